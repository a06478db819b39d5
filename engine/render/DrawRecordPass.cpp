#include "render/DrawRecordPass.hpp"

#include "pt/SharedLayout.hpp"
#include "render/GridDraw.hpp"
#include "vk/Sync.hpp"

namespace ptvk {

namespace sh = shared;
using R = RenderResource;

PassDecl DrawRecordPass::declare() {
    return {"gather_draw_records", {R::Order, R::Geom, R::Mesh, R::Frame}, {R::DrawRecords}};
}

Result<DrawRecordPass> DrawRecordPass::create(const PassContext& ctx) {
    DrawRecordPass p;
    p.grid_w_ = ctx.grid_w;
    p.grid_h_ = ctx.grid_h;
    vk::Device& dev = ctx.dev();
    // Written as colour attachments (whole 4x4 blocks on llvmpipe), read by
    // the draw's vertex stage as storage images; they live in GENERAL.
    const VkImageUsageFlags usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT;
    const auto image = [&](vk::Image& out, VkFormat format) -> Result<void> {
        PTVK_TRY(out, vk::Image::create(dev, {VK_IMAGE_TYPE_2D, format, p.grid_w_, p.grid_h_, usage}, "draw"));
        return success();
    };
    PTVK_CHECK_OK(image(p.ids_, VK_FORMAT_R32G32B32A32_UINT));
    PTVK_CHECK_OK(image(p.clip_, VK_FORMAT_R32G32B32A32_SFLOAT));
    PTVK_CHECK_OK(image(p.ray_, VK_FORMAT_R32G32B32A32_SFLOAT));
    PTVK_TRY(double ms, ctx.pool->run_once([&](VkCommandBuffer cmd) {
        for (VkImage im : {p.ids_.handle(), p.clip_.handle(), p.ray_.handle()})
            vk::image_barrier(cmd, im, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_NONE, 0,
                              VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    }));
    (void)ms;
    return p;
}

void DrawRecordPass::add_bindings(std::vector<vk::Binding>& out) const {
    for (std::uint32_t b : {sh::BIND_RECORD_IDS, sh::BIND_RECORD_CLIP, sh::BIND_RECORD_RAY})
        out.push_back({b, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, kAllStages});
}

void DrawRecordPass::write_descriptors(vk::DescriptorSet& set) const {
    set.write_storage_image(sh::BIND_RECORD_IDS, ids_.view());
    set.write_storage_image(sh::BIND_RECORD_CLIP, clip_.view());
    set.write_storage_image(sh::BIND_RECORD_RAY, ray_.view());
}

Result<void> DrawRecordPass::create_pipeline(const PassContext& ctx, VkPipelineLayout layout) {
    vk::GraphicsPipelineDesc d;
    d.name = "gather_draw_records";
    d.layout = layout;
    d.vertex_shader = "classify.vert";  // the full-grid triangle
    d.fragment_shader = "draw_records.frag";
    d.color_formats = {VK_FORMAT_R32G32B32A32_UINT, VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_R32G32B32A32_SFLOAT};
    // Constant 0: the classification's stress-suite mutant bit 2, which
    // this pass's thick segment shares (thick_vertex.glsl).
    d.fragment_spec.values = {ctx.mutant.thickness_from_positions ? 2u : 0u};
    PTVK_TRY(pipeline_, vk::create_graphics_pipeline(ctx.dev(), d));
    return success();
}

void DrawRecordPass::record(VkCommandBuffer cmd, const SharedSet& set, std::uint32_t visible) const {
    // The previous frame's draw (and the raster baseline's capture) read
    // the records in the vertex stage before they are written again.
    vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT,
                       VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    const VkImageView outs[] = {ids_.view(), clip_.view(), ray_.view()};
    record_grid_draw(cmd, outs, grid_w_, (visible + grid_w_ - 1) / grid_w_, pipeline_, set);
    vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
}

}  // namespace ptvk
