// VTK XML StructuredGrid (.vts): a curvilinear grid, the points given
// explicitly (VTK File Formats, XML section, "StructuredGrid"):
//
//   <StructuredGrid WholeExtent="x0 x1 y0 y1 z0 z1">
//     <Piece Extent="...">  <PointData/> <CellData/>
//       <Points> one 3-component DataArray, one tuple per point, i fastest
//
// The hexahedra between the points are split into tets (VtkXmlStructured).
#include "mesh/VtkXmlStructured.hpp"

namespace ptvk {

namespace {

Result<void> curvilinear_points(VtkXmlFile& f, const XmlNode&, const XmlNode& piece, const Extent& ext,
                                std::vector<glm::dvec3>& out) {
    const XmlNode* points = f.child(piece, "Points");
    if (!points) return f.err(piece, "<Piece> (Extent '" + ext.text() + "') has no <Points>");
    const XmlNode* arr = f.child(*points, "DataArray");
    if (!arr) return f.err(*points, "<Points> has no <DataArray>");
    PTVK_TRY(DataArrayInfo a, f.array_info(*arr));
    if (a.is_string) return f.err(*arr, "the Points DataArray has type String");
    if (a.ncomp != 3) return f.err(*arr, "the Points DataArray has " + std::to_string(a.ncomp) + " components, not 3");
    PTVK_TRY(std::vector<double> xyz, f.read_values<double>(a, ext.points() * 3, "Points"));
    out.reserve(out.size() + ext.points());
    for (std::size_t i = 0; i < ext.points(); ++i) out.emplace_back(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    return success();
}

}  // namespace

Result<VtkXmlDataset> read_vts_dataset(const std::string& name, std::string_view data, const MeshLoadOptions& opts) {
    return read_structured(name, data, "StructuredGrid", opts, curvilinear_points);
}

Result<TetMesh> parse_vts(const std::string& name, std::string_view data, const MeshLoadOptions& opts) {
    PTVK_TRY(VtkXmlDataset ds, read_vts_dataset(name, data, opts));
    return finish_dataset(name, std::move(ds), opts);
}

}  // namespace ptvk
