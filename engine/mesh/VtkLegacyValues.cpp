// Legacy VTK: counts, data types and value arrays, ASCII or big-endian BINARY
// (vtkDataReader), each refused before allocating when the rest of the file
// cannot hold it.
#include "mesh/VtkLegacyParser.hpp"

#include <bit>
#include <cmath>
#include <limits>
#include <optional>

namespace ptvk::legacy_vtk {

namespace {

// The ASCII half of read_doubles and read_ints: `count` whitespace-separated
// tokens, each parsed as T (parse_number) and then checked by
// `check(token, index, value)`.
template <class T, class Check>
Result<std::vector<T>> read_ascii_values(Scanner& s, std::uint64_t count, std::string_view what, Check check) {
    // A number and its separator take at least two bytes.
    if (count > (s.remaining() + 1) / 2)
        return s.error(std::string(what) + ": header declares " + std::to_string(count) + " values, but only " +
                       std::to_string(s.remaining()) + " bytes remain");
    std::vector<T> out(count);
    for (std::size_t i = 0; i < count; ++i) {
        auto tok = s.token();
        if (tok.empty())
            return s.error("unexpected end of file after " + std::to_string(i) + " of " + std::to_string(count) + " " +
                           std::string(what) + " values");
        const std::optional<T> v = parse_number<T>(tok);
        if (!v)
            return s.error("expected " + std::string(number_kind<T>()) + " for " + std::string(what) + " value " +
                           std::to_string(i) + ", got " + quote_token(tok));
        PTVK_CHECK_OK(check(tok, i, *v));
        out[i] = *v;
    }
    return out;
}

}  // namespace

Result<LegacyType> LegacyParser::read_type() {
    auto tok = s_.token();
    if (tok.empty()) return s_.error("unexpected end of file, expected a data type");
    auto t = parse_legacy_type(tok);
    if (!t) return s_.error("unknown data type " + quote_token(tok));
    return *t;
}

Result<std::uint64_t> LegacyParser::read_count(std::string_view what, std::uint64_t max) {
    auto tok = s_.token();
    if (tok.empty()) return s_.error("unexpected end of file, expected " + std::string(what));
    auto v = parse_int(tok);
    if (!v) return s_.error("expected an integer for " + std::string(what) + ", got " + quote_token(tok));
    if (*v < 0) return s_.error(std::string(what) + " must not be negative, got " + std::to_string(*v));
    if (static_cast<std::uint64_t>(*v) > max)
        return s_.error(std::string(what) + " " + std::to_string(*v) + " is too large (at most " + std::to_string(max) +
                        ")");
    return static_cast<std::uint64_t>(*v);
}

// Binary data follows the newline that ends the keyword line.
Result<void> LegacyParser::begin_binary(std::uint64_t count, std::size_t size, std::string_view what) {
    s_.skip_line();
    if (count > s_.remaining() / size)
        return s_.error_at_byte(s_.pos(), std::string(what) + ": header declares " + std::to_string(count) +
                                              " values of " + std::to_string(size) + " bytes, but only " +
                                              std::to_string(s_.remaining()) + " bytes remain");
    return success();
}

Result<std::vector<double>> LegacyParser::read_doubles(std::uint64_t count, const LegacyType& t,
                                                       std::string_view what, bool finite) {
    if (t.string) return s_.error(std::string(what) + ": a string array cannot be used as numbers");
    std::vector<double> out;
    if (binary_) {
        if (t.bit) return s_.error(std::string(what) + ": binary 'bit' arrays are not supported");
        const std::size_t size = value_size(t.type);
        PTVK_CHECK_OK(begin_binary(count, size, what));
        const std::size_t start = s_.pos();
        out.resize(count);
        decode_doubles(s_.data().data() + start, count, t.type, std::endian::big, out.data());
        for (std::size_t i = 0; finite && i < count; ++i)
            if (!std::isfinite(out[i]))
                return s_.error_at_byte(start + i * size,
                                        std::string(what) + " value " + std::to_string(i) + " is not finite");
        s_.advance_binary(count * size);
        return out;
    }
    return read_ascii_values<double>(s_, count, what, [&](std::string_view tok, std::size_t i,
                                                                    double v) -> Result<void> {
        if (finite && !std::isfinite(v))
            return s_.error(std::string(what) + " value " + std::to_string(i) + " is not finite (" + quote_token(tok) + ")");
        return success();
    });
}

Result<std::vector<std::int64_t>> LegacyParser::read_ints(std::uint64_t count, const LegacyType& t,
                                                          std::string_view what) {
    if (t.string || t.bit) return s_.error(std::string(what) + ": expected an integer data type");
    std::vector<std::int64_t> out;
    if (binary_) {
        const std::size_t size = value_size(t.type);
        PTVK_CHECK_OK(begin_binary(count, size, what));
        const std::size_t start = s_.pos();
        out.resize(count);
        const std::size_t bad = decode_ints(s_.data().data() + start, count, t.type, std::endian::big, out.data());
        if (bad != count)
            return s_.error_at_byte(start + bad * size,
                                    std::string(what) + " value " + std::to_string(bad) + " is not an integer id");
        s_.advance_binary(count * size);
        return out;
    }
    return read_ascii_values<std::int64_t>(s_, count, what,
                                           [](std::string_view, std::size_t, std::int64_t) { return success(); });
}

Result<void> LegacyParser::skip_values(std::uint64_t count, const LegacyType& t, std::string_view what) {
    if (t.string) {
        if (binary_) return s_.error(std::string(what) + ": binary string arrays are not supported");
        // vtkDataWriter writes one (escaped) string per line.
        s_.skip_line();
        for (std::uint64_t i = 0; i < count; ++i)
            if (!s_.line_rest())
                return s_.error("unexpected end of file after " + std::to_string(i) + " of " + std::to_string(count) +
                                " " + std::string(what) + " strings");
        return success();
    }
    if (binary_) {
        if (t.bit) {
            // Packed 8 to a byte.
            const std::uint64_t bytes = count / 8 + (count % 8 != 0);
            PTVK_CHECK_OK(begin_binary(bytes, 1, what));
            s_.advance_binary(bytes);
            return success();
        }
        const std::size_t size = value_size(t.type);
        PTVK_CHECK_OK(begin_binary(count, size, what));
        s_.advance_binary(count * size);
        return success();
    }
    if (count > (s_.remaining() + 1) / 2)
        return s_.error(std::string(what) + ": header declares " + std::to_string(count) + " values, but only " +
                        std::to_string(s_.remaining()) + " bytes remain");
    for (std::uint64_t i = 0; i < count; ++i) {
        auto tok = s_.token();
        if (tok.empty())
            return s_.error("unexpected end of file after " + std::to_string(i) + " of " + std::to_string(count) +
                            " " + std::string(what) + " values");
        if (!parse_double(tok))
            return s_.error("expected a number for " + std::string(what) + " value " + std::to_string(i) + ", got " +
                            quote_token(tok));
    }
    return success();
}

// VTK 8+ writes "METADATA" blocks (component names, information keys)
// after arrays; they end at the first empty line.
void LegacyParser::skip_metadata() {
    s_.skip_line();
    while (auto l = s_.line_rest()) {
        bool blank = true;
        for (char c : *l) blank &= is_space(c);
        if (blank) break;
    }
}

Result<std::array<double, 3>> LegacyParser::read_triple(std::string_view what) {
    std::array<double, 3> v{};
    for (int i = 0; i < 3; ++i) {
        auto tok = s_.token();
        if (tok.empty()) return s_.error("unexpected end of file, expected " + std::string(what));
        auto d = parse_double(tok);
        if (!d) return s_.error("expected a number for " + std::string(what) + ", got " + quote_token(tok));
        if (!std::isfinite(*d)) return s_.error(std::string(what) + " is not finite (" + quote_token(tok) + ")");
        v[static_cast<std::size_t>(i)] = *d;
    }
    return v;
}

}  // namespace ptvk::legacy_vtk
