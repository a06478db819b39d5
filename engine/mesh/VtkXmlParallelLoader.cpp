// VTK XML parallel headers (.pvtu .pvts .pvtr .pvti; VTK File Formats, XML
// section, "Parallel File Formats"):
//
//   <VTKFile type="PUnstructuredGrid">            (PStructuredGrid, ...)
//     <PUnstructuredGrid GhostLevel="0">          (WholeExtent= for the structured ones)
//       <PPointData> <PDataArray Name= type= NumberOfComponents=/> ...
//       <PCellData> ...   <PPoints> ...
//       <Piece Source="name_0.vtu"/>              (Extent= for the structured ones)
//
// Every piece file is read (relative to the header's folder) and must hold
// exactly the numeric point and cell arrays the header declares, with the
// declared component counts; the pieces are then merged (VtkXmlCollection:
// coincident points on piece boundaries are not merged). Ghost cells
// (GhostLevel > 0) overlap neighbouring pieces and would be rendered twice,
// so such files are refused with a message.
#include "core/FileBytes.hpp"
#include "mesh/LoaderSupport.hpp"
#include "mesh/VtkXmlCollection.hpp"
#include "mesh/VtkXmlReaders.hpp"
#include "mesh/VtkXmlStructured.hpp"

#include <functional>
#include <set>

namespace ptvk {

namespace {

struct ParallelKind {
    std::string_view header_type;  // PUnstructuredGrid; its pieces are UnstructuredGrid files
    bool structured;
    Result<VtkXmlDataset> (*read)(const std::string&, std::string_view, const MeshLoadOptions&);
};

constexpr ParallelKind kKinds[] = {
    {"PUnstructuredGrid", false, read_vtu_dataset},
    {"PStructuredGrid", true, read_vts_dataset},
    {"PRectilinearGrid", true, read_vtr_dataset},
    {"PImageData", true, read_vti_dataset},
};

std::string kind_text(bool per_cell) { return per_cell ? "cell" : "point"; }

// The numeric arrays a <PPointData>/<PCellData> declares.
Result<std::vector<VtkXmlArrayDecl>> declared_arrays(const VtkXmlFile& f, const XmlNode& grid) {
    std::vector<VtkXmlArrayDecl> out;
    for (const bool per_cell : {false, true}) {
        const XmlNode* sec = f.child(grid, per_cell ? "PCellData" : "PPointData");
        if (!sec) continue;
        for (const XmlNode* n : f.doc().children(*sec, "PDataArray")) {
            PTVK_TRY(DataArrayInfo a, f.array_info(*n));
            if (!a.is_string) out.push_back({a.name, per_cell, a.ncomp});
        }
    }
    return out;
}

// A piece's arrays against the header's: same names, kinds and components.
Result<void> check_piece_arrays(const VtkXmlFile& f, const XmlNode& piece_node, std::size_t index,
                                const std::string& piece_file, const std::vector<VtkXmlArrayDecl>& declared,
                                const std::vector<VtkXmlArrayDecl>& got) {
    const std::string who = "piece " + std::to_string(index) + " (" + piece_file + ")";
    auto find = [](const std::vector<VtkXmlArrayDecl>& v, const VtkXmlArrayDecl& d) -> const VtkXmlArrayDecl* {
        for (const auto& x : v)
            if (x.name == d.name && x.per_cell == d.per_cell) return &x;
        return nullptr;
    };
    for (const auto& d : declared) {
        const VtkXmlArrayDecl* g = find(got, d);
        if (!g)
            return f.err(piece_node, who + " has no " + kind_text(d.per_cell) + " array '" + d.name +
                                         "', which the header declares");
        if (g->ncomp != d.ncomp)
            return f.err(piece_node, who + ": " + kind_text(d.per_cell) + " array '" + d.name + "' has " +
                                         std::to_string(g->ncomp) + " components, the header declares " +
                                         std::to_string(d.ncomp));
    }
    for (const auto& g : got)
        if (!find(declared, g))
            return f.err(piece_node, who + " has " + kind_text(g.per_cell) + " array '" + g.name +
                                         "', which the header does not declare");
    return success();
}

Result<TetMesh> read_parallel(VtkXmlFile& f, const ParallelKind& kind, const MeshLoadOptions& opts,
                              MeshSourceInfo* info) {
    const XmlNode* grid = f.child(f.root(), kind.header_type);
    if (!grid) return f.err(f.root(), "<VTKFile> has no <" + std::string(kind.header_type) + ">");
    if (xml_attr(*grid, "GhostLevel")) {
        PTVK_TRY(std::uint64_t ghost, f.uint_attr(*grid, "GhostLevel", 1u << 16));
        if (ghost > 0)
            return f.err(*grid, "GhostLevel " + std::to_string(ghost) +
                                    ": the pieces overlap by ghost cells, which would be rendered twice "
                                    "(only GhostLevel 0 is supported)");
    }
    std::optional<Extent> whole;
    if (kind.structured) {
        PTVK_TRY(whole, read_extent(f, *grid, "WholeExtent"));
    }
    PTVK_TRY(std::vector<VtkXmlArrayDecl> declared, declared_arrays(f, *grid));
    const MeshLoadOptions member = member_options(opts);
    std::set<std::filesystem::path> seen;
    std::vector<TetMesh> parts;
    std::size_t index = 0, skipped_cells = 0;
    for (const XmlNode* piece : f.doc().children(*grid, "Piece")) {
        if (whole) {
            PTVK_TRY(Extent ext, read_extent(f, *piece, "Extent"));
            for (int a = 0; a < 3; ++a)
                if (ext.lo[a] < whole->lo[a] || ext.hi[a] > whole->hi[a])
                    return f.err(*piece, "piece " + std::to_string(index) + " Extent '" + ext.text() +
                                             "' lies outside the WholeExtent '" + whole->text() + "'");
        }
        PTVK_TRY(std::filesystem::path path, resolve_member(f.name(), *piece, "Source", seen));
        auto bytes = read_file_bytes(path);
        if (!bytes)
            return f.err(*piece, "piece " + std::to_string(index) + ": " + bytes.error().message);
        PTVK_TRY(VtkXmlDataset ds, kind.read(path.string(), *bytes, member));
        PTVK_CHECK_OK(check_piece_arrays(f, *piece, index, path.string(), declared, ds.arrays));
        skipped_cells += ds.skipped_cells;
        parts.push_back(std::move(ds.mesh));
        ++index;
    }
    if (parts.empty()) return f.err(*grid, "<" + std::string(kind.header_type) + "> has no <Piece>");
    PTVK_TRY(TetMesh mesh, merge_parts(f.name(), std::move(parts)));
    if (mesh.tets.empty())
        return Error::in_file(f.name(), "the " + std::to_string(index) + " pieces hold no 3D cells (" +
                                            std::to_string(skipped_cells) +
                                            " cells of lower dimension were skipped), so there are zero tetrahedra");
    if (info) info->pieces = index;
    PTVK_CHECK_OK(finish_loaded_mesh(mesh, f.name(), opts));
    return mesh;
}

}  // namespace

Result<TetMesh> parse_vtk_parallel(const std::string& name, std::string_view data, const MeshLoadOptions& opts,
                                   MeshSourceInfo* info) {
    PTVK_TRY(VtkXmlFile f, VtkXmlFile::parse(name, data, {"PUnstructuredGrid", "PStructuredGrid", "PRectilinearGrid",
                                                          "PImageData"}));
    for (const auto& k : kKinds)
        if (f.type() == k.header_type) return read_parallel(f, k, opts, info);
    return f.err(f.root(), "unreachable VTKFile type");
}

}  // namespace ptvk
