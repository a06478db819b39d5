// VTK XML UnstructuredGrid (.vtu) reader, after Kitware's "VTK File
// Formats" (XML section) and what vtkXMLWriter actually writes:
//
//   <VTKFile type="UnstructuredGrid" byte_order=... header_type=...
//            compressor="vtkZLibDataCompressor">
//     <UnstructuredGrid><Piece NumberOfPoints= NumberOfCells=>
//       <PointData>/<CellData> DataArrays, <Points> one 3-component array,
//       <Cells> "connectivity", "offsets" (end of each cell), "types"
//     </Piece></UnstructuredGrid>
//     <AppendedData encoding="raw|base64">_<payload></AppendedData>
//   </VTKFile>
//
// The XML (XmlTokenizer) and the DataArray encodings (VtkXmlFile,
// VtkXmlPayload) are shared with the other VTK XML readers; this file is
// the unstructured grid's semantics: pieces, points, cells to tets.
#include "mesh/VtkCells.hpp"
#include "mesh/VtkXmlReaders.hpp"

#include <algorithm>
#include <limits>

namespace ptvk {

namespace {

class VtuParser {
public:
    VtuParser(VtkXmlFile& file, const MeshLoadOptions& opts) : f_(file), opts_(opts) {}
    Result<VtkXmlDataset> parse();

private:
    Result<void> read_piece(const XmlNode& piece, std::size_t piece_index);
    Result<void> read_points(const XmlNode& piece, std::uint64_t np);
    Result<void> read_cells(const XmlNode& cells, std::uint64_t np, std::uint64_t nc, std::uint32_t base);
    Result<void> read_polyhedron_faces(const XmlNode& cells, vtk::CellArrays& cell_arrays);

    VtkXmlFile& f_;
    const MeshLoadOptions& opts_;
    VtkXmlDataset ds_;
    vtk::TetConversion conv_;
    VtkXmlFieldSet fields_;
};

Result<void> VtuParser::read_points(const XmlNode& piece, std::uint64_t np) {
    const XmlNode* points = f_.child(piece, "Points");
    if (!points && np > 0) return f_.err(piece, "<Piece> has NumberOfPoints " + std::to_string(np) + " but no <Points>");
    if (np == 0) return success();
    const XmlNode* arr = f_.child(*points, "DataArray");
    if (!arr) return f_.err(*points, "<Points> has no <DataArray>");
    PTVK_TRY(DataArrayInfo a, f_.array_info(*arr));
    if (a.is_string) return f_.err(*arr, "the Points DataArray has type String");
    if (a.ncomp != 3) return f_.err(*arr, "the Points DataArray has " + std::to_string(a.ncomp) + " components, not 3");
    PTVK_TRY(std::vector<double> xyz, f_.read_values<double>(a, np * 3, "Points"));
    auto& pos = ds_.mesh.positions;
    pos.reserve(pos.size() + np);
    for (std::size_t i = 0; i < np; ++i) pos.emplace_back(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    return success();
}

Result<void> VtuParser::read_cells(const XmlNode& cells, std::uint64_t np, std::uint64_t nc, std::uint32_t base) {
    const XmlNode* conn_n = nullptr;
    const XmlNode* off_n = nullptr;
    const XmlNode* types_n = nullptr;
    for (auto ci : cells.children) {
        const XmlNode& n = f_.doc().nodes[ci];
        if (n.name != "DataArray") continue;
        auto nm = xml_attr(n, "Name");
        if (nm == "connectivity") conn_n = &n;
        else if (nm == "offsets") off_n = &n;
        else if (nm == "types") types_n = &n;
    }
    if (!conn_n || !off_n || !types_n)
        return f_.err(cells, std::string("<Cells> has no DataArray named '") +
                                 (!conn_n ? "connectivity" : !off_n ? "offsets" : "types") + "'");
    PTVK_TRY(DataArrayInfo oa, f_.array_info(*off_n));
    PTVK_TRY(DataArrayInfo ca, f_.array_info(*conn_n));
    PTVK_TRY(DataArrayInfo ta, f_.array_info(*types_n));
    if (oa.is_string || ca.is_string || ta.is_string) return f_.err(cells, "a <Cells> DataArray has type String");
    vtk::CellArrays cell_arrays;
    {
        PTVK_TRY(std::vector<std::int64_t> ends, f_.read_values<std::int64_t>(oa, nc, "offsets"));
        cell_arrays.offsets.resize(nc + 1);
        cell_arrays.offsets[0] = 0;
        for (std::size_t i = 0; i < nc; ++i) {
            // Each offset is where cell i ends in the connectivity.
            if (ends[i] < 0 || static_cast<std::uint64_t>(ends[i]) < cell_arrays.offsets[i])
                return f_.err(*off_n, "offsets value " + std::to_string(i) + " (" + std::to_string(ends[i]) +
                                          ") is negative or below the previous one");
            cell_arrays.offsets[i + 1] = static_cast<std::uint64_t>(ends[i]);
        }
    }
    PTVK_TRY(cell_arrays.connectivity, f_.read_values<std::int64_t>(ca, cell_arrays.offsets.back(), "connectivity"));
    PTVK_TRY(cell_arrays.types, f_.read_values<std::int64_t>(ta, nc, "types"));
    for (std::size_t c = 0; c < nc; ++c)
        if (auto r = vtk::check_cell_type(cell_arrays.types[c], c); !r) return f_.err(*types_n, r.error().message);
    PTVK_CHECK_OK(read_polyhedron_faces(cells, cell_arrays));
    if (auto r = vtk::cells_to_tets(cell_arrays, ds_.mesh.positions, np, base, opts_.higher_order, ds_.mesh.tets, conv_);
        !r)
        return f_.err(*conn_n, r.error().message);
    return success();
}

// Polyhedra (type 42): <Cells> also holds "faces" and "faceoffsets" (the
// end of each cell's face stream, -1 for other cells); the face streams are
// checked and attached by vtk::attach_vtu_faces.
Result<void> VtuParser::read_polyhedron_faces(const XmlNode& cells, vtk::CellArrays& cell_arrays) {
    if (std::find(cell_arrays.types.begin(), cell_arrays.types.end(), vtk::kPolyhedron) == cell_arrays.types.end())
        return success();
    const XmlNode* faces_n = nullptr;
    const XmlNode* offsets_n = nullptr;
    for (auto ci : cells.children) {
        const XmlNode& n = f_.doc().nodes[ci];
        if (n.name != "DataArray") continue;
        if (xml_attr(n, "Name") == "faces") faces_n = &n;
        if (xml_attr(n, "Name") == "faceoffsets") offsets_n = &n;
    }
    if (!faces_n || !offsets_n)
        return f_.err(cells, "<Cells> holds polyhedra (VTK type 42) but no DataArray named '" +
                                 std::string(!faces_n ? "faces" : "faceoffsets") + "'");
    PTVK_TRY(DataArrayInfo fa, f_.array_info(*faces_n));
    PTVK_TRY(DataArrayInfo oa, f_.array_info(*offsets_n));
    if (fa.is_string || oa.is_string) return f_.err(cells, "the faces or faceoffsets DataArray has type String");
    PTVK_TRY(std::vector<std::int64_t> offsets, f_.read_values<std::int64_t>(oa, cell_arrays.cell_count(), "faceoffsets"));
    std::int64_t nfaces = 0;
    for (auto o : offsets) nfaces = std::max(nfaces, o);
    PTVK_TRY(std::vector<std::int64_t> faces, f_.read_values<std::int64_t>(fa, static_cast<std::uint64_t>(nfaces), "faces"));
    if (auto r = vtk::attach_vtu_faces(cell_arrays, std::move(faces), offsets); !r)
        return f_.err(*offsets_n, r.error().message);
    return success();
}

Result<void> VtuParser::read_piece(const XmlNode& piece, std::size_t piece_index) {
    const std::uint64_t max_points = std::numeric_limits<std::uint32_t>::max() - 1 - ds_.mesh.positions.size();
    PTVK_TRY(std::uint64_t np, f_.uint_attr(piece, "NumberOfPoints", max_points));
    PTVK_TRY(std::uint64_t nc, f_.uint_attr(piece, "NumberOfCells", std::uint64_t(1) << 40));
    const std::uint32_t base = static_cast<std::uint32_t>(ds_.mesh.positions.size());
    PTVK_CHECK_OK(read_points(piece, np));
    const XmlNode* cells = f_.child(piece, "Cells");
    if (!cells && nc > 0) return f_.err(piece, "<Piece> has NumberOfCells " + std::to_string(nc) + " but no <Cells>");
    if (nc > 0) PTVK_CHECK_OK(read_cells(*cells, np, nc, base));
    if (const XmlNode* pd = f_.child(piece, "PointData")) PTVK_CHECK_OK(fields_.read(f_, *pd, false, np, piece_index));
    if (const XmlNode* cd = f_.child(piece, "CellData")) PTVK_CHECK_OK(fields_.read(f_, *cd, true, nc, piece_index));
    return success();
}

Result<VtkXmlDataset> VtuParser::parse() {
    const XmlNode* grid = f_.child(f_.root(), "UnstructuredGrid");
    if (!grid) return f_.err(f_.root(), "<VTKFile> has no <UnstructuredGrid>");
    std::size_t npieces = 0;
    for (const XmlNode* piece : f_.doc().children(*grid, "Piece")) PTVK_CHECK_OK(read_piece(*piece, npieces++));
    if (npieces == 0) return f_.err(*grid, "<UnstructuredGrid> has no <Piece>");
    ds_.skipped_cells = conv_.skipped_cells;
    if (ds_.mesh.tets.empty())
        ds_.no_volume = "no 3D cells (" + std::to_string(conv_.skipped_cells) +
                        " cells of lower dimension were skipped), so there are zero tetrahedra";
    if (!ds_.mesh.tets.empty()) {
        conv_.derived.finish(ds_.mesh);  // vertices added by the cell splits
        fields_.finish(
            npieces,
            [&](const std::vector<double>& per_cell) {
                return vtk::cell_values_to_tets(per_cell, conv_.cell_first_tet, ds_.mesh.tets.size());
            },
            ds_, [&](std::vector<double>& v) { conv_.derived.extend(v); });
    }
    return std::move(ds_);
}

}  // namespace

Result<VtkXmlDataset> read_vtu_dataset(const std::string& name, std::string_view data, const MeshLoadOptions& opts) {
    PTVK_TRY(VtkXmlFile file, VtkXmlFile::parse(name, data, {"UnstructuredGrid"}));
    VtuParser p(file, opts);
    return p.parse();
}

Result<TetMesh> parse_vtu(const std::string& name, std::string_view data, const MeshLoadOptions& opts) {
    PTVK_TRY(VtkXmlDataset ds, read_vtu_dataset(name, data, opts));
    return finish_dataset(name, std::move(ds), opts);
}

}  // namespace ptvk
