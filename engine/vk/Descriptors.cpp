#include "vk/Descriptors.hpp"

#include "vk/Check.hpp"

#include <map>

namespace ptvk::vk {

Result<DescriptorSetLayout> create_set_layout(Device& device, const std::vector<Binding>& bindings) {
    std::vector<VkDescriptorSetLayoutBinding> b;
    for (const auto& x : bindings) b.push_back({x.binding, x.type, 1, x.stages, nullptr});
    VkDescriptorSetLayoutCreateInfo ci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    ci.bindingCount = static_cast<std::uint32_t>(b.size());
    ci.pBindings = b.data();
    VkDescriptorSetLayout layout = VK_NULL_HANDLE;
    PTVK_VK_TRY(vkCreateDescriptorSetLayout(device, &ci, nullptr, &layout), "vkCreateDescriptorSetLayout");
    return DescriptorSetLayout(device, layout);
}

Result<DescriptorSet> DescriptorSet::create(Device& device, VkDescriptorSetLayout layout,
                                            const std::vector<Binding>& bindings) {
    DescriptorSet s;
    s.device_ = &device;
    std::map<VkDescriptorType, std::uint32_t> counts;
    for (const auto& b : bindings) counts[b.type]++;
    std::vector<VkDescriptorPoolSize> sizes;
    for (auto [t, n] : counts) sizes.push_back({t, n});
    VkDescriptorPoolCreateInfo pi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pi.maxSets = 1;
    pi.poolSizeCount = static_cast<std::uint32_t>(sizes.size());
    pi.pPoolSizes = sizes.data();
    VkDescriptorPool pool = VK_NULL_HANDLE;
    PTVK_VK_TRY(vkCreateDescriptorPool(device, &pi, nullptr, &pool), "vkCreateDescriptorPool");
    s.pool_ = DescriptorPoolHandle(device, pool);
    VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    ai.descriptorPool = pool;
    ai.descriptorSetCount = 1;
    ai.pSetLayouts = &layout;
    PTVK_VK_TRY(vkAllocateDescriptorSets(device, &ai, &s.set_), "vkAllocateDescriptorSets");
    return s;
}

void DescriptorSet::write(std::uint32_t binding, VkDescriptorType type, const VkDescriptorBufferInfo* buffer,
                          const VkDescriptorImageInfo* image, const VkBufferView* texels) {
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = set_;
    w.dstBinding = binding;
    w.descriptorCount = 1;
    w.descriptorType = type;
    w.pBufferInfo = buffer;
    w.pImageInfo = image;
    w.pTexelBufferView = texels;
    vkUpdateDescriptorSets(*device_, 1, &w, 0, nullptr);
}

void DescriptorSet::write_buffer(std::uint32_t binding, VkDescriptorType type, VkBuffer buffer, VkDeviceSize range) {
    const VkDescriptorBufferInfo bi{buffer, 0, range};
    write(binding, type, &bi, nullptr, nullptr);
}

void DescriptorSet::write_texel_buffer(std::uint32_t binding, VkBufferView view) {
    write(binding, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, nullptr, nullptr, &view);
}

void DescriptorSet::write_image(std::uint32_t binding, VkDescriptorType type, const VkDescriptorImageInfo& info) {
    write(binding, type, nullptr, &info, nullptr);
}

void DescriptorSet::write_storage_image(std::uint32_t binding, VkImageView view) {
    write_image(binding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, {VK_NULL_HANDLE, view, VK_IMAGE_LAYOUT_GENERAL});
}

void DescriptorSet::write_sampled_image(std::uint32_t binding, VkImageView view, VkSampler sampler) {
    write_image(binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                {sampler, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
}

}  // namespace ptvk::vk
