#include "run/RenderSetup.hpp"

namespace ptvk {

RenderSetup::~RenderSetup() = default;

Result<std::unique_ptr<RenderSetup>> RenderSetup::load(const std::filesystem::path& scene_file,
                                                       const SceneLoadOptions& scene_opts,
                                                       const vk::DeviceOptions& device_opts) {
    PTVK_TRY(Scene scene, load_scene(scene_file, scene_opts));
    return create(std::move(scene), std::nullopt, device_opts);
}

Result<std::unique_ptr<RenderSetup>> RenderSetup::create(Scene scene, std::optional<TetMesh> mesh,
                                                         const vk::DeviceOptions& device_opts) {
    PTVK_TRY(std::unique_ptr<RenderSetup> s, prepare(std::move(scene), std::move(mesh)));
    PTVK_CHECK_OK(s->start(device_opts));
    return s;
}

Result<std::unique_ptr<RenderSetup>> RenderSetup::create_on(vk::Device& device, Scene scene,
                                                            std::optional<TetMesh> mesh, const PtMutant& mutant) {
    PTVK_TRY(std::unique_ptr<RenderSetup> s, prepare(std::move(scene), std::move(mesh)));
    PTVK_CHECK_OK(s->start_on(device, mutant));
    return s;
}

Result<std::unique_ptr<RenderSetup>> RenderSetup::prepare(Scene scene, std::optional<TetMesh> mesh) {
    std::unique_ptr<RenderSetup> s(new RenderSetup());
    s->scene_ = std::move(scene);
    if (mesh) {
        PTVK_CHECK_OK(mesh->validate("the mesh given"));
        s->mesh_ = std::move(*mesh);
    } else {
        // The loaders' checks, then a mesh without a point scalar is refused
        // unless the TF is constant (load_render_mesh).
        PTVK_TRY(s->mesh_, load_render_mesh(s->scene_, &s->source_info_));
    }
    s->view_bounds_ = s->mesh_.bounds();
    // A glTF context: opaque geometry, a camera, its animation (none are
    // loaded or built for a scene without one). Mesh and context errors come
    // before any device is made.
    PTVK_TRY(s->context_, load_scene_context(s->scene_));
    return s;
}

Result<void> RenderSetup::start(const vk::DeviceOptions& device_opts) {
    PTVK_TRY(owned_device_, vk::Device::create(device_opts));
    return start_on(*owned_device_, PtMutant{});
}

Result<void> RenderSetup::start_on(vk::Device& device, const PtMutant& mutant) {
    device_ = &device;
    mutant_ = mutant;
    return make_renderer();
}

Result<void> RenderSetup::make_renderer() {
    renderer_.reset();
    PTVK_TRY(renderer_, PtRenderer::create(*device_, mesh_, scene_, context_.opaque(), mutant_));
    return success();
}

bool RenderSetup::steps_through_time() const {
    return !source_info_.times.empty() && scene_.camera.orbit.frames == 0 && context_.keyframes() == 0;
}

Result<void> RenderSetup::load_time_step(std::size_t step) {
    Scene step_scene = scene_;
    step_scene.mesh.options.time_step = static_cast<std::int64_t>(step);
    step_scene.mesh.options.time.reset();
    PTVK_TRY(TetMesh mesh, load_render_mesh(step_scene));
    renderer_.reset();
    mesh_ = std::move(mesh);
    source_info_.time_index = step;
    return make_renderer();
}

Result<void> RenderSetup::reconfigure(const RenderOptions& render, std::uint32_t width, std::uint32_t height) {
    scene_.render = render;
    scene_.image.width = width;
    scene_.image.height = height;
    return make_renderer();
}

CameraState RenderSetup::frame_camera(std::uint32_t f, std::uint32_t n) const {
    return camera(context_.camera_for_frame(scene_.camera, f, n), f);
}

CameraState RenderSetup::camera(const CameraDesc& desc, std::uint32_t frame) const {
    return camera(desc, frame, aspect());
}

CameraState RenderSetup::camera(const CameraDesc& desc, std::uint32_t frame, double aspect) const {
    return make_camera(desc, view_bounds_, context_.depth_bounds(view_bounds_), origin(), aspect, frame);
}

CameraState RenderSetup::orbit_camera(double degrees) const {
    // make_camera turns view k of an orbit of N frames by degrees * k / N,
    // so view 1 of a one-frame orbit of `degrees` is the turn asked for.
    CameraDesc d = scene_.camera;
    d.orbit.frames = 1;
    d.orbit.degrees = degrees;
    return camera(d, degrees == 0.0 ? 0u : 1u);
}

Result<void> RenderSetup::set_transfer_function(const TransferFunction& tf) {
    PTVK_CHECK_OK(renderer_->set_transfer_function(tf));
    scene_.tf = tf;
    return success();
}

Result<RgbaImage> RenderSetup::reference(const CameraState& camera, ReferenceOptions opt) const {
    opt.width = scene_.image.width;
    opt.height = scene_.image.height;
    opt.opaque = context_.opaque();
    return render_reference(mesh_, scene_.tf.resolved_for(mesh_.scalar_range()), camera, origin(), opt);
}

Result<void> RenderSetup::check_validation() const {
    if (device_->validation_enabled() && device_->message_count() > 0)
        return Error{std::to_string(device_->message_count()) + " Vulkan validation message(s); failing the run"};
    return success();
}

}  // namespace ptvk
