// gmsh .msh version 4.1, ASCII (gmsh reference manual, "MSH file format").
//
//   $MeshFormat   "4.1 0 8": version, file type (0 ASCII, 1 binary), data size
//   $Entities     parsed only to be skipped exactly (points, curves, surfaces,
//                 volumes with their physical and bounding tags)
//   $Nodes        numBlocks numNodes minTag maxTag, then per block
//                 "entityDim entityTag parametric count", count node tags, then
//                 count rows "x y z [u [v [w]]]" (u, v, w per entityDim when
//                 parametric). Tags may be sparse.
//   $Elements     numBlocks numElements minTag maxTag, then per block
//                 "entityDim entityTag type count" and count rows "tag node...".
//   $NodeData     string tags (first = field name), real tags (time), integer
//                 tags (time step, component count, entity count, ...), then
//                 "nodeTag value" rows. $ElementData is the same per element.
//   anything else ($PhysicalNames, $Periodic, $Foo ... $EndFoo) is skipped.
//
// Volume elements: 4 tet4, 5 hex8, 6 prism6, 7 pyramid5, and the
// higher-order ones: 11 tet10, 12 hex27, 13 prism18, 14 pyramid14, 17 hex20,
// 18 prism15, 19 pyramid13 (corners or subdivided, HigherOrder.hpp), and
// for their corners only 29-31 tet20/35/56, 90-91 prism40/75, 92-93
// hex64/125, 118-119 pyramid30/55 (gmsh lists every element's corners
// first). Elements of lower dimension (points, lines, triangles, quads of
// any order) are boundary or physical-group tags and are skipped; any
// other 3D type is an error. Node order: for the LINEAR hexahedron, prism
// and pyramid, gmsh's reference elements list their corners exactly as VTK
// does (hex: bottom face 0-1-2-3 then top 4-5-6-7; prism: triangle 0-1-2
// then 3-4-5; pyramid: base 0-1-2-3 then apex 4), so no permutation is
// needed; the second-order nodes are permuted to VTK's order (kToVtk*).
//
// Only data with one component is used (vectors and tensors are skipped
// without error, as the renderer needs a scalar). Several $NodeData
// sections with the same name (time steps, partitions) are merged, a later
// section overwriting earlier values; nodes a field never mentions get 0.
// $ElementData is averaged onto the vertices with cell_to_point; data for
// elements that are not volume cells is ignored.
#include "core/TextReader.hpp"
#include "mesh/LoaderSupport.hpp"
#include "mesh/HigherOrder.hpp"
#include "mesh/MeshLoader.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <limits>

namespace ptvk {
namespace {

// A count of items that each take at least `min_bytes`; refused before
// anything is allocated if the rest of the file cannot hold them.
Result<std::uint64_t> read_count(TextReader& r, const char* what, std::uint64_t min_bytes) {
    PTVK_TRY(const std::uint64_t n, r.next_uint(what));
    if (n > r.remaining_bytes() / min_bytes)
        return r.error(std::string(what) + " is " + std::to_string(n) + ", more than the remaining " +
                       std::to_string(r.remaining_bytes()) + " bytes can hold");
    return n;
}

// Skips to the line "$End<section>" (the reader is just past "$<section>").
Result<void> skip_section(TextReader& r, std::string_view section) {
    const std::size_t start = r.line();
    const std::string end = "$End" + std::string(section);
    while (auto line = r.next_line())
        if (trim(*line) == end) return success();
    return Error::at_line(r.name(), start, "section $" + std::string(section) + " has no " + end);
}

Result<void> expect_end(TextReader& r, std::string_view section) {
    const std::string end = "$End" + std::string(section);
    const auto tok = r.next_token();
    if (!tok) return r.error("unexpected end of file, expected " + end);
    if (*tok != end) return r.error("expected " + end + ", got " + quote_token(*tok));
    return success();
}

// Node count and dimension of gmsh element types (gmsh manual, "MSH file
// format", element types). dim = -1: unknown to us.
struct ElementInfo {
    int nodes = 0;
    int dim = -1;
};

ElementInfo element_info(std::int64_t type) {
    switch (type) {
        case 15: return {1, 0};
        case 1: return {2, 1};
        case 8: return {3, 1};
        case 26: return {4, 1};
        case 27: return {5, 1};
        case 28: return {6, 1};
        case 2: return {3, 2};
        case 3: return {4, 2};
        case 9: return {6, 2};
        case 10: return {9, 2};
        case 16: return {8, 2};
        case 20: return {9, 2};
        case 21: return {10, 2};
        case 22: return {12, 2};
        case 23: return {15, 2};
        case 24: return {15, 2};
        case 25: return {21, 2};
        case 4: return {4, 3};
        case 5: return {8, 3};
        case 6: return {6, 3};
        case 7: return {5, 3};
        case 11: return {10, 3};
        case 12: return {27, 3};
        case 13: return {18, 3};
        case 14: return {14, 3};
        case 17: return {20, 3};
        case 18: return {15, 3};
        case 19: return {13, 3};
        case 29: return {20, 3};
        case 30: return {35, 3};
        case 31: return {56, 3};
        case 90: return {40, 3};
        case 91: return {75, 3};
        case 92: return {64, 3};
        case 93: return {125, 3};
        case 118: return {30, 3};
        case 119: return {55, 3};
        default: return {};
    }
}

// gmsh's second-order volumes as the complete quadratic node sets of
// HigherOrder.hpp (VTK order): slot k takes gmsh node kTo...[k]. gmsh
// lists the edges of a hexahedron as 01 03 04 12 15 23 26 37 45 47 56 67
// and its face centres as (0,3,2,1) (0,1,5,4) (0,3,7,4) (1,2,6,5)
// (2,3,7,6) (4,5,6,7); a prism's edges as 01 02 03 12 14 25 34 35 45 and
// quad faces (0,1,4,3) (0,3,5,2) (1,2,5,4); a pyramid's edges as 01 03 04
// 12 14 23 24 34, then the base centre; a tet's as 01 12 20 30 32 31.
constexpr int kToVtkTet[10] = {0, 1, 2, 3, 4, 5, 6, 7, 9, 8};
constexpr int kToVtkHex[27] = {0,  1,  2,  3,  4,  5,  6,  7,  8,  11, 13, 9,  16, 18,
                               19, 17, 10, 12, 14, 15, 22, 23, 21, 24, 20, 25, 26};
constexpr int kToVtkWedge[18] = {0, 1, 2, 3, 4, 5, 6, 9, 7, 12, 14, 13, 8, 10, 11, 15, 17, 16};
constexpr int kToVtkPyramid[14] = {0, 1, 2, 3, 4, 5, 8, 10, 6, 7, 9, 11, 12, 13};

struct HigherOrderType {
    QuadraticShape shape;
    const int* to_vtk;  // nullptr: order 3 or more, corners only
};

HigherOrderType higher_order_type(std::int64_t type) {
    switch (type) {
        case 11: return {QuadraticShape::Tetra, kToVtkTet};
        case 12:
        case 17: return {QuadraticShape::Hex, kToVtkHex};
        case 13:
        case 18: return {QuadraticShape::Wedge, kToVtkWedge};
        case 14:
        case 19: return {QuadraticShape::Pyramid, kToVtkPyramid};
        case 29:
        case 30:
        case 31: return {QuadraticShape::Tetra, nullptr};
        case 90:
        case 91: return {QuadraticShape::Wedge, nullptr};
        case 92:
        case 93: return {QuadraticShape::Hex, nullptr};
        default: return {QuadraticShape::Pyramid, nullptr};  // 118, 119
    }
}

struct NodeField {
    std::string name;
    std::vector<double> values;
};

struct TetField {
    std::string name;
    std::vector<double> values;         // per tet
    std::vector<std::uint8_t> covered;  // per tet
};

struct GmshState {
    TetMesh mesh;
    IdMap node_ids{0};
    bool have_nodes = false;
    bool have_elements = false;
    IdMap element_ids{0};                // volume elements only
    std::vector<std::uint32_t> first_tet;  // per volume element, plus a sentinel
    std::vector<NodeField> node_fields;
    std::vector<TetField> tet_fields;
    DerivedPoints derived;  // face and body nodes that subdivision adds
    // Every distinct field costs a value per vertex (or tet) however few
    // values its section lists, so many tiny sections with new names could
    // make a small file allocate without bound. A fully listed field takes
    // at least 4 file bytes per value; allowing 4 values per input byte in
    // total leaves real files (even with sparse partial fields) far inside.
    std::uint64_t field_value_budget = 0;
};

Result<void> parse_entities(TextReader& r) {
    std::uint64_t counts[4];
    for (auto& c : counts) {
        PTVK_TRY(c, read_count(r, "an $Entities count", 2));
    }
    static constexpr const char* kinds[4] = {"point entity", "curve entity", "surface entity", "volume entity"};
    for (int dim = 0; dim < 4; ++dim) {
        for (std::uint64_t e = 0; e < counts[dim]; ++e) {
            PTVK_TRY(const std::int64_t tag, read_int(r, {kinds[dim], e, "tag"}));
            (void)tag;
            // A point has X Y Z; the others a bounding box minXYZ maxXYZ.
            const int reals = dim == 0 ? 3 : 6;
            for (int k = 0; k < reals; ++k) {
                PTVK_TRY(const double x, read_real(r, {kinds[dim], e, "coordinate", k}, false));
                (void)x;
            }
            // Physical tags, then (not for points) bounding entity tags.
            for (int list = 0; list < (dim == 0 ? 1 : 2); ++list) {
                PTVK_TRY(const std::uint64_t n, read_count(r, "an entity tag count", 2));
                for (std::uint64_t k = 0; k < n; ++k) {
                    PTVK_TRY(const std::int64_t t, read_int(r, {kinds[dim], e, "tag list entry", static_cast<std::int64_t>(k)}));
                    (void)t;
                }
            }
        }
    }
    return expect_end(r, "Entities");
}

struct BlockHeader {
    std::uint64_t blocks = 0;
    std::uint64_t total = 0;  // items in all blocks
};

// "numEntityBlocks numItems minTag maxTag", the first line of $Nodes and
// $Elements; an item takes at least `item_bytes` of the file.
Result<BlockHeader> read_block_header(TextReader& r, const std::string& section, const std::string& item,
                                      std::uint64_t item_bytes) {
    BlockHeader h;
    PTVK_TRY(h.blocks, read_count(r, ("the $" + section + " block count").c_str(), 8));
    PTVK_TRY(h.total, read_count(r, ("the $" + section + " " + item + " count").c_str(), item_bytes));
    PTVK_TRY(const std::uint64_t min_tag, r.next_uint("the minimum " + item + " tag"));
    PTVK_TRY(const std::uint64_t max_tag, r.next_uint("the maximum " + item + " tag"));
    (void)min_tag;
    (void)max_tag;
    return h;
}

Result<void> parse_nodes(TextReader& r, GmshState& s) {
    if (s.have_nodes) return r.error("a second $Nodes section (only one is supported)");
    // A node takes a tag and three coordinates: at least 8 bytes.
    PTVK_TRY(const BlockHeader header, read_block_header(r, "Nodes", "node", 8));
    const std::uint64_t blocks = header.blocks, total = header.total;
    if (total >= kNoIndex) return r.error("too many nodes (" + std::to_string(total) + ") for 32-bit indices");
    s.node_ids = IdMap(total);
    auto& pos = s.mesh.positions;
    pos.resize(static_cast<std::size_t>(total));
    std::uint64_t done = 0;
    for (std::uint64_t b = 0; b < blocks; ++b) {
        PTVK_TRY(const std::int64_t dim, read_int(r, {"node block", b, "entity dimension"}));
        if (dim < 0 || dim > 3) return r.error("node block " + std::to_string(b) + " has entity dimension " +
                                               std::to_string(dim) + " (expected 0..3)");
        PTVK_TRY(const std::int64_t entity, read_int(r, {"node block", b, "entity tag"}));
        (void)entity;
        PTVK_TRY(const std::int64_t parametric, read_int(r, {"node block", b, "parametric flag"}));
        if (parametric != 0 && parametric != 1)
            return r.error("node block " + std::to_string(b) + " has parametric flag " + std::to_string(parametric) +
                           " (expected 0 or 1)");
        PTVK_TRY(const std::uint64_t n, read_uint(r, {"node block", b, "node count"}));
        if (n > total - done)
            return r.error("node block " + std::to_string(b) + " holds " + std::to_string(n) +
                           " nodes, more than the " + std::to_string(total) + " the $Nodes header declares");
        for (std::uint64_t i = 0; i < n; ++i) {
            PTVK_TRY(const std::uint64_t tag, read_uint(r, {"node block", b, "node tag", static_cast<std::int64_t>(i)}));
            if (!s.node_ids.insert(tag, static_cast<std::uint32_t>(done + i)))
                return r.error("node tag " + std::to_string(tag) + " appears twice");
        }
        const int extra = parametric ? static_cast<int>(dim) : 0;
        for (std::uint64_t i = 0; i < n; ++i) {
            auto& p = pos[static_cast<std::size_t>(done + i)];
            PTVK_TRY(p.x, read_real(r, {"node", done + i, "x"}));
            PTVK_TRY(p.y, read_real(r, {"node", done + i, "y"}));
            PTVK_TRY(p.z, read_real(r, {"node", done + i, "z"}));
            for (int k = 0; k < extra; ++k) {
                PTVK_TRY(const double u, read_real(r, {"node", done + i, "parametric coordinate", k}, false));
                (void)u;
            }
        }
        done += n;
    }
    if (done != total)
        return r.error("the $Nodes header declares " + std::to_string(total) + " nodes, but its blocks hold " +
                       std::to_string(done));
    s.have_nodes = true;
    return expect_end(r, "Nodes");
}

// A block of elements that are not volume cells: skipped.
Result<void> skip_element_block(TextReader& r, std::uint64_t b, std::uint64_t n, std::int64_t dim,
                                std::int64_t type, const ElementInfo& info) {
    if (info.dim < 0) {
        if (dim >= 3)
            return r.error("element block " + std::to_string(b) + " has unsupported 3D element type " +
                           std::to_string(type) +
                           " (supported: 4 tet4, 5 hex8, 6 prism6, 7 pyramid5, 11 tet10, 12 hex27, 13 prism18, "
                           "14 pyramid14, 17 hex20, 18 prism15, 19 pyramid13, and for corners only 29-31 "
                           "tet20/35/56, 90-91 prism40/75, 92-93 hex64/125, 118-119 pyramid30/55)");
        // A lower-dimensional type we do not know the size of: gmsh
        // writes one element per line, so skip n lines.
        (void)r.next_line();  // rest of the block header line
        for (std::uint64_t i = 0; i < n; ++i)
            if (!r.next_line()) return r.error("unexpected end of file in element block " + std::to_string(b));
        return success();
    }
    // Boundary / physical-group elements: a tag and info.nodes node tags each.
    const auto per = static_cast<std::uint64_t>(info.nodes) + 1;
    for (std::uint64_t i = 0; i < n * per; ++i)
        if (!r.next_token()) return r.error("unexpected end of file in element block " + std::to_string(b));
    return success();
}

// The tets of one volume element of gmsh type `type` with node indices v.
void append_element_tets(std::int64_t type, const ElementInfo& info, const std::uint32_t* v, HigherOrder higher_order,
                         DerivedPoints& derived, std::vector<Tet>& tets) {
    switch (type) {
        case 4: tets.push_back({v[0], v[1], v[2], v[3]}); break;
        case 5: split_hex(std::span<const std::uint32_t, 8>(v, 8), tets); break;
        case 6: split_wedge(std::span<const std::uint32_t, 6>(v, 6), tets); break;
        case 7: split_pyramid(std::span<const std::uint32_t, 5>(v, 5), tets); break;
        default: {  // higher order: corners first, as in the linear cell
            const HigherOrderType ho = higher_order_type(type);
            QuadraticCell q;
            q.shape = ho.shape;
            q.node.fill(kMissingNode);
            if (ho.to_vtk) {
                for (int k = 0; k < info.nodes; ++k) q.node[static_cast<std::size_t>(k)] = v[ho.to_vtk[k]];
                // hex20, prism15, pyramid13 fill a prefix of the slots
                // (the rest is derived); their tables never read past it.
            } else {
                std::copy_n(v, corner_count(ho.shape), q.node.begin());
            }
            split_quadratic(q, ho.to_vtk ? higher_order : HigherOrder::Corners, derived, tets);
            break;
        }
    }
}

// A block of n volume elements: "tag node1 node2 ..." each.
Result<void> read_volume_block(TextReader& r, GmshState& s, std::uint64_t b, std::uint64_t n, std::int64_t type,
                               const ElementInfo& info, HigherOrder higher_order) {
    auto& tets = s.mesh.tets;
    tets.reserve(tets.size() + static_cast<std::size_t>(n));
    if (type > 7 && !higher_order_type(type).to_vtk && higher_order == HigherOrder::Subdivide)
        return r.error("element block " + std::to_string(b) + " has element type " + std::to_string(type) +
                       " of order 3 or more; mesh.higher_order \"subdivide\" handles second-order elements, "
                       "use \"corners\" for this file");
    for (std::uint64_t i = 0; i < n; ++i) {
        PTVK_TRY(const std::uint64_t tag, read_uint(r, {"element block", b, "element tag", static_cast<std::int64_t>(i)}));
        std::uint32_t v[125];
        for (int k = 0; k < info.nodes; ++k) {
            PTVK_TRY(const std::uint64_t nt, read_uint(r, {"element", tag, "node", k}));
            v[k] = s.node_ids.find(nt);
            if (v[k] == kNoIndex)
                return r.error("element " + std::to_string(tag) + " node " + std::to_string(k) +
                               " refers to unknown node tag " + std::to_string(nt));
        }
        if (!s.element_ids.insert(tag, static_cast<std::uint32_t>(s.first_tet.size())))
            return r.error("element tag " + std::to_string(tag) + " appears twice");
        s.first_tet.push_back(static_cast<std::uint32_t>(tets.size()));
        append_element_tets(type, info, v, higher_order, s.derived, tets);
        if (tets.size() >= kNoIndex) return r.error("too many tetrahedra for 32-bit indexing");
    }
    return success();
}

Result<void> parse_elements(TextReader& r, GmshState& s, const MeshLoadOptions& opts) {
    if (!s.have_nodes) return r.error("$Elements before $Nodes");
    if (s.have_elements) return r.error("a second $Elements section (only one is supported)");
    // An element takes a tag and at least one node tag: 4 bytes.
    PTVK_TRY(const BlockHeader header, read_block_header(r, "Elements", "element", 4));
    const std::uint64_t blocks = header.blocks, total = header.total;
    s.element_ids = IdMap(total);
    std::uint64_t done = 0;
    for (std::uint64_t b = 0; b < blocks; ++b) {
        PTVK_TRY(const std::int64_t dim, read_int(r, {"element block", b, "entity dimension"}));
        PTVK_TRY(const std::int64_t entity, read_int(r, {"element block", b, "entity tag"}));
        (void)entity;
        PTVK_TRY(const std::int64_t type, read_int(r, {"element block", b, "element type"}));
        PTVK_TRY(const std::uint64_t n, read_uint(r, {"element block", b, "element count"}));
        if (n > total - done)
            return r.error("element block " + std::to_string(b) + " holds " + std::to_string(n) +
                           " elements, more than the " + std::to_string(total) + " the $Elements header declares");
        done += n;
        const ElementInfo info = element_info(type);
        if (info.dim >= 0) {
            const auto per = static_cast<std::uint64_t>(info.nodes) + 1;
            if (n > r.remaining_bytes() / (2 * per))
                return r.error("element block " + std::to_string(b) + " declares " + std::to_string(n) +
                               " elements, more than the remaining " + std::to_string(r.remaining_bytes()) +
                               " bytes can hold");
        }
        if (info.dim < 3) PTVK_CHECK_OK(skip_element_block(r, b, n, dim, type, info));
        else PTVK_CHECK_OK(read_volume_block(r, s, b, n, type, info, opts.higher_order));
    }
    if (done != total)
        return r.error("the $Elements header declares " + std::to_string(total) + " elements, but its blocks hold " +
                       std::to_string(done));
    s.first_tet.push_back(static_cast<std::uint32_t>(s.mesh.tets.size()));
    s.have_elements = true;
    return expect_end(r, "Elements");
}

// The header of a $NodeData / $ElementData section (gmsh manual, "MSH file
// format"): string tags (the first is the field name), real tags, integer
// tags (time step, component count, entity count).
struct DataHeader {
    std::string name;
    std::int64_t components = 0;
    std::int64_t entities = 0;
};

Result<DataHeader> read_data_header(TextReader& r, std::string_view section) {
    DataHeader h;
    PTVK_TRY(const std::uint64_t nstrings, read_count(r, "the string tag count", 2));
    for (std::uint64_t i = 0; i < nstrings; ++i) {
        // Each string tag is a whole (usually quoted) line.
        if (r.at_end()) return r.error("unexpected end of file, expected a string tag");
        std::string_view line = trim(*r.next_line());
        if (line.size() >= 2 && line.front() == '"') {
            const auto close = line.find('"', 1);
            line = line.substr(1, close == std::string_view::npos ? std::string_view::npos : close - 1);
        }
        if (i == 0) h.name = std::string(trim(line));
    }
    PTVK_TRY(const std::uint64_t nreals, read_count(r, "the real tag count", 2));
    for (std::uint64_t i = 0; i < nreals; ++i) {
        PTVK_TRY(const double t, read_real(r, {"real tag", i}, false));
        (void)t;
    }
    PTVK_TRY(const std::uint64_t nints, read_count(r, "the integer tag count", 2));
    std::int64_t ints[3] = {0, 0, 0};
    for (std::uint64_t i = 0; i < nints; ++i) {
        PTVK_TRY(const std::int64_t t, read_int(r, {"integer tag", i}));
        if (i < 3) ints[i] = t;
    }
    if (nints < 3)
        return r.error("$" + std::string(section) + " has " + std::to_string(nints) +
                       " integer tags; at least 3 are needed (time step, component count, entity count)");
    h.components = ints[1];
    h.entities = ints[2];
    return h;
}

// The field named `name` (created, and charged to the file's budget, if
// new): its values and, per tet, which of them a section set.
struct FieldSlot {
    std::vector<double>* values = nullptr;
    std::vector<std::uint8_t>* covered = nullptr;  // element data only
};

Result<FieldSlot> field_slot(TextReader& r, GmshState& s, const std::string& name, bool per_node) {
    const std::size_t n = per_node ? s.mesh.vertex_count() : s.mesh.tet_count();
    if (per_node) {
        for (auto& f : s.node_fields)
            if (f.name == name) return FieldSlot{&f.values, nullptr};
    } else {
        for (auto& f : s.tet_fields)
            if (f.name == name) return FieldSlot{&f.values, &f.covered};
    }
    if (n > s.field_value_budget)
        return r.error("too many distinct data fields for the size of the file (field '" + name + "')");
    s.field_value_budget -= n;
    if (per_node) {
        s.node_fields.push_back({name, std::vector<double>(n, 0.0)});
        return FieldSlot{&s.node_fields.back().values, nullptr};
    }
    s.tet_fields.push_back({name, std::vector<double>(n, 0.0), std::vector<std::uint8_t>(n, 0)});
    return FieldSlot{&s.tet_fields.back().values, &s.tet_fields.back().covered};
}

// $NodeData / $ElementData. Returns after $End<section>.
Result<void> parse_data(TextReader& r, GmshState& s, bool per_node) {
    const std::string_view section = per_node ? "NodeData" : "ElementData";
    if (per_node && !s.have_nodes) return r.error("$NodeData before $Nodes");
    if (!per_node && !s.have_elements) return r.error("$ElementData before $Elements");
    PTVK_TRY(DataHeader h, read_data_header(r, section));
    // Vectors and tensors cannot be rendered as one scalar: skip them.
    if (h.components != 1) return skip_section(r, section);
    if (h.entities < 0) return r.error("negative entity count " + std::to_string(h.entities));
    const auto count = static_cast<std::uint64_t>(h.entities);
    if (count > r.remaining_bytes() / 4)
        return r.error("$" + std::string(section) + " declares " + std::to_string(count) +
                       " values, more than the remaining " + std::to_string(r.remaining_bytes()) + " bytes can hold");
    if (h.name.empty()) h.name = per_node ? "node_data" : "element_data";
    PTVK_TRY(const FieldSlot f, field_slot(r, s, h.name, per_node));
    for (std::uint64_t i = 0; i < count; ++i) {
        PTVK_TRY(const std::uint64_t tag, read_uint(r, {per_node ? "node data row" : "element data row", i, "tag"}));
        PTVK_TRY(const double value, read_real(r, {per_node ? "node" : "element", tag, "data value"}, false));
        if (per_node) {
            const std::uint32_t index = s.node_ids.find(tag);
            if (index == kNoIndex) return r.error("node data for unknown node tag " + std::to_string(tag));
            (*f.values)[index] = value;
        } else {
            const std::uint32_t e = s.element_ids.find(tag);
            if (e == kNoIndex) continue;  // a boundary element (or not a volume cell)
            for (std::uint32_t t = s.first_tet[e]; t < s.first_tet[e + 1]; ++t) {
                (*f.values)[t] = value;
                (*f.covered)[t] = 1;
            }
        }
    }
    return expect_end(r, section);
}

}  // namespace

Result<TetMesh> parse_gmsh(const std::string& name, std::string_view data, const MeshLoadOptions& opts) {
    TextReader r(name, data);
    const auto magic = r.next_token();
    if (!magic || *magic != "$MeshFormat")
        return r.error("not a gmsh .msh file: expected '$MeshFormat', got " +
                       (magic ? quote_token(*magic) : "end of file"));
    const auto version = r.next_token();
    if (!version) return r.error("unexpected end of file, expected the .msh version");
    PTVK_TRY(const std::int64_t file_type, r.next_int("the .msh file type"));
    PTVK_TRY(const std::int64_t data_size, r.next_int("the .msh data size"));
    (void)data_size;  // sizeof(size_t) of the writer; irrelevant in ASCII
    if (file_type == 1) return r.error("binary .msh not supported (re-save as ASCII, e.g. gmsh -save -format msh41)");
    if (file_type != 0) return r.error("unknown .msh file type " + std::to_string(file_type) + " (0 = ASCII)");
    if (*version != "4.1")
        return r.error("unsupported .msh version " + quote_token(*version) + "; only 4.1 ASCII is supported");
    PTVK_CHECK_OK(expect_end(r, "MeshFormat"));

    GmshState s;
    s.field_value_budget = 4 * static_cast<std::uint64_t>(data.size()) + 4096;
    while (const auto tok = r.next_token()) {
        if (tok->size() < 2 || tok->front() != '$')
            return r.error("expected a section header such as '$Nodes', got " + quote_token(*tok));
        const std::string_view section = tok->substr(1);
        if (section == "Entities") {
            PTVK_CHECK_OK(parse_entities(r));
        } else if (section == "Nodes") {
            PTVK_CHECK_OK(parse_nodes(r, s));
        } else if (section == "Elements") {
            PTVK_CHECK_OK(parse_elements(r, s, opts));
        } else if (section == "NodeData") {
            PTVK_CHECK_OK(parse_data(r, s, true));
        } else if (section == "ElementData") {
            PTVK_CHECK_OK(parse_data(r, s, false));
        } else if (section == "MeshFormat") {
            return r.error("a second $MeshFormat section");
        } else if (section.substr(0, 3) == "End") {
            return r.error("unexpected " + quote_token(*tok) + " without its opening section");
        } else {
            PTVK_CHECK_OK(skip_section(r, section));
        }
    }
    if (!s.have_nodes) return Error::in_file(name, "no $Nodes section");
    if (!s.have_elements) return Error::in_file(name, "no $Elements section");

    TetMesh& mesh = s.mesh;
    s.derived.finish(mesh);
    for (auto& f : s.node_fields) {
        s.derived.extend(f.values);
        mesh.add_scalar(unique_name(mesh, f.name), std::move(f.values));
    }
    for (auto& f : s.tet_fields) {
        std::vector<double> point = cell_to_point(mesh, f.values);
        bool all = true;
        for (auto c : f.covered) all &= c != 0;
        if (!all) {
            // Average over covered tets only: cell_to_point of the values
            // (0 where uncovered) divided by cell_to_point of the coverage
            // indicator uses the same weights in both sums.
            std::vector<double> indicator(f.covered.begin(), f.covered.end());
            const std::vector<double> w = cell_to_point(mesh, indicator);
            for (std::size_t i = 0; i < point.size(); ++i) point[i] = w[i] > 0 ? point[i] / w[i] : 0.0;
        }
        mesh.add_scalar(unique_name(mesh, f.name), std::move(point));
    }
    PTVK_CHECK_OK(finish_loaded_mesh(mesh, name, opts));
    return std::move(s.mesh);
}

}  // namespace ptvk
