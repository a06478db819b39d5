// OpaquePass: a scene's opaque glTF context geometry, drawn before the fans
// into the colour target and a depth image. The fans blend over that colour
// and are cut by that depth per fragment (fan_*_context.frag), so the
// volume ends where an opaque surface begins.
//
// Reads: context_mesh, frame. Writes: color, opaque_depth.
#pragma once

#include "core/Result.hpp"
#include "render/ColorTarget.hpp"
#include "render/PassContext.hpp"
#include "vk/Buffer.hpp"
#include "vk/Image.hpp"
#include "vk/Pipeline.hpp"

#include <glm/vec4.hpp>

#include <vector>

namespace ptvk {

struct GltfScene;

class OpaquePass {
public:
    static PassDecl declare();
    // All meshes of `context` in one vertex/index buffer pair, recentred
    // like the tet mesh.
    static Result<OpaquePass> create(const PassContext& ctx, const GltfScene& context);
    static void add_bindings(std::vector<vk::Binding>& out);
    void write_descriptors(vk::DescriptorSet& set) const;
    Result<void> create_pipeline(const PassContext& ctx, VkPipelineLayout layout, VkFormat color_format);
    // Clears colour and depth, draws every mesh with its base colour, and
    // leaves the depth readable by the fans' fragment stage.
    void record(VkCommandBuffer cmd, const ColorTarget& target, const SharedSet& set) const;
    // Bytes of the push constant each draw sets (its base colour).
    static constexpr std::uint32_t kPushBytes = 16;

private:
    struct Draw {
        std::uint32_t first_index, index_count;
        glm::vec4 colour;
    };
    std::vector<Draw> draws_;
    vk::Buffer vertices_, indices_;
    vk::Image depth_;
    vk::Sampler depth_sampler_;
    vk::Pipeline pipeline_;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
};

}  // namespace ptvk
