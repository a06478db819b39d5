// PassContext: what every pass of a PtRenderer is built with (the device,
// the scene, the mesh's sizes in the recentred frame, the pass graph), and
// the one descriptor set all its shaders share (set 0, bindings numbered in
// shaders/ptvk_shared.h). Each pass adds the bindings of the resources it
// owns; a resource the graph does not use has no binding.
#pragma once

#include "render/PtMutant.hpp"
#include "render/RenderResource.hpp"
#include "scene/Scene.hpp"
#include "vk/Commands.hpp"
#include "vk/Descriptors.hpp"
#include "vk/Device.hpp"

#include <glm/vec3.hpp>

#include <cstdint>

namespace ptvk {

struct PassContext {
    vk::Device* device = nullptr;
    vk::CommandPool* pool = nullptr;
    const Scene* scene = nullptr;
    PtMutant mutant;
    PassGraph graph;
    std::uint32_t tet_count = 0, vertex_count = 0;
    // The classification grid: one texel per tet, row-major.
    std::uint32_t grid_w = 1, grid_h = 1;
    glm::dvec3 origin{0.0};  // the recentring origin (PtRenderer::origin)
    // The fan draw that runs: render.draw, except that the device sort
    // always pulls. The indexed and silhouette draws read a CPU index stream.
    DrawPath draw = DrawPath::Pull;
    bool indexed() const { return draw != DrawPath::Pull; }
    // The CPU sort reads the classification's key and case-word images in
    // place (render.mapped_readback where the device allows it): they are
    // linear and host-mapped, and nothing is copied (SortStage).
    bool mapped_readback = false;

    bool uses(RenderResource r) const { return graph.uses(r); }
    vk::Device& dev() const { return *device; }
};

// Every stage may read every binding: one set serves all passes.
inline constexpr VkShaderStageFlags kAllStages =
    VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;

// The shared set 0 and the layout of every graphics pipeline.
struct SharedSet {
    VkDescriptorSet set = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    void bind(VkCommandBuffer cmd) const {
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &set, 0, nullptr);
    }
};

}  // namespace ptvk
