#include "core/TextReader.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace ptvk {

std::optional<std::int64_t> parse_int(std::string_view s) {
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    std::int64_t v = 0;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || p != s.data() + s.size() || s.empty()) return std::nullopt;
    return v;
}

std::optional<double> parse_double(std::string_view s) {
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    if (s.empty()) return std::nullopt;
    double v = 0;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec == std::errc::result_out_of_range) {
        // Denormal underflow or overflow: fall back to strtod semantics.
        std::string tmp(s);
        char* end = nullptr;
        v = std::strtod(tmp.c_str(), &end);
        if (end != tmp.c_str() + tmp.size()) return std::nullopt;
        return v;
    }
    if (ec != std::errc() || p != s.data() + s.size()) {
        // Fortran-style exponents (1.0D+03) appear in some solver output.
        std::string tmp(s);
        bool changed = false;
        for (char& c : tmp)
            if (c == 'd' || c == 'D') {
                c = 'e';
                changed = true;
            }
        if (!changed) return std::nullopt;
        auto [p2, ec2] = std::from_chars(tmp.data(), tmp.data() + tmp.size(), v);
        if (ec2 != std::errc() || p2 != tmp.data() + tmp.size()) return std::nullopt;
    }
    return v;
}

bool iequals(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
    return true;
}

Result<std::int64_t> TextReader::next_int(std::string_view what) {
    auto tok = next_token();
    if (!tok) return error("unexpected end of file, expected " + std::string(what));
    auto v = parse_int(*tok);
    if (!v) return error("expected an integer for " + std::string(what) + ", got " + quote_token(*tok));
    return *v;
}

Result<std::uint64_t> TextReader::next_uint(std::string_view what) {
    PTVK_TRY(std::int64_t v, next_int(what));
    if (v < 0) return error(std::string(what) + " must not be negative, got " + std::to_string(v));
    return static_cast<std::uint64_t>(v);
}

Result<double> TextReader::next_double(std::string_view what) {
    auto tok = next_token();
    if (!tok) return error("unexpected end of file, expected " + std::string(what));
    auto v = parse_double(*tok);
    if (!v) return error("expected a number for " + std::string(what) + ", got " + quote_token(*tok));
    if (!std::isfinite(*v)) return error(std::string(what) + " is not finite (" + quote_token(*tok) + ")");
    return *v;
}

Result<std::string_view> TextReader::next_word(std::string_view what) {
    auto tok = next_token();
    if (!tok) return error("unexpected end of file, expected " + std::string(what));
    return *tok;
}

Result<void> TextReader::expect(std::string_view keyword) {
    auto tok = next_token();
    if (!tok) return error("unexpected end of file, expected '" + std::string(keyword) + "'");
    if (!iequals(*tok, keyword)) return error("expected '" + std::string(keyword) + "', got " + quote_token(*tok));
    return success();
}

}  // namespace ptvk
