// VTK XML RectilinearGrid (.vtr): an axis-aligned grid with one coordinate
// array per axis (VTK File Formats, XML section, "RectilinearGrid"):
//
//   <RectilinearGrid WholeExtent="x0 x1 y0 y1 z0 z1">
//     <Piece Extent="...">  <PointData/> <CellData/>
//       <Coordinates> three 1-component DataArrays: x (x1-x0+1 values), y, z
//
// Point (i,j,k) is (x[i], y[j], z[k]); the cells are split into tets
// (VtkXmlStructured).
#include "mesh/VtkXmlStructured.hpp"

namespace ptvk {

namespace {

Result<void> rectilinear_points(VtkXmlFile& f, const XmlNode&, const XmlNode& piece, const Extent& ext,
                                std::vector<glm::dvec3>& out) {
    const XmlNode* coords = f.child(piece, "Coordinates");
    if (!coords) return f.err(piece, "<Piece> (Extent '" + ext.text() + "') has no <Coordinates>");
    const auto arrays = f.doc().children(*coords, "DataArray");
    if (arrays.size() != 3)
        return f.err(*coords, "<Coordinates> has " + std::to_string(arrays.size()) +
                                  " DataArrays, expected 3 (x, y and z)");
    const auto d = ext.dims();
    std::array<std::vector<double>, 3> axis;
    static constexpr const char* kAxis[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
        PTVK_TRY(DataArrayInfo info, f.array_info(*arrays[a]));
        if (info.is_string) return f.err(*arrays[a], std::string("the ") + kAxis[a] + " coordinates have type String");
        if (info.ncomp != 1)
            return f.err(*arrays[a], std::string("the ") + kAxis[a] + " coordinates have " +
                                         std::to_string(info.ncomp) + " components, not 1");
        PTVK_TRY(axis[a], f.read_values<double>(info, d[a], std::string(kAxis[a]) + " coordinates"));
    }
    out.reserve(out.size() + ext.points());
    for (std::uint32_t k = 0; k < d[2]; ++k)
        for (std::uint32_t j = 0; j < d[1]; ++j)
            for (std::uint32_t i = 0; i < d[0]; ++i) out.emplace_back(axis[0][i], axis[1][j], axis[2][k]);
    return success();
}

}  // namespace

Result<VtkXmlDataset> read_vtr_dataset(const std::string& name, std::string_view data, const MeshLoadOptions& opts) {
    return read_structured(name, data, "RectilinearGrid", opts, rectilinear_points);
}

Result<TetMesh> parse_vtr(const std::string& name, std::string_view data, const MeshLoadOptions& opts) {
    PTVK_TRY(VtkXmlDataset ds, read_vtr_dataset(name, data, opts));
    return finish_dataset(name, std::move(ds), opts);
}

}  // namespace ptvk
