#include "mesh/VtkCells.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>

namespace ptvk::vtk {

namespace {

struct CellTypeInfo {
    int dim;
    const char* name;
};

// vtkCellType.h, VTK 9. Ids missing here are not VTK cell types.
CellTypeInfo cell_type_info(std::int64_t t) {
    switch (t) {
        case 0: return {0, "empty cell"};
        case 1: return {0, "vertex"};
        case 2: return {0, "poly-vertex"};
        case 3: return {1, "line"};
        case 4: return {1, "poly-line"};
        case 5: return {2, "triangle"};
        case 6: return {2, "triangle strip"};
        case 7: return {2, "polygon"};
        case 8: return {2, "pixel"};
        case 9: return {2, "quad"};
        case 10: return {3, "tetra"};
        case 11: return {3, "voxel"};
        case 12: return {3, "hexahedron"};
        case 13: return {3, "wedge"};
        case 14: return {3, "pyramid"};
        case 15: return {3, "pentagonal prism"};
        case 16: return {3, "hexagonal prism"};
        case 21: return {1, "quadratic edge"};
        case 22: return {2, "quadratic triangle"};
        case 23: return {2, "quadratic quad"};
        case 24: return {3, "quadratic tetra"};
        case 25: return {3, "quadratic hexahedron"};
        case 26: return {3, "quadratic wedge"};
        case 27: return {3, "quadratic pyramid"};
        case 28: return {2, "biquadratic quad"};
        case 29: return {3, "triquadratic hexahedron"};
        case 30: return {2, "quadratic linear quad"};
        case 31: return {3, "quadratic linear wedge"};
        case 32: return {3, "biquadratic quadratic wedge"};
        case 33: return {3, "biquadratic quadratic hexahedron"};
        case 34: return {2, "biquadratic triangle"};
        case 35: return {1, "cubic line"};
        case 36: return {2, "quadratic polygon"};
        case 37: return {3, "triquadratic pyramid"};
        case 41: return {3, "convex point set"};
        case 42: return {3, "polyhedron"};
        case 51: return {1, "parametric curve"};
        case 52: return {2, "parametric surface"};
        case 53: return {2, "parametric tri surface"};
        case 54: return {2, "parametric quad surface"};
        case 55: return {3, "parametric tetra region"};
        case 56: return {3, "parametric hex region"};
        case 60: return {1, "higher-order edge"};
        case 61: return {2, "higher-order triangle"};
        case 62: return {2, "higher-order quad"};
        case 63: return {2, "higher-order polygon"};
        case 64: return {3, "higher-order tetrahedron"};
        case 65: return {3, "higher-order wedge"};
        case 66: return {3, "higher-order pyramid"};
        case 67: return {3, "higher-order hexahedron"};
        case 68: return {1, "Lagrange curve"};
        case 69: return {2, "Lagrange triangle"};
        case 70: return {2, "Lagrange quadrilateral"};
        case 71: return {3, "Lagrange tetrahedron"};
        case 72: return {3, "Lagrange hexahedron"};
        case 73: return {3, "Lagrange wedge"};
        case 74: return {3, "Lagrange pyramid"};
        case 75: return {1, "Bezier curve"};
        case 76: return {2, "Bezier triangle"};
        case 77: return {2, "Bezier quadrilateral"};
        case 78: return {3, "Bezier tetrahedron"};
        case 79: return {3, "Bezier hexahedron"};
        case 80: return {3, "Bezier wedge"};
        case 81: return {3, "Bezier pyramid"};
        default: return {-1, "unknown"};
    }
}

}  // namespace

int cell_dimension(std::int64_t type) { return cell_type_info(type).dim; }
std::string_view cell_type_name(std::int64_t type) { return cell_type_info(type).name; }

std::vector<double> cell_values_to_tets(const std::vector<double>& per_cell,
                                        const std::vector<std::uint64_t>& cell_first_tet, std::size_t tet_count) {
    std::vector<double> per_tet(tet_count, 0.0);
    const std::size_t n = std::min(per_cell.size(), cell_first_tet.size());
    for (std::size_t c = 0; c < n; ++c) {
        const std::uint64_t b = cell_first_tet[c];
        const std::uint64_t e = c + 1 < cell_first_tet.size() ? cell_first_tet[c + 1] : tet_count;
        for (std::uint64_t t = b; t < e && t < tet_count; ++t) per_tet[t] = per_cell[c];
    }
    return per_tet;
}

std::vector<double> tuple_magnitudes(const std::vector<double>& values, std::size_t ncomp) {
    if (ncomp <= 1) return values;
    std::vector<double> out(values.size() / ncomp);
    for (std::size_t i = 0; i < out.size(); ++i) {
        double s = 0;
        for (std::size_t k = 0; k < ncomp; ++k) s += values[i * ncomp + k] * values[i * ncomp + k];
        out[i] = std::sqrt(s);
    }
    return out;
}

std::string ScalarNamer::unique(const std::string& name) {
    if (used_.insert(name).second) return name;
    std::uint64_t& k = next_suffix_[name];
    if (k < 2) k = 2;
    for (;; ++k) {
        std::string candidate = name + "_" + std::to_string(k);
        if (used_.insert(candidate).second) return candidate;
    }
}

}  // namespace ptvk::vtk
