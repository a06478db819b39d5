// PtRenderer: the three passes of Projected Tetrahedra on Vulkan
// (Marroquim et al. 2006): classify (a fragment pass, one fragment per tet,
// into storage images), sort (CPU, on read-back centroid keys) and draw (one
// indirect triangle-fan command per visible tet, blended back to front).
//
// The scene's options select the passes; each pass declares the resources
// it reads and writes, and only the union of those is created. With average
// colouring no psi table exists; with a CPU sorter nothing for a GPU sort.
#pragma once

#include "core/Result.hpp"
#include "mesh/TetMesh.hpp"
#include "render/PtMutant.hpp"
#include "scene/Camera.hpp"
#include "scene/Scene.hpp"
#include "vk/Device.hpp"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace ptvk {

class Sorter;
struct GltfScene;

struct FrameStats {
    double classify_ms = 0;   // GPU timestamps around the classification draw
    double classify_submit_ms = 0;  // CPU clock: classify + key readback submit and wait
    double readback_ms = 0;   // CPU: copying keys out of mapped memory
    double sort_ms = 0;
    double upload_ms = 0;     // CPU: writing the order and the draw list (index stream or commands) into mapped memory
    double draw_ms = 0;       // GPU timestamps around the fan draw
    double draw_submit_ms = 0;  // CPU clock: draw submit and wait (the draw records' gather runs before, with the upload)
    double gather_ms = 0;     // GPU timestamps around the silhouette's draw-record gather (0 in other draws)
    double total_ms = 0;      // CPU wall clock of the whole frame
    std::uint32_t visible = 0;
    // Tets the classification pass covered: the TF's candidates (every tet
    // unless render.cull_transparent left some out before it ran).
    std::uint32_t classified = 0;
    // [0] discarded (degenerate projection), [1..4] classes, [5] near
    // plane, [6] transparent (left out: scalar interval in a zero-opacity
    // run of the TF).
    std::array<std::uint32_t, 8> per_class{};
    // Silhouette draw: the tets drawn as their fan triangles, not their
    // outline, for a piece thinner than the rasteriser's snap
    // (PT_SLIVER_FAN in ptvk_shared.h); 0 in the other draws.
    std::uint32_t sliver_fans = 0;
    // Silhouette draw: the screen regions drawn one after another
    // (pt/ScreenRegions.hpp); 0 when the whole screen is one draw.
    std::uint32_t region_draws = 0;
    std::string sorter;
    std::string draw_path;  // "indexed", "silhouette" or "pull" (render.draw; gpu-radix always pulls)
    // How the sort got the keys: "mapped" (read in place), "copied" (into
    // readback buffers) or "device" (the device sort; render.mapped_readback).
    std::string key_readback;
    std::string draw_variant;  // the fan pipeline the frame drew with (FanPass::variant_name)
};

struct PassInfo {
    std::string name;
    std::vector<std::string> reads;
    std::vector<std::string> writes;
};

class PtRenderer {
public:
    // `context`: opaque glTF geometry to draw first (SceneContext::opaque());
    // null builds no opaque pass, depth image or context pipelines.
    static Result<std::unique_ptr<PtRenderer>> create(vk::Device& device, const TetMesh& mesh, const Scene& scene,
                                                      const GltfScene* context = nullptr,
                                                      const PtMutant& mutant = {});
    ~PtRenderer();

    // Renders one frame into the colour target.
    Result<FrameStats> render(const CameraState& camera);
    // Raster-only baseline (scene render.raster_baseline): redraws the fan
    // triangles of the last render() with trivial shaders; returns the
    // milliseconds of that draw's submission (CPU clock around submit and
    // wait, like FrameStats::draw_submit_ms).
    Result<double> render_raster_baseline();
    // The colour target as premultiplied linear RGBA floats, row-major, top row first.
    Result<std::vector<float>> read_image();
    // Changing the TF re-uploads the 1D texture only (never the psi table).
    Result<void> set_transfer_function(const TransferFunction& tf);

    Sorter& sorter();
    void set_moving(bool moving);
    const std::vector<PassInfo>& passes() const;
    std::vector<std::string> resource_names() const;
    glm::dvec3 origin() const;
    std::uint32_t width() const;
    std::uint32_t height() const;

    // For tests: the classification images of the last frame.
    struct Classification {
        std::vector<float> geom;  // 4 floats per tet
        std::vector<float> keys;  // 1 float per tet
    };
    Result<Classification> read_classification();

    struct Impl;

private:
    explicit PtRenderer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace ptvk
