#include "render/ClassifyPass.hpp"

#include "pt/SharedLayout.hpp"
#include "render/GridDraw.hpp"
#include "vk/Sync.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace ptvk {

namespace sh = shared;
using R = RenderResource;

PassDecl ClassifyPass::declare(DrawPath draw) {
    // The indexed draw reads the thick vertex; the silhouette's record
    // gather makes it from geom (DrawRecordPass). Both read the case words.
    std::vector<R> writes{R::Geom, R::Key, R::Counters};
    if (draw == DrawPath::Indexed) writes.push_back(R::Thick);
    if (draw != DrawPath::Pull) writes.push_back(R::CaseWords);
    return {"classify", {R::Mesh, R::Cases, R::Frame, R::TfOpaque}, std::move(writes)};
}

Result<ClassifyPass> ClassifyPass::create(const PassContext& ctx) {
    ClassifyPass c;
    c.grid_w_ = ctx.grid_w;
    c.grid_h_ = ctx.grid_h;
    c.thick_ = ctx.uses(R::Thick);
    c.case_words_ = ctx.uses(R::CaseWords);
    vk::Device& dev = ctx.dev();
    PTVK_TRY(c.counters_, vk::Buffer::create(dev, sh::PT_COUNTER_SLOTS * 4,
                                             VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                             vk::MemoryUse::Readback, "classify"));
    // The colour attachments; the pulled draw reads geom as a storage image,
    // the sorts copy the keys out, the indexed draw reads the thick vertex.
    const VkImageUsageFlags attachment = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    const auto image = [&](vk::Image& out, VkFormat format, VkImageUsageFlags usage, bool host = false) -> Result<void> {
        PTVK_TRY(out,
                 vk::Image::create(dev, {VK_IMAGE_TYPE_2D, format, c.grid_w_, c.grid_h_, usage, host}, "classify"));
        return success();
    };
    PTVK_CHECK_OK(image(c.geom_, VK_FORMAT_R32G32B32A32_SFLOAT, attachment | VK_IMAGE_USAGE_STORAGE_BIT));
    // The CPU sort reads the keys and case words in place where it can.
    PTVK_CHECK_OK(image(c.key_, VK_FORMAT_R32_SFLOAT, attachment, ctx.mapped_readback));
    if (c.thick_) {
        const VkImageUsageFlags thick = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT;
        PTVK_CHECK_OK(image(c.thick_clip_, VK_FORMAT_R32G32B32A32_SFLOAT, thick));
        PTVK_CHECK_OK(image(c.thick_ray_, VK_FORMAT_R32G32B32A32_SFLOAT, thick));
    }
    if (c.case_words_) PTVK_CHECK_OK(image(c.case_image_, VK_FORMAT_R32_UINT, attachment, ctx.mapped_readback));
    // The images live in GENERAL: written as colour attachments, read as
    // storage images and by copies.
    PTVK_TRY(double ms, ctx.pool->run_once([&](VkCommandBuffer cmd) {
        for (VkImage im : c.images())
            vk::image_barrier(cmd, im, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_NONE, 0,
                              VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    }));
    (void)ms;
    return c;
}

// In attachment order (classify_common.glsl's outputs).
std::vector<VkImage> ClassifyPass::images() const {
    std::vector<VkImage> v{geom_.handle(), key_.handle()};
    if (thick_) v.insert(v.end(), {thick_clip_.handle(), thick_ray_.handle()});
    if (case_words_) v.push_back(case_image_.handle());
    return v;
}

std::vector<VkImageView> ClassifyPass::views() const {
    std::vector<VkImageView> v{geom_.view(), key_.view()};
    if (thick_) v.insert(v.end(), {thick_clip_.view(), thick_ray_.view()});
    if (case_words_) v.push_back(case_image_.view());
    return v;
}

void ClassifyPass::add_bindings(std::vector<vk::Binding>& out) const {
    out.push_back({sh::BIND_GEOM, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, kAllStages});
    out.push_back({sh::BIND_COUNTERS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kAllStages});
    if (thick_) {
        out.push_back({sh::BIND_THICK, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, kAllStages});
        out.push_back({sh::BIND_THICK_RAY, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, kAllStages});
    }
}

void ClassifyPass::write_descriptors(vk::DescriptorSet& set) const {
    set.write_storage_image(sh::BIND_GEOM, geom_.view());
    set.write_buffer(sh::BIND_COUNTERS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, counters_);
    if (thick_) {
        set.write_storage_image(sh::BIND_THICK, thick_clip_.view());
        set.write_storage_image(sh::BIND_THICK_RAY, thick_ray_.view());
    }
}

Result<void> ClassifyPass::create_pipeline(const PassContext& ctx, VkPipelineLayout layout, bool tf_cull) {
    layout_ = layout;
    return prepare(ctx, tf_cull);
}

Result<void> ClassifyPass::prepare(const PassContext& ctx, bool tf_cull) {
    if (pipelines_[tf_cull].handle()) return success();
    vk::GraphicsPipelineDesc d;
    d.name = tf_cull ? "classify" : "classify_opaque_tf";
    d.layout = layout_;
    d.vertex_shader = "classify.vert";
    d.fragment_shader = thick_ ? "classify_thick.frag" : case_words_ ? "classify_case.frag" : "classify.frag";
    const float tol = static_cast<float>(ctx.scene->render.zero_tolerance);
    std::uint32_t tol_bits;
    std::memcpy(&tol_bits, &tol, 4);
    // Per-subgroup class counts where fragment subgroups have ballots.
    const auto& di = ctx.dev().info();
    const bool subgroup_counts =
        (di.subgroup_stages & VK_SHADER_STAGE_FRAGMENT_BIT) && (di.subgroup_ops & VK_SUBGROUP_FEATURE_BALLOT_BIT);
    // Constants: 0 the zero tolerance, 1 the stress-suite mutant bits, 2
    // per-subgroup counting, 3 the transparency test, 4 the sliver-fan test
    // (only the silhouette draw reads it).
    const std::uint32_t mutant_bits =
        (ctx.mutant.zero_tolerance_s2 ? 1u : 0u) | (ctx.mutant.thickness_from_positions ? 2u : 0u);
    const bool sliver_fans = ctx.draw == DrawPath::Silhouette;
    d.fragment_spec.values = {tol_bits, mutant_bits, subgroup_counts ? 1u : 0u, tf_cull ? 1u : 0u,
                              sliver_fans ? 1u : 0u};
    d.color_formats = {VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_R32_SFLOAT};
    if (thick_) d.color_formats.insert(d.color_formats.end(), {VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_R32G32B32A32_SFLOAT});
    if (case_words_) d.color_formats.push_back(VK_FORMAT_R32_UINT);
    PTVK_TRY(pipelines_[tf_cull], vk::create_graphics_pipeline(ctx.dev(), d));
    return success();
}

void ClassifyPass::record_setup(VkCommandBuffer cmd) const {
    vkCmdFillBuffer(cmd, counters_, 0, VK_WHOLE_SIZE, 0);
    // The previous frame's readers of the images and counters (vertex and
    // compute shaders, copies, the host) before this frame's attachment
    // writes and counter atomics.
    vk::memory_barrier(cmd,
                       VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
                           VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_CLEAR_BIT,
                       VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT,
                       VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                       VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT |
                           VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
}

void ClassifyPass::record(VkCommandBuffer cmd, const SharedSet& set, std::uint32_t count, bool tf_cull) const {
    // One fragment per tet over the rows that hold them (every texel of a
    // tet is written; the tail past the last tet is never read).
    const std::vector<VkImageView> outs = views();
    record_grid_draw(cmd, outs, grid_w_, rows_for(count), pipelines_[tf_cull], set);
}

void ClassifyPass::record_done(VkCommandBuffer cmd) const {
    vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                       VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_HOST_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT,
                       VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_HOST_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
}

Result<void> ClassifyPass::read_back(const PassContext& ctx, std::vector<float>& geom, std::vector<float>& keys) const {
    const VkDeviceSize texels = VkDeviceSize(grid_w_) * grid_h_;
    PTVK_TRY(vk::Buffer buf, vk::Buffer::create(ctx.dev(), texels * 20, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                vk::MemoryUse::Readback, "test_readback"));
    PTVK_TRY(double ms, ctx.pool->run_once([&](VkCommandBuffer cmd) {
        vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT,
                           VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                           VK_ACCESS_2_TRANSFER_READ_BIT);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {grid_w_, grid_h_, 1};
        const std::vector<VkImage> copied{geom_.handle(), key_.handle()};
        vk::to_transfer_source(cmd, copied, true);
        vkCmdCopyImageToBuffer(cmd, geom_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buf, 1, &region);
        region.bufferOffset = texels * 16;
        vkCmdCopyImageToBuffer(cmd, key_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buf, 1, &region);
        vk::to_transfer_source(cmd, copied, false);
        vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_TRANSFER_READ_BIT,
                           VK_PIPELINE_STAGE_2_HOST_BIT | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                           VK_ACCESS_2_HOST_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    }));
    (void)ms;
    geom.resize(std::size_t(ctx.tet_count) * 4);
    keys.resize(ctx.tet_count);
    buf.read(geom.data(), geom.size() * 4);
    buf.read(keys.data(), keys.size() * 4, texels * 16);
    return success();
}

}  // namespace ptvk
