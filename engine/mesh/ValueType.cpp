#include "mesh/ValueType.hpp"

#include "core/BinaryReader.hpp"
#include "core/TextReader.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

namespace ptvk {

namespace {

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

const ValueTypeName* find_value_type(std::span<const ValueTypeName> table, std::string_view name, bool ignore_case) {
    for (const auto& e : table)
        if (ignore_case ? iequals(name, e.name) : name == e.name) return &e;
    return nullptr;
}

std::string value_type_names(std::span<const ValueTypeName> table) {
    std::string names;
    for (const auto& e : table) names += std::string(names.empty() ? "" : ", ") + e.name;
    return names;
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

}  // namespace ptvk
