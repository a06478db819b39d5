// Descriptor set layouts, pools and sets. Each pass owns one pool sized for
// exactly the sets it allocates, so a pass that is not built costs nothing.
#pragma once

#include "core/Result.hpp"
#include "vk/Device.hpp"
#include "vk/Handle.hpp"

#include <vector>

namespace ptvk::vk {

using DescriptorSetLayout = Handle<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
using DescriptorPoolHandle = Handle<VkDescriptorPool, vkDestroyDescriptorPool>;

struct Binding {
    std::uint32_t binding;
    VkDescriptorType type;
    VkShaderStageFlags stages;
};

Result<DescriptorSetLayout> create_set_layout(Device& device, const std::vector<Binding>& bindings);

// A pool holding exactly one set of the given layout; the set lives as long
// as the pool.
class DescriptorSet {
public:
    static Result<DescriptorSet> create(Device& device, VkDescriptorSetLayout layout, const std::vector<Binding>& bindings);
    VkDescriptorSet handle() const { return set_; }

    void write_buffer(std::uint32_t binding, VkDescriptorType type, VkBuffer buffer, VkDeviceSize range = VK_WHOLE_SIZE);
    void write_storage_image(std::uint32_t binding, VkImageView view);
    void write_texel_buffer(std::uint32_t binding, VkBufferView view);
    void write_sampled_image(std::uint32_t binding, VkImageView view, VkSampler sampler);

private:
    // One descriptor: exactly one of buffer, image and texels is given, as `type` needs.
    void write(std::uint32_t binding, VkDescriptorType type, const VkDescriptorBufferInfo* buffer,
               const VkDescriptorImageInfo* image, const VkBufferView* texels);
    void write_image(std::uint32_t binding, VkDescriptorType type, const VkDescriptorImageInfo& info);
    Device* device_ = nullptr;
    DescriptorPoolHandle pool_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
};

}  // namespace ptvk::vk
