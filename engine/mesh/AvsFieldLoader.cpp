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
#include "core/BinaryReader.hpp"
#include "core/TextReader.hpp"
#include "mesh/MeshLoader.hpp"

#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>

namespace ptvk {
namespace {

enum class AvsType { Byte, Short, Integer, Float, Double };

struct AvsTypeInfo {
    const char* name;
    AvsType type;
    std::uint64_t size;
};

constexpr AvsTypeInfo kTypes[] = {{"byte", AvsType::Byte, 1},        {"short", AvsType::Short, 2},
                                  {"integer", AvsType::Integer, 4},  {"float", AvsType::Float, 4},
                                  {"double", AvsType::Double, 8},    {"xdr_short", AvsType::Short, 2},
                                  {"xdr_integer", AvsType::Integer, 4}, {"xdr_float", AvsType::Float, 4},
                                  {"xdr_double", AvsType::Double, 8}};

std::string_view trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return s;
}

std::vector<std::string_view> split_words(std::string_view s) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    auto sep = [](char c) { return c == ',' || std::isspace(static_cast<unsigned char>(c)); };
    while (i < s.size()) {
        while (i < s.size() && sep(s[i])) ++i;
        const std::size_t start = i;
        while (i < s.size() && !sep(s[i])) ++i;
        if (i > start) out.push_back(s.substr(start, i - start));
    }
    return out;
}

template <class T>
double load_be(const char* p) {
    T v;
    std::memcpy(&v, p, sizeof(T));
    if constexpr (std::endian::native != std::endian::big) v = BinaryReader::byteswap_value(v);
    return static_cast<double>(v);
}

double decode(AvsType t, const char* p) {
    switch (t) {
        case AvsType::Byte: return static_cast<double>(static_cast<unsigned char>(*p));
        case AvsType::Short: return load_be<std::int16_t>(p);
        case AvsType::Integer: return load_be<std::int32_t>(p);
        case AvsType::Float: return load_be<float>(p);
        case AvsType::Double: return load_be<double>(p);
    }
    return 0.0;
}

struct IntKey {
    std::optional<std::int64_t> value;
    std::size_t line = 0;
};

}  // namespace

Result<TetMesh> parse_avs_field(const std::string& name, std::string_view data, const MeshLoadOptions& opts) {
    if (data.substr(0, 5) != "# AVS")
        return Error::at_line(name, 1, "not an AVS field file: the first line must start with '# AVS'");
    const std::size_t sep = data.find("\f\f");
    const std::string_view header = sep == std::string_view::npos ? data : data.substr(0, sep);

    IntKey ndim, dims[3], nspace, veclen;
    const AvsTypeInfo* type = nullptr;
    std::size_t field_line = 0;
    std::optional<std::array<double, 3>> min_ext, max_ext;
    std::size_t ext_line = 0;
    std::string label = "value";

    TextReader tr(name, header);
    std::size_t last_line = 1;
    while (true) {
        const std::size_t line_no = tr.line();
        auto raw = tr.next_line();
        if (!raw) break;
        last_line = line_no;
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
        const std::string_view key = trim(line.substr(0, eq));
        const std::string_view value = trim(line.substr(eq + 1));
        auto int_key = [&](IntKey& k) -> Result<void> {
            auto v = parse_int(value);
            if (!v) return Error::at_line(name, line_no, "expected an integer for '" + std::string(key) + "', got '" +
                                                             std::string(value) + "'");
            k.value = *v;
            k.line = line_no;
            return success();
        };
        auto ext_key = [&](std::optional<std::array<double, 3>>& e) -> Result<void> {
            const auto parts = split_words(value);
            std::array<double, 3> v{};
            if (parts.size() != 3)
                return Error::at_line(name, line_no, "'" + std::string(key) + "' needs 3 numbers, got '" +
                                                         std::string(value) + "'");
            for (std::size_t i = 0; i < 3; ++i) {
                auto x = parse_double(parts[i]);
                if (!x || !std::isfinite(*x))
                    return Error::at_line(name, line_no, "expected a finite number in '" + std::string(key) +
                                                             "', got '" + std::string(parts[i]) + "'");
                v[i] = *x;
            }
            e = v;
            ext_line = line_no;
            return success();
        };
        if (iequals(key, "ndim")) {
            PTVK_CHECK_OK(int_key(ndim));
        } else if (iequals(key, "dim1")) {
            PTVK_CHECK_OK(int_key(dims[0]));
        } else if (iequals(key, "dim2")) {
            PTVK_CHECK_OK(int_key(dims[1]));
        } else if (iequals(key, "dim3")) {
            PTVK_CHECK_OK(int_key(dims[2]));
        } else if (iequals(key, "nspace")) {
            PTVK_CHECK_OK(int_key(nspace));
        } else if (iequals(key, "veclen")) {
            PTVK_CHECK_OK(int_key(veclen));
        } else if (iequals(key, "data")) {
            type = nullptr;
            std::string names;
            for (const auto& t : kTypes) {
                if (iequals(value, t.name)) type = &t;
                names += std::string(names.empty() ? "" : ", ") + t.name;
            }
            if (!type)
                return Error::at_line(name, line_no, "unknown data type '" + std::string(value) + "' (expected " +
                                                         names + ")");
        } else if (iequals(key, "field")) {
            if (!iequals(value, "uniform"))
                return Error::at_line(name, line_no, "field = " + std::string(value) +
                                                         " is not supported (only uniform fields)");
            field_line = line_no;
        } else if (iequals(key, "min_ext")) {
            PTVK_CHECK_OK(ext_key(min_ext));
        } else if (iequals(key, "max_ext")) {
            PTVK_CHECK_OK(ext_key(max_ext));
        } else if (iequals(key, "label")) {
            const auto parts = split_words(value);
            if (!parts.empty()) label = std::string(parts[0]);
        }
        // Other keys (unit, min_val, max_val, ...) do not affect the mesh.
    }

    auto missing = [&](const char* key) { return Error::at_line(name, last_line, std::string("missing '") + key + "' in the header"); };
    if (!ndim.value) return missing("ndim");
    if (*ndim.value != 3)
        return Error::at_line(name, ndim.line, "ndim = " + std::to_string(*ndim.value) + ": only 3D fields are supported");
    std::array<std::uint32_t, 3> d{};
    for (std::size_t c = 0; c < 3; ++c) {
        static constexpr const char* keys[3] = {"dim1", "dim2", "dim3"};
        if (!dims[c].value) return missing(keys[c]);
        const std::int64_t v = *dims[c].value;
        if (v < 1 || v > std::numeric_limits<std::int32_t>::max())
            return Error::at_line(name, dims[c].line, std::string(keys[c]) + " = " + std::to_string(v) +
                                                          " must be a positive 32-bit integer");
        d[c] = static_cast<std::uint32_t>(v);
    }
    const std::int64_t nsp = nspace.value.value_or(3);
    if (nsp != 3)
        return Error::at_line(name, nspace.line, "nspace = " + std::to_string(nsp) + ": only 3D coordinates are supported");
    if (veclen.value && *veclen.value != 1)
        return Error::at_line(name, veclen.line, "veclen = " + std::to_string(*veclen.value) +
                                                     ": only scalar fields (veclen = 1) are supported");
    if (!type) return missing("data");
    if (field_line == 0) return missing("field");
    if (sep == std::string_view::npos)
        return Error::at_line(name, last_line, "no embedded data: the header must end with two form-feed bytes (0x0C 0x0C)");

    // Geometry: extents if given, else the caller's spacing from the origin.
    std::array<double, 3> spacing = opts.spacing, origin{0.0, 0.0, 0.0};
    if (min_ext.has_value() != max_ext.has_value())
        return Error::at_line(name, ext_line, "min_ext and max_ext must be given together");
    if (min_ext) {
        for (std::size_t c = 0; c < 3; ++c) {
            origin[c] = (*min_ext)[c];
            spacing[c] = d[c] > 1 ? ((*max_ext)[c] - (*min_ext)[c]) / (d[c] - 1) : 1.0;
        }
    }
    for (std::size_t c = 0; c < 3; ++c)
        if (!std::isfinite(spacing[c]) || spacing[c] <= 0.0)
            return Error::at_line(name, ext_line ? ext_line : last_line,
                                  "spacing along axis " + std::to_string(c) + " is " + std::to_string(spacing[c]) +
                                      " (max_ext must exceed min_ext)");

    const std::uint64_t count_xy = std::uint64_t(d[0]) * d[1];
    if (d[2] > std::numeric_limits<std::uint32_t>::max() / count_xy)
        return Error::at_line(name, dims[2].line, "the field has more points than 32-bit tet indices can address");
    const std::uint64_t count = count_xy * d[2];
    const std::uint64_t offset = sep + 2;
    const std::uint64_t need = count * type->size;
    const std::uint64_t have = data.size() - offset;
    if (need > have)
        return Error::at_byte(name, data.size(), "truncated data: " + std::to_string(d[0]) + "x" + std::to_string(d[1]) +
                                                     "x" + std::to_string(d[2]) + " " + type->name + " values need " +
                                                     std::to_string(need) + " bytes after the header at byte " +
                                                     std::to_string(offset) + ", only " + std::to_string(have) +
                                                     " are present");
    const std::uint64_t extra = have - need;
    if (extra != 0 && extra != 2 * 3 * sizeof(float))
        return Error::at_byte(name, offset + need, std::to_string(extra) + " unexpected bytes after the data");

    std::vector<double> values(static_cast<std::size_t>(count));
    const char* p = data.data() + offset;
    for (std::uint64_t i = 0; i < count; ++i) {
        const double v = decode(type->type, p + i * type->size);
        if (!std::isfinite(v))
            return Error::at_byte(name, offset + i * type->size,
                                  "value " + std::to_string(i) + " is " + (std::isnan(v) ? "NaN" : "infinite"));
        values[static_cast<std::size_t>(i)] = v;
    }
    TetMesh mesh = volume_to_tets(d, spacing, std::move(values), opts.split, label);
    if (min_ext)
        for (auto& pos : mesh.positions) pos += glm::dvec3(origin[0], origin[1], origin[2]);
    if (!opts.scalar.empty())
        if (auto r = mesh.select_scalar(opts.scalar); !r) return Error(r.error()).prepend(name);
    PTVK_CHECK_OK(mesh.validate(name));
    return mesh;
}

}  // namespace ptvk
