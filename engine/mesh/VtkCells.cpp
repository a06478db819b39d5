#include "mesh/VtkCells.hpp"

#include "core/BinaryReader.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <span>
#include <type_traits>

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

template <class T>
T load(const char* p, bool swap) {
    T v;
    std::memcpy(&v, p, sizeof(T));
    if (swap) v = BinaryReader::byteswap_value(v);
    return v;
}

template <class T>
void decode_doubles_as(const char* bytes, std::size_t count, bool swap, double* out) {
    for (std::size_t i = 0; i < count; ++i) out[i] = static_cast<double>(load<T>(bytes + i * sizeof(T), swap));
}

template <class T>
std::size_t decode_ints_as(const char* bytes, std::size_t count, bool swap, std::int64_t* out) {
    for (std::size_t i = 0; i < count; ++i) {
        const T v = load<T>(bytes + i * sizeof(T), swap);
        if constexpr (std::is_floating_point_v<T>) {
            // 2^63 is exactly representable; anything at or above it is not an int64.
            if (!(v >= static_cast<T>(-9.2233720368547758e18) && v < static_cast<T>(9.2233720368547758e18)) ||
                std::trunc(v) != v)
                return i;
            out[i] = static_cast<std::int64_t>(v);
        } else if constexpr (std::is_same_v<T, std::uint64_t>) {
            if (v > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) return i;
            out[i] = static_cast<std::int64_t>(v);
        } else {
            out[i] = static_cast<std::int64_t>(v);
        }
    }
    return count;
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

std::size_t value_size(ValueType t) {
    switch (t) {
        case ValueType::Int8:
        case ValueType::UInt8: return 1;
        case ValueType::Int16:
        case ValueType::UInt16: return 2;
        case ValueType::Int32:
        case ValueType::UInt32:
        case ValueType::Float32: return 4;
        case ValueType::Int64:
        case ValueType::UInt64:
        case ValueType::Float64: return 8;
    }
    return 1;
}

std::string_view value_type_name(ValueType t) {
    switch (t) {
        case ValueType::Int8: return "Int8";
        case ValueType::UInt8: return "UInt8";
        case ValueType::Int16: return "Int16";
        case ValueType::UInt16: return "UInt16";
        case ValueType::Int32: return "Int32";
        case ValueType::UInt32: return "UInt32";
        case ValueType::Int64: return "Int64";
        case ValueType::UInt64: return "UInt64";
        case ValueType::Float32: return "Float32";
        case ValueType::Float64: return "Float64";
    }
    return "?";
}

std::optional<ValueType> parse_xml_value_type(std::string_view name) {
    static constexpr ValueType all[] = {ValueType::Int8,  ValueType::UInt8,  ValueType::Int16,   ValueType::UInt16,
                                        ValueType::Int32, ValueType::UInt32, ValueType::Int64,   ValueType::UInt64,
                                        ValueType::Float32, ValueType::Float64};
    for (ValueType t : all)
        if (name == value_type_name(t)) return t;
    return std::nullopt;
}

void decode_doubles(const char* bytes, std::size_t count, ValueType t, std::endian order, double* out) {
    const bool swap = order != std::endian::native;
    switch (t) {
        case ValueType::Int8: decode_doubles_as<std::int8_t>(bytes, count, swap, out); break;
        case ValueType::UInt8: decode_doubles_as<std::uint8_t>(bytes, count, swap, out); break;
        case ValueType::Int16: decode_doubles_as<std::int16_t>(bytes, count, swap, out); break;
        case ValueType::UInt16: decode_doubles_as<std::uint16_t>(bytes, count, swap, out); break;
        case ValueType::Int32: decode_doubles_as<std::int32_t>(bytes, count, swap, out); break;
        case ValueType::UInt32: decode_doubles_as<std::uint32_t>(bytes, count, swap, out); break;
        case ValueType::Int64: decode_doubles_as<std::int64_t>(bytes, count, swap, out); break;
        case ValueType::UInt64: decode_doubles_as<std::uint64_t>(bytes, count, swap, out); break;
        case ValueType::Float32: decode_doubles_as<float>(bytes, count, swap, out); break;
        case ValueType::Float64: decode_doubles_as<double>(bytes, count, swap, out); break;
    }
}

std::size_t decode_ints(const char* bytes, std::size_t count, ValueType t, std::endian order, std::int64_t* out) {
    const bool swap = order != std::endian::native;
    switch (t) {
        case ValueType::Int8: return decode_ints_as<std::int8_t>(bytes, count, swap, out);
        case ValueType::UInt8: return decode_ints_as<std::uint8_t>(bytes, count, swap, out);
        case ValueType::Int16: return decode_ints_as<std::int16_t>(bytes, count, swap, out);
        case ValueType::UInt16: return decode_ints_as<std::uint16_t>(bytes, count, swap, out);
        case ValueType::Int32: return decode_ints_as<std::int32_t>(bytes, count, swap, out);
        case ValueType::UInt32: return decode_ints_as<std::uint32_t>(bytes, count, swap, out);
        case ValueType::Int64: return decode_ints_as<std::int64_t>(bytes, count, swap, out);
        case ValueType::UInt64: return decode_ints_as<std::uint64_t>(bytes, count, swap, out);
        case ValueType::Float32: return decode_ints_as<float>(bytes, count, swap, out);
        case ValueType::Float64: return decode_ints_as<double>(bytes, count, swap, out);
    }
    return 0;
}

}  // namespace ptvk::vtk
