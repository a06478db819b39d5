// Tokenizer: the one whitespace tokenizer of the text formats. A cursor
// over a string_view (it owns nothing: the caller keeps the text alive)
// that hands out whitespace-separated tokens and whole lines and counts
// newlines, so every parse error can name "file:line". TextReader (gmsh,
// UCD, OFF, AVS headers), the legacy VTK scanner and the ascii DataArrays
// of VTK XML files all read through it.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace ptvk {

// White space in every text format: the six ASCII bytes that isspace
// accepts in the "C" locale (' ', '\t', '\n', '\v', '\f', '\r'), whatever
// locale the process runs in.
constexpr bool is_space(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }

class Tokenizer {
public:
    // `line` is the line number of the first byte of `text` (a window of a
    // larger file starts where it stands).
    explicit Tokenizer(std::string_view text, std::size_t line = 1) : text_(text), line_(line) {}

    std::string_view text() const { return text_; }
    std::size_t pos() const { return pos_; }
    std::size_t line() const { return line_; }
    std::size_t remaining() const { return text_.size() - pos_; }

    // Skips white space, counting newlines; true if a token follows.
    bool skip_space() {
        while (pos_ < text_.size() && is_space(text_[pos_])) {
            if (text_[pos_] == '\n') ++line_;
            ++pos_;
        }
        return pos_ < text_.size();
    }
    // The next token; "" only at the end of the text.
    std::string_view next_token() {
        skip_space();
        const std::size_t start = pos_;
        while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
        return text_.substr(start, pos_ - start);
    }
    // The next token without consuming it (the white space before it is
    // consumed); "" at the end.
    std::string_view peek_token() {
        skip_space();
        std::size_t end = pos_;
        while (end < text_.size() && !is_space(text_[end])) ++end;
        return text_.substr(pos_, end - pos_);
    }
    // Skips white space up to the newline; true if a token follows on the
    // current line.
    bool more_on_line() {
        while (pos_ < text_.size() && text_[pos_] != '\n' && is_space(text_[pos_])) ++pos_;
        return pos_ < text_.size() && text_[pos_] != '\n';
    }
    // The rest of the current line without its newline (and a '\r' before
    // it), stepping past the newline; nullopt at the end of the text.
    std::optional<std::string_view> next_line();
    // Moves to byte `pos` (at most the end), counting the newlines passed
    // when moving forward.
    void seek(std::size_t pos);
    // Steps over `n` raw bytes (binary data) without counting lines in them.
    void skip_bytes(std::size_t n) { pos_ += n < remaining() ? n : remaining(); }

private:
    std::string_view text_;
    std::size_t pos_ = 0;
    std::size_t line_;
};

// A token as error messages show it: in single quotes, cut to 40
// characters so a binary blob or a huge line does not flood the message.
std::string quote_token(std::string_view tok);

}  // namespace ptvk
