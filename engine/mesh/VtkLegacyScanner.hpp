// The legacy VTK reader's token scanner: whitespace tokens, keyword lines
// and raw binary runs over one buffer, with the line or byte offset of
// each item for error messages; the legacy data type names; and array
// name decoding. Private to engine/mesh (VtkLegacy*.cpp).
#pragma once

#include "core/Result.hpp"
#include "core/TextReader.hpp"
#include "mesh/VtkCells.hpp"

#include <optional>
#include <string>
#include <string_view>

namespace ptvk::legacy_vtk {

using vtk::ValueType;

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

inline std::string quote(std::string_view tok) {
    std::string s(tok.substr(0, 40));
    if (tok.size() > 40) s += "...";
    return "'" + s + "'";
}

// Where an item started, to report an error about it later.
struct Mark {
    std::size_t line = 0;
    std::size_t byte = 0;
    bool binary = false;
};

// Whitespace tokenizer that can also hand out raw bytes.
class Scanner {
public:
    Scanner(const std::string& name, std::string_view data) : name_(name), data_(data) {}

    const std::string& name() const { return name_; }
    std::string_view data() const { return data_; }
    std::size_t pos() const { return pos_; }
    std::size_t remaining() const { return data_.size() - pos_; }
    bool binary_seen() const { return binary_seen_; }

    void skip_space() {
        while (pos_ < data_.size() && is_space(data_[pos_])) {
            if (data_[pos_] == '\n') ++line_;
            ++pos_;
        }
    }
    // Next token, empty at the end.
    std::string_view token() {
        skip_space();
        // At the end, errors keep pointing at the last token read.
        if (pos_ >= data_.size()) return {};
        tok_start_ = pos_;
        tok_line_ = line_;
        while (pos_ < data_.size() && !is_space(data_[pos_])) ++pos_;
        return data_.substr(tok_start_, pos_ - tok_start_);
    }
    // True if another token follows on the current line.
    bool more_on_line() {
        while (pos_ < data_.size() && data_[pos_] != '\n' && is_space(data_[pos_])) ++pos_;
        return pos_ < data_.size() && data_[pos_] != '\n';
    }
    // The rest of the current line, without its newline (and '\r').
    std::optional<std::string_view> line_rest() {
        if (pos_ >= data_.size()) return std::nullopt;
        const std::size_t start = pos_;
        while (pos_ < data_.size() && data_[pos_] != '\n') ++pos_;
        std::string_view l = data_.substr(start, pos_ - start);
        if (pos_ < data_.size()) {
            ++pos_;
            ++line_;
        }
        if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
        return l;
    }
    void skip_line() { (void)line_rest(); }
    void advance_binary(std::size_t n) {
        pos_ += n;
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
    std::string_view data_;
    std::size_t pos_ = 0;
    std::size_t line_ = 1;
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
