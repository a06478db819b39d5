// ColorTarget: the frame's colour image (premultiplied linear RGBA, RGBA32F
// or RGBA16F as render.framebuffer says), which the opaque pass clears and
// the fan draw blends into back to front, and its read-back.
#pragma once

#include "core/Result.hpp"
#include "render/PassContext.hpp"
#include "vk/Buffer.hpp"
#include "vk/Image.hpp"

#include <vector>

namespace ptvk {

class ColorTarget {
public:
    static Result<ColorTarget> create(const PassContext& ctx);
    VkFormat format() const { return format_; }
    const vk::Image& image() const { return image_; }
    // Begins rendering into the target (and `depth`, if any) with the whole
    // target as viewport and scissor, `pipeline` and the shared set bound.
    void begin_pass(VkCommandBuffer cmd, const VkRenderingAttachmentInfo& colour, const VkRenderingAttachmentInfo* depth,
                    VkPipeline pipeline, const SharedSet& set) const;
    // The attachment the fans blend into: over the opaque pass's image when
    // there is one (`load`), else cleared to transparent black.
    VkRenderingAttachmentInfo attachment(bool load) const;
    // The image as premultiplied linear RGBA floats, row-major, top row
    // first. Leaves the image in TRANSFER_SRC: the next frame re-clears it.
    Result<std::vector<float>> read(const PassContext& ctx);

private:
    VkFormat format_ = VK_FORMAT_R32G32B32A32_SFLOAT;
    vk::Image image_;
    vk::Buffer readback_;
};

// IEEE 754 binary16 to float, every value (subnormals, infinities, NaN).
float half_to_float(std::uint16_t h);

}  // namespace ptvk
