#include "render/OpaquePass.hpp"

#include "pt/SharedLayout.hpp"
#include "scene/GltfScene.hpp"
#include "vk/Sync.hpp"
#include "vk/Upload.hpp"

namespace ptvk {

namespace sh = shared;
using R = RenderResource;

PassDecl OpaquePass::declare() { return {"opaque_context", {R::ContextMesh, R::Frame}, {R::Color, R::OpaqueDepth}}; }

Result<OpaquePass> OpaquePass::create(const PassContext& ctx, const GltfScene& context) {
    OpaquePass o;
    // vec4 position + vec4 normal per vertex, recentred in double, then float.
    std::vector<float> v;
    std::vector<std::uint32_t> idx;
    for (const GltfMesh& gm : context.meshes) {
        const auto base = static_cast<std::uint32_t>(v.size() / 8);
        for (std::size_t i = 0; i < gm.positions.size(); ++i) {
            const glm::dvec3 q = gm.positions[i] - ctx.origin;
            const glm::dvec3 n = i < gm.normals.size() ? gm.normals[i] : glm::dvec3(0, 0, 1);
            v.insert(v.end(), {float(q.x), float(q.y), float(q.z), 1.0f, float(n.x), float(n.y), float(n.z), 0.0f});
        }
        o.draws_.push_back({static_cast<std::uint32_t>(idx.size()), static_cast<std::uint32_t>(gm.indices.size()),
                            glm::vec4(gm.base_colour)});
        for (std::uint32_t i : gm.indices) idx.push_back(base + i);
    }
    if (v.empty() || idx.empty()) return Error{"the glTF context has no triangles to draw"};
    vk::Device& dev = ctx.dev();
    if (VkDeviceSize(v.size()) * 4 > dev.limits().maxStorageBufferRange)
        return Error{"the glTF context geometry needs a storage buffer larger than maxStorageBufferRange"};
    PTVK_TRY(o.vertices_, vk::upload_buffer(dev, *ctx.pool, v.data(), v.size() * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                            "context"));
    PTVK_TRY(o.indices_, vk::upload_buffer(dev, *ctx.pool, idx.data(), idx.size() * 4, VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                                           "context"));
    PTVK_TRY(o.depth_, vk::Image::create(dev,
                                         {VK_IMAGE_TYPE_2D, VK_FORMAT_D32_SFLOAT, ctx.scene->image.width,
                                          ctx.scene->image.height,
                                          VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT},
                                         "context"));
    // texelFetch only, and D32 need not support linear filtering.
    PTVK_TRY(o.depth_sampler_, vk::create_nearest_clamp_sampler(dev));
    return o;
}

void OpaquePass::add_bindings(std::vector<vk::Binding>& out) {
    out.push_back({sh::BIND_OPAQUE_VERTICES, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kAllStages});
    out.push_back({sh::BIND_OPAQUE_DEPTH, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kAllStages});
}

void OpaquePass::write_descriptors(vk::DescriptorSet& set) const {
    set.write_buffer(sh::BIND_OPAQUE_VERTICES, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, vertices_);
    set.write_sampled_image(sh::BIND_OPAQUE_DEPTH, depth_.view(), depth_sampler_);
}

Result<void> OpaquePass::create_pipeline(const PassContext& ctx, VkPipelineLayout layout, VkFormat color_format) {
    vk::GraphicsPipelineDesc d;
    d.name = "opaque_context";
    d.layout = layout;
    d.vertex_shader = "opaque.vert";
    d.fragment_shader = "opaque.frag";
    d.color_formats = {color_format};
    d.depth_format = VK_FORMAT_D32_SFLOAT;
    d.depth_test = true;
    d.depth_write = true;
    PTVK_TRY(pipeline_, vk::create_graphics_pipeline(ctx.dev(), d));
    layout_ = layout;
    return success();
}

void OpaquePass::record(VkCommandBuffer cmd, const ColorTarget& target, const SharedSet& set) const {
    vk::image_barrier(cmd, depth_.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                      VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0,
                      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                      VK_IMAGE_ASPECT_DEPTH_BIT);
    VkRenderingAttachmentInfo ca = target.attachment(false);
    ca.clearValue.color = {{0.0f, 0.0f, 0.0f, 0.0f}};
    VkRenderingAttachmentInfo da{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    da.imageView = depth_.view();
    da.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    da.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    da.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    da.clearValue.depthStencil = {1.0f, 0};
    target.begin_pass(cmd, ca, &da, pipeline_, set);
    vkCmdBindIndexBuffer(cmd, indices_, 0, VK_INDEX_TYPE_UINT32);
    for (const Draw& d : draws_) {
        vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_ALL, 0, sizeof(d.colour), &d.colour);
        vkCmdDrawIndexed(cmd, d.index_count, 1, d.first_index, 0, 0);
    }
    vkCmdEndRendering(cmd);
    // The fans blend over this colour and read this depth.
    vk::image_barrier(cmd, depth_.handle(), VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                      VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                      VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_ASPECT_DEPTH_BIT);
    vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                       VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
}

}  // namespace ptvk
