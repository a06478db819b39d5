#include "mesh/VtkLegacyScanner.hpp"

#include "core/FileBytes.hpp"

namespace ptvk::legacy_vtk {

std::optional<LegacyType> parse_legacy_type(std::string_view s) {
    // vtkIdType is written as 32-bit int (vtkDataWriter converts ids for
    // compatibility); "long" is taken as 8 bytes, sizeof(long) on the LP64
    // systems that write nearly every such file.
    static constexpr ValueTypeName table[] = {
        {"unsigned_char", ValueType::UInt8},   {"char", ValueType::Int8},
        {"signed_char", ValueType::Int8},      {"unsigned_short", ValueType::UInt16},
        {"short", ValueType::Int16},           {"unsigned_int", ValueType::UInt32},
        {"int", ValueType::Int32},             {"unsigned_long", ValueType::UInt64},
        {"long", ValueType::Int64},            {"unsigned_long_long", ValueType::UInt64},
        {"long_long", ValueType::Int64},       {"vtkIdType", ValueType::Int32},
        {"float", ValueType::Float32},         {"double", ValueType::Float64},
        {"vtktypeint8", ValueType::Int8},      {"vtktypeuint8", ValueType::UInt8},
        {"vtktypeint16", ValueType::Int16},    {"vtktypeuint16", ValueType::UInt16},
        {"vtktypeint32", ValueType::Int32},    {"vtktypeuint32", ValueType::UInt32},
        {"vtktypeint64", ValueType::Int64},    {"vtktypeuint64", ValueType::UInt64},
        {"vtktypefloat32", ValueType::Float32}, {"vtktypefloat64", ValueType::Float64},
    };
    if (const ValueTypeName* e = find_value_type(table, s, true)) return LegacyType{e->type, false, false};
    if (iequals(s, "bit")) return LegacyType{ValueType::UInt8, true, false};
    if (iequals(s, "string") || iequals(s, "utf8_string")) return LegacyType{ValueType::UInt8, false, true};
    return std::nullopt;
}

std::string decode_array_name(std::string_view s) {
    const auto hex = hex_digit_value;
    std::string out;
    out.reserve(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '%' && i + 2 < s.size() && hex(s[i + 1]) >= 0 && hex(s[i + 2]) >= 0) {
            out += static_cast<char>(hex(s[i + 1]) * 16 + hex(s[i + 2]));
            i += 2;
        } else {
            out += s[i];
        }
    }
    return out;
}

}  // namespace ptvk::legacy_vtk
