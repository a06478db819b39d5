// The legacy VTK reader's token scanner: whitespace tokens and keyword
// lines (the Tokenizer) and raw binary runs over one buffer, with the line
// or byte offset of each item for error messages; the legacy data type
// names; and array name decoding. Private to engine/mesh (VtkLegacy*.cpp).
#pragma once

#include "core/Result.hpp"
#include "core/TextReader.hpp"
#include "mesh/VtkCells.hpp"

#include <optional>
#include <string>
#include <string_view>

namespace ptvk::legacy_vtk {


// Where an item started, to report an error about it later.
struct Mark {
    std::size_t line = 0;
    std::size_t byte = 0;
    bool binary = false;
};

// The Tokenizer, remembering where the last token started, that can also
// step over raw binary runs.
class Scanner {
public:
    Scanner(const std::string& name, std::string_view data) : name_(name), t_(data) {}

    const std::string& name() const { return name_; }
    std::string_view data() const { return t_.text(); }
    std::size_t pos() const { return t_.pos(); }
    std::size_t remaining() const { return t_.remaining(); }
    bool binary_seen() const { return binary_seen_; }

    void skip_space() { t_.skip_space(); }
    // Next token, empty at the end.
    std::string_view token() {
        // At the end, errors keep pointing at the last token read.
        if (!t_.skip_space()) return {};
        tok_start_ = t_.pos();
        tok_line_ = t_.line();
        return t_.next_token();
    }
    // True if another token follows on the current line.
    bool more_on_line() { return t_.more_on_line(); }
    // The rest of the current line, without its newline (and '\r').
    std::optional<std::string_view> line_rest() { return t_.next_line(); }
    void skip_line() { (void)t_.next_line(); }
    void advance_binary(std::size_t n) {
        t_.skip_bytes(n);
        binary_seen_ = true;
    }

    // The last token's position.
    Mark mark() const { return {tok_line_, tok_start_, binary_seen_}; }
    Error error_at(const Mark& m, std::string_view msg) const {
        return m.binary ? Error::at_byte(name_, m.byte, msg) : Error::at_line(name_, m.line, msg);
    }
    // About the last token.
    Error error(std::string_view msg) const { return error_at(mark(), msg); }
    Error error_at_byte(std::size_t byte, std::string_view msg) const { return Error::at_byte(name_, byte, msg); }

private:
    const std::string& name_;
    Tokenizer t_;
    std::size_t tok_start_ = 0;
    std::size_t tok_line_ = 1;
    bool binary_seen_ = false;
};

// A legacy data type name (vtkDataReader).
struct LegacyType {
    ValueType type = ValueType::Float32;
    bool bit = false;     // "bit": ASCII 0/1 values, packed bits in binary
    bool string = false;  // "string", "utf8_string": one value per line in ASCII
};

std::optional<LegacyType> parse_legacy_type(std::string_view s);

// vtkDataWriter writes array names with every byte that is not printable,
// or is a space, '"' or '%', as "%xx" (two hex digits); undo it ("%zz",
// not an escape, stays).
std::string decode_array_name(std::string_view s);

}  // namespace ptvk::legacy_vtk
