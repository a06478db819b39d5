// FanPass: pass 3 of Marroquim et al. 2006 (Section 3.3). Each visible tet,
// back to front, is drawn as the triangle fan of its class around the thick
// vertex, and each fragment composites its ray segment through the tet
// (average colouring, or partial pre-integration with the psi table,
// Section 4) over the colour target.
//
// Three draws read the sort differently (render.draw): "indexed", a plain
// index stream over the mesh vertices and the classification's thick
// vertices; "silhouette", an index stream of each tet's projected outline
// alone, whose fragments find their piece of the fan (1 or 2 triangles a
// tet instead of 1 to 4: fan_silhouette_vertex.glsl); "pull", indirect
// draws replaying one static fan pattern whose vertex stage gathers the
// order, the classification and the mesh.
//
// The pipeline is a variant per frame: what a frame does not need is
// compiled out (llvmpipe runs every branch of a fragment shader under a
// mask, so a feature left in costs every fragment). Bits: kNearPath (the
// frame has class-5 tets), kFarCut (the far plane cuts the mesh), kPsiTail
// (the table is read and a + b can pass its accurate range: twice the
// segment depth bound of SegmentDepthBounds.hpp > PSI_TAIL_DEPTH), kConstantTau (pre-integration under a TF of one tau:
// Psi in closed form, the table not read), kConstantTf (every TF texel the
// same: the TF texture not read, either colouring), kPsiSeries (every
// segment's optical depths small and close, SegmentDepthBounds.hpp: Psi
// from its series, the table not read). Variants are built on first use.
//
// The raster-only baseline (render.raster_baseline, benchmarks only)
// captures the last frame's fan vertices and redraws the same triangles
// with trivial shaders.
#pragma once

#include "core/Result.hpp"
#include "render/ColorTarget.hpp"
#include "render/PassContext.hpp"
#include "render/SortStage.hpp"
#include "scene/Camera.hpp"
#include "vk/Buffer.hpp"
#include "vk/Pipeline.hpp"

#include <array>
#include <vector>

namespace ptvk {

class SceneInputs;

class FanPass {
public:
    static constexpr std::uint32_t kNearPath = 1, kFarCut = 2, kPsiTail = 4, kConstantTau = 8,
                                  kConstantTf = 16, kPsiSeries = 32;
    // The bounds within which kPsiSeries is accurate (fan_common.glsl,
    // psi_series): q = (a + b) / 2 and |b - a| / 2.
    static constexpr double kSeriesMaxDepth = 1.0, kSeriesMaxSlope = 0.15;

    // Adds the fan draw (and the baseline's capture and redraw).
    static void declare(PassGraph& graph, const Scene& scene, DrawPath draw, bool opaque);
    static Result<FanPass> create(const PassContext& ctx);
    // The vertex ids a draw uses for V mesh vertices and T tets: the pulled
    // draw's fan slots, the indexed draw's mesh, thick and near-plane ids,
    // and the silhouette's sliver-fan pieces too (FanIndexStream.hpp).
    static std::uint64_t vertex_ids(DrawPath draw, std::uint32_t vertex_count, std::uint32_t tet_count);
    void add_bindings(const PassContext& ctx, std::vector<vk::Binding>& out) const;
    void write_descriptors(const PassContext& ctx, vk::DescriptorSet& set) const;
    // The variant a frame with neither near-plane tets nor a far cut uses,
    // and the baseline's pipelines.
    Result<void> create_pipelines(const PassContext& ctx, VkPipelineLayout layout, VkFormat color_format,
                                  const SceneInputs& inputs);

    std::uint32_t frame_variant(const CameraState& camera, std::uint32_t near_tets, const SceneInputs& inputs) const;
    // Whether `variant` samples the psi table (the raster baseline's capture
    // always does: it is built without the TF's variant bits).
    bool reads_psi_table(std::uint32_t variant) const {
        return preint_ && (variant & (kConstantTau | kPsiSeries)) == 0u;
    }
    bool preintegrated() const { return preint_; }
    // kConstantTau, kConstantTf and kPsiSeries as the TF allows.
    std::uint32_t tf_variant_bits(const SceneInputs& inputs) const;
    Result<VkPipeline> pipeline_for(const PassContext& ctx, std::uint32_t variant);
    // The variant's pipeline name, e.g. "draw_fans_preintegrated_near_constant_tau".
    std::string variant_name(std::uint32_t variant) const;
    // Draws `list` with `pipeline` over the target (loaded when an opaque
    // pass drew first, else cleared).
    void record(VkCommandBuffer cmd, const ColorTarget& target, const SharedSet& set, VkPipeline pipeline,
                const FanDrawList& list) const;
    // The baseline for the last frame's `list`: milliseconds of the trivial
    // redraw's submission (CPU clock around submit and wait).
    Result<double> run_raster_baseline(const PassContext& ctx, const ColorTarget& target, const SharedSet& set,
                                       const FanDrawList& list) const;

private:
    void record_draw(VkCommandBuffer cmd, const ColorTarget& target, const SharedSet& set, VkPipeline pipeline,
                     const FanDrawList& list, bool vertex_input) const;
    Result<vk::Pipeline> make_pipeline(const PassContext& ctx, std::uint32_t variant) const;
    // The draw's shaders: fan[_indexed|_silhouette][_capture].vert and
    // fan_{preint,average}[_context][_silhouette].frag.
    std::string vertex_shader(bool capture) const;
    std::string fragment_shader(bool context) const;
    bool psi_tail(const SceneInputs& inputs) const;

    DrawPath draw_ = DrawPath::Pull;
    bool preint_ = false, context_ = false;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkFormat color_format_ = VK_FORMAT_UNDEFINED;
    vk::Buffer fan_indices_;  // the pulled draw's static pattern
    std::array<vk::Pipeline, 64> variants_;
    vk::Buffer capture_;
    vk::Pipeline capture_pipeline_, baseline_pipeline_;
};

}  // namespace ptvk
