#include "render/FanPass.hpp"

#include "pt/FanIndexStream.hpp"
#include "pt/SharedLayout.hpp"
#include "render/SceneInputs.hpp"
#include "vk/Sync.hpp"
#include "vk/Upload.hpp"

#include <algorithm>

namespace ptvk {

namespace sh = shared;
using R = RenderResource;

// Past this optical depth a + b the psi table's rescaled tail takes over
// (PSI_TAIL_DEPTH in fan_common.glsl).
static constexpr double kPsiTailDepth = 40.0;

void FanPass::declare(PassGraph& graph, const Scene& scene, DrawPath draw_path, bool opaque) {
    const bool preint = scene.render.colouring == Colouring::Preintegrated;
    const bool indexed = draw_path != DrawPath::Pull, silhouette = draw_path == DrawPath::Silhouette;
    // What the vertex stage reads: the index stream over the precomputed
    // vertices (the silhouette's over its draw records), or the order, the
    // classification and the mesh.
    std::vector<R> inputs = silhouette ? std::vector<R>{R::IndexStream, R::DrawRecords, R::Mesh, R::Frame}
                            : indexed  ? std::vector<R>{R::IndexStream, R::Thick, R::Mesh, R::Frame}
                                       : std::vector<R>{R::DrawCommand, R::Order, R::Mesh, R::Geom, R::Frame};
    PassDecl draw{std::string(preint ? "draw_fans_preintegrated" : "draw_fans_average") +
                      (silhouette ? "_silhouette" : indexed ? "_indexed" : ""),
                  inputs,
                  {R::Color}};
    draw.reads.push_back(R::Tf);
    if (preint) draw.reads.push_back(R::Psi);
    if (opaque) draw.reads.push_back(R::OpaqueDepth);
    graph.add(std::move(draw));
    if (scene.render.raster_baseline) {
        graph.add({"capture_fans", inputs, {R::Capture}});
        graph.add({"raster_baseline", {R::Capture, indexed ? R::IndexStream : R::DrawCommand}, {R::Color}});
    }
}

Result<FanPass> FanPass::create(const PassContext& ctx) {
    FanPass p;
    p.draw_ = ctx.draw;
    p.preint_ = ctx.uses(R::Psi);
    p.context_ = ctx.uses(R::OpaqueDepth);
    vk::Device& dev = ctx.dev();
    if (!ctx.indexed()) {
        // Pulled fans: indexed indirect draws, one per chunk of PT_FAN_CHUNK
        // tets, all replaying one static uint16 pattern (see fan.vert):
        // (0,1,2) (0,2,3) (0,3,4) (0,4,1), a closed fan over 5 slots.
        const std::uint32_t pattern_tets = std::min(ctx.tet_count, sh::PT_FAN_CHUNK);
        std::vector<std::uint16_t> idx;
        idx.reserve(std::size_t(pattern_tets) * sh::PT_FAN_INDICES);
        for (std::uint32_t i = 0; i < pattern_tets; ++i)
            for (std::uint32_t k = 0; k < 4; ++k) {
                const std::uint32_t base = i * sh::PT_FAN_SLOTS;
                idx.push_back(static_cast<std::uint16_t>(base));
                idx.push_back(static_cast<std::uint16_t>(base + 1 + k));
                idx.push_back(static_cast<std::uint16_t>(base + 1 + (k + 1) % 4));
            }
        PTVK_TRY(p.fan_indices_, vk::upload_buffer(dev, *ctx.pool, idx.data(), idx.size() * 2,
                                                   VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "draw"));
    }
    if (ctx.uses(R::Capture)) {
        if (!dev.features().vertexPipelineStoresAndAtomics)
            return Error{"the raster baseline needs vertexPipelineStoresAndAtomics, which '" + dev.info().name +
                         "' lacks"};
        // One clip position per vertex id of the draw.
        const VkDeviceSize ids = vertex_ids(ctx.draw, ctx.vertex_count, ctx.tet_count);
        PTVK_TRY(p.capture_, vk::Buffer::create(dev, ids * 16,
                                                VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                                vk::MemoryUse::DeviceLocal, "baseline"));
    }
    return p;
}

std::uint64_t FanPass::vertex_ids(DrawPath draw, std::uint32_t vertex_count, std::uint32_t tet_count) {
    switch (draw) {
    case DrawPath::Silhouette: return silhouette_vertex_ids(vertex_count, tet_count);
    case DrawPath::Indexed: return std::uint64_t(vertex_count) + 5ull * tet_count;
    default: return std::uint64_t(tet_count) * sh::PT_FAN_SLOTS;  // pull
    }
}

void FanPass::add_bindings(const PassContext& ctx, std::vector<vk::Binding>& out) const {
    if (ctx.uses(R::Capture)) out.push_back({sh::BIND_CAPTURE, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kAllStages});
}

void FanPass::write_descriptors(const PassContext& ctx, vk::DescriptorSet& set) const {
    if (ctx.uses(R::Capture)) set.write_buffer(sh::BIND_CAPTURE, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, capture_);
}

bool FanPass::psi_tail(const SceneInputs& inputs) const {
    // a + b = 2 q, and q is bounded over the tets the draw can see
    // (SegmentDepthBounds.hpp); the series and one-tau variants read no table.
    if (!preint_ || (tf_variant_bits(inputs) & (kPsiSeries | kConstantTau)) != 0u) return false;
    return 2.0 * inputs.segment_bounds().depth > kPsiTailDepth;
}

Result<void> FanPass::create_pipelines(const PassContext& ctx, VkPipelineLayout layout, VkFormat color_format,
                                       const SceneInputs& inputs) {
    layout_ = layout;
    color_format_ = color_format;
    const std::uint32_t v = (psi_tail(inputs) ? kPsiTail : 0u) | tf_variant_bits(inputs);
    PTVK_TRY(variants_[v], make_pipeline(ctx, v));
    if (!ctx.uses(R::Capture)) return success();
    vk::GraphicsPipelineDesc d;
    d.name = "capture_fans";
    d.layout = layout;
    d.vertex_shader = vertex_shader(true);
    d.fragment_shader = fragment_shader(false);
    d.vertex_spec.values = {1u};  // NEAR_PATH: capture whatever the frame had
    d.fragment_spec.values = {1u};
    d.color_formats = {color_format};
    d.premultiplied_blend = true;
    PTVK_TRY(capture_pipeline_, vk::create_graphics_pipeline(ctx.dev(), d));
    d.name = "raster_baseline";
    d.vertex_shader = "baseline.vert";
    d.fragment_shader = "baseline.frag";
    d.vertex_spec.values.clear();
    d.fragment_spec.values.clear();
    d.vertex_stride = 16;
    PTVK_TRY(baseline_pipeline_, vk::create_graphics_pipeline(ctx.dev(), d));
    return success();
}

std::uint32_t FanPass::frame_variant(const CameraState& cam, std::uint32_t near_tets, const SceneInputs& inputs) const {
    std::uint32_t v = near_tets > 0 ? kNearPath : 0u;
    // The far plane cuts the mesh when a corner of its box lies beyond it.
    const Bounds& b = inputs.local_bounds();
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 x((c & 1) ? b.max.x : b.min.x, (c & 2) ? b.max.y : b.min.y, (c & 4) ? b.max.z : b.min.z);
        if (-(cam.view * glm::dvec4(x, 1.0)).z >= cam.far_plane * (1.0 - 1e-6)) v |= kFarCut;
    }
    if (psi_tail(inputs)) v |= kPsiTail;
    return v | tf_variant_bits(inputs);
}

std::uint32_t FanPass::tf_variant_bits(const SceneInputs& inputs) const {
    std::uint32_t v = inputs.tf_constant() ? kConstantTf : 0u;
    if (!preint_) return v;
    if (inputs.tf_constant_tau()) return v | kConstantTau;
    const SegmentDepthBounds& b = inputs.segment_bounds();
    return b.depth <= kSeriesMaxDepth && b.slope <= kSeriesMaxSlope ? v | kPsiSeries : v;
}

Result<VkPipeline> FanPass::pipeline_for(const PassContext& ctx, std::uint32_t variant) {
    if (!variants_[variant].handle()) {
        PTVK_TRY(variants_[variant], make_pipeline(ctx, variant));
    }
    return variants_[variant].handle();
}

std::string FanPass::variant_name(std::uint32_t variant) const {
    return std::string(preint_ ? "draw_fans_preintegrated" : "draw_fans_average") + (context_ ? "_context" : "") +
           ((variant & kNearPath) ? "_near" : "") + ((variant & kFarCut) ? "_far" : "") +
           ((variant & kPsiTail) ? "_tail" : "") + ((variant & kConstantTau) ? "_constant_tau" : "") +
           ((variant & kConstantTf) ? "_constant_tf" : "") + ((variant & kPsiSeries) ? "_psi_series" : "");
}

std::string FanPass::vertex_shader(bool capture) const {
    const char* base = draw_ == DrawPath::Silhouette ? "fan_silhouette" : draw_ == DrawPath::Indexed ? "fan_indexed" : "fan";
    return std::string(base) + (capture ? "_capture" : "") + ".vert";
}

std::string FanPass::fragment_shader(bool context) const {
    return std::string(preint_ ? "fan_preint" : "fan_average") + (context ? "_context" : "") +
           (draw_ == DrawPath::Silhouette ? "_silhouette" : "") + ".frag";
}

Result<vk::Pipeline> FanPass::make_pipeline(const PassContext& ctx, std::uint32_t variant) const {
    const bool near_path = (variant & kNearPath) != 0;
    vk::GraphicsPipelineDesc d;
    d.name = variant_name(variant);
    d.layout = layout_;
    d.vertex_shader = vertex_shader(false);
    d.fragment_shader = fragment_shader(context_);
    // Specialization constant 0 of both stages: NEAR_PATH.
    d.vertex_spec.values = {near_path ? 1u : 0u};
    // Constant 1 of the fragment stage: the stress-suite mutant bits; 2 to
    // 6: the far-plane cut, the psi tail, one tau, one TF texel, Psi's
    // series (fan_common.glsl).
    const PtMutant& m = ctx.mutant;
    const std::uint32_t mutant_bits = (m.psi_no_tail ? 1u : 0u) | (m.plain_float_exp ? 2u : 0u) |
                                      (m.psi_series_flipped ? 16u : 0u) |
                                      (m.near_path_off ? 4u : 0u) | (m.far_cut_off ? 8u : 0u);
    d.fragment_spec.values = {near_path ? 1u : 0u, mutant_bits, (variant & kFarCut) ? 1u : 0u,
                              (variant & kPsiTail) ? 1u : 0u, (variant & kConstantTau) ? 1u : 0u,
                              (variant & kConstantTf) ? 1u : 0u, (variant & kPsiSeries) ? 1u : 0u};
    d.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    d.color_formats = {color_format_};
    d.premultiplied_blend = true;
    return vk::create_graphics_pipeline(ctx.dev(), d);
}

void FanPass::record(VkCommandBuffer cmd, const ColorTarget& target, const SharedSet& set, VkPipeline pipeline,
                     const FanDrawList& list) const {
    record_draw(cmd, target, set, pipeline, list, false);
}

void FanPass::record_draw(VkCommandBuffer cmd, const ColorTarget& target, const SharedSet& set, VkPipeline pipeline,
                          const FanDrawList& list, bool vertex_input) const {
    target.begin_pass(cmd, target.attachment(context_), nullptr, pipeline, set);
    if (vertex_input) {
        const VkBuffer vb = capture_.handle();
        const VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
    }
    if (list.indexed) {
        vkCmdBindIndexBuffer(cmd, list.index_stream, 0, VK_INDEX_TYPE_UINT32);
        if (list.regions.empty() && list.index_count > 0) vkCmdDrawIndexed(cmd, list.index_count, 1, 0, 0, 0);
        // The silhouette's screen regions, one after another, each under its
        // scissor (pt/ScreenRegions: the same fragments in the same order
        // per pixel as one draw).
        for (const RegionDraw& r : list.regions) {
            const VkRect2D sc{{r.scissor.x, r.scissor.y}, {r.scissor.width, r.scissor.height}};
            vkCmdSetScissor(cmd, 0, 1, &sc);
            vkCmdDrawIndexed(cmd, r.index_count, 1, r.first_index, 0, 0);
        }
    } else {
        vkCmdBindIndexBuffer(cmd, fan_indices_, 0, VK_INDEX_TYPE_UINT16);
        if (list.draws > 0)
            vkCmdDrawIndexedIndirect(cmd, list.commands, 0, list.draws, sizeof(VkDrawIndexedIndirectCommand));
    }
    vkCmdEndRendering(cmd);
}

Result<double> FanPass::run_raster_baseline(const PassContext& ctx, const ColorTarget& target, const SharedSet& set,
                                            const FanDrawList& list) const {
    // Capture the fan vertices of the last frame, then time the trivial
    // redraw alone: its own submission, timed by the CPU clock around submit
    // and wait (compare with FrameStats::draw_submit_ms, timed the same way).
    PTVK_TRY(double capture_ms, ctx.pool->run_once([&](VkCommandBuffer cmd) {
        record_draw(cmd, target, set, capture_pipeline_, list, false);
        vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                           VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                           VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
                               VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
    }));
    (void)capture_ms;
    return ctx.pool->run_once([&](VkCommandBuffer cmd) { record_draw(cmd, target, set, baseline_pipeline_, list, true); });
}

}  // namespace ptvk
