// RenderSetup: everything one rendering run assembles before its first
// frame, in one place: the scene (with its --set overrides and data roots),
// the mesh (loaded, or given in memory), the glTF context, the device with
// the validation policy, the renderer, and the camera of each frame. The
// recentring origin has one source, the renderer (PtRenderer::origin), so
// cameras, the reference and read-backs agree on it.
//
// `ptvk render`, `bench`, `reference`, `stress`, the Python module
// (python/) and the unit tests' render helpers all assemble their runs
// through this, which is what makes a render from Python equal `ptvk
// render` bit for bit and keeps every reference on the renderer's origin.
#pragma once

#include "core/Result.hpp"
#include "image/ImageIo.hpp"
#include "mesh/TetMesh.hpp"
#include "reference/ReferenceRenderer.hpp"
#include "render/PtRenderer.hpp"
#include "scene/Camera.hpp"
#include "scene/Scene.hpp"
#include "scene/SceneContext.hpp"
#include "vk/Device.hpp"

#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>

namespace ptvk {

class RenderSetup {
public:
    // Loads the scene file (overrides and data roots in `scene_opts`), then
    // as create().
    static Result<std::unique_ptr<RenderSetup>> load(const std::filesystem::path& scene_file,
                                                     const SceneLoadOptions& scene_opts,
                                                     const vk::DeviceOptions& device_opts);
    // From a parsed scene. `mesh`, when given, is used instead of the
    // scene's mesh source (a mesh built in memory); it is validated first.
    static Result<std::unique_ptr<RenderSetup>> create(Scene scene, std::optional<TetMesh> mesh,
                                                       const vk::DeviceOptions& device_opts);
    // As create(), on a device the caller owns and keeps alive longer than
    // the setup: many setups on one device (ptvk stress, the unit tests).
    // `mutant` is the deliberately broken renderer of a stress case
    // (engine/stress only; render/PtMutant.hpp).
    static Result<std::unique_ptr<RenderSetup>> create_on(vk::Device& device, Scene scene, std::optional<TetMesh> mesh,
                                                          const PtMutant& mutant = {});
    // The two halves of create(), for callers that report the halves'
    // errors differently (the Python module: bad input vs the device):
    // prepare() reads the scene's mesh and glTF context and makes no device;
    // start() makes the device and the renderer.
    static Result<std::unique_ptr<RenderSetup>> prepare(Scene scene, std::optional<TetMesh> mesh);
    Result<void> start(const vk::DeviceOptions& device_opts);
    ~RenderSetup();
    RenderSetup(const RenderSetup&) = delete;
    RenderSetup& operator=(const RenderSetup&) = delete;

    const Scene& scene() const { return scene_; }
    const TetMesh& mesh() const { return mesh_; }
    // What the scene's file was made of (pieces, blocks, time steps).
    const MeshSourceInfo& source_info() const { return source_info_; }
    // A .pvd time series rendered step by step: a series with no orbit and
    // no glTF animation, whose frames step through the time steps.
    bool steps_through_time() const;
    // Replaces the mesh by time step `step` of the series (a new renderer on
    // the same device); cameras keep framing the first step loaded.
    Result<void> load_time_step(std::size_t step);
    // A new renderer for other render options and image size, on the same
    // device, mesh and origin: one configuration of ptvk bench's sweep. The
    // old renderer is released first, so the device bytes counted are the
    // new one's alone.
    Result<void> reconfigure(const RenderOptions& render, std::uint32_t width, std::uint32_t height);
    const SceneContext& context() const { return context_; }
    vk::Device& device() { return *device_; }  // after start()
    const vk::Device& device() const { return *device_; }
    PtRenderer& renderer() { return *renderer_; }  // after start()
    // The recentring origin every camera of this run is built around.
    glm::dvec3 origin() const { return renderer_->origin(); }
    double aspect() const { return double(scene_.image.width) / double(scene_.image.height); }

    // Frames a run renders when the user does not say: one per keyframe of
    // the glTF animation, else 1.
    std::uint32_t default_frames() const { return std::max(1u, context_.keyframes()); }
    // The camera of frame f of n, as `ptvk render` takes it: the animation's,
    // else the glTF camera, else the scene camera on its orbit, framing the
    // first mesh loaded.
    CameraState frame_camera(std::uint32_t f, std::uint32_t n) const;
    // A camera description of the user's (same framing rules and clip
    // planes as the scene camera), at view `frame` of its orbit.
    CameraState camera(const CameraDesc& desc, std::uint32_t frame = 0) const;
    // The same at another aspect ratio (width / height): ptvk bench's
    // references at each image size of its sweep.
    CameraState camera(const CameraDesc& desc, std::uint32_t frame, double aspect) const;
    // The scene camera turned `degrees` about its orbit axis (the scene's
    // orbit axis, default +y).
    CameraState orbit_camera(double degrees) const;

    // Replaces the transfer function: only the renderer's 1D texture is
    // re-uploaded (PtRenderer::set_transfer_function), and the reference
    // uses the new one too.
    Result<void> set_transfer_function(const TransferFunction& tf);

    // The exact CPU reference for `camera` at the scene's size (`opt` gives
    // supersampling and threads; size and opaque geometry are filled in).
    Result<RgbaImage> reference(const CameraState& camera, ReferenceOptions opt) const;

    // The validation policy of a run: with the validation layer on, any
    // message it reported fails the run (this error; success otherwise).
    Result<void> check_validation() const;

private:
    RenderSetup() = default;
    // The renderer on device_ (released first) for mesh_, scene_ and mutant_.
    Result<void> start_on(vk::Device& device, const PtMutant& mutant);
    Result<void> make_renderer();
    // Declaration order is destruction order in reverse: the renderer goes
    // before the context it may draw and the device it lives on.
    std::unique_ptr<vk::Device> owned_device_;  // null on a device the caller owns
    vk::Device* device_ = nullptr;
    PtMutant mutant_;
    Scene scene_;
    TetMesh mesh_;
    MeshSourceInfo source_info_;
    Bounds view_bounds_;  // of the first mesh loaded: what every camera frames
    SceneContext context_;
    std::unique_ptr<PtRenderer> renderer_;
};

}  // namespace ptvk
