#include "render/ColorTarget.hpp"

#include "vk/Sync.hpp"

#include <cmath>
#include <cstring>

namespace ptvk {

Result<ColorTarget> ColorTarget::create(const PassContext& ctx) {
    ColorTarget t;
    const Scene& scene = *ctx.scene;
    t.format_ = scene.render.framebuffer == FramebufferFormat::Rgba32f ? VK_FORMAT_R32G32B32A32_SFLOAT
                                                                        : VK_FORMAT_R16G16B16A16_SFLOAT;
    PTVK_TRY(t.image_, vk::Image::create(ctx.dev(),
                                         {VK_IMAGE_TYPE_2D, t.format_, scene.image.width, scene.image.height,
                                          VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT},
                                         "framebuffer"));
    return t;
}

void ColorTarget::begin_pass(VkCommandBuffer cmd, const VkRenderingAttachmentInfo& colour,
                             const VkRenderingAttachmentInfo* depth, VkPipeline pipeline, const SharedSet& set) const {
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = {{0, 0}, {image_.width(), image_.height()}};
    ri.layerCount = 1;
    ri.colorAttachmentCount = 1;
    ri.pColorAttachments = &colour;
    ri.pDepthAttachment = depth;
    vkCmdBeginRendering(cmd, &ri);
    const VkViewport vp{0, 0, float(image_.width()), float(image_.height()), 0, 1};
    const VkRect2D sc{{0, 0}, {image_.width(), image_.height()}};
    vkCmdSetViewport(cmd, 0, 1, &vp);
    vkCmdSetScissor(cmd, 0, 1, &sc);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    set.bind(cmd);
}

VkRenderingAttachmentInfo ColorTarget::attachment(bool load) const {
    VkRenderingAttachmentInfo ca{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    ca.imageView = image_.view();
    ca.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    ca.loadOp = load ? VK_ATTACHMENT_LOAD_OP_LOAD : VK_ATTACHMENT_LOAD_OP_CLEAR;
    ca.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    ca.clearValue.color = {{0.0f, 0.0f, 0.0f, 0.0f}};  // premultiplied: the background is composited later
    return ca;
}

Result<std::vector<float>> ColorTarget::read(const PassContext& ctx) {
    const std::uint32_t w = image_.width(), h = image_.height();
    const std::uint32_t texel = vk::format_bytes(format_);
    if (!readback_.handle()) {
        PTVK_TRY(readback_, vk::Buffer::create(ctx.dev(), VkDeviceSize(w) * h * texel, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                               vk::MemoryUse::Readback, "image_readback"));
    }
    PTVK_TRY(double ms, ctx.pool->run_once([&](VkCommandBuffer cmd) {
        vk::image_barrier(cmd, image_.handle(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                          VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                          VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                          VK_ACCESS_2_TRANSFER_READ_BIT);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {w, h, 1};
        vkCmdCopyImageToBuffer(cmd, image_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_, 1, &region);
        vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    }));
    (void)ms;
    std::vector<float> out(std::size_t(w) * h * 4);
    if (format_ == VK_FORMAT_R32G32B32A32_SFLOAT) {
        readback_.read(out.data(), out.size() * 4);
        return out;
    }
    std::vector<std::uint16_t> half(out.size());
    readback_.read(half.data(), half.size() * 2);
    for (std::size_t i = 0; i < half.size(); ++i) out[i] = half_to_float(half[i]);
    return out;
}

float half_to_float(std::uint16_t h) {
    const std::uint32_t hbits = h;
    const std::uint32_t sign = (hbits & 0x8000u) << 16, exp = (hbits >> 10) & 0x1f, man = hbits & 0x3ff;
    float v;
    if (exp == 0) v = std::ldexp(float(man), -24);  // zero and subnormals: man * 2^-24
    else if (exp == 31) v = man ? NAN : INFINITY;
    else v = std::ldexp(float(man | 0x400), int(exp) - 25);  // (1024 + man) * 2^(exp - 15 - 10)
    std::uint32_t bits;
    std::memcpy(&bits, &v, 4);
    bits |= sign;
    std::memcpy(&v, &bits, 4);
    return v;
}

}  // namespace ptvk
