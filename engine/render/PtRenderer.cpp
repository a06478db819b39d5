#include "render/PtRenderer.hpp"

#include "pt/CaseTable.hpp"
#include "pt/FanIndexStream.hpp"
#include "pt/PsiTable.hpp"
#include "pt/SharedLayout.hpp"
#include "pt/Sorter.hpp"
#include "render/GpuRadixSorter.hpp"
#include "scene/GltfScene.hpp"
#include "scene/TfTexels.hpp"
#include "vk/Buffer.hpp"
#include "vk/Check.hpp"
#include "vk/Commands.hpp"
#include "vk/Descriptors.hpp"
#include "vk/Image.hpp"
#include "vk/Pipeline.hpp"
#include "vk/Queries.hpp"
#include "vk/Sync.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <set>

namespace ptvk {

namespace sh = shared;
using Clock = std::chrono::steady_clock;

static double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

struct PtRenderer::Impl {
    vk::Device* device = nullptr;
    Scene scene;
    PtMutant mutant;  // the stress suite's deliberate defects (none in a normal render)
    std::uint32_t tet_count = 0;
    std::uint32_t grid_w = 1, grid_h = 1;
    glm::dvec3 origin{0.0};
    double scalar_lo = 0, scalar_hi = 1;
    std::vector<PassInfo> passes;
    std::set<std::string> resources;

    // Resources (created only when a selected pass declares them).
    vk::Buffer vertices, tets, cases, frame, counters, key_readback, order, commands, fan_indices;
    // The TF's zero-opacity runs (classification: transparent tets).
    vk::Buffer tf_opaque;
    // The indexed draw (render.draw = "indexed"): thick vertices and case
    // words from the classification, the frame's index stream from the CPU.
    bool indexed = false;
    vk::Image thick_clip, thick_ray, case_image;
    vk::Buffer case_words, index_stream;
    std::vector<std::uint32_t> case_host;
    std::vector<Tet> tets_host;  // as uploaded (degenerate tets collapsed)
    std::uint32_t vertex_count = 0, index_count = 0;
    vk::Image geom, key, tf_texture, psi_texture, color;
    vk::Buffer color_readback;
    vk::Sampler sampler;
    vk::DescriptorSetLayout set_layout;
    std::vector<vk::Binding> bindings;
    std::unique_ptr<vk::DescriptorSet> set;
    vk::PipelineLayout layout;
    vk::Pipeline classify_pipeline;
    std::unique_ptr<vk::CommandPool> pool;
    VkCommandBuffer cmd_classify = VK_NULL_HANDLE, cmd_draw = VK_NULL_HANDLE;
    std::unique_ptr<vk::TimestampQueries> queries;
    vk::Fence fence;
    std::unique_ptr<Sorter> sorter;
    // "gpu-radix": the sorter above, seen as the device sort (else null).
    GpuRadixSorter* gpu_sorter = nullptr;
    // The buffers the draw reads: ours (CPU sorters) or the device sort's.
    VkBuffer order_buffer = VK_NULL_HANDLE, command_buffer = VK_NULL_HANDLE;
    VkCommandBuffer cmd_sort = VK_NULL_HANDLE;
    std::vector<float> keys_host;
    std::vector<std::uint32_t> order_host;
    VkFormat color_format = VK_FORMAT_R32G32B32A32_SFLOAT;
    bool color_valid = false;
    bool first_frame = true;

    // Opaque context geometry (scenes with a glTF): one vertex/index buffer
    // for all meshes, a draw per mesh with its base colour, and the depth
    // image the fan pass clips against.
    struct OpaqueDraw {
        std::uint32_t first_index, index_count;
        glm::vec4 colour;
    };
    std::vector<OpaqueDraw> opaque_draws;
    vk::Buffer opaque_vertices, opaque_indices;
    vk::Image opaque_depth;
    vk::Sampler depth_sampler;
    vk::Pipeline opaque_pipeline;
    void record_opaque(VkCommandBuffer cmd);
    void record_classify(VkCommandBuffer cmd);
    // Begins rendering into the colour target (and `depth`, if any) with
    // the full-target viewport and scissor, `pipeline` and set 0 bound.
    void begin_pass(VkCommandBuffer cmd, const VkRenderingAttachmentInfo& colour, const VkRenderingAttachmentInfo* depth,
                    VkPipeline pipeline);

    bool uses(const std::string& r) const { return resources.count(r) != 0; }
    // The classification pass's colour attachments, in location order.
    std::vector<VkImage> classification_images() const {
        std::vector<VkImage> v{geom.handle(), key.handle()};
        if (indexed) v.insert(v.end(), {thick_clip.handle(), thick_ray.handle(), case_image.handle()});
        return v;
    }
    std::vector<VkImageView> classification_views() const {
        std::vector<VkImageView> v{geom.view(), key.view()};
        if (indexed) v.insert(v.end(), {thick_clip.view(), thick_ray.view(), case_image.view()});
        return v;
    }
    Result<void> build(const TetMesh& mesh, const GltfScene* context);
    Result<void> upload_image(vk::Image& image, const void* data, VkDeviceSize bytes, VkImageLayout final_layout);
    Result<void> upload_tf(const TransferFunction& tf);
    // The fan draw's pipeline variants, built on first use: what a frame
    // does not need is compiled out (llvmpipe runs every branch of a
    // fragment shader under a mask, so a feature left in costs every
    // fragment). Bits: kNearPath (the frame has class-5 tets), kFarCut (the
    // far plane cuts the mesh), kPsiTail (a + b can pass the psi table's
    // accurate range: 2 tau_max diag > PSI_TAIL_DEPTH).
    static constexpr std::uint32_t kNearPath = 1, kFarCut = 2, kPsiTail = 4;
    std::array<vk::Pipeline, 8> draw_variants;
    Result<VkPipeline> draw_pipeline_for(std::uint32_t variant);
    Result<vk::Pipeline> make_draw_pipeline(std::uint32_t variant);
    std::uint32_t frame_variant(const CameraState& cam, std::uint32_t near_tets) const;
    Bounds local_bounds;        // the mesh bounds, recentred
    float tf_max_tau = 0.0f;    // the largest TF texel tau, without the opacity scale
    // Raster-only baseline (benchmarks only).
    vk::Buffer capture;
    vk::Pipeline capture_pipeline, baseline_pipeline;
    std::uint32_t last_draws = 0;
    void record_fan_draw(VkCommandBuffer cmd, VkPipeline pipeline, bool vertex_input);
    Result<void> sort_on_cpu(FrameStats& st, shared::PtFrame& f, std::uint32_t& draws);
};

void PtRenderer::Impl::record_fan_draw(VkCommandBuffer cmd, VkPipeline pipeline, bool vertex_input) {
    VkRenderingAttachmentInfo ca{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    ca.imageView = color.view();
    ca.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    // Over the opaque pass's image when there is one, else cleared.
    ca.loadOp = uses("opaque_depth") ? VK_ATTACHMENT_LOAD_OP_LOAD : VK_ATTACHMENT_LOAD_OP_CLEAR;
    ca.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    ca.clearValue.color = {{0.0f, 0.0f, 0.0f, 0.0f}};  // premultiplied: the background is composited later
    begin_pass(cmd, ca, nullptr, pipeline);
    if (vertex_input) {
        VkBuffer vb = capture.handle();
        VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
    }
    if (indexed) {
        vkCmdBindIndexBuffer(cmd, index_stream, 0, VK_INDEX_TYPE_UINT32);
        if (index_count > 0) vkCmdDrawIndexed(cmd, index_count, 1, 0, 0, 0);
    } else {
        vkCmdBindIndexBuffer(cmd, fan_indices, 0, VK_INDEX_TYPE_UINT16);
        if (last_draws > 0)
            vkCmdDrawIndexedIndirect(cmd, command_buffer, 0, last_draws, sizeof(VkDrawIndexedIndirectCommand));
    }
    vkCmdEndRendering(cmd);
}

void PtRenderer::Impl::record_classify(VkCommandBuffer cmd) {
    // One fragment per tet over a grid_w x grid_h grid, into the colour
    // attachments (every texel of a tet is written; the tail past the last
    // tet is never read).
    std::vector<VkRenderingAttachmentInfo> outs;
    for (VkImageView v : classification_views()) {
        VkRenderingAttachmentInfo a{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        a.imageView = v;
        a.imageLayout = VK_IMAGE_LAYOUT_GENERAL;
        a.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
        a.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        outs.push_back(a);
    }
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = {{0, 0}, {grid_w, grid_h}};
    ri.layerCount = 1;
    ri.colorAttachmentCount = static_cast<std::uint32_t>(outs.size());
    ri.pColorAttachments = outs.data();
    vkCmdBeginRendering(cmd, &ri);
    VkViewport vp{0, 0, float(grid_w), float(grid_h), 0, 1};
    VkRect2D sc{{0, 0}, {grid_w, grid_h}};
    vkCmdSetViewport(cmd, 0, 1, &vp);
    vkCmdSetScissor(cmd, 0, 1, &sc);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, classify_pipeline);
    VkDescriptorSet ds = set->handle();
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &ds, 0, nullptr);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    vkCmdEndRendering(cmd);
}

void PtRenderer::Impl::begin_pass(VkCommandBuffer cmd, const VkRenderingAttachmentInfo& colour,
                                  const VkRenderingAttachmentInfo* depth, VkPipeline pipeline) {
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = {{0, 0}, {color.width(), color.height()}};
    ri.layerCount = 1;
    ri.colorAttachmentCount = 1;
    ri.pColorAttachments = &colour;
    ri.pDepthAttachment = depth;
    vkCmdBeginRendering(cmd, &ri);
    VkViewport vp{0, 0, float(color.width()), float(color.height()), 0, 1};
    VkRect2D sc{{0, 0}, {color.width(), color.height()}};
    vkCmdSetViewport(cmd, 0, 1, &vp);
    vkCmdSetScissor(cmd, 0, 1, &sc);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    VkDescriptorSet ds = set->handle();
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &ds, 0, nullptr);
}

void PtRenderer::Impl::record_opaque(VkCommandBuffer cmd) {
    vk::image_barrier(cmd, opaque_depth.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                      VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0,
                      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                      VK_IMAGE_ASPECT_DEPTH_BIT);
    VkRenderingAttachmentInfo ca{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    ca.imageView = color.view();
    ca.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    ca.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    ca.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    VkRenderingAttachmentInfo da{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    da.imageView = opaque_depth.view();
    da.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    da.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    da.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    da.clearValue.depthStencil = {1.0f, 0};
    begin_pass(cmd, ca, &da, opaque_pipeline);
    vkCmdBindIndexBuffer(cmd, opaque_indices, 0, VK_INDEX_TYPE_UINT32);
    for (const OpaqueDraw& d : opaque_draws) {
        vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_ALL, 0, sizeof(d.colour), &d.colour);
        vkCmdDrawIndexed(cmd, d.index_count, 1, d.first_index, 0, 0);
    }
    vkCmdEndRendering(cmd);
    // The fans blend over this colour and read this depth.
    vk::image_barrier(cmd, opaque_depth.handle(), VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                      VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                      VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_ASPECT_DEPTH_BIT);
    vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                       VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
}

std::uint32_t PtRenderer::Impl::frame_variant(const CameraState& cam, std::uint32_t near_tets) const {
    std::uint32_t v = near_tets > 0 ? kNearPath : 0u;
    // The far plane cuts the mesh when a corner of its box lies beyond it.
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 x((c & 1) ? local_bounds.max.x : local_bounds.min.x, (c & 2) ? local_bounds.max.y : local_bounds.min.y,
                           (c & 4) ? local_bounds.max.z : local_bounds.min.z);
        if (-(cam.view * glm::dvec4(x, 1.0)).z >= cam.far_plane * (1.0 - 1e-6)) v |= kFarCut;
    }
    // No segment is longer than the box diagonal, so a + b <= 2 tau_max diag.
    const double tau = double(tf_max_tau) * scene.tf.opacity_scale;
    if (scene.render.colouring == Colouring::Preintegrated && 2.0 * tau * local_bounds.diagonal() > 40.0) v |= kPsiTail;
    return v;
}

Result<VkPipeline> PtRenderer::Impl::draw_pipeline_for(std::uint32_t variant) {
    if (!draw_variants[variant].handle()) {
        PTVK_TRY(draw_variants[variant], make_draw_pipeline(variant));
    }
    return draw_variants[variant].handle();
}

Result<vk::Pipeline> PtRenderer::Impl::make_draw_pipeline(std::uint32_t variant) {
    const bool preint = scene.render.colouring == Colouring::Preintegrated;
    const bool context = uses("opaque_depth");
    const bool near_path = (variant & kNearPath) != 0;
    vk::GraphicsPipelineDesc d;
    d.name = std::string(preint ? "draw_fans_preintegrated" : "draw_fans_average") + (context ? "_context" : "") +
             (near_path ? "_near" : "") + ((variant & kFarCut) ? "_far" : "") + ((variant & kPsiTail) ? "_tail" : "");
    d.layout = layout;
    d.vertex_shader = indexed ? "fan_indexed.vert" : "fan.vert";
    d.fragment_shader = std::string(preint ? "fan_preint" : "fan_average") + (context ? "_context" : "") + ".frag";
    // Specialization constant 0 of both stages: NEAR_PATH.
    d.vertex_spec.values = {near_path ? 1u : 0u};
    // Constant 1 of the fragment stage: the stress-suite mutant bits (fan_common.glsl).
    const std::uint32_t mutant_bits = (mutant.psi_no_tail ? 1u : 0u) | (mutant.plain_float_exp ? 2u : 0u) |
                                      (mutant.near_path_off ? 4u : 0u) | (mutant.far_cut_off ? 8u : 0u);
    // Constants 2 and 3: the far-plane cut and the psi tail (fan_common.glsl).
    d.fragment_spec.values = {near_path ? 1u : 0u, mutant_bits, (variant & kFarCut) ? 1u : 0u,
                              (variant & kPsiTail) ? 1u : 0u};
    d.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    d.color_formats = {color_format};
    d.premultiplied_blend = true;
    return vk::create_graphics_pipeline(*device, d);
}

// ------------------------------------------------------------------ build

Result<void> PtRenderer::Impl::upload_image(vk::Image& image, const void* data, VkDeviceSize bytes,
                                            VkImageLayout final_layout) {
    PTVK_TRY(vk::Buffer stage, vk::Buffer::create(*device, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, vk::MemoryUse::Upload,
                                                  "staging"));
    stage.write(data, bytes);
    PTVK_TRY(double ms, pool->run_once([&](VkCommandBuffer cmd) {
        vk::image_barrier(cmd, image.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                          VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0, VK_PIPELINE_STAGE_2_COPY_BIT,
                          VK_ACCESS_2_TRANSFER_WRITE_BIT);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {image.width(), image.height(), 1};
        vkCmdCopyBufferToImage(cmd, stage, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
        vk::image_barrier(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, final_layout,
                          VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    }));
    (void)ms;
    return success();
}

Result<void> PtRenderer::Impl::upload_tf(const TransferFunction& tf_in) {
    const TfTexels t = sample_tf_texels(tf_in, scalar_lo, scalar_hi);
    const std::uint32_t n = t.count();
    if (!tf_texture.handle() || tf_texture.width() != n) {
        PTVK_TRY(tf_texture, vk::Image::create(*device,
                                               {VK_IMAGE_TYPE_1D, VK_FORMAT_R32G32B32A32_SFLOAT, n, 1,
                                                VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT},
                                               "transfer_function"));
        if (set) set->write_sampled_image(sh::BIND_TF, tf_texture.view(), sampler);
    }
    // The zero-opacity runs of exactly these texels, for the classification.
    const VkDeviceSize runs_bytes = t.opaque_prefix.size() * 4;
    if (!tf_opaque.handle() || tf_opaque.size() != runs_bytes) {
        // The previous frame's classification may still read the old buffer.
        if (tf_opaque.handle()) device->wait_idle();
        PTVK_TRY(tf_opaque, vk::Buffer::create(*device, runs_bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                               vk::MemoryUse::Upload, "transfer_function"));
        if (set) set->write_buffer(sh::BIND_TF_OPAQUE, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, tf_opaque);
    }
    tf_opaque.write(t.opaque_prefix.data(), runs_bytes);
    tf_max_tau = 0.0f;
    for (std::uint32_t i = 0; i < n; ++i) tf_max_tau = std::max(tf_max_tau, t.rgba[4 * i + 3]);
    scene.tf = tf_in;
    return upload_image(tf_texture, t.rgba.data(), t.rgba.size() * sizeof(float), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
}

Result<void> PtRenderer::Impl::build(const TetMesh& mesh, const GltfScene* context) {
    const bool preint = scene.render.colouring == Colouring::Preintegrated;
    const bool gpu_sort = scene.render.sort == kGpuRadixSpec;
    // The device sort builds its draw commands on the device: it pulls.
    indexed = scene.render.draw == DrawPath::Indexed && !gpu_sort;
    // The pass graph of this scene. Resource names are what the passes
    // declare; nothing outside their union is created. With the device sort
    // the keys never leave the device: no readback, no CPU sort.
    passes = {{"classify", {"mesh", "cases", "frame", "tf_opaque"}, {"geom", "key", "counters"}}};
    if (indexed) {
        passes.back().writes.push_back("thick");
        passes.back().writes.push_back("case_words");
    }
    if (gpu_sort) {
        passes.push_back({"sort_gpu_radix", {"key"}, {"radix_buffers", "order", "draw_command"}});
    } else if (indexed) {
        passes.push_back({"readback_keys", {"key"}, {"key_readback"}});
        passes.push_back({"sort_cpu", {"key_readback", "case_words"}, {"index_stream"}});
    } else {
        passes.push_back({"readback_keys", {"key"}, {"key_readback"}});
        passes.push_back({"sort_cpu", {"key_readback"}, {"order", "draw_command"}});
    }
    // Opaque context geometry first: the fans blend over it and are cut by
    // its depth per fragment.
    const bool opaque = context && !context->meshes.empty();
    if (opaque) passes.push_back({"opaque_context", {"context_mesh", "frame"}, {"color", "opaque_depth"}});
    // What the fan draw's vertex stage reads: the index stream over the
    // precomputed vertices, or the order, the classification and the mesh.
    const std::vector<std::string> fan_inputs =
        indexed ? std::vector<std::string>{"index_stream", "thick", "mesh", "frame"}
                : std::vector<std::string>{"draw_command", "order", "mesh", "geom", "frame"};
    passes.push_back({std::string(preint ? "draw_fans_preintegrated" : "draw_fans_average") + (indexed ? "_indexed" : ""),
                      fan_inputs, {"color"}});
    passes.back().reads.push_back("tf");
    if (preint) passes.back().reads.push_back("psi");
    if (opaque) passes.back().reads.push_back("opaque_depth");
    if (scene.render.raster_baseline) {
        passes.push_back({"capture_fans", fan_inputs, {"capture"}});
        passes.push_back({"raster_baseline", {"capture", indexed ? "index_stream" : "draw_command"}, {"color"}});
    }
    for (const auto& p : passes) {
        resources.insert(p.reads.begin(), p.reads.end());
        resources.insert(p.writes.begin(), p.writes.end());
    }

    tet_count = static_cast<std::uint32_t>(mesh.tet_count());
    const std::uint32_t max_dim = device->limits().maxImageDimension2D;
    grid_w = std::min<std::uint32_t>(max_dim, static_cast<std::uint32_t>(std::ceil(std::sqrt(double(tet_count)))));
    grid_w = std::max(grid_w, 1u);
    grid_h = (tet_count + grid_w - 1) / grid_w;
    if (grid_h > max_dim)
        return Error{"the mesh has " + std::to_string(tet_count) + " tets, more than the " +
                     std::to_string(std::uint64_t(max_dim) * max_dim) + " a " + std::to_string(max_dim) +
                     "^2 classification image holds"};
    // Every per-tet array is bound as one storage buffer; the largest is the
    // 16-byte tet records (the device sort's are 4 bytes per key).
    const VkDeviceSize max_range = device->limits().maxStorageBufferRange;
    if (VkDeviceSize(tet_count) * sizeof(Tet) > max_range ||
        VkDeviceSize(mesh.vertex_count()) * 16 > max_range)
        return Error{"the mesh (" + std::to_string(tet_count) + " tets, " + std::to_string(mesh.vertex_count()) +
                     " vertices) needs storage buffers larger than the " + std::to_string(max_range) +
                     "-byte maxStorageBufferRange of '" + device->info().name + "'"};
    origin = mutant.no_recentre ? glm::dvec3(0.0) : mesh.bounds().center();
    vertex_count = static_cast<std::uint32_t>(mesh.vertex_count());
    if (indexed) {
        // Vertex ids of the index stream: V mesh vertices, T thick vertices
        // and 4 T near-plane corners (fan_indexed_vertex.glsl).
        const std::uint64_t ids = std::uint64_t(vertex_count) + 5ull * tet_count;
        if (ids > device->limits().maxDrawIndexedIndexValue)
            return Error{"the mesh (" + std::to_string(tet_count) + " tets, " + std::to_string(vertex_count) +
                         " vertices) needs " + std::to_string(ids) + " vertex ids in the indexed fan draw, more than the " +
                         std::to_string(device->limits().maxDrawIndexedIndexValue) + " '" + device->info().name +
                         "' allows; use render.draw = \"pull\""};
    }
    const auto domain = tf_domain(mesh.scalar_range());
    scalar_lo = domain[0];
    scalar_hi = domain[1];

    PTVK_TRY(auto p, vk::CommandPool::create(*device));
    pool = std::make_unique<vk::CommandPool>(std::move(p));
    PTVK_TRY(fence, vk::create_fence(*device));

    const VkBufferUsageFlags ssbo = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    auto upload_buffer = [&](vk::Buffer& dst, const void* data, VkDeviceSize bytes, VkBufferUsageFlags usage,
                             const std::string& purpose) -> Result<void> {
        PTVK_TRY(dst, vk::Buffer::create(*device, bytes, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                         vk::MemoryUse::DeviceLocal, purpose));
        PTVK_TRY(vk::Buffer stage, vk::Buffer::create(*device, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                                      vk::MemoryUse::Upload, "staging"));
        stage.write(data, bytes);
        PTVK_TRY(double ms, pool->run_once([&](VkCommandBuffer cmd) {
            VkBufferCopy region{0, 0, bytes};
            vkCmdCopyBuffer(cmd, stage, dst, 1, &region);
            vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                               VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_UNIFORM_READ_BIT);
        }));
        (void)ms;
        return success();
    };

    // Mesh: uploaded once. Positions are recentred in double first.
    {
        const std::vector<float> pos = to_device_positions(mesh, origin);
        const auto& sv = mesh.scalar();
        std::vector<float> v(mesh.vertex_count() * 4, 0.0f);
        // Scalars normalised to the TF domain in double, u = (s - lo) / (hi -
        // lo), then rounded once: a raw float scalar of 1e6 + x moves in
        // steps of 1/16, so a range of 1 at that offset would reach the TF in
        // 16 steps (the stress suite's "scalar offset 1e6, range 1").
        // PtFrame.tf_range maps u to the texture as the identity then.
        const double inv_range = 1.0 / (scalar_hi - scalar_lo);
        for (std::size_t i = 0; i < mesh.vertex_count(); ++i) {
            for (int k = 0; k < 3; ++k) v[4 * i + k] = pos[3 * i + k];
            const double si = i < sv.size() ? sv[i] : 0.0;
            v[4 * i + 3] = static_cast<float>(mutant.raw_scalars ? si : (si - scalar_lo) * inv_range);
        }
        PTVK_CHECK_OK(upload_buffer(vertices, v.data(), v.size() * sizeof(float), ssbo, "mesh"));
        // Degenerate tets (a repeated vertex, or zero volume by the double-
        // precision test the reference uses) are uploaded with all four ids
        // equal: their projection is a point, so the classification discards
        // them exactly. Classified in float, a flat tet seen from the side
        // would get a thickness of rounding noise instead of zero (the
        // stress suite's "only repeated-vertex tets" case).
        std::vector<Tet> device_tets = mesh.tets;
        for (Tet& t : device_tets)
            if (tet_degeneracy(mesh.positions, t) != Degeneracy::None) t = {t[0], t[0], t[0], t[0]};
        PTVK_CHECK_OK(upload_buffer(tets, device_tets.data(), device_tets.size() * sizeof(Tet), ssbo, "mesh"));
        // The indexed draw's CPU half names the tets' vertices in its stream.
        if (indexed) tets_host = std::move(device_tets);
    }
    {
        const auto table = build_case_table();
        std::uint32_t words[84] = {};
        std::copy(table.begin(), table.end(), words);
        PTVK_CHECK_OK(upload_buffer(cases, words, sizeof(words), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "cases"));
    }
    PTVK_TRY(frame, vk::Buffer::create(*device, sizeof(sh::PtFrame), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                       vk::MemoryUse::Upload, "frame"));
    PTVK_TRY(counters, vk::Buffer::create(*device, sh::PT_COUNTER_SLOTS * 4,
                                          VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                          vk::MemoryUse::Readback, "classify"));
    // The classification's colour attachments; the pulled draw reads geom
    // as a storage image, the sorts copy the keys out.
    const VkImageUsageFlags attachment = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    PTVK_TRY(geom, vk::Image::create(*device, {VK_IMAGE_TYPE_2D, VK_FORMAT_R32G32B32A32_SFLOAT, grid_w, grid_h,
                                               attachment | VK_IMAGE_USAGE_STORAGE_BIT}, "classify"));
    PTVK_TRY(key, vk::Image::create(*device, {VK_IMAGE_TYPE_2D, VK_FORMAT_R32_SFLOAT, grid_w, grid_h, attachment},
                                    "classify"));
    if (gpu_sort) {
        GpuRadixOptions go;
        go.capacity = tet_count;
        go.raw_capacity = grid_w * grid_h;  // the key image is copied whole
        go.draw_commands = true;
        PTVK_TRY(auto gs, GpuRadixSorter::create(*device, go));
        gpu_sorter = gs.get();
        sorter = std::move(gs);
        order_buffer = gpu_sorter->order();
        command_buffer = gpu_sorter->commands();
    } else if (indexed) {
        PTVK_TRY(key_readback, vk::Buffer::create(*device, VkDeviceSize(grid_w) * grid_h * 4,
                                                  VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback, "sort"));
        const VkImageUsageFlags thick_usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT;
        PTVK_TRY(thick_clip, vk::Image::create(*device, {VK_IMAGE_TYPE_2D, VK_FORMAT_R32G32B32A32_SFLOAT, grid_w, grid_h,
                                                         thick_usage}, "classify"));
        PTVK_TRY(thick_ray, vk::Image::create(*device, {VK_IMAGE_TYPE_2D, VK_FORMAT_R32G32B32A32_SFLOAT, grid_w, grid_h,
                                                        thick_usage}, "classify"));
        PTVK_TRY(case_image, vk::Image::create(*device, {VK_IMAGE_TYPE_2D, VK_FORMAT_R32_UINT, grid_w, grid_h,
                                                         VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT},
                                                "classify"));
        PTVK_TRY(case_words, vk::Buffer::create(*device, VkDeviceSize(grid_w) * grid_h * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                vk::MemoryUse::Readback, "sort"));
        PTVK_TRY(index_stream, vk::Buffer::create(*device, VkDeviceSize(tet_count) * kFanIndicesPerTet * 4,
                                                  VK_BUFFER_USAGE_INDEX_BUFFER_BIT, vk::MemoryUse::Upload, "draw"));
        case_host.resize(tet_count);
    } else {
        PTVK_TRY(key_readback, vk::Buffer::create(*device, VkDeviceSize(grid_w) * grid_h * 4,
                                                  VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback, "sort"));
        PTVK_TRY(order, vk::Buffer::create(*device, VkDeviceSize(tet_count) * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                           vk::MemoryUse::Upload, "sort"));
        const std::uint32_t chunks = (tet_count + sh::PT_FAN_CHUNK - 1) / sh::PT_FAN_CHUNK;
        PTVK_TRY(commands, vk::Buffer::create(*device, VkDeviceSize(chunks) * sizeof(VkDrawIndexedIndirectCommand),
                                              VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT, vk::MemoryUse::Upload, "draw"));
        order_buffer = order;
        command_buffer = commands;
    }
    // Pulled fans: indexed indirect draws, one per chunk of PT_FAN_CHUNK
    // tets, all replaying one static uint16 index pattern (see fan.vert).
    if (!indexed) {
        const std::uint32_t pattern_tets = std::min(tet_count, sh::PT_FAN_CHUNK);
        std::vector<std::uint16_t> idx;
        idx.reserve(std::size_t(pattern_tets) * sh::PT_FAN_INDICES);
        for (std::uint32_t i = 0; i < pattern_tets; ++i)
            for (std::uint32_t k = 0; k < 4; ++k) {
                // (0,1,2) (0,2,3) (0,3,4) (0,4,1): a closed fan over 5 slots.
                const std::uint32_t base = i * sh::PT_FAN_SLOTS;
                idx.push_back(static_cast<std::uint16_t>(base));
                idx.push_back(static_cast<std::uint16_t>(base + 1 + k));
                idx.push_back(static_cast<std::uint16_t>(base + 1 + (k + 1) % 4));
            }
        PTVK_CHECK_OK(upload_buffer(fan_indices, idx.data(), idx.size() * 2, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "draw"));
    }
    color_format = scene.render.framebuffer == FramebufferFormat::Rgba32f ? VK_FORMAT_R32G32B32A32_SFLOAT
                                                                          : VK_FORMAT_R16G16B16A16_SFLOAT;
    PTVK_TRY(color, vk::Image::create(*device,
                                      {VK_IMAGE_TYPE_2D, color_format, scene.image.width, scene.image.height,
                                       VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT},
                                      "framebuffer"));
    // Linear filtering of R32F (psi) and RGBA32F (TF) is optional in Vulkan:
    // without it the samplers would silently read garbage or nearest texels.
    for (auto [fmt, what] : {std::pair{VK_FORMAT_R32G32B32A32_SFLOAT, "RGBA32F (transfer function texture)"},
                             std::pair{VK_FORMAT_R32_SFLOAT, "R32F (psi table)"}}) {
        if (fmt == VK_FORMAT_R32_SFLOAT && !uses("psi")) continue;
        VkFormatProperties fp{};
        vkGetPhysicalDeviceFormatProperties(device->physical(), fmt, &fp);
        if (!(fp.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT))
            return Error{"'" + device->info().name + "' cannot filter " + what +
                         " images linearly (VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT, optional in Vulkan); "
                         "PT needs it"};
    }
    PTVK_TRY(sampler, vk::create_linear_clamp_sampler(*device));
    if (opaque) {
        // All meshes in one buffer pair, recentred like the tet mesh (in
        // double, then float), vec4 position + vec4 normal per vertex.
        std::vector<float> v;
        std::vector<std::uint32_t> idx;
        for (const GltfMesh& gm : context->meshes) {
            const auto base = static_cast<std::uint32_t>(v.size() / 8);
            for (std::size_t i = 0; i < gm.positions.size(); ++i) {
                const glm::dvec3 q = gm.positions[i] - origin;
                const glm::dvec3 n = i < gm.normals.size() ? gm.normals[i] : glm::dvec3(0, 0, 1);
                v.insert(v.end(), {float(q.x), float(q.y), float(q.z), 1.0f, float(n.x), float(n.y), float(n.z), 0.0f});
            }
            opaque_draws.push_back({static_cast<std::uint32_t>(idx.size()), static_cast<std::uint32_t>(gm.indices.size()),
                                    glm::vec4(gm.base_colour)});
            for (std::uint32_t i : gm.indices) idx.push_back(base + i);
        }
        if (v.empty() || idx.empty()) return Error{"the glTF context has no triangles to draw"};
        if (VkDeviceSize(v.size()) * 4 > max_range)
            return Error{"the glTF context geometry needs a storage buffer larger than maxStorageBufferRange"};
        PTVK_CHECK_OK(upload_buffer(opaque_vertices, v.data(), v.size() * 4, ssbo, "context"));
        PTVK_CHECK_OK(upload_buffer(opaque_indices, idx.data(), idx.size() * 4, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "context"));
        PTVK_TRY(opaque_depth, vk::Image::create(*device,
                                                 {VK_IMAGE_TYPE_2D, VK_FORMAT_D32_SFLOAT, scene.image.width,
                                                  scene.image.height,
                                                  VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT},
                                                 "context"));
        // texelFetch only, and D32 need not support linear filtering.
        PTVK_TRY(depth_sampler, vk::create_nearest_clamp_sampler(*device));
    }

    // The classification images live in GENERAL: written as colour
    // attachments, read as storage images and by copies.
    PTVK_TRY(double ms0, pool->run_once([&](VkCommandBuffer cmd) {
        for (VkImage im : classification_images())
            vk::image_barrier(cmd, im, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_NONE, 0,
                              VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    }));
    (void)ms0;

    // Descriptor set: the bindings of the selected passes only.
    const VkShaderStageFlags all = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;
    bindings = {{sh::BIND_VERTICES, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, all},
                {sh::BIND_TETS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, all},
                {sh::BIND_CASES, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, all},
                {sh::BIND_GEOM, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, all},
                {sh::BIND_TF, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, all},
                {sh::BIND_TF_OPAQUE, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, all},
                {sh::BIND_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, all},
                {sh::BIND_COUNTERS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, all}};
    if (uses("order")) bindings.push_back({sh::BIND_ORDER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, all});
    if (uses("thick")) {
        bindings.push_back({sh::BIND_THICK, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, all});
        bindings.push_back({sh::BIND_THICK_RAY, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, all});
    }
    if (uses("psi")) bindings.push_back({sh::BIND_PSI, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, all});
    if (uses("capture")) bindings.push_back({sh::BIND_CAPTURE, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, all});
    if (opaque) {
        bindings.push_back({sh::BIND_OPAQUE_VERTICES, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, all});
        bindings.push_back({sh::BIND_OPAQUE_DEPTH, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, all});
    }
    PTVK_TRY(set_layout, vk::create_set_layout(*device, bindings));
    PTVK_TRY(auto ds, vk::DescriptorSet::create(*device, set_layout, bindings));
    set = std::make_unique<vk::DescriptorSet>(std::move(ds));

    PTVK_CHECK_OK(upload_tf(scene.tf));
    if (uses("psi")) {
        const PsiTable psi(scene.render.psi_size);
        const std::uint32_t n = psi.size();
        PTVK_TRY(psi_texture, vk::Image::create(*device,
                                                {VK_IMAGE_TYPE_2D, VK_FORMAT_R32_SFLOAT, n, n,
                                                 VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT},
                                                "psi_table"));
        // Row-major [front][back]: image row y = front, column x = back,
        // exactly as fan_common.glsl samples it (PTINT transposes this,
        // which the stress suite's psi_transposed mutant reproduces).
        std::vector<float> texels = psi.data();
        if (mutant.psi_transposed)
            for (std::uint32_t i = 0; i < n; ++i)
                for (std::uint32_t j = 0; j < n; ++j) texels[std::size_t(i) * n + j] = psi.at(j, i);
        PTVK_CHECK_OK(upload_image(psi_texture, texels.data(), texels.size() * sizeof(float),
                                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL));
        set->write_sampled_image(sh::BIND_PSI, psi_texture.view(), sampler);
    }
    const VkDescriptorType sb = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ub = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    set->write_buffer(sh::BIND_VERTICES, sb, vertices);
    set->write_buffer(sh::BIND_TETS, sb, tets);
    set->write_buffer(sh::BIND_CASES, ub, cases);
    set->write_buffer(sh::BIND_FRAME, ub, frame);
    set->write_buffer(sh::BIND_COUNTERS, sb, counters);
    if (uses("order")) set->write_buffer(sh::BIND_ORDER, sb, order_buffer);
    if (uses("thick")) {
        set->write_storage_image(sh::BIND_THICK, thick_clip.view());
        set->write_storage_image(sh::BIND_THICK_RAY, thick_ray.view());
    }
    set->write_buffer(sh::BIND_TF_OPAQUE, sb, tf_opaque);
    if (uses("capture")) {
        // One clip position per vertex id of the draw (fan slots, or the
        // indexed draw's mesh, thick and near-plane ids).
        const VkDeviceSize ids = indexed ? VkDeviceSize(vertex_count) + 5ull * tet_count
                                         : VkDeviceSize(tet_count) * sh::PT_FAN_SLOTS;
        PTVK_TRY(capture, vk::Buffer::create(*device, ids * 16,
                                             VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                             vk::MemoryUse::DeviceLocal, "baseline"));
        set->write_buffer(sh::BIND_CAPTURE, sb, capture);
    }
    if (opaque) {
        set->write_buffer(sh::BIND_OPAQUE_VERTICES, sb, opaque_vertices);
        set->write_sampled_image(sh::BIND_OPAQUE_DEPTH, opaque_depth.view(), depth_sampler);
    }
    set->write_storage_image(sh::BIND_GEOM, geom.view());
    set->write_sampled_image(sh::BIND_TF, tf_texture.view(), sampler);

    VkDescriptorSetLayout layouts[] = {set_layout};
    // The opaque pass pushes each mesh's base colour.
    PTVK_TRY(layout, vk::create_pipeline_layout(*device, layouts, opaque ? 16u : 0u));
    {
        vk::GraphicsPipelineDesc d;
        d.name = "classify";
        d.layout = layout;
        d.vertex_shader = "classify.vert";
        d.fragment_shader = indexed ? "classify_thick.frag" : "classify.frag";
        float tol = static_cast<float>(scene.render.zero_tolerance);
        std::uint32_t bits;
        std::memcpy(&bits, &tol, 4);
        // Per-subgroup class counts where fragment subgroups have ballots.
        const auto& di = device->info();
        const bool subgroup_counts = (di.subgroup_stages & VK_SHADER_STAGE_FRAGMENT_BIT) &&
                                     (di.subgroup_ops & VK_SUBGROUP_FEATURE_BALLOT_BIT);
        // Constants: 0 the zero tolerance, 1 the stress-suite mutant bits, 2
        // per-subgroup counting.
        d.fragment_spec.values = {bits,
                                  (mutant.zero_tolerance_s2 ? 1u : 0u) | (mutant.thickness_from_positions ? 2u : 0u),
                                  subgroup_counts ? 1u : 0u};
        d.color_formats = {VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_R32_SFLOAT};
        if (indexed)
            d.color_formats.insert(d.color_formats.end(),
                                   {VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_R32_UINT});
        PTVK_TRY(classify_pipeline, vk::create_graphics_pipeline(*device, d));
    }
    local_bounds = {mesh.bounds().min - origin, mesh.bounds().max - origin};
    // The variant a frame with neither near-plane tets nor a far cut uses.
    {
        const double tau = double(tf_max_tau) * scene.tf.opacity_scale;
        const bool tail = preint && 2.0 * tau * local_bounds.diagonal() > 40.0;
        PTVK_TRY(draw_variants[tail ? kPsiTail : 0u], make_draw_pipeline(tail ? kPsiTail : 0u));
    }
    if (opaque) {
        vk::GraphicsPipelineDesc d;
        d.name = "opaque_context";
        d.layout = layout;
        d.vertex_shader = "opaque.vert";
        d.fragment_shader = "opaque.frag";
        d.color_formats = {color_format};
        d.depth_format = VK_FORMAT_D32_SFLOAT;
        d.depth_test = true;
        d.depth_write = true;
        PTVK_TRY(opaque_pipeline, vk::create_graphics_pipeline(*device, d));
    }
    if (uses("capture")) {
        if (!device->features().vertexPipelineStoresAndAtomics)
            return Error{"the raster baseline needs vertexPipelineStoresAndAtomics, which '" + device->info().name +
                         "' lacks"};
        vk::GraphicsPipelineDesc d;
        d.name = "capture_fans";
        d.layout = layout;
        d.vertex_shader = indexed ? "fan_indexed_capture.vert" : "fan_capture.vert";
        d.fragment_shader = preint ? "fan_preint.frag" : "fan_average.frag";
        d.vertex_spec.values = {1u};  // NEAR_PATH: capture whatever the frame had
        d.fragment_spec.values = {1u};
        d.color_formats = {color_format};
        d.premultiplied_blend = true;
        PTVK_TRY(capture_pipeline, vk::create_graphics_pipeline(*device, d));
        d.name = "raster_baseline";
        d.vertex_shader = "baseline.vert";
        d.fragment_shader = "baseline.frag";
        d.vertex_spec.values.clear();
        d.fragment_spec.values.clear();
        d.vertex_stride = 16;
        PTVK_TRY(baseline_pipeline, vk::create_graphics_pipeline(*device, d));
    }
    PTVK_TRY(cmd_classify, pool->allocate());
    PTVK_TRY(cmd_draw, pool->allocate());
    if (gpu_sort) {
        PTVK_TRY(cmd_sort, pool->allocate());
    }
    PTVK_TRY(auto q, vk::TimestampQueries::create(*device, 4));
    queries = std::make_unique<vk::TimestampQueries>(std::move(q));

    if (!gpu_sort) {
        PTVK_TRY(sorter, make_sorter(scene.render.sort));
    }
    if (!gpu_sort) {
        keys_host.resize(tet_count);
        order_host.reserve(tet_count);
    }
    return success();
}

// CPU sorters: read the keys back, sort, write the order and the draw
// commands into mapped memory.
Result<void> PtRenderer::Impl::sort_on_cpu(FrameStats& st, shared::PtFrame& f, std::uint32_t& draws) {
    auto t0 = Clock::now();
    key_readback.read(keys_host.data(), VkDeviceSize(tet_count) * 4);
    if (indexed) {
        // The indexed classification counts nothing on the device: its case
        // words (class bits, or the slot of a tet left out) are read here.
        case_words.read(case_host.data(), VkDeviceSize(tet_count) * 4);  // the first tet_count texels
        st.per_class = {};
        for (const std::uint32_t w : case_host) ++st.per_class[w & sh::PT_CLASS_MASK];
    } else {
        counters.read(st.per_class.data(), sizeof(st.per_class));
    }
    st.readback_ms = ms_since(t0);
    t0 = Clock::now();
    sorter->sort(keys_host, order_host);
    // Stress-suite mutant: one bucket, i.e. the visible tets in index order.
    if (mutant.one_bucket_sort) std::sort(order_host.begin(), order_host.end());
    if (mutant.reversed_sort) std::reverse(order_host.begin(), order_host.end());
    st.sort_ms = ms_since(t0);
    st.sorter = std::string(sorter->name());
    st.visible = static_cast<std::uint32_t>(order_host.size());
    t0 = Clock::now();
    if (indexed) {
        // The frame's triangles in draw order (FanIndexStream.hpp).
        auto* out = static_cast<std::uint32_t*>(index_stream.mapped());
        index_count = write_fan_indices(order_host, case_host.data(), tets_host, vertex_count, out);
        index_stream.flush();
        f.visible_count = st.visible;
        frame.write(&f, sizeof(f));
        st.upload_ms = ms_since(t0);
        return success();
    }
    if (!order_host.empty()) order.write(order_host.data(), order_host.size() * 4);
    draws = 0;
    for (std::uint32_t first = 0; first < st.visible; first += sh::PT_FAN_CHUNK, ++draws) {
        const std::uint32_t n = std::min(sh::PT_FAN_CHUNK, st.visible - first);
        const VkDrawIndexedIndirectCommand c{n * sh::PT_FAN_INDICES, 1u, 0u,
                                             static_cast<std::int32_t>(first * sh::PT_FAN_SLOTS), 0u};
        commands.write(&c, sizeof(c), VkDeviceSize(draws) * sizeof(c));
    }
    f.visible_count = st.visible;
    frame.write(&f, sizeof(f));
    st.upload_ms = ms_since(t0);
    return success();
}

// ------------------------------------------------------------------ frame

Result<FrameStats> PtRenderer::render(const CameraState& cam) {
    Impl& m = *impl_;
    FrameStats st;
    const auto t_frame = Clock::now();

    sh::PtFrame f{};
    auto put = [](sh::mat4& dst, const glm::dmat4& src) {
        for (int c = 0; c < 4; ++c)
            dst.c[c] = {float(src[c][0]), float(src[c][1]), float(src[c][2]), float(src[c][3])};
    };
    put(f.view, cam.view);
    put(f.proj, cam.proj);
    put(f.view_proj, cam.proj * cam.view);
    f.eye_ortho = {float(cam.eye.x), float(cam.eye.y), float(cam.eye.z), cam.ortho ? 1.0f : 0.0f};
    const auto tf = m.scene.tf;
    // Scalars arrive normalised to [0, 1] of the TF domain (build()); the
    // raw_scalars mutant uploads them raw and normalises here, in float.
    f.tf_range = m.mutant.raw_scalars
                     ? sh::vec4{float(m.scalar_lo), float(1.0 / (m.scalar_hi - m.scalar_lo)), float(tf.opacity_scale), 0.0f}
                     : sh::vec4{0.0f, 1.0f, float(tf.opacity_scale), 0.0f};
    f.tf_texcoord = {float(double(tf.resolution - 1) / tf.resolution), float(0.5 / tf.resolution), 0.0f, 0.0f};
    // Transparent tets: a margin of one texel (classify_common.glsl).
    f.tf_cull = {float(tf.resolution - 1), m.scene.render.cull_transparent ? 1.0f : 0.0f, 1.0f, 0.0f};
    f.vertex_count = m.vertex_count;
    f.tet_count = m.tet_count;
    f.grid_width = m.grid_w;
    f.visible_count = 0;
    f.psi_size = m.scene.render.psi_size;
    f.clip_planes = {float(cam.near_plane), float(cam.far_plane), 0.0f, 0.0f};
    f.pixel_ray = {float(2.0 / m.scene.image.width), float(2.0 / m.scene.image.height), 0.0f, 0.0f};
    if (!cam.ortho)
        f.ray_offset = {float(cam.proj[2][0]), float(cam.proj[2][1]), float(1.0 / cam.proj[0][0]),
                        float(1.0 / cam.proj[1][1])};
    m.frame.write(&f, sizeof(f));

    // ---- submit 1: classify, then copy the keys out.
    VkCommandBuffer cmd = m.cmd_classify;
    PTVK_VK_CHECK(vkResetCommandBuffer(cmd, 0));
    vk::begin_commands(cmd);
    m.queries->reset(cmd);
    vkCmdFillBuffer(cmd, m.counters, 0, VK_WHOLE_SIZE, 0);
    // Previous frame's readers of the classification images and counters
    // (vertex and compute shaders, copies, the host) before this frame's
    // attachment writes and counter atomics.
    vk::memory_barrier(cmd,
                       VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
                           VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_CLEAR_BIT,
                       VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT,
                       VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                       VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT |
                           VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    m.queries->write(cmd, 0, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT);
    m.record_classify(cmd);
    m.queries->write(cmd, 1, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT);
    // Attachments and counters to the copies, the host and the draw's
    // vertex stage (which reads geom or the thick vertex).
    vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                       VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_HOST_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT,
                       VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_HOST_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    {
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {m.grid_w, m.grid_h, 1};
        // The device sort reads the keys where they are copied; the CPU
        // sorters read them (and the indexed draw its case words) from
        // mapped memory.
        std::vector<VkImage> copied{m.key.handle()};
        if (m.indexed) copied.push_back(m.case_image.handle());
        vk::to_transfer_source(cmd, copied, true);
        vkCmdCopyImageToBuffer(cmd, m.key.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               m.gpu_sorter ? m.gpu_sorter->raw_keys() : m.key_readback.handle(), 1, &region);
        if (m.indexed)
            vkCmdCopyImageToBuffer(cmd, m.case_image.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                   m.case_words.handle(), 1, &region);
        vk::to_transfer_source(cmd, copied, false);
    }
    if (m.gpu_sorter)
        vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    else
        vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    vk::end_commands(cmd);
    st.classify_submit_ms = vk::submit_and_wait(*m.device, cmd, m.fence);
    PTVK_TRY(st.classify_ms, m.queries->elapsed_ms(0, 1));

    std::uint32_t draws = 0;
    if (m.gpu_sorter) {
        // ---- submit 2 (device sort): keys -> order -> draw commands, with
        // nothing read back but the counters. Its own submission so the
        // CPU clock times it (lavapipe's timestamps miss compute).
        cmd = m.cmd_sort;
        PTVK_VK_CHECK(vkResetCommandBuffer(cmd, 0));
        vk::begin_commands(cmd);
        m.gpu_sorter->record(cmd, m.tet_count);
        vk::end_commands(cmd);
        st.sort_ms = vk::submit_and_wait(*m.device, cmd, m.fence);
        m.counters.read(st.per_class.data(), sizeof(st.per_class));
        st.visible = m.gpu_sorter->visible_count();
        st.sorter = std::string(m.gpu_sorter->name());
        // Every chunk: those past the visible tets have zero indices.
        draws = (m.tet_count + sh::PT_FAN_CHUNK - 1) / sh::PT_FAN_CHUNK;
    } else {
        PTVK_CHECK_OK(m.sort_on_cpu(st, f, draws));
    }

    PTVK_TRY(VkPipeline fan_pipeline, m.draw_pipeline_for(m.frame_variant(cam, st.per_class[5])));

    // ---- last submit: draw the fans.
    cmd = m.cmd_draw;
    PTVK_VK_CHECK(vkResetCommandBuffer(cmd, 0));
    vk::begin_commands(cmd);
    m.queries->reset(cmd);
    vk::image_barrier(cmd, m.color.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                      VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, 0,
                      VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                      VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
    m.queries->write(cmd, 2, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT);
    m.last_draws = draws;
    if (m.uses("opaque_depth")) m.record_opaque(cmd);
    m.record_fan_draw(cmd, fan_pipeline, false);
    m.queries->write(cmd, 3, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT);
    vk::end_commands(cmd);
    const double submit2 = vk::submit_and_wait(*m.device, cmd, m.fence);
    PTVK_TRY(st.draw_ms, m.queries->elapsed_ms(2, 3));
    st.draw_submit_ms = submit2;
    st.total_ms = ms_since(t_frame);
    st.draw_path = m.indexed ? "indexed" : "pull";
    m.color_valid = true;
    return st;
}

Result<double> PtRenderer::render_raster_baseline() {
    Impl& m = *impl_;
    if (!m.uses("capture")) return Error{"the raster baseline needs render.raster_baseline = true in the scene"};
    if (!m.color_valid) return Error{"render_raster_baseline: call render() first"};
    // Capture the fan vertices of the last frame, then time the trivial
    // redraw alone: its own submission, timed by the CPU clock around submit
    // and wait (compare with FrameStats::draw_submit_ms, timed the same way).
    PTVK_TRY(double capture_ms, m.pool->run_once([&](VkCommandBuffer cmd) {
        m.record_fan_draw(cmd, m.capture_pipeline, false);
        vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                           VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                           VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
                               VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
    }));
    (void)capture_ms;
    return m.pool->run_once([&](VkCommandBuffer cmd) { m.record_fan_draw(cmd, m.baseline_pipeline, true); });
}

Result<std::vector<float>> PtRenderer::read_image() {
    Impl& m = *impl_;
    if (!m.color_valid) return Error{"read_image: nothing rendered yet"};
    const std::uint32_t w = m.color.width(), h = m.color.height();
    const std::uint32_t texel = vk::format_bytes(m.color_format);
    if (!m.color_readback.handle()) {
        PTVK_TRY(m.color_readback, vk::Buffer::create(*m.device, VkDeviceSize(w) * h * texel,
                                                      VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback,
                                                      "image_readback"));
    }
    PTVK_TRY(double ms, m.pool->run_once([&](VkCommandBuffer cmd) {
        vk::image_barrier(cmd, m.color.handle(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                          VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                          VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                          VK_ACCESS_2_TRANSFER_READ_BIT);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {w, h, 1};
        vkCmdCopyImageToBuffer(cmd, m.color.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, m.color_readback, 1, &region);
        vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    }));
    (void)ms;
    m.color_valid = false;  // the image is now in TRANSFER_SRC; the next frame re-clears it
    std::vector<float> out(std::size_t(w) * h * 4);
    if (m.color_format == VK_FORMAT_R32G32B32A32_SFLOAT) {
        m.color_readback.read(out.data(), out.size() * 4);
    } else {
        std::vector<std::uint16_t> half(out.size());
        m.color_readback.read(half.data(), half.size() * 2);
        for (std::size_t i = 0; i < half.size(); ++i) {
            // IEEE half -> float.
            const std::uint32_t hbits = half[i];
            const std::uint32_t sign = (hbits & 0x8000u) << 16, exp = (hbits >> 10) & 0x1f, man = hbits & 0x3ff;
            float v;
            if (exp == 0) v = std::ldexp(float(man), -24);
            else if (exp == 31) v = man ? NAN : INFINITY;
            else v = std::ldexp(float(man | 0x400), int(exp) - 25);
            std::uint32_t bits;
            std::memcpy(&bits, &v, 4);
            bits |= sign;
            std::memcpy(&out[i], &bits, 4);
        }
    }
    return out;
}

Result<PtRenderer::Classification> PtRenderer::read_classification() {
    Impl& m = *impl_;
    Classification c;
    const VkDeviceSize texels = VkDeviceSize(m.grid_w) * m.grid_h;
    PTVK_TRY(vk::Buffer buf, vk::Buffer::create(*m.device, texels * 20, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                vk::MemoryUse::Readback, "test_readback"));
    PTVK_TRY(double ms, m.pool->run_once([&](VkCommandBuffer cmd) {
        // The images stay in GENERAL (see build()).
        vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT,
                           VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                           VK_ACCESS_2_TRANSFER_READ_BIT);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {m.grid_w, m.grid_h, 1};
        const std::vector<VkImage> copied{m.geom.handle(), m.key.handle()};
        vk::to_transfer_source(cmd, copied, true);
        vkCmdCopyImageToBuffer(cmd, m.geom.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buf, 1, &region);
        region.bufferOffset = texels * 16;
        vkCmdCopyImageToBuffer(cmd, m.key.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buf, 1, &region);
        vk::to_transfer_source(cmd, copied, false);
        vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_TRANSFER_READ_BIT,
                           VK_PIPELINE_STAGE_2_HOST_BIT | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                           VK_ACCESS_2_HOST_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    }));
    (void)ms;
    c.geom.resize(std::size_t(m.tet_count) * 4);
    c.keys.resize(m.tet_count);
    buf.read(c.geom.data(), c.geom.size() * 4);
    buf.read(c.keys.data(), c.keys.size() * 4, texels * 16);
    return c;
}

Result<void> PtRenderer::set_transfer_function(const TransferFunction& tf) { return impl_->upload_tf(tf); }
Sorter& PtRenderer::sorter() { return *impl_->sorter; }
void PtRenderer::set_moving(bool moving) { impl_->sorter->set_moving(moving); }
const std::vector<PassInfo>& PtRenderer::passes() const { return impl_->passes; }
std::vector<std::string> PtRenderer::resource_names() const { return {impl_->resources.begin(), impl_->resources.end()}; }
glm::dvec3 PtRenderer::origin() const { return impl_->origin; }
std::uint32_t PtRenderer::width() const { return impl_->scene.image.width; }
std::uint32_t PtRenderer::height() const { return impl_->scene.image.height; }

PtRenderer::PtRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
PtRenderer::~PtRenderer() {
    if (impl_ && impl_->device) impl_->device->wait_idle();
}

Result<std::unique_ptr<PtRenderer>> PtRenderer::create(vk::Device& device, const TetMesh& mesh, const Scene& scene,
                                                      const GltfScene* context, const PtMutant& mutant) {
    auto impl = std::make_unique<Impl>();
    impl->device = &device;
    impl->scene = scene;
    impl->mutant = mutant;
    if (mesh.tet_count() == 0) return Error{"the mesh has no tets"};
    if (mesh.tet_count() > 0xffffffffull / 2) return Error{"too many tets for 32-bit indices"};
    PTVK_CHECK_OK(impl->build(mesh, context));
    return std::unique_ptr<PtRenderer>(new PtRenderer(std::move(impl)));
}

}  // namespace ptvk
