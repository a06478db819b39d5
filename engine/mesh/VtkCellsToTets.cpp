// The VTK cell types the engine renders, and their conversion to tets
// (VtkCells.hpp): linear cells through CellSplit.hpp, quadratic and
// Lagrange cells through HigherOrder.hpp, prisms with 5 or 6 sides and
// polyhedra through PolyhedronSplit.hpp. Node orders: vtkCellType.h and
// the cell classes of VTK 9 (see HigherOrder.hpp for the quadratic ones);
// Lagrange cells (vtkHigherOrder*) list their corners first, in the linear
// cell's order, then edge, face and body nodes.
#include "mesh/CellSplit.hpp"
#include "mesh/PolyhedronSplit.hpp"
#include "mesh/VtkCells.hpp"

#include <algorithm>
#include <array>

namespace ptvk::vtk {

namespace {

// VTK_VOXEL orders its corners x fastest (like a grid cell); the hexahedron
// orders each face counter-clockwise, so corners 2,3 and 6,7 swap.
constexpr int kVoxelToHex[8] = {0, 1, 3, 2, 4, 5, 7, 6};

constexpr const char* kSupported =
    "supported 3D cells: tetra 10, voxel 11, hexahedron 12, wedge 13, pyramid 14, pentagonal prism 15, hexagonal "
    "prism 16, quadratic tetra 24, quadratic hexahedron 25, quadratic wedge 26, quadratic pyramid 27, "
    "triquadratic hexahedron 29, biquadratic quadratic wedge 32, biquadratic quadratic hexahedron 33, polyhedron "
    "42, Lagrange tetrahedron 71, hexahedron 72, wedge 73, pyramid 74";

// Point count of the 3D cell types with a fixed count; 0 for the others.
std::size_t fixed_point_count(std::int64_t t) {
    switch (t) {
        case kTetra: return 4;
        case kVoxel:
        case kHexahedron: return 8;
        case kWedge: return 6;
        case kPyramid: return 5;
        case kPentagonalPrism: return 10;
        case kHexagonalPrism: return 12;
        case kQuadraticTetra: return 10;
        case kQuadraticHexahedron: return 20;
        case kQuadraticWedge: return 15;
        case kQuadraticPyramid: return 13;
        case kTriquadraticHexahedron: return 27;
        case kBiquadraticQuadraticWedge: return 18;
        case kBiquadraticQuadraticHexahedron: return 24;
        default: return 0;
    }
}

bool is_lagrange(std::int64_t t) { return t >= kLagrangeTetrahedron && t <= kLagrangePyramid; }

bool is_supported_3d(std::int64_t t) { return fixed_point_count(t) != 0 || t == kPolyhedron || is_lagrange(t); }

QuadraticShape lagrange_shape(std::int64_t t) {
    switch (t) {
        case kLagrangeTetrahedron: return QuadraticShape::Tetra;
        case kLagrangeHexahedron: return QuadraticShape::Hex;
        case kLagrangeWedge: return QuadraticShape::Wedge;
        default: return QuadraticShape::Pyramid;
    }
}

// Points of a Lagrange cell of order p: the lattice of its shape.
std::uint64_t lagrange_point_count(QuadraticShape s, std::uint64_t p) {
    switch (s) {
        case QuadraticShape::Tetra: return (p + 1) * (p + 2) * (p + 3) / 6;
        case QuadraticShape::Hex: return (p + 1) * (p + 1) * (p + 1);
        case QuadraticShape::Wedge: return (p + 1) * (p + 1) * (p + 2) / 2;
        case QuadraticShape::Pyramid: return (p + 1) * (p + 2) * (2 * p + 3) / 6;
    }
    return 0;
}

// The order of a Lagrange cell with n points, or 0 if no order fits.
std::uint64_t lagrange_order(QuadraticShape s, std::uint64_t n) {
    for (std::uint64_t p = 1; p <= 64; ++p) {
        const std::uint64_t c = lagrange_point_count(s, p);
        if (c == n) return p;
        if (c > n) break;
    }
    return 0;
}

std::string cell_label(std::size_t c, std::int64_t type) {
    return "cell " + std::to_string(c) + " (" + std::string(cell_type_name(type)) + ", VTK type " +
           std::to_string(type) + ")";
}

// Reads the face stream "nFaces, (nPts, id...)*" of polyhedron c.
Result<PolygonFaces> read_face_stream(std::span<const std::int64_t> s, std::size_t c, std::uint64_t point_count,
                                      std::uint32_t base) {
    const std::string where = cell_label(c, kPolyhedron);
    if (s.empty()) return Error{where + " has an empty face stream"};
    if (s[0] < 0 || static_cast<std::uint64_t>(s[0]) > s.size() - 1)
        return Error{where + " declares " + std::to_string(s[0]) + " faces in a face stream of " +
                     std::to_string(s.size()) + " integers"};
    PolygonFaces faces;
    std::size_t p = 1;
    for (std::int64_t f = 0; f < s[0]; ++f) {
        if (p >= s.size()) return Error{where + ": the face stream ends before face " + std::to_string(f)};
        const std::int64_t n = s[p++];
        if (n < 0 || static_cast<std::uint64_t>(n) > s.size() - p)
            return Error{where + " face " + std::to_string(f) + " declares " + std::to_string(n) + " points, but only " +
                         std::to_string(s.size() - p) + " integers of its face stream remain"};
        for (std::int64_t k = 0; k < n; ++k) {
            const std::int64_t v = s[p++];
            if (v < 0 || static_cast<std::uint64_t>(v) >= point_count)
                return Error{where + " face " + std::to_string(f) + " point " + std::to_string(k) + " is " +
                             std::to_string(v) + ", but there are only " + std::to_string(point_count) + " points"};
            faces.ids.push_back(static_cast<std::uint32_t>(static_cast<std::uint64_t>(v) + base));
        }
        faces.first.push_back(faces.ids.size());
    }
    if (p != s.size())
        return Error{where + ": its " + std::to_string(s[0]) + " faces use " + std::to_string(p) + " of the " +
                     std::to_string(s.size()) + " integers of its face stream"};
    return faces;
}

// A quadratic or Lagrange cell, as the complete quadratic node set of
// HigherOrder.hpp.
Result<void> convert_higher_order(std::int64_t type, std::span<const std::uint32_t> id, std::size_t c,
                                  HigherOrder mode, TetConversion& conv, std::vector<Tet>& out) {
    QuadraticCell q;
    q.node.fill(kMissingNode);
    switch (type) {
        case kQuadraticTetra: q.shape = QuadraticShape::Tetra; break;
        case kQuadraticHexahedron:
        case kTriquadraticHexahedron:
        case kBiquadraticQuadraticHexahedron: q.shape = QuadraticShape::Hex; break;
        case kQuadraticWedge:
        case kBiquadraticQuadraticWedge: q.shape = QuadraticShape::Wedge; break;
        case kQuadraticPyramid: q.shape = QuadraticShape::Pyramid; break;
        default: {  // Lagrange
            q.shape = lagrange_shape(type);
            const std::uint64_t p = lagrange_order(q.shape, id.size());
            const bool linear = p == 1;
            // At order 2 the Lagrange tet, hex and wedge list their nodes
            // exactly as the complete quadratic sets of HigherOrder.hpp
            // (VTK 9.1's GetParametricCoords: corners, edges 01 12 32 03
            // 45 56 76 47 04 15 26 37, faces -x +x -y +y -z +z, body; the
            // wedge's quad faces (0,1,4,3) (1,2,5,4) (2,0,3,5)). VTK has no
            // Lagrange pyramid class whose order-2 layout could be checked.
            const bool as_quadratic = p == 2 && q.shape != QuadraticShape::Pyramid;
            if (mode == HigherOrder::Subdivide && !linear && !as_quadratic)
                return Error{cell_label(c, type) + " has order " + std::to_string(p) +
                             "; mesh.higher_order \"subdivide\" handles quadratic cells and order-2 Lagrange "
                             "tetrahedra, hexahedra and wedges, use \"corners\" for this file"};
            if (linear || mode == HigherOrder::Corners) {
                std::copy_n(id.begin(), corner_count(q.shape), q.node.begin());
                split_quadratic(q, HigherOrder::Corners, conv.derived, out);
                return success();
            }
            break;
        }
    }
    std::copy(id.begin(), id.end(), q.node.begin());
    split_quadratic(q, mode, conv.derived, out);
    return success();
}

}  // namespace

Result<void> check_cell_type(std::int64_t type, std::size_t c) {
    const int dim = cell_dimension(type);
    if (dim < 0) return Error{"cell " + std::to_string(c) + " has unknown VTK cell type " + std::to_string(type)};
    if (dim == 3 && !is_supported_3d(type))
        return Error{cell_label(c, type) + " is not supported (" + kSupported + ")"};
    return success();
}

Result<void> cells_to_tets(const CellArrays& cells, std::span<const glm::dvec3> positions, std::uint64_t point_count,
                           std::uint32_t point_base, HigherOrder higher_order, std::vector<Tet>& out,
                           TetConversion& conv) {
    const std::size_t n = cells.cell_count();
    if (cells.offsets.size() != n + 1)
        return Error{"there are " + std::to_string(cells.offsets.size() == 0 ? 0 : cells.offsets.size() - 1) +
                     " cells in the connectivity but " + std::to_string(n) + " cell types"};
    if (cells.offsets[0] != 0) return Error{"the first cell offset is " + std::to_string(cells.offsets[0]) + ", not 0"};
    if (std::uint64_t(point_base) + point_count >= DerivedPoints::kTag || positions.size() < point_base + point_count)
        return Error{"too many points (" + std::to_string(std::uint64_t(point_base) + point_count) +
                     "; at most 2^31 - 1 are supported)"};
    // Every cell has at least as many ids as it makes tets, but for
    // subdivided and polyhedral cells; the connectivity (real data) bounds
    // the reservation whatever the types say.
    out.reserve(out.size() + cells.connectivity.size());
    conv.cell_first_tet.reserve(conv.cell_first_tet.size() + n);

    std::vector<std::uint32_t> id;
    for (std::size_t c = 0; c < n; ++c) {
        conv.cell_first_tet.push_back(out.size());
        const std::uint64_t b = cells.offsets[c], e = cells.offsets[c + 1];
        if (e < b || e > cells.connectivity.size())
            return Error{"cell " + std::to_string(c) + ": offset " + std::to_string(e) +
                         (e < b ? " is below the previous offset " + std::to_string(b)
                                : " is past the end of the connectivity (" +
                                      std::to_string(cells.connectivity.size()) + " ids)")};
        const std::int64_t type = cells.types[c];
        PTVK_CHECK_OK(check_cell_type(type, c));
        if (cell_dimension(type) < 3) {
            ++conv.skipped_cells;
            continue;
        }
        if (type == kPolyhedron) {
            std::span<const std::int64_t> stream(cells.connectivity.data() + b, e - b);
            if (!cells.face_offsets.empty())
                stream = std::span<const std::int64_t>(cells.faces.data() + cells.face_offsets[c],
                                                       cells.face_offsets[c + 1] - cells.face_offsets[c]);
            PTVK_TRY(PolygonFaces faces, read_face_stream(stream, c, point_count, point_base));
            if (auto r = split_star_cell(faces, positions, conv.derived, out); !r)
                return Error{cell_label(c, type) + " " + r.error().message};
            continue;
        }
        const std::size_t need = fixed_point_count(type);
        if (need != 0 && e - b != need)
            return Error{cell_label(c, type) + " has " + std::to_string(e - b) + " points, expected " +
                         std::to_string(need)};
        if (is_lagrange(type) && lagrange_order(lagrange_shape(type), e - b) == 0)
            return Error{cell_label(c, type) + " has " + std::to_string(e - b) +
                         " points, which is no order's point count (" + std::to_string(lagrange_point_count(lagrange_shape(type), 1)) +
                         ", " + std::to_string(lagrange_point_count(lagrange_shape(type), 2)) + ", " +
                         std::to_string(lagrange_point_count(lagrange_shape(type), 3)) + ", ...)"};
        id.resize(e - b);
        for (std::size_t k = 0; k < id.size(); ++k) {
            const std::int64_t v = cells.connectivity[b + k];
            if (v < 0 || static_cast<std::uint64_t>(v) >= point_count)
                return Error{"cell " + std::to_string(c) + " point " + std::to_string(k) + " is " + std::to_string(v) +
                             ", but there are only " + std::to_string(point_count) + " points"};
            id[k] = static_cast<std::uint32_t>(static_cast<std::uint64_t>(v) + point_base);
        }
        switch (type) {
            case kTetra: out.push_back({id[0], id[1], id[2], id[3]}); break;
            case kVoxel: {
                std::array<std::uint32_t, 8> hex{};
                for (int k = 0; k < 8; ++k) hex[static_cast<std::size_t>(k)] = id[static_cast<std::size_t>(kVoxelToHex[k])];
                split_hex(std::span<const std::uint32_t, 8>(hex.data(), 8), out);
                break;
            }
            case kHexahedron: split_hex(std::span<const std::uint32_t, 8>(id.data(), 8), out); break;
            case kWedge: split_wedge(std::span<const std::uint32_t, 6>(id.data(), 6), out); break;
            case kPyramid: split_pyramid(std::span<const std::uint32_t, 5>(id.data(), 5), out); break;
            case kPentagonalPrism:
            case kHexagonalPrism:
                if (auto r = split_star_cell(prism_faces(id), positions, conv.derived, out); !r)
                    return Error{cell_label(c, type) + " " + r.error().message};
                break;
            default: PTVK_CHECK_OK(convert_higher_order(type, id, c, higher_order, conv, out)); break;
        }
    }
    return success();
}

Result<void> attach_vtu_faces(CellArrays& cells, std::vector<std::int64_t> faces,
                              const std::vector<std::int64_t>& faceoffsets) {
    const std::size_t n = cells.cell_count();
    if (faceoffsets.size() != n)
        return Error{"faceoffsets has " + std::to_string(faceoffsets.size()) + " values for " + std::to_string(n) +
                     " cells"};
    cells.face_offsets.assign(n + 1, 0);
    for (std::size_t c = 0; c < n; ++c) {
        const std::int64_t end = faceoffsets[c];
        const std::uint64_t begin = cells.face_offsets[c];
        if (end < 0) {  // not a polyhedron
            cells.face_offsets[c + 1] = begin;
            if (cells.types[c] == kPolyhedron)
                return Error{cell_label(c, kPolyhedron) + " has faceoffsets -1, so no faces"};
            continue;
        }
        if (static_cast<std::uint64_t>(end) < begin || static_cast<std::uint64_t>(end) > faces.size())
            return Error{"faceoffsets value " + std::to_string(c) + " (" + std::to_string(end) +
                         ") is below the previous one or past the " + std::to_string(faces.size()) +
                         " values of faces"};
        cells.face_offsets[c + 1] = static_cast<std::uint64_t>(end);
    }
    cells.faces = std::move(faces);
    return success();
}

}  // namespace ptvk::vtk
