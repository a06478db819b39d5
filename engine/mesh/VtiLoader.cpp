// VTK XML ImageData (.vti): a regular grid given by its origin, spacing and
// orientation (VTK File Formats, XML section, "ImageData"; Direction since
// VTK 9):
//
//   <ImageData WholeExtent="x0 x1 y0 y1 z0 z1" Origin="ox oy oz"
//              Spacing="sx sy sz" Direction="d00 d01 d02 d10 ... d22">
//     <Piece Extent="...">  <PointData/> <CellData/>
//
// Point (i,j,k), the extent's global indices, is at
//   Origin + Direction * (i sx, j sy, k sz)
// (vtkImageData::TransformIndexToPhysicalPoint; Direction row-major, the
// identity when absent). The image carries no points in the file, so a
// piece must hold at least one array: its read bounds the point count by
// the file, and an image without data has nothing to render.
#include "mesh/VtkXmlStructured.hpp"

namespace ptvk {

namespace {

Result<void> image_points(VtkXmlFile& f, const XmlNode& grid, const XmlNode& piece, const Extent& ext,
                          std::vector<glm::dvec3>& out) {
    const XmlNode* pd = f.child(piece, "PointData");
    const XmlNode* cd = f.child(piece, "CellData");
    const bool has_data = (pd && !f.doc().children(*pd, "DataArray").empty()) ||
                          (cd && !f.doc().children(*cd, "DataArray").empty());
    if (!has_data)
        return f.err(piece, "<Piece> (Extent '" + ext.text() +
                                "') has no PointData or CellData array: an image without data has nothing to render");
    PTVK_TRY(std::vector<double> origin, read_real_list(f, grid, "Origin", 3, {0, 0, 0}));
    PTVK_TRY(std::vector<double> spacing, read_real_list(f, grid, "Spacing", 3, {1, 1, 1}));
    PTVK_TRY(std::vector<double> dir, read_real_list(f, grid, "Direction", 9, {1, 0, 0, 0, 1, 0, 0, 0, 1}));
    for (int a = 0; a < 3; ++a)
        if (spacing[a] == 0.0) return f.err(grid, "Spacing has a zero component: the image has no volume");
    const auto d = ext.dims();
    out.reserve(out.size() + ext.points());
    for (std::uint32_t k = 0; k < d[2]; ++k)
        for (std::uint32_t j = 0; j < d[1]; ++j)
            for (std::uint32_t i = 0; i < d[0]; ++i) {
                const double u = double(ext.lo[0] + i) * spacing[0];
                const double v = double(ext.lo[1] + j) * spacing[1];
                const double w = double(ext.lo[2] + k) * spacing[2];
                out.emplace_back(origin[0] + dir[0] * u + dir[1] * v + dir[2] * w,
                                 origin[1] + dir[3] * u + dir[4] * v + dir[5] * w,
                                 origin[2] + dir[6] * u + dir[7] * v + dir[8] * w);
            }
    return success();
}

}  // namespace

Result<VtkXmlDataset> read_vti_dataset(const std::string& name, std::string_view data, const MeshLoadOptions& opts) {
    return read_structured(name, data, "ImageData", opts, image_points);
}

Result<TetMesh> parse_vti(const std::string& name, std::string_view data, const MeshLoadOptions& opts) {
    PTVK_TRY(VtkXmlDataset ds, read_vti_dataset(name, data, opts));
    return finish_dataset(name, std::move(ds), opts);
}

}  // namespace ptvk
