// Strict scene-file reader. Every object is read through ObjectReader, which
// remembers the keys it consumed; any key left over is an error that names
// its JSON path ("$.camera.fovy"), so a typo never silently falls back to a
// default.
#include "core/FileBytes.hpp"
#include "mesh/TetMesh.hpp"
#include "pt/Sorter.hpp"
#include "scene/Scene.hpp"
#include "scene/SceneNames.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cstdlib>
#include <set>

namespace ptvk {

using nlohmann::json;

namespace {

class ObjectReader {
public:
    ObjectReader(const json& j, std::string path, const std::string& file) : j_(j), path_(std::move(path)), file_(file) {}

    Result<void> check_object() const {
        if (!j_.is_object()) return err(path_, "must be an object");
        return success();
    }
    bool has(const std::string& key) const { return j_.contains(key); }
    std::string child(const std::string& key) const { return path_ + "." + key; }
    const json& at(const std::string& key) {
        used_.insert(key);
        return j_.at(key);
    }

    Result<void> number(const std::string& key, double& out, double lo = -INFINITY, double hi = INFINITY) {
        if (!has(key)) return success();
        const json& v = at(key);
        if (!v.is_number()) return err(child(key), "must be a number");
        const double d = v.get<double>();
        if (!std::isfinite(d) || d < lo || d > hi)
            return err(child(key), "must be a finite number in [" + fmt(lo) + ", " + fmt(hi) + "], got " + v.dump());
        out = d;
        return success();
    }
    Result<void> uint(const std::string& key, std::uint32_t& out, std::uint32_t lo = 0, std::uint32_t hi = 1u << 30) {
        if (!has(key)) return success();
        const json& v = at(key);
        if (!v.is_number_integer() || v.get<std::int64_t>() < lo || v.get<std::int64_t>() > hi)
            return err(child(key), "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                       "], got " + v.dump());
        out = static_cast<std::uint32_t>(v.get<std::int64_t>());
        return success();
    }
    Result<void> boolean(const std::string& key, bool& out) {
        if (!has(key)) return success();
        const json& v = at(key);
        if (!v.is_boolean()) return err(child(key), "must be true or false");
        out = v.get<bool>();
        return success();
    }
    Result<void> string(const std::string& key, std::string& out) {
        if (!has(key)) return success();
        const json& v = at(key);
        if (!v.is_string()) return err(child(key), "must be a string");
        out = v.get<std::string>();
        return success();
    }
    Result<void> choice(const std::string& key, std::string& out, std::initializer_list<const char*> allowed) {
        PTVK_CHECK_OK(string(key, out));
        if (!has(key)) return success();
        std::string list;
        for (const char* a : allowed) {
            if (out == a) return success();
            list += std::string(list.empty() ? "" : ", ") + a;
        }
        return err(child(key), "must be one of " + list + ", got '" + out + "'");
    }
    // A key spelled as in E's name table (SceneNames.hpp); `out` keeps its
    // value when the key is absent.
    template <class E>
    Result<void> named(const std::string& key, E& out) {
        std::string name;
        PTVK_CHECK_OK(string(key, name));
        if (!has(key)) return success();
        if (const std::optional<E> v = from_name<E>(name)) {
            out = *v;
            return success();
        }
        return err(child(key), "must be one of " + name_list<E>() + ", got '" + name + "'");
    }
    Result<void> vec3(const std::string& key, glm::dvec3& out) {
        if (!has(key)) return success();
        const json& v = at(key);
        if (!v.is_array() || v.size() != 3 || !std::all_of(v.begin(), v.end(), [](const json& x) { return x.is_number(); }))
            return err(child(key), "must be an array of 3 numbers");
        for (int i = 0; i < 3; ++i) {
            out[i] = v[static_cast<std::size_t>(i)].get<double>();
            if (!std::isfinite(out[i])) return err(child(key), "must be finite");
        }
        return success();
    }
    Result<void> opt_vec3(const std::string& key, std::optional<glm::dvec3>& out) {
        if (!has(key)) return success();
        glm::dvec3 v(0.0);
        PTVK_CHECK_OK(vec3(key, v));
        out = v;
        return success();
    }
    Result<void> uvec3(const std::string& key, std::array<std::uint32_t, 3>& out, std::uint32_t lo, std::uint32_t hi) {
        if (!has(key)) return success();
        const json& v = at(key);
        if (!v.is_array() || v.size() != 3) return err(child(key), "must be an array of 3 integers");
        for (std::size_t i = 0; i < 3; ++i) {
            if (!v[i].is_number_integer() || v[i].get<std::int64_t>() < lo || v[i].get<std::int64_t>() > hi)
                return err(child(key), "entries must be integers in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
            out[i] = static_cast<std::uint32_t>(v[i].get<std::int64_t>());
        }
        return success();
    }
    // Any key not consumed is an error.
    Result<void> finish() const {
        for (auto it = j_.begin(); it != j_.end(); ++it)
            if (!used_.count(it.key())) return err(child(it.key()), "unknown key");
        return success();
    }
    Error err(const std::string& path, const std::string& msg) const { return Error{file_ + ": " + path + ": " + msg}; }

private:
    static std::string fmt(double d) {
        if (std::isinf(d)) return d < 0 ? "-inf" : "inf";
        json j = d;
        return j.dump();
    }
    const json& j_;
    std::string path_;
    const std::string& file_;
    std::set<std::string> used_;
};

struct Ctx {
    std::string file;
    std::filesystem::path base_dir;
    std::vector<std::filesystem::path> roots;

    Result<std::filesystem::path> resolve(const std::string& p, const std::string& json_path) const {
        std::filesystem::path path(p);
        if (path.is_absolute()) {
            if (std::filesystem::exists(path)) return path;
            return Error{file + ": " + json_path + ": file '" + p + "' does not exist"};
        }
        std::string tried;
        std::vector<std::filesystem::path> candidates{base_dir / path};
        for (const auto& r : roots) candidates.push_back(r / path);
        for (const auto& c : candidates) {
            if (std::filesystem::exists(c)) return std::filesystem::weakly_canonical(c);
            tried += "\n  " + c.string();
        }
        return Error{file + ": " + json_path + ": cannot find '" + p + "'; tried:" + tried +
                     (roots.empty() ? "\n  (set PTVK_DATA or pass --data DIR to add a data root)" : "")};
    }
};

// mesh.blocks (.vtm: names and indices) and mesh.time_step / mesh.time
// (.pvd), each valid only for its format.
Result<void> read_collection_keys(ObjectReader& r, MeshSource& m) {
    const std::string ext = lower_extension(m.file);
    if (r.has("blocks")) {
        const json& b = r.at("blocks");
        if (ext != ".vtm") return r.err("$.mesh.blocks", "applies only to multiblock .vtm files, not '" + ext + "'");
        if (!b.is_array() || b.empty() || b.size() > 4096)
            return r.err("$.mesh.blocks", "must be a non-empty array of block names and indices");
        for (std::size_t i = 0; i < b.size(); ++i) {
            const std::string path = "$.mesh.blocks[" + std::to_string(i) + "]";
            MeshLoadOptions::BlockSelector sel;
            if (b[i].is_string() && !b[i].get<std::string>().empty()) {
                sel.name = b[i].get<std::string>();
            } else if (b[i].is_number_integer() && b[i].get<std::int64_t>() >= 0 && b[i].get<std::int64_t>() < (1 << 30)) {
                sel.index = b[i].get<std::int64_t>();
            } else {
                return r.err(path, "must be a block name (a non-empty string) or an index (an integer >= 0), got " +
                                       b[i].dump());
            }
            m.options.blocks.push_back(sel);
        }
    }
    // Exodus II files have time steps too (by index only).
    const bool exodus = ext == ".exo" || ext == ".e" || ext == ".ex2";
    if (r.has("time_step") && ext != ".pvd" && !exodus)
        return r.err("$.mesh.time_step", "applies only to .pvd time series and Exodus files, not '" + ext + "'");
    if (r.has("time") && ext != ".pvd")
        return r.err("$.mesh.time", "applies only to .pvd time series, not '" + ext + "'");
    if (r.has("time_step") && r.has("time")) return r.err("$.mesh", "give 'time_step' or 'time', not both");
    if (r.has("time_step")) {
        std::uint32_t step = 0;
        PTVK_CHECK_OK(r.uint("time_step", step, 0, 1u << 30));
        m.options.time_step = step;
    }
    if (r.has("time")) {
        double t = 0;
        PTVK_CHECK_OK(r.number("time", t));
        m.options.time = t;
    }
    return success();
}

Result<void> read_mesh(const json& j, const Ctx& ctx, MeshSource& m) {
    ObjectReader r(j, "$.mesh", ctx.file);
    PTVK_CHECK_OK(r.check_object());
    if (r.has("file") == r.has("generator")) return r.err("$.mesh", "needs exactly one of 'file' or 'generator'");
    if (r.has("generator")) {
        ObjectReader g(r.at("generator"), "$.mesh.generator", ctx.file);
        PTVK_CHECK_OK(g.check_object());
        GridGenerator gen;
        std::string type = "grid";
        PTVK_CHECK_OK(g.choice("type", type, {"grid"}));
        PTVK_CHECK_OK(g.uvec3("cells", gen.cells, 1, 1024));
        PTVK_CHECK_OK(g.vec3("min", gen.min));
        PTVK_CHECK_OK(g.vec3("max", gen.max));
        PTVK_CHECK_OK(g.named("field", gen.field));
        PTVK_CHECK_OK(g.number("constant", gen.constant));
        PTVK_CHECK_OK(g.named("split", gen.split));
        PTVK_CHECK_OK(g.finish());
        for (int i = 0; i < 3; ++i)
            if (!(gen.max[i] > gen.min[i])) return g.err("$.mesh.generator", "max must exceed min on every axis");
        const std::uint64_t cells = std::uint64_t(gen.cells[0]) * gen.cells[1] * gen.cells[2];
        if (cells > 40'000'000ull) return g.err("$.mesh.generator.cells", "more than 4e7 cells");
        m.generator = gen;
    } else {
        std::string file;
        PTVK_CHECK_OK(r.string("file", file));
        PTVK_TRY(m.file, ctx.resolve(file, "$.mesh.file"));
        PTVK_CHECK_OK(r.named("split", m.options.split));
        PTVK_CHECK_OK(read_collection_keys(r, m));
    }
    PTVK_CHECK_OK(r.string("scalar", m.options.scalar));
    if (r.has("q_file")) {
        std::string q;
        PTVK_CHECK_OK(r.string("q_file", q));
        PTVK_TRY(m.options.q_file, ctx.resolve(q, "$.mesh.q_file"));
    }
    PTVK_CHECK_OK(r.string("q_variable", m.options.q_variable));
    PTVK_CHECK_OK(r.choice("endian", m.options.endian, {"auto", "little", "big"}));
    if (r.has("subdivide_quadratic"))
        return r.err("$.mesh.subdivide_quadratic",
                     "was replaced by \"higher_order\": \"corners\" | \"subdivide\" (true is \"subdivide\"), which "
                     "now covers every quadratic cell type");
    PTVK_CHECK_OK(r.named("higher_order", m.options.higher_order));
    PTVK_CHECK_OK(r.named("non_finite", m.options.non_finite));
    if (r.has("raw")) {
        ObjectReader raw(r.at("raw"), "$.mesh.raw", ctx.file);
        PTVK_CHECK_OK(raw.check_object());
        PTVK_CHECK_OK(raw.uvec3("dims", m.options.raw_dims, 2, 1u << 16));
        PTVK_CHECK_OK(raw.choice("type", m.options.raw_type,
                                 {"uint8", "int8", "uint16", "int16", "uint32", "int32", "float32", "float64"}));
        glm::dvec3 sp(1.0);
        PTVK_CHECK_OK(raw.vec3("spacing", sp));
        m.options.spacing = {sp.x, sp.y, sp.z};
        double header = 0;
        PTVK_CHECK_OK(raw.number("header_bytes", header, 0, 1e12));
        m.options.raw_header_bytes = static_cast<std::uint64_t>(header);
        PTVK_CHECK_OK(raw.finish());
    }
    return r.finish();
}

Result<void> read_tf(const json& j, const Ctx& ctx, TransferFunction& tf) {
    ObjectReader r(j, "$.transfer_function", ctx.file);
    PTVK_CHECK_OK(r.check_object());
    std::string domain = "normalized";
    PTVK_CHECK_OK(r.choice("domain", domain, {"normalized", "data"}));
    tf.normalized = domain == "normalized";
    PTVK_CHECK_OK(r.number("opacity_scale", tf.opacity_scale, 0.0, 1e12));
    PTVK_CHECK_OK(r.uint("resolution", tf.resolution, 2, 65536));
    if (!r.has("points")) return r.err("$.transfer_function", "needs 'points'");
    const json& pts = r.at("points");
    if (!pts.is_array() || pts.empty()) return r.err("$.transfer_function.points", "must be a non-empty array");
    tf.points.clear();
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const std::string path = "$.transfer_function.points[" + std::to_string(i) + "]";
        ObjectReader p(pts[i], path, ctx.file);
        PTVK_CHECK_OK(p.check_object());
        TfPoint tp;
        if (!p.has("s")) return p.err(path, "needs 's'");
        PTVK_CHECK_OK(p.number("s", tp.s));
        PTVK_CHECK_OK(p.vec3("color", tp.color));
        PTVK_CHECK_OK(p.number("tau", tp.tau, 0.0, 1e30));
        PTVK_CHECK_OK(p.finish());
        for (int c = 0; c < 3; ++c)
            if (tp.color[c] < 0) return p.err(path + ".color", "must not be negative");
        if (!tf.points.empty() && tp.s < tf.points.back().s)
            return p.err(path + ".s", "control points must be sorted by s");
        tf.points.push_back(tp);
    }
    return r.finish();
}

Result<void> read_camera(const json& j, const Ctx& ctx, CameraDesc& c) {
    ObjectReader r(j, "$.camera", ctx.file);
    PTVK_CHECK_OK(r.check_object());
    PTVK_CHECK_OK(r.named("projection", c.projection));
    PTVK_CHECK_OK(r.opt_vec3("eye", c.eye));
    PTVK_CHECK_OK(r.opt_vec3("target", c.target));
    PTVK_CHECK_OK(r.vec3("direction", c.direction));
    PTVK_CHECK_OK(r.number("distance", c.distance, 1e-9, 1e9));
    PTVK_CHECK_OK(r.vec3("up", c.up));
    PTVK_CHECK_OK(r.number("fov_y_deg", c.fov_y_deg, 0.01, 179.0));
    PTVK_CHECK_OK(r.number("ortho_height", c.ortho_height, 0.0, 1e30));
    PTVK_CHECK_OK(r.number("near", c.near_plane, 0.0, 1e30));
    PTVK_CHECK_OK(r.number("far", c.far_plane, 0.0, 1e30));
    if (r.has("orbit")) {
        ObjectReader o(r.at("orbit"), "$.camera.orbit", ctx.file);
        PTVK_CHECK_OK(o.check_object());
        PTVK_CHECK_OK(o.uint("frames", c.orbit.frames, 0, 100000));
        PTVK_CHECK_OK(o.vec3("axis", c.orbit.axis));
        PTVK_CHECK_OK(o.number("degrees", c.orbit.degrees));
        PTVK_CHECK_OK(o.finish());
    }
    if (c.far_plane > 0 && c.near_plane > 0 && c.far_plane <= c.near_plane)
        return r.err("$.camera.far", "must exceed near");
    return r.finish();
}

Result<void> read_render(const json& j, const Ctx& ctx, RenderOptions& o) {
    ObjectReader r(j, "$.render", ctx.file);
    PTVK_CHECK_OK(r.check_object());
    PTVK_CHECK_OK(r.named("colouring", o.colouring));
    PTVK_CHECK_OK(r.uint("psi_size", o.psi_size, 2, 4096));
    PTVK_CHECK_OK(r.string("sort", o.sort));
    if (auto ok = check_sorter_spec(o.sort); !ok) return r.err("$.render.sort", ok.error().message);
    PTVK_CHECK_OK(r.named("framebuffer", o.framebuffer));
    PTVK_CHECK_OK(r.number("zero_tolerance", o.zero_tolerance, 0.0, 0.1));
    PTVK_CHECK_OK(r.boolean("raster_baseline", o.raster_baseline));
    PTVK_CHECK_OK(r.named("draw", o.draw));
    PTVK_CHECK_OK(r.boolean("cull_transparent", o.cull_transparent));
    PTVK_CHECK_OK(r.boolean("screen_regions", o.screen_regions));
    PTVK_CHECK_OK(r.boolean("mapped_readback", o.mapped_readback));
    return r.finish();
}

// Whether `s` is a name in E's table.
template <class E>
bool is_name_of(const std::string& s) {
    return from_name<E>(s).has_value();
}

// `allowed`, when given, says which strings the list may hold.
Result<void> read_string_list(ObjectReader& r, const std::string& key, std::vector<std::string>& out,
                              bool (*allowed)(const std::string&) = nullptr) {
    if (!r.has(key)) return success();
    const json& v = r.at(key);
    const std::string path = r.child(key);
    if (!v.is_array() || v.empty()) return r.err(path, "must be a non-empty array");
    out.clear();
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (!v[i].is_string()) return r.err(path + "[" + std::to_string(i) + "]", "must be a string");
        const std::string s = v[i].get<std::string>();
        if (allowed && !allowed(s))
            return r.err(path + "[" + std::to_string(i) + "]", "unknown value '" + s + "'");
        out.push_back(s);
    }
    return success();
}

Result<void> read_bench(const json& j, const Ctx& ctx, BenchDesc& b) {
    ObjectReader r(j, "$.bench", ctx.file);
    PTVK_CHECK_OK(r.check_object());
    PTVK_CHECK_OK(read_string_list(r, "colouring", b.colouring, is_name_of<Colouring>));
    PTVK_CHECK_OK(read_string_list(r, "sort", b.sort));
    for (std::size_t i = 0; i < b.sort.size(); ++i)
        if (auto ok = check_sorter_spec(b.sort[i]); !ok)
            return r.err("$.bench.sort[" + std::to_string(i) + "]", ok.error().message);
    PTVK_CHECK_OK(read_string_list(r, "framebuffer", b.framebuffer, is_name_of<FramebufferFormat>));
    if (r.has("psi_size")) {
        const json& v = r.at("psi_size");
        if (!v.is_array() || v.empty()) return r.err("$.bench.psi_size", "must be a non-empty array");
        b.psi_size.clear();
        for (const auto& x : v) {
            if (!x.is_number_integer() || x.get<std::int64_t>() < 2 || x.get<std::int64_t>() > 4096)
                return r.err("$.bench.psi_size", "entries must be integers in [2, 4096]");
            b.psi_size.push_back(static_cast<std::uint32_t>(x.get<std::int64_t>()));
        }
    }
    if (r.has("size")) {
        const json& v = r.at("size");
        if (!v.is_array() || v.empty()) return r.err("$.bench.size", "must be a non-empty array of [width, height]");
        b.size.clear();
        for (std::size_t i = 0; i < v.size(); ++i) {
            const json& wh = v[i];
            if (!wh.is_array() || wh.size() != 2 || !wh[0].is_number_integer() || !wh[1].is_number_integer() ||
                wh[0].get<std::int64_t>() < 1 || wh[1].get<std::int64_t>() < 1 || wh[0].get<std::int64_t>() > 16384 ||
                wh[1].get<std::int64_t>() > 16384)
                return r.err("$.bench.size[" + std::to_string(i) + "]", "must be [width, height] in [1, 16384]");
            b.size.push_back({static_cast<std::uint32_t>(wh[0].get<std::int64_t>()),
                              static_cast<std::uint32_t>(wh[1].get<std::int64_t>())});
        }
    }
    PTVK_CHECK_OK(r.uint("views", b.views, 1, 3600));
    PTVK_CHECK_OK(r.uint("warmup", b.warmup, 0, 100));
    PTVK_CHECK_OK(r.uint("repeats", b.repeats, 1, 1000));
    PTVK_CHECK_OK(r.uint("reference_supersample", b.reference_supersample, 1, 16));
    PTVK_CHECK_OK(r.boolean("raster_baseline", b.raster_baseline));
    std::string out;
    PTVK_CHECK_OK(r.string("output", out));
    if (!out.empty()) b.output = std::filesystem::path(out).is_absolute() ? std::filesystem::path(out) : ctx.base_dir / out;
    return r.finish();
}

// Applies "a.b.c=value": the value is JSON if it parses, else a string.
Result<void> apply_override(json& root, const std::string& text, const std::string& file) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0) return Error{"--set '" + text + "': expected key.path=value"};
    const std::string key = text.substr(0, eq), value = text.substr(eq + 1);
    json parsed = json::parse(value, nullptr, false);
    if (parsed.is_discarded()) parsed = value;
    json* node = &root;
    std::size_t start = 0;
    std::string path = "$";
    while (true) {
        const auto dot = key.find('.', start);
        const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
        if (part.empty()) return Error{"--set '" + text + "': empty key component"};
        path += "." + part;
        if (!node->is_object()) return Error{file + ": --set " + key + ": " + path + " is inside a non-object"};
        if (dot == std::string::npos) {
            (*node)[part] = parsed;
            return success();
        }
        node = &(*node)[part];
        if (node->is_null()) *node = json::object();
        start = dot + 1;
    }
}

std::size_t line_of(const std::string& text, std::size_t byte) {
    return 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(std::min(byte, text.size())), '\n'));
}

}  // namespace

Result<Scene> parse_scene(const std::string& text, const std::string& name, const std::filesystem::path& base_dir,
                          const SceneLoadOptions& opts) {
    json root;
    try {
        root = json::parse(text);
    } catch (const json::parse_error& e) {
        // nlohmann reports a byte offset; users want a line.
        return Error::at_line(name, line_of(text, e.byte), std::string("invalid JSON: ") + e.what());
    }
    for (const auto& o : opts.overrides) PTVK_CHECK_OK(apply_override(root, o, name));

    Ctx ctx{name, base_dir, opts.data_roots};
    if (const char* env = std::getenv("PTVK_DATA"); env && *env) ctx.roots.emplace_back(env);

    ObjectReader r(root, "$", ctx.file);
    PTVK_CHECK_OK(r.check_object());
    Scene s;
    if (!r.has("version")) return r.err("$", "missing \"version\": 1");
    std::uint32_t version = 0;
    PTVK_CHECK_OK(r.uint("version", version, 0, 1000));
    if (version != 1) return r.err("$.version", "unsupported scene version " + std::to_string(version) + " (this ptvk reads 1)");
    PTVK_CHECK_OK(r.string("description", s.description));
    if (!r.has("mesh")) return r.err("$", "missing 'mesh'");
    PTVK_CHECK_OK(read_mesh(r.at("mesh"), ctx, s.mesh));
    if (!r.has("transfer_function")) return r.err("$", "missing 'transfer_function'");
    PTVK_CHECK_OK(read_tf(r.at("transfer_function"), ctx, s.tf));
    if (r.has("camera")) PTVK_CHECK_OK(read_camera(r.at("camera"), ctx, s.camera));
    if (r.has("image")) {
        ObjectReader im(r.at("image"), "$.image", ctx.file);
        PTVK_CHECK_OK(im.check_object());
        PTVK_CHECK_OK(im.uint("width", s.image.width, 1, 16384));
        PTVK_CHECK_OK(im.uint("height", s.image.height, 1, 16384));
        PTVK_CHECK_OK(im.vec3("background", s.image.background));
        PTVK_CHECK_OK(im.finish());
    }
    if (r.has("render")) PTVK_CHECK_OK(read_render(r.at("render"), ctx, s.render));
    if (r.has("bench")) {
        s.bench.emplace();
        PTVK_CHECK_OK(read_bench(r.at("bench"), ctx, *s.bench));
    }
    if (r.has("context")) {
        ObjectReader c(r.at("context"), "$.context", ctx.file);
        PTVK_CHECK_OK(c.check_object());
        ContextDesc cd;
        if (!c.has("gltf")) return c.err("$.context", "needs 'gltf' (a .gltf or .glb file)");
        std::string file;
        PTVK_CHECK_OK(c.string("gltf", file));
        PTVK_TRY(cd.gltf, ctx.resolve(file, "$.context.gltf"));
        PTVK_CHECK_OK(c.boolean("geometry", cd.geometry));
        PTVK_CHECK_OK(c.string("camera", cd.camera));
        PTVK_CHECK_OK(c.string("animation", cd.animation));
        PTVK_CHECK_OK(c.finish());
        if (!cd.animation.empty() && cd.camera.empty())
            return c.err("$.context.animation", "names an animation but no 'camera' for it to move");
        s.context = cd;
    }
    if (r.has("output")) {
        ObjectReader out(r.at("output"), "$.output", ctx.file);
        PTVK_CHECK_OK(out.check_object());
        std::string img, rep;
        PTVK_CHECK_OK(out.string("image", img));
        PTVK_CHECK_OK(out.string("report", rep));
        PTVK_CHECK_OK(out.finish());
        // Outputs are relative to the scene file too.
        auto rel = [&](const std::string& p) {
            return std::filesystem::path(p).is_absolute() ? std::filesystem::path(p) : base_dir / p;
        };
        if (!img.empty()) s.output.image = rel(img);
        if (!rep.empty()) s.output.report = rel(rep);
    }
    PTVK_CHECK_OK(r.finish());
    return s;
}

Result<Scene> load_scene(const std::filesystem::path& path, const SceneLoadOptions& opts) {
    PTVK_TRY(std::string text, read_file_bytes(path));
    std::error_code ec;
    const auto abs = std::filesystem::absolute(path, ec);
    PTVK_TRY(Scene s, parse_scene(text, path.string(), abs.parent_path(), opts));
    s.path = abs;
    return s;
}

std::string MeshSource::describe() const {
    if (generator) {
        const auto& g = *generator;
        return "generator grid " + std::to_string(g.cells[0]) + "x" + std::to_string(g.cells[1]) + "x" +
               std::to_string(g.cells[2]) + (g.split == HexSplit::Five ? " (5 tets/cell)" : " (6 tets/cell)");
    }
    return file.string();
}

bool is_constant(const TransferFunction& tf) {
    for (const auto& p : tf.points)
        if (p.color != tf.points.front().color || p.tau != tf.points.front().tau) return false;
    return true;
}

Result<TetMesh> load_render_mesh(const Scene& scene, MeshSourceInfo* info) {
    PTVK_TRY(TetMesh mesh, load_scene_mesh(scene.mesh, info));
    if (mesh.scalars.empty() && !is_constant(scene.tf)) {
        const auto& pts = scene.tf.points;
        return Error::in_file(scene.mesh.describe(),
                              "has no point scalar, but the transfer function maps one to colour and opacity (" +
                                  std::to_string(pts.size()) + " control points from s = " +
                                  std::to_string(pts.front().s) + " to " + std::to_string(pts.back().s) +
                                  (scene.tf.normalized ? ", normalized to the scalar's range" : "") +
                                  "): add point or cell data to the file, or give every control point the same "
                                  "colour and tau");
    }
    return mesh;
}

Result<TetMesh> load_scene_mesh(const MeshSource& source, MeshSourceInfo* info) {
    if (source.generator) {
        TetMesh m = generate_grid(*source.generator);
        if (!source.options.scalar.empty()) PTVK_CHECK_OK(m.select_scalar(source.options.scalar));
        return m;
    }
    return load_mesh_file(source.file, source.options, info);
}

}  // namespace ptvk
