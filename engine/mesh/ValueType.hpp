// ValueType: the scalar types of binary mesh data and their decoding from
// packed bytes of either byte order. VTK names them (legacy "float",
// XML "Float32"; VTK File Formats, "Data types"), AVS fields and raw
// volumes use a subset; every binary array reader decodes through here.
// Private to engine/mesh.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace ptvk {

enum class ValueType : std::uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64, Float32, Float64 };

std::size_t value_size(ValueType t);
// XML-style name (Float32, Int64, ...), for messages.
std::string_view value_type_name(ValueType t);
// The names .vtu files use: Int8 ... Float64 (VTK's vtkXMLDataElement).
std::optional<ValueType> parse_xml_value_type(std::string_view name);

// A format's name for a value type ("float", "xdr_short", "uint16").
struct ValueTypeName {
    const char* name;
    ValueType type;
};
// The entry of `table` called `name` (ASCII case ignored when
// `ignore_case`), or nullptr.
const ValueTypeName* find_value_type(std::span<const ValueTypeName> table, std::string_view name, bool ignore_case);
// The names of `table`, comma-separated, for the message about an unknown one.
std::string value_type_names(std::span<const ValueTypeName> table);

// Converts `count` packed values of type `t` in byte order `order`.
void decode_doubles(const char* bytes, std::size_t count, ValueType t, std::endian order, double* out);
// As integers: returns the index of the first value that is not an integer
// representable as int64 (a fractional float, a uint64 above INT64_MAX), or
// `count` when all are.
std::size_t decode_ints(const char* bytes, std::size_t count, ValueType t, std::endian order, std::int64_t* out);

}  // namespace ptvk
