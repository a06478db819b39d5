// AVS field files (.fld), uniform 3D scalar fields with the data embedded.
//
// Format (AVS 5 Developer's Guide, "AVS field file format"): the first line
// starts with "# AVS"; then ASCII lines `key = value` ('#' starts a comment):
//   ndim = 3, dim1/dim2/dim3 (x fastest), nspace = 3, veclen = 1,
//   data = byte | short | integer | float | double (also xdr_short, ...),
//   field = uniform, optional min_ext / max_ext (3 numbers each), label.
// The header ends with two form feeds (0x0C 0x0C) and the binary data follows.
// Multi-byte values are read BIG-endian: AVS ran on big-endian workstations
// and its portable xdr_* types are XDR, i.e. big-endian by definition.
// After the data the file may carry nothing, or exactly 2*nspace float32
// extents (appended by some AVS writers); those are ignored: min_ext/max_ext
// in the header set the geometry, else the spacing is opts.spacing (1 1 1).
//
// Not supported, with a clear error: field = rectilinear / irregular,
// veclen > 1, ndim != 3, and `variable`/`coord` lines that point at external
// data files (a loader fed from memory has no folder to resolve them in).
#include "core/TextReader.hpp"
#include "mesh/LoaderSupport.hpp"
#include "mesh/MeshLoader.hpp"
#include "mesh/ValueType.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <optional>

namespace ptvk {
namespace {

// byte is unsigned; short, integer, float and double are 2, 4, 4 and 8
// bytes (AVS 5, "data" key).
constexpr ValueTypeName kTypes[] = {{"byte", ValueType::UInt8},       {"short", ValueType::Int16},
                                  {"integer", ValueType::Int32},    {"float", ValueType::Float32},
                                  {"double", ValueType::Float64},   {"xdr_short", ValueType::Int16},
                                  {"xdr_integer", ValueType::Int32}, {"xdr_float", ValueType::Float32},
                                  {"xdr_double", ValueType::Float64}};

std::vector<std::string_view> split_words(std::string_view s) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    auto sep = [](char c) { return c == ',' || is_space(c); };
    while (i < s.size()) {
        while (i < s.size() && sep(s[i])) ++i;
        const std::size_t start = i;
        while (i < s.size() && !sep(s[i])) ++i;
        if (i > start) out.push_back(s.substr(start, i - start));
    }
    return out;
}

struct IntKey {
    std::optional<std::int64_t> value;
    std::size_t line = 0;
};

// What the header says, each key with the line that set it.
struct AvsHeader {
    IntKey ndim, dims[3], nspace, veclen;
    const ValueTypeName* type = nullptr;
    std::size_t field_line = 0;
    std::optional<std::array<double, 3>> min_ext, max_ext;
    std::size_t ext_line = 0;
    std::string label = "value";
    std::size_t last_line = 1;  // the last line of the header
};

// One "key = value" line of the header (AVS 5 field file keys).
class HeaderLine {
public:
    HeaderLine(const std::string& name, std::size_t line_no, std::string_view key, std::string_view value)
        : name_(name), line_no_(line_no), key_(key), value_(value) {}

    Result<void> apply(AvsHeader& h) const {
        if (iequals(key_, "ndim")) return int_key(h.ndim);
        if (iequals(key_, "dim1")) return int_key(h.dims[0]);
        if (iequals(key_, "dim2")) return int_key(h.dims[1]);
        if (iequals(key_, "dim3")) return int_key(h.dims[2]);
        if (iequals(key_, "nspace")) return int_key(h.nspace);
        if (iequals(key_, "veclen")) return int_key(h.veclen);
        if (iequals(key_, "data")) return data_type(h.type);
        if (iequals(key_, "field")) {
            if (!iequals(value_, "uniform"))
                return error("field = " + std::string(value_) + " is not supported (only uniform fields)");
            h.field_line = line_no_;
        } else if (iequals(key_, "min_ext")) {
            PTVK_CHECK_OK(ext_key(h.min_ext));
            h.ext_line = line_no_;
        } else if (iequals(key_, "max_ext")) {
            PTVK_CHECK_OK(ext_key(h.max_ext));
            h.ext_line = line_no_;
        } else if (iequals(key_, "label")) {
            const auto parts = split_words(value_);
            if (!parts.empty()) h.label = std::string(parts[0]);
        }
        // Other keys (unit, min_val, max_val, ...) do not affect the mesh.
        return success();
    }

private:
    Error error(std::string_view msg) const { return Error::at_line(name_, line_no_, msg); }

    Result<void> int_key(IntKey& k) const {
        auto v = parse_int(value_);
        if (!v) return error("expected an integer for '" + std::string(key_) + "', got '" + std::string(value_) + "'");
        k.value = *v;
        k.line = line_no_;
        return success();
    }
    Result<void> ext_key(std::optional<std::array<double, 3>>& e) const {
        const auto parts = split_words(value_);
        std::array<double, 3> v{};
        if (parts.size() != 3)
            return error("'" + std::string(key_) + "' needs 3 numbers, got '" + std::string(value_) + "'");
        for (std::size_t i = 0; i < 3; ++i) {
            auto x = parse_double(parts[i]);
            if (!x || !std::isfinite(*x))
                return error("expected a finite number in '" + std::string(key_) + "', got '" +
                             std::string(parts[i]) + "'");
            v[i] = *x;
        }
        e = v;
        return success();
    }
    Result<void> data_type(const ValueTypeName*& type) const {
        type = find_value_type(kTypes, value_, true);
        if (!type)
            return error("unknown data type '" + std::string(value_) + "' (expected " + value_type_names(kTypes) + ")");
        return success();
    }

    const std::string& name_;
    std::size_t line_no_;
    std::string_view key_, value_;
};

// The header lines up to the two form feeds ('#' starts a comment).
Result<AvsHeader> read_header(const std::string& name, std::string_view header) {
    AvsHeader h;
    TextReader tr(name, header);
    while (true) {
        const std::size_t line_no = tr.line();
        auto raw = tr.next_line();
        if (!raw) break;
        h.last_line = line_no;
        std::string_view line = *raw;
        if (auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
        line = trim(line);
        if (line.empty()) continue;
        // Control bytes mean binary data: the separator is missing (or the
        // file is not a field file); never echo such bytes in the message.
        for (char ch : line)
            if (static_cast<unsigned char>(ch) < 0x20 && ch != '\t')
                return Error::at_line(name, line_no,
                                      "binary bytes in the header (the two form feeds 0x0C 0x0C that end it are missing?)");
        const auto words = split_words(line);
        if (!words.empty() && (iequals(words[0], "variable") || iequals(words[0], "coord")))
            return Error::at_line(name, line_no,
                                  "external data files are not supported ('" + std::string(words[0]) +
                                      "' line); embed the data after the header's two form feeds");
        const std::size_t eq = line.find('=');
        if (eq == std::string_view::npos)
            return Error::at_line(name, line_no, "expected 'key = value', got '" + std::string(line) + "'");
        PTVK_CHECK_OK(HeaderLine(name, line_no, trim(line.substr(0, eq)), trim(line.substr(eq + 1))).apply(h));
    }
    return h;
}

// The grid size, once the header is known to describe a supported field.
Result<std::array<std::uint32_t, 3>> check_header(const std::string& name, const AvsHeader& h, bool has_data) {
    auto missing = [&](const char* key) {
        return Error::at_line(name, h.last_line, std::string("missing '") + key + "' in the header");
    };
    if (!h.ndim.value) return missing("ndim");
    if (*h.ndim.value != 3)
        return Error::at_line(name, h.ndim.line,
                              "ndim = " + std::to_string(*h.ndim.value) + ": only 3D fields are supported");
    std::array<std::uint32_t, 3> d{};
    for (std::size_t c = 0; c < 3; ++c) {
        static constexpr const char* keys[3] = {"dim1", "dim2", "dim3"};
        if (!h.dims[c].value) return missing(keys[c]);
        const std::int64_t v = *h.dims[c].value;
        if (v < 1 || v > std::numeric_limits<std::int32_t>::max())
            return Error::at_line(name, h.dims[c].line, std::string(keys[c]) + " = " + std::to_string(v) +
                                                            " must be a positive 32-bit integer");
        d[c] = static_cast<std::uint32_t>(v);
    }
    const std::int64_t nsp = h.nspace.value.value_or(3);
    if (nsp != 3)
        return Error::at_line(name, h.nspace.line,
                              "nspace = " + std::to_string(nsp) + ": only 3D coordinates are supported");
    if (h.veclen.value && *h.veclen.value != 1)
        return Error::at_line(name, h.veclen.line, "veclen = " + std::to_string(*h.veclen.value) +
                                                       ": only scalar fields (veclen = 1) are supported");
    if (!h.type) return missing("data");
    if (h.field_line == 0) return missing("field");
    if (!has_data)
        return Error::at_line(name, h.last_line,
                              "no embedded data: the header must end with two form-feed bytes (0x0C 0x0C)");
    return d;
}

struct Geometry {
    std::array<double, 3> origin{0.0, 0.0, 0.0};
    std::array<double, 3> spacing;
};

// Extents if given (min_ext at the first point, max_ext at the last), else
// the caller's spacing from the origin.
Result<Geometry> geometry(const std::string& name, const AvsHeader& h, const std::array<std::uint32_t, 3>& d,
                          const MeshLoadOptions& opts) {
    Geometry g{{0.0, 0.0, 0.0}, opts.spacing};
    if (h.min_ext.has_value() != h.max_ext.has_value())
        return Error::at_line(name, h.ext_line, "min_ext and max_ext must be given together");
    if (h.min_ext) {
        for (std::size_t c = 0; c < 3; ++c) {
            g.origin[c] = (*h.min_ext)[c];
            g.spacing[c] = d[c] > 1 ? ((*h.max_ext)[c] - (*h.min_ext)[c]) / (d[c] - 1) : 1.0;
        }
    }
    for (std::size_t c = 0; c < 3; ++c)
        if (!std::isfinite(g.spacing[c]) || g.spacing[c] <= 0.0)
            return Error::at_line(name, h.ext_line ? h.ext_line : h.last_line,
                                  "spacing along axis " + std::to_string(c) + " is " + std::to_string(g.spacing[c]) +
                                      " (max_ext must exceed min_ext)");
    return g;
}

// The d[0]*d[1]*d[2] big-endian values that start at byte `offset`.
Result<std::vector<double>> read_data(const std::string& name, std::string_view data, std::uint64_t offset,
                                      const AvsHeader& h, const std::array<std::uint32_t, 3>& d) {
    const std::uint64_t count_xy = std::uint64_t(d[0]) * d[1];
    if (d[2] > std::numeric_limits<std::uint32_t>::max() / count_xy)
        return Error::at_line(name, h.dims[2].line, "the field has more points than 32-bit tet indices can address");
    const std::uint64_t count = count_xy * d[2];
    const std::uint64_t size = value_size(h.type->type);
    const std::uint64_t need = count * size;
    const std::uint64_t have = data.size() - offset;
    if (need > have)
        return Error::at_byte(name, data.size(), "truncated data: " + std::to_string(d[0]) + "x" + std::to_string(d[1]) +
                                                     "x" + std::to_string(d[2]) + " " + h.type->name + " values need " +
                                                     std::to_string(need) + " bytes after the header at byte " +
                                                     std::to_string(offset) + ", only " + std::to_string(have) +
                                                     " are present");
    const std::uint64_t extra = have - need;
    if (extra != 0 && extra != 2 * 3 * sizeof(float))
        return Error::at_byte(name, offset + need, std::to_string(extra) + " unexpected bytes after the data");
    std::vector<double> values(static_cast<std::size_t>(count));
    decode_doubles(data.data() + offset, values.size(), h.type->type, std::endian::big, values.data());
    for (std::size_t i = 0; i < values.size(); ++i)
        if (!std::isfinite(values[i]))
            return Error::at_byte(name, offset + i * size,
                                  "value " + std::to_string(i) + " is " + (std::isnan(values[i]) ? "NaN" : "infinite"));
    return values;
}

}  // namespace

Result<TetMesh> parse_avs_field(const std::string& name, std::string_view data, const MeshLoadOptions& opts) {
    if (data.substr(0, 5) != "# AVS")
        return Error::at_line(name, 1, "not an AVS field file: the first line must start with '# AVS'");
    const std::size_t sep = data.find("\f\f");
    PTVK_TRY(const AvsHeader h, read_header(name, sep == std::string_view::npos ? data : data.substr(0, sep)));
    PTVK_TRY(const auto d, check_header(name, h, sep != std::string_view::npos));
    PTVK_TRY(const Geometry g, geometry(name, h, d, opts));
    PTVK_TRY(std::vector<double> values, read_data(name, data, sep + 2, h, d));
    TetMesh mesh = volume_to_tets(d, g.spacing, std::move(values), opts.split, h.label);
    if (h.min_ext)
        for (auto& pos : mesh.positions) pos += glm::dvec3(g.origin[0], g.origin[1], g.origin[2]);
    if (!opts.scalar.empty())
        if (auto r = mesh.select_scalar(opts.scalar); !r) return Error(r.error()).prepend(name);
    PTVK_CHECK_OK(mesh.validate(name));
    return mesh;
}

}  // namespace ptvk
