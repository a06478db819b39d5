#include "vk/Pipeline.hpp"

#include "vk/Check.hpp"
#include "vk/ShaderBlob.hpp"

#include <utility>


namespace ptvk::vk {

std::span<const std::uint32_t> shader_code(std::string_view file_name) {
    for (std::size_t i = 0; i < k_shader_blob_count; ++i)
        if (k_shader_blobs[i].name == file_name) return {k_shader_blobs[i].code, k_shader_blobs[i].words};
    return {};
}

std::vector<std::string> shader_names() {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < k_shader_blob_count; ++i) out.emplace_back(k_shader_blobs[i].name);
    return out;
}

Result<ShaderModule> create_shader(Device& device, std::string_view file_name) {
    auto code = shader_code(file_name);
    if (code.empty()) return Error{"no embedded shader named '" + std::string(file_name) + "'"};
    VkShaderModuleCreateInfo ci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    ci.codeSize = code.size_bytes();
    ci.pCode = code.data();
    VkShaderModule m = VK_NULL_HANDLE;
    PTVK_VK_TRY(vkCreateShaderModule(device, &ci, nullptr, &m), "vkCreateShaderModule");
    return ShaderModule(device, m);
}

Result<PipelineLayout> create_pipeline_layout(Device& device, std::span<const VkDescriptorSetLayout> sets,
                                              std::uint32_t push_constant_bytes) {
    VkPushConstantRange range{VK_SHADER_STAGE_ALL, 0, push_constant_bytes};
    VkPipelineLayoutCreateInfo ci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    ci.setLayoutCount = static_cast<std::uint32_t>(sets.size());
    ci.pSetLayouts = sets.data();
    ci.pushConstantRangeCount = push_constant_bytes ? 1 : 0;
    ci.pPushConstantRanges = &range;
    VkPipelineLayout l = VK_NULL_HANDLE;
    PTVK_VK_TRY(vkCreatePipelineLayout(device, &ci, nullptr, &l), "vkCreatePipelineLayout");
    return PipelineLayout(device, l);
}

PipelineRegistry& PipelineRegistry::instance() {
    static PipelineRegistry r;
    return r;
}
void PipelineRegistry::add(const std::string& name) {
    std::lock_guard lock(mutex_);
    live_[name]++;
}
void PipelineRegistry::remove(const std::string& name) {
    std::lock_guard lock(mutex_);
    if (--live_[name] <= 0) live_.erase(name);
}
std::map<std::string, int> PipelineRegistry::live() const {
    std::lock_guard lock(mutex_);
    return live_;
}
int PipelineRegistry::count(const std::string& name) const {
    std::lock_guard lock(mutex_);
    auto it = live_.find(name);
    return it == live_.end() ? 0 : it->second;
}

Pipeline::Pipeline(VkDevice device, VkPipeline pipeline, std::string name)
    : device_(device), pipeline_(pipeline), name_(std::move(name)) {
    PipelineRegistry::instance().add(name_);
}
Pipeline::~Pipeline() { release(); }
void Pipeline::release() {
    if (pipeline_) {
        vkDestroyPipeline(device_, pipeline_, nullptr);
        PipelineRegistry::instance().remove(name_);
    }
    pipeline_ = VK_NULL_HANDLE;
}
Pipeline::Pipeline(Pipeline&& o) noexcept
    : device_(o.device_), pipeline_(std::exchange(o.pipeline_, VK_NULL_HANDLE)), name_(std::move(o.name_)) {}
Pipeline& Pipeline::operator=(Pipeline&& o) noexcept {
    if (this != &o) {
        release();
        device_ = o.device_;
        pipeline_ = std::exchange(o.pipeline_, VK_NULL_HANDLE);
        name_ = std::move(o.name_);
    }
    return *this;
}

namespace {
struct SpecData {
    std::vector<VkSpecializationMapEntry> entries;
    VkSpecializationInfo info{};
    void fill(const SpecConstants& s) {
        for (std::uint32_t i = 0; i < s.values.size(); ++i)
            entries.push_back({i, i * 4u, 4});
        info.mapEntryCount = static_cast<std::uint32_t>(entries.size());
        info.pMapEntries = entries.data();
        info.dataSize = s.values.size() * 4;
        info.pData = s.values.data();
    }
};

// One shader stage's create info, with its specialisation constants (none
// where `spec` has no values).
VkPipelineShaderStageCreateInfo stage_info(VkShaderStageFlagBits stage, VkShaderModule module,
                                           const SpecConstants& spec, const SpecData& data) {
    VkPipelineShaderStageCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    info.stage = stage;
    info.module = module;
    info.pName = "main";
    info.pSpecializationInfo = spec.values.empty() ? nullptr : &data.info;
    return info;
}

// Every colour attachment writes RGBA; with premultiplied blending,
// dst = src + (1 - src.a) dst on colour and alpha alike: Porter and Duff's
// src over dst, for fragments drawn back to front.
std::vector<VkPipelineColorBlendAttachmentState> color_blends(std::size_t attachments, bool premultiplied) {
    std::vector<VkPipelineColorBlendAttachmentState> blends(attachments);
    for (auto& b : blends) {
        b.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                           VK_COLOR_COMPONENT_A_BIT;
        if (premultiplied) {
            b.blendEnable = VK_TRUE;
            b.srcColorBlendFactor = VK_BLEND_FACTOR_ONE;
            b.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
            b.colorBlendOp = VK_BLEND_OP_ADD;
            b.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
            b.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
            b.alphaBlendOp = VK_BLEND_OP_ADD;
        }
    }
    return blends;
}
}  // namespace

Result<Pipeline> create_compute_pipeline(Device& device, const std::string& name, VkPipelineLayout layout,
                                         std::string_view shader, const SpecConstants& spec,
                                         VkPipelineShaderStageCreateFlags stage_flags) {
    PTVK_TRY(ShaderModule module, create_shader(device, shader));
    SpecData sd;
    sd.fill(spec);
    VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    ci.stage = stage_info(VK_SHADER_STAGE_COMPUTE_BIT, module, spec, sd);
    ci.stage.flags = stage_flags;
    ci.layout = layout;
    VkPipeline p = VK_NULL_HANDLE;
    PTVK_VK_TRY(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &ci, nullptr, &p), "vkCreateComputePipelines");
    return Pipeline(device, p, name);
}

Result<Pipeline> create_graphics_pipeline(Device& device, const GraphicsPipelineDesc& d) {
    PTVK_TRY(ShaderModule vs, create_shader(device, d.vertex_shader));
    PTVK_TRY(ShaderModule fs, create_shader(device, d.fragment_shader));
    SpecData vsd, fsd;
    vsd.fill(d.vertex_spec);
    fsd.fill(d.fragment_spec);
    const VkPipelineShaderStageCreateInfo stages[2] = {
        stage_info(VK_SHADER_STAGE_VERTEX_BIT, vs, d.vertex_spec, vsd),
        stage_info(VK_SHADER_STAGE_FRAGMENT_BIT, fs, d.fragment_spec, fsd)};

    VkPipelineVertexInputStateCreateInfo vi{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    const VkVertexInputBindingDescription vb{0, d.vertex_stride, VK_VERTEX_INPUT_RATE_VERTEX};
    const VkVertexInputAttributeDescription va{0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 0};
    if (d.vertex_stride) {
        vi.vertexBindingDescriptionCount = 1;
        vi.pVertexBindingDescriptions = &vb;
        vi.vertexAttributeDescriptionCount = 1;
        vi.pVertexAttributeDescriptions = &va;
    }
    VkPipelineInputAssemblyStateCreateInfo ia{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    ia.topology = d.topology;
    VkPipelineViewportStateCreateInfo vp{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    vp.viewportCount = 1;
    vp.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo rs{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    rs.polygonMode = VK_POLYGON_MODE_FILL;
    rs.cullMode = VK_CULL_MODE_NONE;  // fans of either orientation: never assume one
    rs.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    rs.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineDepthStencilStateCreateInfo ds{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    ds.depthTestEnable = d.depth_test;
    ds.depthWriteEnable = d.depth_write;
    ds.depthCompareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
    const std::vector<VkPipelineColorBlendAttachmentState> blends =
        color_blends(d.color_formats.size(), d.premultiplied_blend);
    VkPipelineColorBlendStateCreateInfo cb{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    cb.attachmentCount = static_cast<std::uint32_t>(blends.size());
    cb.pAttachments = blends.data();
    const VkDynamicState dyn[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dy{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dy.dynamicStateCount = 2;
    dy.pDynamicStates = dyn;
    VkPipelineRenderingCreateInfo ri{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    ri.colorAttachmentCount = static_cast<std::uint32_t>(d.color_formats.size());
    ri.pColorAttachmentFormats = d.color_formats.data();
    ri.depthAttachmentFormat = d.depth_format;

    VkGraphicsPipelineCreateInfo ci{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    ci.pNext = &ri;
    ci.stageCount = 2;
    ci.pStages = stages;
    ci.pVertexInputState = &vi;
    ci.pInputAssemblyState = &ia;
    ci.pViewportState = &vp;
    ci.pRasterizationState = &rs;
    ci.pMultisampleState = &ms;
    ci.pDepthStencilState = &ds;
    ci.pColorBlendState = &cb;
    ci.pDynamicState = &dy;
    ci.layout = d.layout;
    VkPipeline p = VK_NULL_HANDLE;
    PTVK_VK_TRY(vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &ci, nullptr, &p), "vkCreateGraphicsPipelines");
    return Pipeline(device, p, d.name);
}

}  // namespace ptvk::vk
