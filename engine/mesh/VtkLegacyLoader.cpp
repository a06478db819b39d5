// Legacy VTK (.vtk) reader: "File Formats for VTK Version 4.2" (Kitware),
// plus the VTK 5.1 cell layout (CELLS followed by OFFSETS and CONNECTIVITY
// arrays) that VTK 9 writes. DATASET UNSTRUCTURED_GRID and
// STRUCTURED_POINTS, ASCII or BINARY. In BINARY files every array is raw
// big-endian data that starts right after the newline ending its keyword
// line (vtkDataReader reads the rest of that line, then the bytes).
//
// Keyword lines are text in both modes, so errors name the line; once
// binary data has been read, line numbers no longer mean anything (binary
// bytes may contain newlines) and errors name the byte offset instead.
#include "core/TextReader.hpp"
#include "mesh/LoaderSupport.hpp"
#include "mesh/MeshLoader.hpp"
#include "mesh/VtkCells.hpp"

#include <bit>
#include <cctype>
#include <cmath>
#include <limits>
#include <optional>

namespace ptvk {

namespace {

using vtk::ValueType;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

std::string quote(std::string_view tok) {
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

std::optional<LegacyType> parse_legacy_type(std::string_view s) {
    struct Entry {
        const char* name;
        ValueType type;
    };
    // vtkIdType is written as 32-bit int (vtkDataWriter converts ids for
    // compatibility); "long" is taken as 8 bytes, sizeof(long) on the LP64
    // systems that write nearly every such file.
    static constexpr Entry table[] = {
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
    for (const auto& e : table)
        if (iequals(s, e.name)) return LegacyType{e.type, false, false};
    if (iequals(s, "bit")) return LegacyType{ValueType::UInt8, true, false};
    if (iequals(s, "string") || iequals(s, "utf8_string")) return LegacyType{ValueType::UInt8, false, true};
    return std::nullopt;
}

enum class Section { None, Point, Cell };

enum class Dataset { Unstructured, StructuredPoints, StructuredGrid, Rectilinear };

// vtkDataWriter writes array names with every byte that is not printable,
// or is a space, '"' or '%', as "%xx" (two hex digits); undo it.
std::string decode_array_name(std::string_view s) {
    auto hex = [](char c) -> int {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return -1;
    };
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

struct PendingField {
    std::string name;
    bool per_cell = false;
    std::vector<double> values;  // one per point or per cell
};

class LegacyParser {
public:
    LegacyParser(const std::string& name, std::string_view data, const MeshLoadOptions& opts)
        : s_(name, data), opts_(opts) {}

    Result<TetMesh> parse();

private:
    Result<void> parse_header();
    Result<LegacyType> read_type();
    Result<std::uint64_t> read_count(std::string_view what,
                                     std::uint64_t max = std::numeric_limits<std::uint32_t>::max());
    // `finite`: refuse NaN and Inf (coordinates); attribute data may hold them.
    Result<std::vector<double>> read_doubles(std::uint64_t count, const LegacyType& t, std::string_view what,
                                             bool finite = false);
    Result<std::vector<std::int64_t>> read_ints(std::uint64_t count, const LegacyType& t, std::string_view what);
    Result<void> skip_values(std::uint64_t count, const LegacyType& t, std::string_view what);
    Result<void> begin_binary(std::uint64_t count, std::size_t size, std::string_view what);
    void skip_metadata();

    Result<void> read_points();
    Result<void> read_cells();
    Result<void> read_cell_types();
    Result<void> read_field(Section section);
    Result<void> read_attribute(std::string_view keyword);
    Result<std::array<double, 3>> read_triple(std::string_view what);
    Result<void> read_dimensions();
    Result<void> read_coordinates(int axis);

    Result<TetMesh> build_structured_grid();
    Result<TetMesh> build_rectilinear_grid();
    Result<TetMesh> grid_mesh(std::vector<glm::dvec3> positions);
    Result<void> check_grid_counts(std::uint64_t npoints, std::uint64_t ncells);

    Result<TetMesh> build_unstructured();
    Result<TetMesh> build_structured_points();
    Result<void> attach_fields(TetMesh& mesh, const std::vector<std::uint64_t>& cell_first_tet,
                               const DerivedPoints* derived = nullptr);

    std::uint64_t section_count() const { return section_ == Section::Point ? point_data_n_ : cell_data_n_; }
    void add_field(std::string name, std::vector<double> values, std::size_t ncomp);

    Scanner s_;
    const MeshLoadOptions& opts_;
    bool binary_ = false;
    Dataset dataset_ = Dataset::Unstructured;

    // UNSTRUCTURED_GRID
    std::optional<std::vector<glm::dvec3>> points_;
    Mark points_mark_;
    bool have_cells_ = false;
    vtk::CellArrays cells_;
    std::uint64_t cells_n_ = 0;
    Mark cells_mark_;
    bool have_types_ = false;
    Mark types_mark_;

    // STRUCTURED_POINTS, STRUCTURED_GRID (with points_), RECTILINEAR_GRID
    std::optional<std::array<std::uint32_t, 3>> dims_;
    std::array<std::optional<std::vector<double>>, 3> coords_;  // X_, Y_, Z_COORDINATES
    std::array<Mark, 3> coords_mark_;
    Mark dims_mark_;
    std::array<double, 3> origin_{0, 0, 0};
    std::array<double, 3> spacing_{1, 1, 1};
    // A point or cell array of the grid's size was read: its counts are
    // backed by bytes of the file, not only by the DIMENSIONS header.
    bool grid_backed_ = false;

    // Attribute data
    Section section_ = Section::None;
    std::uint64_t point_data_n_ = 0, cell_data_n_ = 0;
    Mark point_data_mark_, cell_data_mark_;
    bool have_point_data_ = false, have_cell_data_ = false;
    std::vector<PendingField> fields_;
};

Result<void> LegacyParser::parse_header() {
    // Line 1: "# vtk DataFile Version x.y" (vtkDataReader::ReadHeader).
    static constexpr std::string_view magic = "# vtk DataFile Version";
    auto first = s_.line_rest();
    if (!first || first->size() < magic.size() || !iequals(first->substr(0, magic.size()), magic))
        return Error::at_line(s_.name(), 1,
                              "not a legacy VTK file: the first line must start with '# vtk DataFile Version', got " +
                                  quote(first ? *first : std::string_view{}));
    // Line 2: a free-form title (may be empty).
    if (!s_.line_rest()) return Error::at_line(s_.name(), 2, "unexpected end of file, expected the title line");
    auto fmt = s_.token();
    if (iequals(fmt, "ASCII"))
        binary_ = false;
    else if (iequals(fmt, "BINARY"))
        binary_ = true;
    else
        return s_.error("expected 'ASCII' or 'BINARY', got " + quote(fmt));
    auto kw = s_.token();
    if (!iequals(kw, "DATASET")) return s_.error("expected 'DATASET', got " + quote(kw));
    auto type = s_.token();
    if (iequals(type, "UNSTRUCTURED_GRID"))
        dataset_ = Dataset::Unstructured;
    else if (iequals(type, "STRUCTURED_POINTS"))
        dataset_ = Dataset::StructuredPoints;
    else if (iequals(type, "STRUCTURED_GRID"))
        dataset_ = Dataset::StructuredGrid;
    else if (iequals(type, "RECTILINEAR_GRID"))
        dataset_ = Dataset::Rectilinear;
    else
        return s_.error("DATASET " + quote(type) +
                        " is not supported (supported: UNSTRUCTURED_GRID, STRUCTURED_POINTS, STRUCTURED_GRID, "
                        "RECTILINEAR_GRID; POLYDATA holds surfaces, not volumes)");
    return success();
}

Result<LegacyType> LegacyParser::read_type() {
    auto tok = s_.token();
    if (tok.empty()) return s_.error("unexpected end of file, expected a data type");
    auto t = parse_legacy_type(tok);
    if (!t) return s_.error("unknown data type " + quote(tok));
    return *t;
}

Result<std::uint64_t> LegacyParser::read_count(std::string_view what, std::uint64_t max) {
    auto tok = s_.token();
    if (tok.empty()) return s_.error("unexpected end of file, expected " + std::string(what));
    auto v = parse_int(tok);
    if (!v) return s_.error("expected an integer for " + std::string(what) + ", got " + quote(tok));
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
        const std::size_t size = vtk::value_size(t.type);
        PTVK_CHECK_OK(begin_binary(count, size, what));
        const std::size_t start = s_.pos();
        out.resize(count);
        vtk::decode_doubles(s_.data().data() + start, count, t.type, std::endian::big, out.data());
        for (std::size_t i = 0; finite && i < count; ++i)
            if (!std::isfinite(out[i]))
                return s_.error_at_byte(start + i * size,
                                        std::string(what) + " value " + std::to_string(i) + " is not finite");
        s_.advance_binary(count * size);
        return out;
    }
    // A number and its separator take at least two bytes.
    if (count > (s_.remaining() + 1) / 2)
        return s_.error(std::string(what) + ": header declares " + std::to_string(count) + " values, but only " +
                        std::to_string(s_.remaining()) + " bytes remain");
    out.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        auto tok = s_.token();
        if (tok.empty())
            return s_.error("unexpected end of file after " + std::to_string(i) + " of " + std::to_string(count) +
                            " " + std::string(what) + " values");
        auto v = parse_double(tok);
        if (!v)
            return s_.error("expected a number for " + std::string(what) + " value " + std::to_string(i) + ", got " +
                            quote(tok));
        if (finite && !std::isfinite(*v))
            return s_.error(std::string(what) + " value " + std::to_string(i) + " is not finite (" + quote(tok) + ")");
        out[i] = *v;
    }
    return out;
}

Result<std::vector<std::int64_t>> LegacyParser::read_ints(std::uint64_t count, const LegacyType& t,
                                                          std::string_view what) {
    if (t.string || t.bit) return s_.error(std::string(what) + ": expected an integer data type");
    std::vector<std::int64_t> out;
    if (binary_) {
        const std::size_t size = vtk::value_size(t.type);
        PTVK_CHECK_OK(begin_binary(count, size, what));
        const std::size_t start = s_.pos();
        out.resize(count);
        const std::size_t bad = vtk::decode_ints(s_.data().data() + start, count, t.type, std::endian::big, out.data());
        if (bad != count)
            return s_.error_at_byte(start + bad * size,
                                    std::string(what) + " value " + std::to_string(bad) + " is not an integer id");
        s_.advance_binary(count * size);
        return out;
    }
    if (count > (s_.remaining() + 1) / 2)
        return s_.error(std::string(what) + ": header declares " + std::to_string(count) + " values, but only " +
                        std::to_string(s_.remaining()) + " bytes remain");
    out.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        auto tok = s_.token();
        if (tok.empty())
            return s_.error("unexpected end of file after " + std::to_string(i) + " of " + std::to_string(count) +
                            " " + std::string(what) + " values");
        auto v = parse_int(tok);
        if (!v)
            return s_.error("expected an integer for " + std::string(what) + " value " + std::to_string(i) +
                            ", got " + quote(tok));
        out[i] = *v;
    }
    return out;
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
        const std::size_t size = vtk::value_size(t.type);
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
                            quote(tok));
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
        if (!d) return s_.error("expected a number for " + std::string(what) + ", got " + quote(tok));
        if (!std::isfinite(*d)) return s_.error(std::string(what) + " is not finite (" + quote(tok) + ")");
        v[static_cast<std::size_t>(i)] = *d;
    }
    return v;
}

Result<void> LegacyParser::read_dimensions() {
    if (dims_) return s_.error("a second DIMENSIONS");
    std::array<std::uint32_t, 3> d{};
    for (auto& v : d) {
        PTVK_TRY(std::uint64_t x, read_count("a DIMENSIONS value", std::numeric_limits<std::uint32_t>::max()));
        if (x == 0) return s_.error("DIMENSIONS must be at least 1");
        v = static_cast<std::uint32_t>(x);
    }
    if (std::uint64_t(d[0]) * d[1] * d[2] > std::numeric_limits<std::uint32_t>::max() - 1)
        return s_.error("DIMENSIONS " + std::to_string(d[0]) + " " + std::to_string(d[1]) + " " +
                        std::to_string(d[2]) + " give more points than 32-bit indices can address");
    if (points_ && points_->size() != std::uint64_t(d[0]) * d[1] * d[2])
        return s_.error("DIMENSIONS give " + std::to_string(std::uint64_t(d[0]) * d[1] * d[2]) +
                        " points, but POINTS declares " + std::to_string(points_->size()));
    dims_ = d;
    return success();
}

// RECTILINEAR_GRID: "X_COORDINATES n type" and n values, one axis each.
Result<void> LegacyParser::read_coordinates(int axis) {
    const std::string what = std::string(1, static_cast<char>('X' + axis)) + "_COORDINATES";
    if (coords_[static_cast<std::size_t>(axis)]) return s_.error("a second " + what);
    coords_mark_[static_cast<std::size_t>(axis)] = s_.mark();
    PTVK_TRY(std::uint64_t n, read_count("the " + what + " count", std::numeric_limits<std::uint32_t>::max()));
    if (dims_ && n != (*dims_)[static_cast<std::size_t>(axis)])
        return s_.error(what + " declares " + std::to_string(n) + " values, but DIMENSIONS give " +
                        std::to_string((*dims_)[static_cast<std::size_t>(axis)]));
    PTVK_TRY(LegacyType t, read_type());
    PTVK_TRY(coords_[static_cast<std::size_t>(axis)], read_doubles(n, t, what, true));
    return success();
}

Result<void> LegacyParser::read_points() {
    if (points_) return s_.error("a second POINTS section");
    points_mark_ = s_.mark();
    // Point ids must fit the engine's uint32 indices (one id is kept spare).
    PTVK_TRY(std::uint64_t n, read_count("the POINTS count", std::numeric_limits<std::uint32_t>::max() - 1));
    PTVK_TRY(LegacyType t, read_type());
    if (dims_ && n != std::uint64_t((*dims_)[0]) * (*dims_)[1] * (*dims_)[2])
        return s_.error_at(points_mark_, "POINTS declares " + std::to_string(n) + " points, but DIMENSIONS give " +
                                             std::to_string(std::uint64_t((*dims_)[0]) * (*dims_)[1] * (*dims_)[2]));
    PTVK_TRY(std::vector<double> xyz, read_doubles(n * 3, t, "POINTS coordinate", true));
    std::vector<glm::dvec3> p(n);
    for (std::size_t i = 0; i < n; ++i) p[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
    points_ = std::move(p);
    return success();
}

Result<void> LegacyParser::read_cells() {
    if (have_cells_) return s_.error("a second CELLS section");
    cells_mark_ = s_.mark();
    PTVK_TRY(std::uint64_t a, read_count("the CELLS count", std::numeric_limits<std::int64_t>::max()));
    PTVK_TRY(std::uint64_t b, read_count("the CELLS size", std::numeric_limits<std::int64_t>::max()));
    // VTK 5.1 layout: "CELLS nOffsets nConnectivity" then "OFFSETS type"
    // and "CONNECTIVITY type" arrays. Detect it by the keyword after the line.
    bool v51 = false;
    if (binary_) {
        // In binary the old layout's data starts right after the newline;
        // do not skip whitespace, which may be data.
        std::string_view rest = s_.data().substr(s_.pos());
        const std::size_t nl = rest.find('\n');
        if (nl != std::string_view::npos) {
            std::string_view next = rest.substr(nl + 1);
            v51 = next.size() >= 8 && iequals(next.substr(0, 7), "OFFSETS") && is_space(next[7]);
        }
    } else {
        s_.skip_space();
        std::string_view rest = s_.data().substr(s_.pos());
        v51 = rest.size() >= 8 && iequals(rest.substr(0, 7), "OFFSETS") && is_space(rest[7]);
    }
    if (v51) {
        if (binary_) s_.skip_line();
        (void)s_.token();  // OFFSETS
        if (a == 0) return s_.error("CELLS declares 0 offsets; the 5.1 layout needs at least one (0)");
        PTVK_TRY(LegacyType ot, read_type());
        PTVK_TRY(std::vector<std::int64_t> off, read_ints(a, ot, "OFFSETS"));
        auto kw = s_.token();
        if (!iequals(kw, "CONNECTIVITY")) return s_.error("expected 'CONNECTIVITY', got " + quote(kw));
        PTVK_TRY(LegacyType ct, read_type());
        PTVK_TRY(std::vector<std::int64_t> conn, read_ints(b, ct, "CONNECTIVITY"));
        cells_.offsets.resize(a);
        for (std::size_t i = 0; i < a; ++i) {
            if (off[i] < 0 || (i > 0 && off[i] < off[i - 1]) || static_cast<std::uint64_t>(off[i]) > b)
                return s_.error_at(cells_mark_, "OFFSETS value " + std::to_string(i) + " (" + std::to_string(off[i]) +
                                                    ") is negative, decreasing or past the " + std::to_string(b) +
                                                    " connectivity ids");
            cells_.offsets[i] = static_cast<std::uint64_t>(off[i]);
        }
        if (cells_.offsets[0] != 0) return s_.error_at(cells_mark_, "the first OFFSETS value must be 0");
        if (cells_.offsets.back() != b)
            return s_.error_at(cells_mark_, "the last OFFSETS value is " + std::to_string(cells_.offsets.back()) +
                                                ", but CONNECTIVITY has " + std::to_string(b) + " ids");
        cells_.connectivity = std::move(conn);
        cells_n_ = a - 1;
    } else {
        // Legacy layout: per cell "npts id0 id1 ...", `b` integers in all.
        if (a > b) return s_.error_at(cells_mark_, "CELLS declares " + std::to_string(a) + " cells in only " +
                                                       std::to_string(b) + " integers");
        PTVK_TRY(std::vector<std::int64_t> raw, read_ints(b, LegacyType{ValueType::Int32}, "CELLS"));
        cells_.offsets.clear();
        cells_.offsets.reserve(a + 1);
        cells_.offsets.push_back(0);
        cells_.connectivity.clear();
        cells_.connectivity.reserve(b - a);
        std::size_t p = 0;
        for (std::size_t c = 0; c < a; ++c) {
            if (p >= raw.size())
                return s_.error_at(cells_mark_, "CELLS size " + std::to_string(b) + " ends before cell " +
                                                    std::to_string(c) + " of " + std::to_string(a));
            const std::int64_t npts = raw[p++];
            if (npts < 0 || static_cast<std::uint64_t>(npts) > raw.size() - p)
                return s_.error_at(cells_mark_, "cell " + std::to_string(c) + " declares " + std::to_string(npts) +
                                                    " points, but only " + std::to_string(raw.size() - p) +
                                                    " integers of the CELLS size remain");
            cells_.connectivity.insert(cells_.connectivity.end(), raw.begin() + static_cast<std::ptrdiff_t>(p),
                                       raw.begin() + static_cast<std::ptrdiff_t>(p + static_cast<std::size_t>(npts)));
            p += static_cast<std::size_t>(npts);
            cells_.offsets.push_back(cells_.connectivity.size());
        }
        if (p != raw.size())
            return s_.error_at(cells_mark_, "CELLS size is " + std::to_string(b) + ", but its " + std::to_string(a) +
                                                " cells use " + std::to_string(p) + " integers");
        cells_n_ = a;
    }
    have_cells_ = true;
    return success();
}

Result<void> LegacyParser::read_cell_types() {
    if (have_types_) return s_.error("a second CELL_TYPES section");
    types_mark_ = s_.mark();
    PTVK_TRY(std::uint64_t n, read_count("the CELL_TYPES count", std::numeric_limits<std::int64_t>::max()));
    PTVK_TRY(std::vector<std::int64_t> types, read_ints(n, LegacyType{ValueType::Int32}, "CELL_TYPES"));
    for (std::size_t c = 0; c < types.size(); ++c)
        if (auto r = vtk::check_cell_type(types[c], c); !r) return s_.error_at(types_mark_, r.error().message);
    cells_.types = std::move(types);
    have_types_ = true;
    return success();
}

void LegacyParser::add_field(std::string name, std::vector<double> values, std::size_t ncomp) {
    PendingField f;
    f.per_cell = section_ == Section::Cell;
    f.name = ncomp > 1 ? name + "_magnitude" : std::move(name);
    f.values = vtk::tuple_magnitudes(values, ncomp);
    fields_.push_back(std::move(f));
}

// FIELD name nArrays, then per array "name nComponents nTuples type" and
// its data. At dataset level (before POINT_DATA/CELL_DATA) the arrays are
// not per point and are skipped.
Result<void> LegacyParser::read_field(Section section) {
    (void)s_.token();  // field name
    PTVK_TRY(std::uint64_t narrays, read_count("the FIELD array count"));
    for (std::uint64_t a = 0; a < narrays; ++a) {
        auto aname = s_.token();
        if (aname.empty()) return s_.error("unexpected end of file, expected FIELD array " + std::to_string(a));
        if (iequals(aname, "NULL_ARRAY")) continue;  // vtkDataWriter's placeholder for a null array
        if (iequals(aname, "METADATA")) {
            skip_metadata();
            --a;
            continue;
        }
        std::string name = decode_array_name(aname);
        PTVK_TRY(std::uint64_t ncomp, read_count("the FIELD array component count", 1u << 20));
        if (ncomp == 0) return s_.error("FIELD array '" + name + "' has 0 components");
        PTVK_TRY(std::uint64_t ntuples, read_count("the FIELD array tuple count",
                                                   std::numeric_limits<std::int64_t>::max() / (1u << 20)));
        PTVK_TRY(LegacyType t, read_type());
        const std::string what = "FIELD array '" + name + "'";
        const bool keep = section != Section::None && ntuples == section_count() && !t.string;
        if (keep) {
            PTVK_TRY(std::vector<double> v, read_doubles(ntuples * ncomp, t, what));
            add_field(std::move(name), std::move(v), ncomp);
            grid_backed_ = true;
        } else {
            PTVK_CHECK_OK(skip_values(ntuples * ncomp, t, what));
        }
    }
    return success();
}

Result<void> LegacyParser::read_attribute(std::string_view kw) {
    if (section_ == Section::None)
        return s_.error(quote(kw) + " must follow POINT_DATA or CELL_DATA");
    const std::uint64_t n = section_count();
    auto name_tok = s_.token();
    if (name_tok.empty())
        return s_.error("unexpected end of file, expected the name of the " + std::string(kw) + " array");
    std::string name = decode_array_name(name_tok);
    const std::string what = std::string(kw) + " '" + name + "'";
    if (iequals(kw, "SCALARS")) {
        PTVK_TRY(LegacyType t, read_type());
        std::uint64_t ncomp = 1;
        if (s_.more_on_line()) {
            PTVK_TRY(std::uint64_t c, read_count("the SCALARS component count", 4));
            ncomp = c;
        }
        if (ncomp == 0) return s_.error(what + " has 0 components");
        auto lt = s_.token();
        if (!iequals(lt, "LOOKUP_TABLE"))
            return s_.error("expected 'LOOKUP_TABLE' after " + what + ", got " + quote(lt));
        if (s_.token().empty()) return s_.error("unexpected end of file, expected the lookup table name");
        if (t.string) return s_.error(what + " has a string type");
        PTVK_TRY(std::vector<double> v, read_doubles(n * ncomp, t, what));
        add_field(std::move(name), std::move(v), ncomp);
        grid_backed_ = true;
        return success();
    }
    if (iequals(kw, "VECTORS")) {
        PTVK_TRY(LegacyType t, read_type());
        PTVK_TRY(std::vector<double> v, read_doubles(n * 3, t, what));
        add_field(std::move(name), std::move(v), 3);
        grid_backed_ = true;
        return success();
    }
    // The rest is not a scalar: skip it, keeping the reader aligned.
    std::uint64_t per = 1;
    LegacyType t{ValueType::Float32};
    if (iequals(kw, "COLOR_SCALARS")) {
        PTVK_TRY(std::uint64_t c, read_count("the COLOR_SCALARS component count", 4));
        per = c;
        if (binary_) t = LegacyType{ValueType::UInt8};  // binary colours are unsigned char
    } else if (iequals(kw, "LOOKUP_TABLE")) {
        // A lookup table's own size, 4 RGBA values per entry.
        PTVK_TRY(std::uint64_t size, read_count("the LOOKUP_TABLE size"));
        if (binary_) t = LegacyType{ValueType::UInt8};
        PTVK_CHECK_OK(skip_values(size * 4, t, what));
        return success();
    } else if (iequals(kw, "NORMALS")) {
        per = 3;
        PTVK_TRY(LegacyType tt, read_type());
        t = tt;
    } else if (iequals(kw, "TEXTURE_COORDINATES")) {
        PTVK_TRY(std::uint64_t d, read_count("the TEXTURE_COORDINATES dimension", 3));
        per = d;
        PTVK_TRY(LegacyType tt, read_type());
        t = tt;
    } else if (iequals(kw, "TENSORS") || iequals(kw, "TENSORS6")) {
        per = iequals(kw, "TENSORS") ? 9 : 6;
        PTVK_TRY(LegacyType tt, read_type());
        t = tt;
    } else {  // GLOBAL_IDS, PEDIGREE_IDS, EDGE_FLAGS
        PTVK_TRY(LegacyType tt, read_type());
        t = tt;
    }
    PTVK_CHECK_OK(skip_values(n * per, t, what));
    grid_backed_ = true;
    return success();
}

Result<TetMesh> LegacyParser::parse() {
    PTVK_CHECK_OK(parse_header());
    for (;;) {
        auto kw = s_.token();
        if (kw.empty()) break;
        const Mark m = s_.mark();
        if (iequals(kw, "FIELD")) {
            PTVK_CHECK_OK(read_field(section_));
        } else if (iequals(kw, "METADATA")) {
            skip_metadata();
        } else if (iequals(kw, "POINT_DATA") || iequals(kw, "CELL_DATA")) {
            const bool point = iequals(kw, "POINT_DATA");
            if (point ? have_point_data_ : have_cell_data_) return s_.error("a second " + std::string(kw) + " section");
            PTVK_TRY(std::uint64_t n, read_count(point ? "the POINT_DATA count" : "the CELL_DATA count",
                                                 std::numeric_limits<std::int64_t>::max() / 16));
            if (point) {
                have_point_data_ = true;
                point_data_n_ = n;
                point_data_mark_ = m;
                section_ = Section::Point;
            } else {
                have_cell_data_ = true;
                cell_data_n_ = n;
                cell_data_mark_ = m;
                section_ = Section::Cell;
            }
        } else if (iequals(kw, "SCALARS") || iequals(kw, "VECTORS") || iequals(kw, "NORMALS") ||
                   iequals(kw, "TEXTURE_COORDINATES") || iequals(kw, "TENSORS") || iequals(kw, "TENSORS6") ||
                   iequals(kw, "COLOR_SCALARS") || iequals(kw, "LOOKUP_TABLE") || iequals(kw, "GLOBAL_IDS") ||
                   iequals(kw, "PEDIGREE_IDS") || iequals(kw, "EDGE_FLAGS")) {
            PTVK_CHECK_OK(read_attribute(kw));
        } else if ((dataset_ == Dataset::Unstructured || dataset_ == Dataset::StructuredGrid) &&
                   iequals(kw, "POINTS")) {
            PTVK_CHECK_OK(read_points());
        } else if (dataset_ == Dataset::Unstructured && iequals(kw, "CELLS")) {
            PTVK_CHECK_OK(read_cells());
        } else if (dataset_ == Dataset::Unstructured && iequals(kw, "CELL_TYPES")) {
            PTVK_CHECK_OK(read_cell_types());
        } else if (dataset_ != Dataset::Unstructured && iequals(kw, "DIMENSIONS")) {
            dims_mark_ = m;
            PTVK_CHECK_OK(read_dimensions());
        } else if (dataset_ == Dataset::Rectilinear &&
                   (iequals(kw, "X_COORDINATES") || iequals(kw, "Y_COORDINATES") || iequals(kw, "Z_COORDINATES"))) {
            PTVK_CHECK_OK(read_coordinates(std::toupper(static_cast<unsigned char>(kw[0])) - 'X'));
        } else if (dataset_ == Dataset::StructuredPoints && iequals(kw, "ORIGIN")) {
            PTVK_TRY(origin_, read_triple("an ORIGIN value"));
        } else if (dataset_ == Dataset::StructuredPoints && (iequals(kw, "SPACING") || iequals(kw, "ASPECT_RATIO"))) {
            PTVK_TRY(spacing_, read_triple("a SPACING value"));
        } else {
            return s_.error("unknown or misplaced keyword " + quote(kw));
        }
    }
    switch (dataset_) {
        case Dataset::Unstructured: return build_unstructured();
        case Dataset::StructuredPoints: return build_structured_points();
        case Dataset::StructuredGrid: return build_structured_grid();
        case Dataset::Rectilinear: return build_rectilinear_grid();
    }
    return Error::in_file(s_.name(), "unknown dataset");
}

Result<void> LegacyParser::attach_fields(TetMesh& mesh, const std::vector<std::uint64_t>& cell_first_tet,
                                         const DerivedPoints* derived) {
    vtk::ScalarNamer namer;
    for (auto& f : fields_) {
        if (f.per_cell) {
            auto per_tet = vtk::cell_values_to_tets(f.values, cell_first_tet, mesh.tets.size());
            std::vector<double> at_points = cell_to_point(mesh, per_tet);
            mesh.scalars.push_back({namer.unique(f.name), std::move(at_points)});
        } else {
            if (derived) derived->extend(f.values);
            mesh.scalars.push_back({namer.unique(f.name), std::move(f.values)});
        }
    }
    return finish_loaded_mesh(mesh, s_.name(), opts_);
}

Result<TetMesh> LegacyParser::build_unstructured() {
    if (!points_) return Error::in_file(s_.name(), "UNSTRUCTURED_GRID has no POINTS section");
    if (!have_cells_) return Error::in_file(s_.name(), "UNSTRUCTURED_GRID has no CELLS section");
    if (!have_types_) return Error::in_file(s_.name(), "UNSTRUCTURED_GRID has no CELL_TYPES section");
    if (cells_.types.size() != cells_n_)
        return s_.error_at(types_mark_, "CELL_TYPES declares " + std::to_string(cells_.types.size()) +
                                            " cells, but CELLS declares " + std::to_string(cells_n_));
    if (have_point_data_ && point_data_n_ != points_->size())
        return s_.error_at(point_data_mark_, "POINT_DATA declares " + std::to_string(point_data_n_) +
                                                 " values, but there are " + std::to_string(points_->size()) +
                                                 " points");
    if (have_cell_data_ && cell_data_n_ != cells_n_)
        return s_.error_at(cell_data_mark_, "CELL_DATA declares " + std::to_string(cell_data_n_) +
                                                " values, but there are " + std::to_string(cells_n_) + " cells");
    TetMesh mesh;
    vtk::TetConversion conv;
    if (auto r = vtk::cells_to_tets(cells_, *points_, points_->size(), 0, opts_.higher_order, mesh.tets, conv); !r)
        return s_.error_at(cells_mark_, r.error().message);
    if (mesh.tets.empty())
        return Error::in_file(s_.name(), "no 3D cells (" + std::to_string(conv.skipped_cells) +
                                             " cells of lower dimension were skipped), so there are zero tetrahedra");
    cells_ = {};
    mesh.positions = std::move(*points_);
    conv.derived.finish(mesh);  // face, body and centroid vertices the splits added
    PTVK_CHECK_OK(attach_fields(mesh, conv.cell_first_tet, &conv.derived));
    return mesh;
}

// POINT_DATA and CELL_DATA against a grid of npoints / ncells, and the grid
// having 3D cells at all.
Result<void> LegacyParser::check_grid_counts(std::uint64_t npoints, std::uint64_t ncells) {
    const auto d = *dims_;
    if (have_point_data_ && point_data_n_ != npoints)
        return s_.error_at(point_data_mark_, "POINT_DATA declares " + std::to_string(point_data_n_) +
                                                 " values, but DIMENSIONS give " + std::to_string(npoints) + " points");
    if (have_cell_data_ && cell_data_n_ != ncells)
        return s_.error_at(cell_data_mark_, "CELL_DATA declares " + std::to_string(cell_data_n_) +
                                                " values, but DIMENSIONS give " + std::to_string(ncells) + " cells");
    if (d[0] < 2 || d[1] < 2 || d[2] < 2)
        return s_.error_at(dims_mark_, "DIMENSIONS " + std::to_string(d[0]) + " " + std::to_string(d[1]) + " " +
                                           std::to_string(d[2]) + " have no 3D cells, so there are zero tetrahedra");
    return success();
}

// A grid's points (i fastest) split like every structured volume; split_structured
// emits the same number of tets for each cell, in VTK's cell order (x fastest).
Result<TetMesh> LegacyParser::grid_mesh(std::vector<glm::dvec3> positions) {
    const auto d = *dims_;
    std::uint64_t ncells = 1;
    for (auto v : d) ncells *= v > 1 ? v - 1 : 1;
    TetMesh mesh;
    mesh.positions = std::move(positions);
    split_structured(d, opts_.split, nullptr, mesh.tets);
    const std::uint64_t per = opts_.split == HexSplit::Five ? 5 : 6;
    std::vector<std::uint64_t> first(have_cell_data_ ? ncells : 0);
    for (std::size_t c = 0; c < first.size(); ++c) first[c] = c * per;
    PTVK_CHECK_OK(attach_fields(mesh, first));
    return mesh;
}

Result<TetMesh> LegacyParser::build_structured_grid() {
    if (!dims_) return Error::in_file(s_.name(), "STRUCTURED_GRID has no DIMENSIONS");
    if (!points_) return Error::in_file(s_.name(), "STRUCTURED_GRID has no POINTS section");
    const auto d = *dims_;
    std::uint64_t ncells = 1;
    for (auto v : d) ncells *= v > 1 ? v - 1 : 1;
    PTVK_CHECK_OK(check_grid_counts(points_->size(), ncells));
    return grid_mesh(std::move(*points_));
}

Result<TetMesh> LegacyParser::build_rectilinear_grid() {
    if (!dims_) return Error::in_file(s_.name(), "RECTILINEAR_GRID has no DIMENSIONS");
    for (int a = 0; a < 3; ++a)
        if (!coords_[static_cast<std::size_t>(a)])
            return Error::in_file(s_.name(), "RECTILINEAR_GRID has no " + std::string(1, static_cast<char>('X' + a)) +
                                                 "_COORDINATES");
    const auto d = *dims_;
    std::uint64_t ncells = 1;
    for (auto v : d) ncells *= v > 1 ? v - 1 : 1;
    PTVK_CHECK_OK(check_grid_counts(std::uint64_t(d[0]) * d[1] * d[2], ncells));
    // Each axis is backed by file bytes, but their product is not: without
    // an array of the grid's size in the file, the grid would be as large as
    // three short axes claim.
    if (!grid_backed_) return Error::in_file(s_.name(), "RECTILINEAR_GRID has no point or cell data to render");
    const auto &x = *coords_[0], &y = *coords_[1], &z = *coords_[2];
    std::vector<glm::dvec3> p;
    p.reserve(std::size_t(d[0]) * d[1] * d[2]);
    for (std::uint32_t k = 0; k < d[2]; ++k)
        for (std::uint32_t j = 0; j < d[1]; ++j)
            for (std::uint32_t i = 0; i < d[0]; ++i) p.emplace_back(x[i], y[j], z[k]);
    return grid_mesh(std::move(p));
}

Result<TetMesh> LegacyParser::build_structured_points() {
    if (!dims_) return Error::in_file(s_.name(), "STRUCTURED_POINTS has no DIMENSIONS");
    const auto d = *dims_;
    const std::uint64_t npoints = std::uint64_t(d[0]) * d[1] * d[2];
    std::uint64_t ncells = 1;
    for (auto v : d) ncells *= v > 1 ? v - 1 : 1;
    if (have_point_data_ && point_data_n_ != npoints)
        return s_.error_at(point_data_mark_, "POINT_DATA declares " + std::to_string(point_data_n_) +
                                                 " values, but DIMENSIONS give " + std::to_string(npoints) + " points");
    if (have_cell_data_ && cell_data_n_ != ncells)
        return s_.error_at(cell_data_mark_, "CELL_DATA declares " + std::to_string(cell_data_n_) +
                                                " values, but DIMENSIONS give " + std::to_string(ncells) + " cells");
    if (d[0] < 2 || d[1] < 2 || d[2] < 2)
        return s_.error_at(dims_mark_, "DIMENSIONS " + std::to_string(d[0]) + " " + std::to_string(d[1]) + " " +
                                           std::to_string(d[2]) + " have no 3D cells, so there are zero tetrahedra");
    // The grid itself is only a header; without an array of its size in the
    // file, its size would be whatever the header claims.
    if (!grid_backed_) return Error::in_file(s_.name(), "STRUCTURED_POINTS has no point or cell data to render");
    TetMesh mesh = volume_to_tets(d, spacing_, {}, opts_.split, "");
    mesh.scalars.clear();
    for (auto& p : mesh.positions) p += glm::dvec3(origin_[0], origin_[1], origin_[2]);
    // split_structured emits the same number of tets for each cell, in
    // VTK's cell order (x fastest).
    const std::uint64_t per = opts_.split == HexSplit::Five ? 5 : 6;
    std::vector<std::uint64_t> first(have_cell_data_ ? ncells : 0);
    for (std::size_t c = 0; c < first.size(); ++c) first[c] = c * per;
    PTVK_CHECK_OK(attach_fields(mesh, first));
    return mesh;
}

}  // namespace

Result<TetMesh> parse_vtk_legacy(const std::string& name, std::string_view data, const MeshLoadOptions& opts) {
    LegacyParser p(name, data, opts);
    return p.parse();
}

}  // namespace ptvk
