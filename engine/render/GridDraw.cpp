#include "render/GridDraw.hpp"

#include <vector>

namespace ptvk {

void record_grid_draw(VkCommandBuffer cmd, std::span<const VkImageView> attachments, std::uint32_t width,
                      std::uint32_t rows, VkPipeline pipeline, const SharedSet& set) {
    if (rows == 0) return;
    std::vector<VkRenderingAttachmentInfo> outs;
    for (VkImageView v : attachments) {
        VkRenderingAttachmentInfo a{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        a.imageView = v;
        a.imageLayout = VK_IMAGE_LAYOUT_GENERAL;
        a.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;  // every texel read is written
        a.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        outs.push_back(a);
    }
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = {{0, 0}, {width, rows}};
    ri.layerCount = 1;
    ri.colorAttachmentCount = static_cast<std::uint32_t>(outs.size());
    ri.pColorAttachments = outs.data();
    vkCmdBeginRendering(cmd, &ri);
    const VkViewport vp{0, 0, float(width), float(rows), 0, 1};
    const VkRect2D sc{{0, 0}, {width, rows}};
    vkCmdSetViewport(cmd, 0, 1, &vp);
    vkCmdSetScissor(cmd, 0, 1, &sc);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    set.bind(cmd);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    vkCmdEndRendering(cmd);
}

}  // namespace ptvk
