// Exodus II, read through the netCDF C API. The names and shapes follow
// "EXODUS II: A Finite Element Data Model" (Schoof & Yarberry, SAND92-2137),
// Appendix A (the netCDF file), as the Exodus library of SEACAS writes it:
//
//   dimensions  num_dim (3), num_nodes, num_elem, num_el_blk, time_step
//               (unlimited), num_el_in_blkB, num_nod_per_elB, num_nod_var,
//               num_elem_var (B = 1-based block position, not the block id)
//   coordx, coordy, coordz [num_nodes]  (or, older, coord [num_dim][num_nodes])
//   connectB [num_el_in_blkB][num_nod_per_elB], 1-based node numbers, with
//               the text attribute elem_type ("TETRA", "HEX8", "SHELL4", ...)
//   eb_prop1 [num_el_blk]  the block ids (for messages)
//   time_whole [time_step]
//   name_nod_var [num_nod_var][len], vals_nod_varV [time_step][num_nodes]
//               (or, older, vals_nod_var [time_step][num_nod_var][num_nodes])
//   name_elem_var [num_elem_var][len], elem_var_tab [num_el_blk][num_elem_var],
//               vals_elem_varVebB [time_step][num_el_in_blkB]
//
// Node ordering (Exodus manual, "element types"): every element lists its
// corners first, in the VTK order of the linear cell (hex: bottom face then
// top; wedge: bottom triangle then top; pyramid: base then apex), and the
// TETRA10 edge nodes follow VTK's quadratic tetra (edges 01 12 20 03 13 23).
// So quadratic elements are reduced to their corners, and the cells are
// handed to the VTK cell conversion, whose hex, wedge and pyramid splits
// are conforming (CellSplit.hpp). Blocks without volume (shells, quads,
// triangles, bars, beams, spheres) are skipped and counted.
#include "mesh/ExodusLoader.hpp"

#include "mesh/CellSplit.hpp"
#include "mesh/LoaderSupport.hpp"
#include "mesh/NcFile.hpp"
#include "mesh/VtkCells.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <initializer_list>

namespace ptvk {
namespace {

struct VolumeTopology {
    const char* prefix;  // Exodus matches element types by their first three letters
    const char* name;
    std::uint32_t corners;
    int vtk_type;
    std::initializer_list<std::uint64_t> node_counts;  // linear first, then the higher-order forms
};

const VolumeTopology kVolumes[] = {
    {"TET", "tetrahedron", 4, vtk::kTetra, {4, 8, 10, 14, 15}},
    {"HEX", "hexahedron", 8, vtk::kHexahedron, {8, 9, 20, 27}},
    {"WED", "wedge", 6, vtk::kWedge, {6, 15, 18}},
    {"PYR", "pyramid", 5, vtk::kPyramid, {5, 13, 14}},
};

// Element types with no volume, by prefix: shells, quadrilaterals,
// triangles (and trishells), bars, beams, trusses, spheres, circles, edges,
// points and n-sided polygons.
const char* const kSurfaceOrLine[] = {"SHE", "QUA", "TRI", "BAR", "BEA", "TRU", "SPH", "CIR", "EDG", "POI", "NSI"};

std::string upper(std::string s) {
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

// The number at the end of a type name ("HEX20" -> 20), or 0 if none.
std::uint64_t trailing_number(const std::string& type) {
    std::size_t i = type.size();
    while (i > 0 && std::isdigit(static_cast<unsigned char>(type[i - 1]))) --i;
    if (i == type.size() || type.size() - i > 6) return 0;
    return std::stoull(type.substr(i));
}

struct Block {
    std::size_t position = 0;  // 1-based, as in connectB
    long long id = 0;
    std::string type;
    std::uint64_t elements = 0;
    std::uint64_t nodes_per_element = 0;
    const VolumeTopology* topology = nullptr;  // null: skipped or empty
    std::uint64_t first_cell = 0;              // index of its first element among the volume cells
};

class ExodusReader {
public:
    ExodusReader(const NcFile& f, const MeshLoadOptions& opts, ExodusSummary& summary)
        : f_(f), opts_(opts), summary_(summary) {}

    Result<TetMesh> read() {
        PTVK_CHECK_OK(read_header());
        PTVK_CHECK_OK(read_coordinates());
        PTVK_CHECK_OK(read_blocks());
        PTVK_CHECK_OK(make_tets());
        PTVK_CHECK_OK(choose_time_step());
        if (summary_.time_steps > 0) {
            PTVK_CHECK_OK(read_nodal_variables());
            PTVK_CHECK_OK(read_element_variables());
        }
        PTVK_CHECK_OK(finish_loaded_mesh(mesh_, f_.name(), opts_));
        return std::move(mesh_);
    }

private:
    std::string label(const Block& b) const {
        return "element block " + std::to_string(b.position) + " (id " + std::to_string(b.id) +
               (b.type.empty() ? std::string() : ", " + b.type) + ")";
    }

    Result<void> read_header() {
        const auto dim = f_.dimension("num_dim");
        if (!dim) return f_.error("no 'num_dim' dimension: a netCDF file, but not an Exodus II file");
        if (*dim != 3)
            return f_.error("the mesh is " + std::to_string(*dim) + "D (num_dim = " + std::to_string(*dim) +
                            "); only 3D Exodus meshes hold volumes");
        const auto nodes = f_.dimension("num_nodes");
        if (!nodes || *nodes == 0) return f_.error("no nodes (dimension 'num_nodes' is missing or 0)");
        if (*nodes >= kNoIndex) return f_.error("num_nodes = " + std::to_string(*nodes) + " is too many for 32-bit indices");
        num_nodes_ = *nodes;
        const auto blocks = f_.dimension("num_el_blk");
        if (!blocks || *blocks == 0) return f_.error("no element blocks (dimension 'num_el_blk' is missing or 0)");
        num_blocks_ = *blocks;
        return success();
    }

    // One [num_nodes] coordinate, from coordx/y/z or row `axis` of coord.
    Result<std::vector<double>> coordinate(int axis) {
        const std::string var = std::string("coord") + "xyz"[axis];
        if (const auto id = f_.variable(var)) {
            PTVK_TRY(const auto dims, f_.shape(*id, var));
            if (dims.size() != 1 || dims[0] != num_nodes_)
                return f_.error("variable '" + var + "' should hold num_nodes = " + std::to_string(num_nodes_) +
                                " values");
            return f_.read_doubles(*id, var, {0}, {num_nodes_});
        }
        const auto id = f_.variable("coord");
        if (!id) return f_.error("no node coordinates (neither '" + var + "' nor 'coord')");
        PTVK_TRY(const auto dims, f_.shape(*id, "coord"));
        if (dims.size() != 2 || dims[0] != 3 || dims[1] != num_nodes_)
            return f_.error("variable 'coord' should be [num_dim = 3][num_nodes = " + std::to_string(num_nodes_) + "]");
        return f_.read_doubles(*id, "coord", {std::size_t(axis), 0}, {1, num_nodes_});
    }

    // num_nodes is only a header number: the positions are sized after the
    // first coordinate array was read (a read the file's size bounds).
    Result<void> read_coordinates() {
        for (int axis = 0; axis < 3; ++axis) {
            PTVK_TRY(const auto c, coordinate(axis));
            mesh_.positions.resize(num_nodes_);
            for (std::size_t i = 0; i < num_nodes_; ++i) mesh_.positions[i][axis] = c[i];
        }
        return success();
    }

    // Block b's type and sizes; `topology` stays null for skipped blocks.
    Result<void> read_block(Block& b) {
        const std::string n = std::to_string(b.position);
        const auto elements = f_.dimension("num_el_in_blk" + n);
        if (!elements || *elements == 0) {
            ++summary_.empty_blocks;
            return success();
        }
        b.elements = *elements;
        const auto connect = f_.variable("connect" + n);
        if (!connect) return f_.error(label(b) + ": has " + std::to_string(b.elements) + " elements but no 'connect" + n + "' variable");
        const auto type = f_.text_attribute(*connect, "elem_type");
        if (!type) return f_.error(label(b) + ": 'connect" + n + "' has no elem_type text attribute");
        b.type = *type;
        const std::string t = upper(b.type);
        for (const char* p : kSurfaceOrLine)
            if (t.rfind(p, 0) == 0) {
                ++summary_.skipped_blocks;
                return success();
            }
        for (const auto& v : kVolumes)
            if (t.rfind(v.prefix, 0) == 0) b.topology = &v;
        if (!b.topology)
            return f_.error(label(b) + ": element type '" + b.type +
                            "' is not supported (volume types: TETRA, HEX, WEDGE, PYRAMID and their quadratic forms; "
                            "shells, quads, triangles, bars and beams are skipped)");
        PTVK_TRY(const auto dims, f_.shape(*connect, "connect" + n));
        if (dims.size() != 2 || dims[0] != b.elements)
            return f_.error(label(b) + ": 'connect" + n + "' should be [num_el_in_blk" + n + " = " +
                            std::to_string(b.elements) + "][nodes per element]");
        b.nodes_per_element = dims[1];
        const auto& counts = b.topology->node_counts;
        const std::uint64_t named = trailing_number(t);
        if (std::find(counts.begin(), counts.end(), b.nodes_per_element) == counts.end() ||
            (named != 0 && named != b.nodes_per_element)) {
            std::string allowed;
            for (auto c : counts) allowed += (allowed.empty() ? "" : ", ") + std::to_string(c);
            return f_.error(label(b) + ": 'connect" + n + "' has " + std::to_string(b.nodes_per_element) +
                            " nodes per element; a " + b.topology->name + " " +
                            (named != 0 ? "named " + b.type + " has " + std::to_string(named)
                                        : "has " + allowed));
        }
        return success();
    }

    // Appends block b's elements (corners, or all ten nodes of a TETRA10
    // that will be subdivided) to the VTK cell arrays, node numbers checked.
    Result<void> add_cells(Block& b) {
        const std::string var = "connect" + std::to_string(b.position);
        PTVK_TRY(const auto conn, f_.read_ints(*f_.variable(var), var, {0, 0}, {b.elements, b.nodes_per_element}));
        // Exodus numbers a TETRA10's nodes as VTK's quadratic tetra (corners,
        // then the edges 01 12 20 03 13 23); the other quadratic elements
        // order their edge nodes differently and keep their corners.
        const bool quad_tet = b.topology->vtk_type == vtk::kTetra && b.nodes_per_element == 10 &&
                              opts_.higher_order == HigherOrder::Subdivide;
        const std::uint64_t keep = quad_tet ? 10 : b.topology->corners;
        b.first_cell = cells_.cell_count();
        for (std::uint64_t e = 0; e < b.elements; ++e) {
            for (std::uint64_t k = 0; k < keep; ++k) {
                const long long v = conn[e * b.nodes_per_element + k];
                if (v < 1 || static_cast<std::uint64_t>(v) > num_nodes_)
                    return f_.error(label(b) + ": element " + std::to_string(e + 1) + " node " + std::to_string(k + 1) +
                                    " is " + std::to_string(v) + ", outside the node numbers 1.." +
                                    std::to_string(num_nodes_) + " ('" + var + "')");
                cells_.connectivity.push_back(v - 1);
            }
            cells_.offsets.push_back(cells_.connectivity.size());
            cells_.types.push_back(quad_tet ? vtk::kQuadraticTetra : b.topology->vtk_type);
        }
        return success();
    }

    Result<void> read_blocks() {
        std::vector<long long> ids;
        if (const auto id = f_.variable("eb_prop1")) {
            PTVK_TRY(ids, f_.read_ints(*id, "eb_prop1", {0}, {num_blocks_}));
        }
        // Each block has at least its 4-byte id in eb_prop1 (and a header
        // entry per dimension), so a file holds fewer blocks than bytes / 4.
        if (num_blocks_ > f_.file_bytes() / 4)
            return f_.error("num_el_blk = " + std::to_string(num_blocks_) + " is more than a " +
                            std::to_string(f_.file_bytes()) + "-byte file can describe");
        cells_.offsets.push_back(0);
        std::uint64_t total = 0;
        for (std::size_t i = 0; i < num_blocks_; ++i) {
            Block b;
            b.position = i + 1;
            b.id = i < ids.size() ? ids[i] : static_cast<long long>(i + 1);
            PTVK_CHECK_OK(read_block(b));
            total += b.elements;
            if (b.topology) {
                PTVK_CHECK_OK(add_cells(b));
                ++summary_.volume_blocks;
            }
            blocks_.push_back(std::move(b));
        }
        if (const auto ne = f_.dimension("num_elem"); ne && *ne != total)
            return f_.error("num_elem = " + std::to_string(*ne) + ", but the element blocks hold " +
                            std::to_string(total) + " elements");
        if (summary_.volume_blocks == 0)
            return f_.error("no volume element blocks (" + std::to_string(summary_.skipped_blocks) +
                            " blocks of shells, faces or bars were skipped, " + std::to_string(summary_.empty_blocks) +
                            " blocks are empty), so there are zero tetrahedra");
        return success();
    }

    Result<void> make_tets() {
        auto r = vtk::cells_to_tets(cells_, mesh_.positions, num_nodes_, 0, opts_.higher_order, mesh_.tets, conv_);
        if (!r) return f_.error(r.error().message);
        conv_.derived.finish(mesh_);  // vertices a split added, if any
        if (mesh_.tets.size() >= kNoIndex) return f_.error("too many tetrahedra for 32-bit indexing");
        return success();
    }

    Result<void> choose_time_step() {
        const std::uint64_t steps = f_.dimension("time_step").value_or(0);
        summary_.time_steps = steps;
        if (opts_.time_step >= 0 && static_cast<std::uint64_t>(opts_.time_step) >= steps)
            return f_.error("time step " + std::to_string(opts_.time_step) + " was asked for, but the file has " +
                            (steps == 0 ? std::string("no time steps")
                                        : std::to_string(steps) + " (0.." + std::to_string(steps - 1) + ")"));
        if (steps == 0) return success();
        step_ = opts_.time_step >= 0 ? static_cast<std::size_t>(opts_.time_step) : steps - 1;
        summary_.time_step = step_;
        if (const auto id = f_.variable("time_whole")) {
            PTVK_TRY(const auto t, f_.read_doubles(*id, "time_whole", {step_}, {1}));
            summary_.time = t[0];
        }
        return success();
    }

    // Variable names from `var` ([count][len] chars), or `fallback`N.
    Result<std::vector<std::string>> names(const char* var, std::uint64_t count, const std::string& fallback) {
        std::vector<std::string> out;
        if (const auto id = f_.variable(var)) {
            PTVK_TRY(out, f_.read_names(*id, var));
        }
        out.resize(count);
        for (std::size_t i = 0; i < out.size(); ++i)
            if (out[i].empty()) out[i] = fallback + std::to_string(i + 1);
        return out;
    }

    // One time step of a [time_step][...][n] variable, at `index` in the
    // middle dimensions (empty for [time_step][n]).
    Result<std::vector<double>> step_values(const std::string& var, std::vector<std::size_t> middle, std::uint64_t n) {
        const int id = *f_.variable(var);
        PTVK_TRY(const auto dims, f_.shape(id, var));
        if (dims.size() != middle.size() + 2 || dims.back() != n)
            return f_.error("variable '" + var + "' should be [time_step]" + (middle.empty() ? "" : "[...]") + "[" +
                            std::to_string(n) + "], one value per " + (n == num_nodes_ ? "node" : "element"));
        std::vector<std::size_t> start{step_}, count{1};
        for (std::size_t m : middle) {
            start.push_back(m);
            count.push_back(1);
        }
        start.push_back(0);
        count.push_back(n);
        return f_.read_doubles(id, var, start, count);
    }

    Result<void> read_nodal_variables() {
        const std::uint64_t count = f_.dimension("num_nod_var").value_or(0);
        if (count > (1u << 16)) return f_.error("num_nod_var = " + std::to_string(count) + " is implausibly large");
        PTVK_TRY(const auto var_names, names("name_nod_var", count, "nodal_variable_"));
        const bool combined = f_.variable("vals_nod_var").has_value();
        for (std::size_t v = 0; v < count; ++v) {
            const std::string var = combined ? "vals_nod_var" : "vals_nod_var" + std::to_string(v + 1);
            if (!f_.variable(var))
                return f_.error("nodal variable '" + var_names[v] + "' has no values ('" + var + "' is missing)");
            PTVK_TRY(auto values, step_values(var, combined ? std::vector<std::size_t>{v} : std::vector<std::size_t>{},
                                              num_nodes_));
            conv_.derived.extend(values);
            mesh_.add_scalar(unique_name(mesh_, var_names[v]), std::move(values));
        }
        return success();
    }

    // Whether element variable v (0-based) is stored for block b: the truth
    // table if there is one, else the presence of its array.
    Result<bool> defined(const std::vector<long long>& table, std::uint64_t count, const Block& b, std::size_t v) {
        const std::string var = "vals_elem_var" + std::to_string(v + 1) + "eb" + std::to_string(b.position);
        if (!table.empty() && table[(b.position - 1) * count + v] == 0) return false;
        return f_.variable(var).has_value();
    }

    Result<void> read_element_variables() {
        const std::uint64_t count = f_.dimension("num_elem_var").value_or(0);
        if (count > (1u << 16)) return f_.error("num_elem_var = " + std::to_string(count) + " is implausibly large");
        if (count == 0) return success();
        PTVK_TRY(const auto var_names, names("name_elem_var", count, "element_variable_"));
        std::vector<long long> table;
        if (const auto id = f_.variable("elem_var_tab")) {
            PTVK_TRY(table, f_.read_ints(*id, "elem_var_tab", {0, 0}, {num_blocks_, count}));
        }
        for (std::size_t v = 0; v < count; ++v) {
            std::vector<double> per_cell(cells_.cell_count(), 0.0);
            bool complete = true;
            for (const Block& b : blocks_) {
                if (!b.topology) continue;
                PTVK_TRY(const bool has, defined(table, count, b, v));
                if (!has) {
                    complete = false;
                    break;
                }
                const std::string var = "vals_elem_var" + std::to_string(v + 1) + "eb" + std::to_string(b.position);
                PTVK_TRY(const auto values, step_values(var, {}, b.elements));
                std::copy(values.begin(), values.end(), per_cell.begin() + static_cast<std::ptrdiff_t>(b.first_cell));
            }
            if (!complete) {
                summary_.skipped_element_variables.push_back(var_names[v]);
                continue;
            }
            const auto per_tet = vtk::cell_values_to_tets(per_cell, conv_.cell_first_tet, mesh_.tets.size());
            mesh_.add_scalar(unique_name(mesh_, var_names[v]), cell_to_point(mesh_, per_tet));
        }
        return success();
    }

    const NcFile& f_;
    const MeshLoadOptions& opts_;
    ExodusSummary& summary_;
    std::uint64_t num_nodes_ = 0;
    std::uint64_t num_blocks_ = 0;
    std::size_t step_ = 0;
    std::vector<Block> blocks_;
    vtk::CellArrays cells_;
    vtk::TetConversion conv_;
    TetMesh mesh_;
};

}  // namespace

Result<TetMesh> read_exodus(const std::string& name, std::string_view data, const MeshLoadOptions& opts,
                            ExodusSummary& summary) {
    summary = {};
    PTVK_TRY(const NcFile file, NcFile::open_memory(name, data));
    return ExodusReader(file, opts, summary).read();
}

Result<TetMesh> parse_exodus(const std::string& name, std::string_view data, const MeshLoadOptions& opts) {
    ExodusSummary summary;
    return read_exodus(name, data, opts, summary);
}

}  // namespace ptvk
