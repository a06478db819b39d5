// TextReader: typed reads (integers, finite numbers, keywords) over the
// Tokenizer, with errors that name "file:line". It is a view: the text it
// reads (usually the bytes of the file being parsed) must outlive it.
#pragma once

#include "core/Result.hpp"
#include "core/Tokenizer.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

namespace ptvk {

class TextReader {
public:
    // `name` is what errors print (usually the path); `text` is the content,
    // not copied: it must outlive the reader (a temporary string cannot be
    // passed).
    TextReader(std::string name, std::string_view text) : name_(std::move(name)), t_(text) {}
    TextReader(std::string name, std::string&& text) = delete;

    const std::string& name() const { return name_; }
    std::size_t line() const { return t_.line(); }
    bool at_end() { return !t_.skip_space(); }  // true when only whitespace remains
    std::size_t remaining_bytes() const { return t_.remaining(); }

    // Next whitespace-separated token, or nullopt at the end.
    std::optional<std::string_view> next_token() {
        const std::string_view tok = t_.next_token();
        if (tok.empty()) return std::nullopt;
        return tok;
    }
    // The next token without consuming it (whitespace before it is skipped),
    // or "" at the end: lets a format look ahead at a keyword or count.
    std::string_view peek_token() { return t_.peek_token(); }
    // Rest of the current line (without the newline), advancing past it.
    // Returns nullopt at the end of the text.
    std::optional<std::string_view> next_line() { return t_.next_line(); }
    // Skips whitespace but stops at a newline; true if the next char is on
    // the current line.
    bool more_on_line() { return t_.more_on_line(); }

    // Typed tokens. `what` names the expected item in the error message.
    Result<std::int64_t> next_int(std::string_view what);
    Result<std::uint64_t> next_uint(std::string_view what);
    // Rejects NaN and Inf: coordinates and scalars must be finite.
    Result<double> next_double(std::string_view what);
    Result<std::string_view> next_word(std::string_view what);
    // The next token must equal `keyword` (case-insensitive).
    Result<void> expect(std::string_view keyword);

    Error error(std::string_view msg) const { return Error::at_line(name_, line(), msg); }

    // Raw access for formats that switch to binary after a text header.
    std::size_t position() const { return t_.pos(); }
    void seek(std::size_t pos) { t_.seek(pos); }
    std::string_view text() const { return t_.text(); }

private:
    std::string name_;
    Tokenizer t_;
};

// Strict number parsing of a whole token (no trailing garbage).
std::optional<std::int64_t> parse_int(std::string_view s);
std::optional<double> parse_double(std::string_view s);  // accepts nan/inf; caller checks finiteness
// parse_double or parse_int by the type read, for readers templated on it,
// and how a message names what it expected ("a number", "an integer").
template <class T>
std::optional<T> parse_number(std::string_view s) {
    static_assert(std::is_same_v<T, double> || std::is_same_v<T, std::int64_t>);
    if constexpr (std::is_same_v<T, double>) return parse_double(s);
    else return parse_int(s);
}
template <class T>
constexpr const char* number_kind() {
    return std::is_same_v<T, double> ? "a number" : "an integer";
}
bool iequals(std::string_view a, std::string_view b);

}  // namespace ptvk
