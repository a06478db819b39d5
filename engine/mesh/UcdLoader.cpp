// AVS UCD, ASCII (the AVS/Express "Unstructured Cell Data" file, e.g. the
// KVS spx.inp data set). Layout:
//
//   # comment lines (top of file only)
//   nnodes ncells nnode_data ncell_data nmodel_data
//   id x y z                          nnodes lines; ids arbitrary (usually 1-based)
//   id mat type v1 v2 ...             ncells lines; v* are node ids
//   [node data, if nnode_data > 0]    ncomp size1 size2 ...
//                                     "label, unit" (one line per component)
//                                     id v1 v2 ...  (nnodes lines, sum(size) values)
//   [cell data, if ncell_data > 0]    the same, with cell ids
//   [model data]                      ignored
//
// Cell types: tet (4), pyr (5), prism (6), hex (8). UCD orders hex and prism
// corners like VTK; the pyramid lists its apex FIRST (VTK's vtkAVSucdReader
// rotates 0,1,2,3,4 -> 1,2,3,4,0), so we rotate it to VTK's apex-last order
// before splitting. Lower-dimensional cells (pt, line, tri, quad) carry no
// volume and are rejected with their line; quadratic cells are not part of
// the ASCII UCD cell list we know, so any other type name is an error too.
//
// Node data components become point scalars named by the label (the text
// before the comma, trimmed); a component of size k > 1 becomes label_0 ..
// label_{k-1} plus label_magnitude. Cell data is moved to the vertices with
// cell_to_point (volume-weighted).
#include "core/TextReader.hpp"
#include "mesh/LoaderSupport.hpp"
#include "mesh/MeshLoader.hpp"

#include <array>
#include <cmath>
#include <span>

namespace ptvk {
namespace {

struct DataField {
    std::string name;
    std::vector<double> values;  // one per node or per cell
};

// The header of a node- or cell-data block: "ncomp size1 size2 ..." and
// one "label, unit" line per component.
struct DataLayout {
    std::vector<std::uint64_t> sizes;  // values per component
    std::uint64_t total = 0;           // values per row
    std::vector<std::string> labels;
};

Result<DataLayout> read_data_layout(TextReader& r, std::uint64_t count, const char* kind) {
    const std::string k(kind);
    PTVK_TRY(const std::uint64_t ncomp, r.next_uint(k + " data component count"));
    if (ncomp == 0) return r.error(k + " data declares zero components");
    if (ncomp > r.remaining_bytes() / 4)
        return r.error(k + " data declares " + std::to_string(ncomp) + " components, more than the file can hold");
    DataLayout l;
    l.sizes.resize(static_cast<std::size_t>(ncomp));
    for (std::uint64_t c = 0; c < ncomp; ++c) {
        PTVK_TRY(l.sizes[static_cast<std::size_t>(c)], r.next_uint(k + " data component size"));
        const std::uint64_t s = l.sizes[static_cast<std::size_t>(c)];
        if (s == 0) return r.error(k + " data component " + std::to_string(c) + " has size 0");
        l.total += s;
        if (l.total > r.remaining_bytes() / 2)
            return r.error(k + " data component sizes exceed what the file can hold");
    }
    PTVK_CHECK_OK(expect_end_of_line(r, {kind, ncomp, "data component sizes"}));
    // Each row is an id and `total` values of >= 2 bytes each.
    if (count > 0 && (l.total + 1) > r.remaining_bytes() / 2 / count)
        return r.error(k + " data declares " + std::to_string(count) + " rows of " + std::to_string(l.total) +
                       " values, more than the remaining " + std::to_string(r.remaining_bytes()) + " bytes can hold");
    for (std::uint64_t c = 0; c < ncomp; ++c) {
        if (r.at_end()) return r.error("unexpected end of file, expected the label of " + k + " data component " +
                                       std::to_string(c));
        const std::string_view line = *r.next_line();
        std::string_view label = trim(line.substr(0, line.find(',')));
        l.labels.emplace_back(label.empty() ? k + "_data_" + std::to_string(c) : std::string(label));
    }
    return l;
}

// `count` rows "id v1 v2 ...", `total` values each, stored by the index of
// the id (row-major).
Result<std::vector<double>> read_data_rows(TextReader& r, std::uint64_t count, std::uint64_t total, const IdMap& ids,
                                           const char* kind) {
    const std::string k(kind);
    std::vector<double> values(static_cast<std::size_t>(count * total));
    std::vector<std::uint8_t> seen(static_cast<std::size_t>(count), 0);
    for (std::uint64_t row = 0; row < count; ++row) {
        PTVK_TRY(const std::uint64_t id, read_uint(r, {kind, row, "data id"}));
        const std::uint32_t index = ids.find(id);
        if (index == kNoIndex) return r.error(k + " data row " + std::to_string(row) + " names unknown " + k + " id " +
                                           std::to_string(id));
        if (seen[index]) return r.error(k + " data for " + k + " id " + std::to_string(id) + " appears twice");
        seen[index] = 1;
        double* out = values.data() + static_cast<std::size_t>(index) * total;
        // Data may hold NaN or Inf; only the selected scalar refuses them
        // (finish_loaded_mesh, MeshLoadOptions::non_finite).
        for (std::uint64_t j = 0; j < total; ++j) {
            PTVK_TRY(out[j], read_real(r, {kind, id, "data value", static_cast<std::int64_t>(j)}, false));
        }
        PTVK_CHECK_OK(expect_end_of_line(r, {kind, id, "data"}));
    }
    return values;
}

// The components as fields: a component of size k > 1 becomes label_0 ..
// label_{k-1} and label_magnitude.
std::vector<DataField> split_components(const DataLayout& l, const std::vector<double>& values, std::uint64_t count) {
    std::vector<DataField> fields;
    std::uint64_t offset = 0;
    for (std::size_t c = 0; c < l.sizes.size(); ++c) {
        const std::uint64_t s = l.sizes[c];
        auto column = [&](std::uint64_t j) {
            std::vector<double> v(static_cast<std::size_t>(count));
            for (std::uint64_t i = 0; i < count; ++i) v[i] = values[static_cast<std::size_t>(i * l.total + offset + j)];
            return v;
        };
        const std::string& label = l.labels[c];
        if (s == 1) {
            fields.push_back({label, column(0)});
        } else {
            std::vector<double> mag(static_cast<std::size_t>(count), 0.0);
            for (std::uint64_t j = 0; j < s; ++j) {
                auto v = column(j);
                for (std::size_t i = 0; i < v.size(); ++i) mag[i] += v[i] * v[i];
                fields.push_back({label + "_" + std::to_string(j), std::move(v)});
            }
            for (double& m : mag) m = std::sqrt(m);
            fields.push_back({label + "_magnitude", std::move(mag)});
        }
        offset += s;
    }
    return fields;
}

// One node- or cell-data block. `count` rows keyed by ids in `ids`.
Result<std::vector<DataField>> read_data_block(TextReader& r, std::uint64_t count, const IdMap& ids,
                                               const char* kind) {
    PTVK_TRY(const DataLayout layout, read_data_layout(r, count, kind));
    PTVK_TRY(const std::vector<double> values, read_data_rows(r, count, layout.total, ids, kind));
    return split_components(layout, values, count);
}

struct UcdCounts {
    std::uint64_t nodes = 0, cells = 0, node_data = 0, cell_data = 0;
};

// The first line after the comments: five counts, checked against the
// bytes that follow.
Result<UcdCounts> read_counts(TextReader& r) {
    UcdCounts n;
    PTVK_TRY(n.nodes, r.next_uint("the node count"));
    PTVK_TRY(n.cells, r.next_uint("the cell count"));
    PTVK_TRY(n.node_data, r.next_uint("the node data count"));
    PTVK_TRY(n.cell_data, r.next_uint("the cell data count"));
    // Model data is not used by the renderer.
    PTVK_TRY(const std::uint64_t nmodel_data, r.next_uint("the model data count"));
    (void)nmodel_data;
    if (r.more_on_line())
        return r.error("unexpected extra value " + quote_token(r.peek_token()) + " after the 5 header counts");
    // "id x y z\n" and the shortest cell line take at least 8 bytes each.
    const std::uint64_t left = r.remaining_bytes();
    if (n.nodes > left / 8 || n.cells > left / 8 || (n.nodes + n.cells) * 8 > left)
        return r.error("the header declares " + std::to_string(n.nodes) + " nodes and " + std::to_string(n.cells) +
                       " cells, more than the remaining " + std::to_string(left) + " bytes can hold");
    if (n.nodes >= kNoIndex) return r.error("too many nodes (" + std::to_string(n.nodes) + ") for 32-bit indices");
    return n;
}

Result<void> read_nodes(TextReader& r, std::uint64_t nnodes, TetMesh& mesh, IdMap& node_ids) {
    mesh.positions.resize(static_cast<std::size_t>(nnodes));
    for (std::uint64_t i = 0; i < nnodes; ++i) {
        PTVK_TRY(const std::uint64_t id, read_uint(r, {"node", i, "id"}));
        if (!node_ids.insert(id, static_cast<std::uint32_t>(i)))
            return r.error("node id " + std::to_string(id) + " appears twice");
        auto& p = mesh.positions[static_cast<std::size_t>(i)];
        PTVK_TRY(p.x, read_real(r, {"node", id, "x"}));
        PTVK_TRY(p.y, read_real(r, {"node", id, "y"}));
        PTVK_TRY(p.z, read_real(r, {"node", id, "z"}));
        PTVK_CHECK_OK(expect_end_of_line(r, {"node", id}));
    }
    return success();
}

// The corner count of a cell type name.
Result<std::size_t> cell_corner_count(TextReader& r, std::uint64_t id, std::string_view type) {
    if (iequals(type, "tet")) return 4;
    if (iequals(type, "pyr")) return 5;
    if (iequals(type, "prism")) return 6;
    if (iequals(type, "hex")) return 8;
    if (iequals(type, "pt") || iequals(type, "line") || iequals(type, "tri") || iequals(type, "quad"))
        return r.error("cell " + std::to_string(id) + " has type " + quote_token(type) +
                       ", which has no volume; only tet, pyr, prism and hex cells are supported");
    return r.error("cell " + std::to_string(id) + " has unknown or unsupported type " + quote_token(type) +
                   " (supported: tet, pyr, prism, hex; quadratic cells are not supported)");
}

// The tets of a cell of n corners v (UCD corner order, see the top).
void append_cell_tets(std::size_t n, std::span<const std::uint32_t, 8> v, std::vector<Tet>& tets) {
    switch (n) {
        case 4: tets.push_back({v[0], v[1], v[2], v[3]}); break;
        case 5: {
            const std::array<std::uint32_t, 5> pyr = {v[1], v[2], v[3], v[4], v[0]};
            split_pyramid(pyr, tets);
            break;
        }
        case 6: split_wedge(v.first<6>(), tets); break;
        default: split_hex(v, tets); break;
    }
}

// The cells, split into tets. With cell data (`cell_ids` sized for it),
// also each cell id's index and each cell's first tet, plus a sentinel.
struct UcdCells {
    IdMap ids{0};
    std::vector<std::uint32_t> first_tet;
};

Result<UcdCells> read_cells(TextReader& r, std::uint64_t ncells, bool want_cells, const IdMap& node_ids,
                            TetMesh& mesh) {
    UcdCells cells{IdMap(want_cells ? ncells : 0), {}};
    if (want_cells) cells.first_tet.reserve(static_cast<std::size_t>(ncells + 1));
    mesh.tets.reserve(static_cast<std::size_t>(ncells));
    for (std::uint64_t c = 0; c < ncells; ++c) {
        PTVK_TRY(const std::uint64_t id, read_uint(r, {"cell", c, "id"}));
        // The material id is not used; it is usually an integer, but any
        // token is accepted.
        if (!r.next_token()) return r.error("unexpected end of file, expected the material of cell " + std::to_string(id));
        const auto type_tok = r.next_token();
        if (!type_tok) return r.error("unexpected end of file, expected the type of cell " + std::to_string(id));
        PTVK_TRY(const std::size_t n, cell_corner_count(r, id, *type_tok));
        std::array<std::uint32_t, 8> v{};
        for (std::size_t k = 0; k < n; ++k) {
            PTVK_TRY(const std::uint64_t nid, read_uint(r, {"cell", id, "node", static_cast<std::int64_t>(k)}));
            v[k] = node_ids.find(nid);
            if (v[k] == kNoIndex)
                return r.error("cell " + std::to_string(id) + " node " + std::to_string(k) + " refers to unknown node id " +
                               std::to_string(nid));
        }
        PTVK_CHECK_OK(expect_end_of_line(r, {"cell", id}));
        if (want_cells) {
            if (!cells.ids.insert(id, static_cast<std::uint32_t>(c)))
                return r.error("cell id " + std::to_string(id) + " appears twice");
            cells.first_tet.push_back(static_cast<std::uint32_t>(mesh.tets.size()));
        }
        append_cell_tets(n, v, mesh.tets);
        if (mesh.tets.size() >= kNoIndex) return r.error("too many tetrahedra for 32-bit indexing");
    }
    if (want_cells) cells.first_tet.push_back(static_cast<std::uint32_t>(mesh.tets.size()));
    return cells;
}

}  // namespace

Result<TetMesh> parse_ucd(const std::string& name, std::string_view data, const MeshLoadOptions& opts) {
    // Binary UCD starts with the byte 7. AVS documents only the ASCII
    // layout (AVS/Express "Read UCD" help); the binary one is known only
    // from other readers' code, with no published description or sample
    // file to test against, so it is refused with what the file looked like.
    if (!data.empty() && data[0] == 7)
        return Error::in_file(name, "is a binary AVS UCD file (" + std::to_string(data.size()) +
                                        " bytes, starting with the byte 0x07 that marks binary UCD); only ASCII UCD is "
                                        "read (a first line of 5 counts: nodes cells node-data cell-data model-data), "
                                        "so write it as ASCII UCD or VTK");
    TextReader r(name, data);
    skip_comment_lines(r);  // '#' lines, at the top of the file only
    PTVK_TRY(const UcdCounts n, read_counts(r));

    TetMesh mesh;
    IdMap node_ids(n.nodes);
    PTVK_CHECK_OK(read_nodes(r, n.nodes, mesh, node_ids));
    // Cell data needs cell id -> cell index and cell -> its tets.
    PTVK_TRY(const UcdCells cells, read_cells(r, n.cells, n.cell_data > 0, node_ids, mesh));

    if (n.node_data > 0) {
        PTVK_TRY(auto fields, read_data_block(r, n.nodes, node_ids, "node"));
        for (auto& f : fields) mesh.add_scalar(unique_name(mesh, f.name), std::move(f.values));
    }
    if (n.cell_data > 0) {
        PTVK_TRY(auto fields, read_data_block(r, n.cells, cells.ids, "cell"));
        const auto& first_tet = cells.first_tet;
        std::vector<double> per_tet(mesh.tet_count());
        for (auto& f : fields) {
            for (std::size_t c = 0; c + 1 < first_tet.size(); ++c)
                for (std::uint32_t t = first_tet[c]; t < first_tet[c + 1]; ++t) per_tet[t] = f.values[c];
            mesh.add_scalar(unique_name(mesh, f.name), cell_to_point(mesh, per_tet));
        }
    }
    PTVK_CHECK_OK(finish_loaded_mesh(mesh, name, opts));
    return mesh;
}

}  // namespace ptvk
