// _core.Renderer: one RenderSetup (engine/run, the setup `ptvk render` uses)
// that renders many cameras. The scene is kept as its source (a file, or
// JSON text from a Python dict) so a camera or a transfer function given as
// a dict goes through the scene reader's own strict checks, as `--set` does.
#include "Arrays.hpp"
#include "Bindings.hpp"
#include "Errors.hpp"
#include "render/Report.hpp"
#include "run/RenderSetup.hpp"
#include "scene/SceneNames.hpp"

#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <optional>

namespace ptvk::py {

namespace {

struct SceneSource {
    std::filesystem::path file;  // a scene file, or "" for `text`
    std::string text, name;
    std::filesystem::path base_dir;
    SceneLoadOptions opts;

    Result<Scene> parse(const std::vector<std::string>& extra = {}) const {
        SceneLoadOptions o = opts;
        o.overrides.insert(o.overrides.end(), extra.begin(), extra.end());
        if (!file.empty()) return load_scene(file, o);
        return parse_scene(text, name, base_dir, o);
    }
};

// How a render names its camera: a dict of scene-file camera keys (JSON),
// an orbit angle about the scene camera's orbit axis, or frame f of n of
// the scene's own frames (its orbit, or its glTF camera and animation).
struct CameraChoice {
    std::optional<std::string> camera_json;
    std::optional<double> angle;
    std::uint32_t frame = 0;
    std::optional<std::uint32_t> frames;
};

class Renderer {
public:
    Renderer(SceneSource src, std::optional<TetMesh> mesh, const vk::DeviceOptions& device) : src_(std::move(src)) {
        Scene scene = unwrap(src_.parse(), Failure::Input);
        Result<std::unique_ptr<RenderSetup>> r = Error{""};
        Result<void> started;
        {
            nb::gil_scoped_release unlocked;
            r = RenderSetup::prepare(std::move(scene), std::move(mesh));
            if (r) started = r.value()->start(device);
        }
        setup_ = unwrap(std::move(r), Failure::Input);
        unwrap(std::move(started), Failure::Device);
    }

    RenderSetup& setup() {
        if (!setup_) throw std::runtime_error("this Renderer was closed");
        return *setup_;
    }

    CameraState camera(const CameraChoice& c) {
        RenderSetup& s = setup();
        if (c.camera_json) {
            const Scene with = unwrap(src_.parse({"camera=" + *c.camera_json}), Failure::Input);
            return s.camera(with.camera, c.frame);
        }
        if (c.angle) return s.orbit_camera(*c.angle);
        const std::uint32_t n = c.frames.value_or(s.default_frames());
        if (n == 0) throw nb::value_error("frames must be at least 1");
        if (c.frame >= n)
            throw nb::value_error(("frame " + std::to_string(c.frame) + " is past the last of " + std::to_string(n) +
                                   " frames")
                                      .c_str());
        return s.frame_camera(c.frame, n);
    }

    std::pair<FloatOut, std::string> render(const CameraChoice& c, bool moving) {
        RenderSetup& s = setup();
        const CameraState cam = camera(c);
        Result<FrameStats> st = Error{""};
        Result<std::vector<float>> px = Error{""};
        {
            nb::gil_scoped_release unlocked;
            s.renderer().set_moving(moving);
            st = s.renderer().render(cam);
            if (st) px = s.renderer().read_image();
        }
        const FrameStats stats = unwrap(std::move(st), Failure::Device);
        RgbaImage img{s.scene().image.width, s.scene().image.height, unwrap(std::move(px), Failure::Device)};
        check_validation();
        nlohmann::json j = frame_json(stats, s.mesh().tet_count());
        const glm::dvec3 eye = cam.eye + s.origin(), at = cam.target + s.origin();
        j["camera"] = {{"eye", {eye.x, eye.y, eye.z}}, {"target", {at.x, at.y, at.z}}};
        j["bytes_per_tet"] = memory_json(s.device(), s.mesh().tet_count())["bytes_per_tet"];
        return {image_to_array(std::move(img)), j.dump()};
    }

    FloatOut reference(const CameraChoice& c, std::uint32_t supersample, unsigned threads) {
        RenderSetup& s = setup();
        if (supersample < 1 || supersample > 16) throw nb::value_error("supersample needs an integer from 1 to 16");
        const CameraState cam = camera(c);
        ReferenceOptions opt;
        opt.supersample = supersample;
        opt.threads = threads;
        opt.progress = false;
        Result<RgbaImage> r = Error{""};
        {
            nb::gil_scoped_release unlocked;
            r = s.reference(cam, opt);
        }
        return image_to_array(unwrap(std::move(r), Failure::Input));
    }

    void set_transfer_function(const std::string& tf_json) {
        const Scene with = unwrap(src_.parse({"transfer_function=" + tf_json}), Failure::Input);
        Result<void> r;
        {
            nb::gil_scoped_release unlocked;
            r = setup().set_transfer_function(with.tf);
        }
        unwrap(std::move(r), Failure::Device);
        src_.opts.overrides.push_back("transfer_function=" + tf_json);
    }

    std::string info() {
        RenderSetup& s = setup();
        const Scene& sc = s.scene();
        nlohmann::json passes = nlohmann::json::array();
        for (const auto& p : s.renderer().passes()) passes.push_back({{"name", p.name}, {"reads", p.reads}, {"writes", p.writes}});
        const glm::dvec3 o = s.origin(), bg = sc.image.background;
        return nlohmann::json{{"device", device_json(s.device())},
                              {"memory", memory_json(s.device(), s.mesh().tet_count())},
                              {"mesh", {{"source", sc.mesh.describe()}, {"vertices", s.mesh().vertex_count()}, {"tets", s.mesh().tet_count()}}},
                              {"size", {sc.image.width, sc.image.height}},
                              {"background", {bg.x, bg.y, bg.z}},
                              {"colouring", colouring_name(sc.render.colouring)},
                              {"sort", sc.render.sort},
                              {"framebuffer", to_name(sc.render.framebuffer)},
                              {"frames", s.default_frames()},
                              {"origin", {o.x, o.y, o.z}},
                              {"passes", passes},
                              {"validation_messages", s.device().message_count()}}
            .dump();
    }

    // The mesh this renderer draws (loaded, generated or given), a copy.
    Mesh mesh() { return Mesh{std::make_shared<TetMesh>(setup().mesh())}; }

    void close() {
        nb::gil_scoped_release unlocked;
        setup_.reset();
    }

private:
    // The run's validation policy (RenderSetup::check_validation), as RuntimeError.
    void check_validation() { unwrap(setup().check_validation(), Failure::Device); }

    SceneSource src_;
    std::unique_ptr<RenderSetup> setup_;
};

Renderer* make_renderer(const std::optional<std::filesystem::path>& file, const std::string& text,
                        const std::string& name, const std::filesystem::path& base_dir,
                        const std::vector<std::string>& overrides, const std::vector<std::filesystem::path>& data_roots,
                        const std::optional<Mesh>& mesh, const std::string& device, bool validate) {
    SceneSource src;
    if (file) src.file = *file;
    src.text = text;
    src.name = name;
    src.base_dir = base_dir;
    src.opts.overrides = overrides;
    src.opts.data_roots = data_roots;
    vk::DeviceOptions d;
    d.device = device;
    d.validation = validate;
    std::optional<TetMesh> m;
    if (mesh) m = *mesh->mesh;
    return new Renderer(std::move(src), std::move(m), vk::device_options_from_env(d));
}

CameraChoice choice(std::optional<std::string> camera, std::optional<double> angle, std::uint32_t frame,
                    std::optional<std::uint32_t> frames) {
    return {std::move(camera), angle, frame, frames};
}

}  // namespace

void bind_renderer(nb::module_& m) {
    nb::class_<Renderer>(m, "Renderer")
        .def_static("create", &make_renderer, nb::arg("file").none(), nb::arg("text"), nb::arg("name"),
                    nb::arg("base_dir"), nb::arg("overrides"), nb::arg("data_roots"), nb::arg("mesh").none(),
                    nb::arg("device"), nb::arg("validate"), nb::rv_policy::take_ownership)
        .def(
            "render",
            [](Renderer& r, std::optional<std::string> camera, std::optional<double> angle, std::uint32_t frame,
               std::optional<std::uint32_t> frames, bool moving) {
                return r.render(choice(std::move(camera), angle, frame, frames), moving);
            },
            nb::arg("camera").none(), nb::arg("angle").none(), nb::arg("frame"), nb::arg("frames").none(),
            nb::arg("moving"))
        .def(
            "reference",
            [](Renderer& r, std::optional<std::string> camera, std::optional<double> angle, std::uint32_t frame,
               std::optional<std::uint32_t> frames, std::uint32_t supersample, unsigned threads) {
                return r.reference(choice(std::move(camera), angle, frame, frames), supersample, threads);
            },
            nb::arg("camera").none(), nb::arg("angle").none(), nb::arg("frame"), nb::arg("frames").none(),
            nb::arg("supersample"), nb::arg("threads"))
        .def("set_transfer_function", &Renderer::set_transfer_function, nb::arg("tf_json"))
        .def("info", &Renderer::info)
        .def("mesh", &Renderer::mesh)
        .def("close", &Renderer::close);
}

}  // namespace ptvk::py
