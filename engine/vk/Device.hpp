// Device: the Vulkan instance, the validation messenger, the chosen physical
// device, the logical device and its one universal queue. Everything else in
// engine/vk borrows a Device.
#pragma once

#include "core/Result.hpp"
#include "vk/MemoryTracker.hpp"

#include <vulkan/vulkan.h>

#include <atomic>
#include <memory>
#include <string>
#include <vector>

namespace ptvk::vk {

struct DeviceOptions {
    // "" = automatic (prefer a discrete, then an integrated GPU, then any
    // other, lavapipe last); otherwise an index or a substring of the name.
    std::string device;
    // The Khronos validation layer; any message counts (see message_count).
    bool validation = false;
    // Synchronization validation (implies validation).
    bool sync_validation = false;
    // Instance extensions a window system needs (GLFW's list).
    std::vector<std::string> instance_extensions;
    bool swapchain = false;
    // Print each validation message to stderr.
    bool print_messages = true;
};

// Reads PTVK_VALIDATION / PTVK_SYNC_VALIDATION / PTVK_DEVICE from the
// environment on top of `base`: the test suite turns validation on this way.
DeviceOptions device_options_from_env(DeviceOptions base);

struct DeviceInfo {
    std::string name;
    std::string driver_name;
    std::string driver_info;
    std::string api_version;
    std::string type;  // "discrete", "integrated", "virtual", "cpu", "other"
    std::uint32_t index = 0;
    float timestamp_period_ns = 1.0f;
    std::uint32_t subgroup_size = 0;
    // Subgroup sizes a compute dispatch may run with (Vulkan 1.3 subgroup
    // size control), the stages and operations subgroups support, and
    // whether pipelines may require full subgroups (computeFullSubgroups).
    std::uint32_t subgroup_min_size = 0;
    std::uint32_t subgroup_max_size = 0;
    VkShaderStageFlags subgroup_stages = 0;
    VkSubgroupFeatureFlags subgroup_ops = 0;
    bool full_subgroups = false;
};

class Device {
public:
    static Result<std::unique_ptr<Device>> create(const DeviceOptions& opts);
    ~Device();
    Device(const Device&) = delete;
    Device& operator=(const Device&) = delete;

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physical() const { return physical_; }
    VkDevice handle() const { return device_; }
    operator VkDevice() const { return device_; }
    VkQueue queue() const { return queue_; }
    std::uint32_t queue_family() const { return queue_family_; }
    const DeviceInfo& info() const { return info_; }
    const VkPhysicalDeviceLimits& limits() const { return props_.limits; }
    const VkPhysicalDeviceMemoryProperties& memory_properties() const { return mem_props_; }
    // The core features enabled on this device.
    const VkPhysicalDeviceFeatures& features() const { return enabled_; }
    MemoryTracker& memory() { return *memory_; }

    // Number of validation messages (warnings and errors) seen so far.
    std::uint64_t message_count() const { return messages_->count.load(); }
    const std::vector<std::string>& messages() const { return messages_->texts; }
    bool validation_enabled() const { return validation_; }

    void wait_idle() const;

    // Lists every physical device as "index: name (type)".
    static Result<std::vector<std::string>> list_devices();

    struct MessageSink {
        std::atomic<std::uint64_t> count{0};
        std::vector<std::string> texts;
        bool print = true;
    };

private:
    Device() = default;
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    std::uint32_t queue_family_ = 0;
    VkPhysicalDeviceProperties props_{};
    VkPhysicalDeviceMemoryProperties mem_props_{};
    VkPhysicalDeviceFeatures enabled_{};
    DeviceInfo info_;
    bool validation_ = false;
    std::unique_ptr<MessageSink> messages_ = std::make_unique<MessageSink>();
    std::unique_ptr<MemoryTracker> memory_;
};

}  // namespace ptvk::vk
