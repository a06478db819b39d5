// Shader modules (from the SPIR-V embedded at build time), pipeline
// layouts, compute and graphics pipelines, and the PipelineRegistry that
// records which pipelines exist: tests use it to assert that a scene builds
// only the pipelines it asks for.
#pragma once

#include "core/Result.hpp"
#include "vk/Device.hpp"
#include "vk/Handle.hpp"

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <vector>

namespace ptvk::vk {

using ShaderModule = Handle<VkShaderModule, vkDestroyShaderModule>;
using PipelineLayout = Handle<VkPipelineLayout, vkDestroyPipelineLayout>;

// The embedded SPIR-V of shaders/<file_name>; empty span if unknown.
std::span<const std::uint32_t> shader_code(std::string_view file_name);
std::vector<std::string> shader_names();
Result<ShaderModule> create_shader(Device& device, std::string_view file_name);

Result<PipelineLayout> create_pipeline_layout(Device& device, std::span<const VkDescriptorSetLayout> sets,
                                              std::uint32_t push_constant_bytes = 0);

// Process-wide registry of live pipelines by name.
class PipelineRegistry {
public:
    static PipelineRegistry& instance();
    void add(const std::string& name);
    void remove(const std::string& name);
    std::map<std::string, int> live() const;
    int count(const std::string& name) const;

private:
    mutable std::mutex mutex_;
    std::map<std::string, int> live_;
};

class Pipeline {
public:
    Pipeline() = default;
    Pipeline(VkDevice device, VkPipeline pipeline, std::string name);
    ~Pipeline();
    Pipeline(Pipeline&& o) noexcept;
    Pipeline& operator=(Pipeline&& o) noexcept;
    Pipeline(const Pipeline&) = delete;
    Pipeline& operator=(const Pipeline&) = delete;
    VkPipeline handle() const { return pipeline_; }
    operator VkPipeline() const { return pipeline_; }
    const std::string& name() const { return name_; }

private:
    void release();
    VkDevice device_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    std::string name_;
};

// Specialization constants: ids 0..n-1 as 32-bit values.
struct SpecConstants {
    std::vector<std::uint32_t> values;
};

// `stage_flags`: e.g. VK_PIPELINE_SHADER_STAGE_CREATE_REQUIRE_FULL_SUBGROUPS_BIT.
Result<Pipeline> create_compute_pipeline(Device& device, const std::string& name, VkPipelineLayout layout,
                                         std::string_view shader, const SpecConstants& spec = {},
                                         VkPipelineShaderStageCreateFlags stage_flags = 0);

struct GraphicsPipelineDesc {
    std::string name;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    std::string vertex_shader;
    std::string fragment_shader;
    SpecConstants vertex_spec;
    SpecConstants fragment_spec;
    VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    // 0 = no vertex input (vertex pulling); else one binding of vec4
    // positions at location 0 with this stride.
    std::uint32_t vertex_stride = 0;
    std::vector<VkFormat> color_formats;
    VkFormat depth_format = VK_FORMAT_UNDEFINED;
    bool depth_test = false;
    bool depth_write = false;
    // Premultiplied "over": ONE, ONE_MINUS_SRC_ALPHA (back to front).
    bool premultiplied_blend = false;
};

Result<Pipeline> create_graphics_pipeline(Device& device, const GraphicsPipelineDesc& desc);

}  // namespace ptvk::vk
