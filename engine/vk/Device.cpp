#include "vk/Device.hpp"

#include "vk/Check.hpp"
#include "vk/HostHeap.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace ptvk::vk {

namespace {

const char* k_validation_layer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                          VkDebugUtilsMessageTypeFlagsEXT, const VkDebugUtilsMessengerCallbackDataEXT* data,
                                          void* user) {
    auto* sink = static_cast<Device::MessageSink*>(user);
    const char* level = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error" : "warning";
    std::string text = std::string("validation ") + level + ": " + (data && data->pMessage ? data->pMessage : "");
    sink->count.fetch_add(1);
    if (sink->texts.size() < 64) sink->texts.push_back(text);
    if (sink->print) std::fprintf(stderr, "%s\n", text.c_str());
    return VK_FALSE;
}

bool env_flag(const char* name) {
    const char* v = std::getenv(name);
    return v && *v && std::strcmp(v, "0") != 0;
}

std::string type_name(VkPhysicalDeviceType t) {
    switch (t) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete";
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated";
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual";
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
        default: return "other";
    }
}

int type_rank(VkPhysicalDeviceType t) {
    switch (t) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
        case VK_PHYSICAL_DEVICE_TYPE_OTHER: return 3;
        default: return 4;  // CPU (lavapipe) last
    }
}

std::string version_string(std::uint32_t v) {
    return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
           std::to_string(VK_API_VERSION_PATCH(v));
}

Result<VkInstance> make_instance(const DeviceOptions& opts, bool& validation) {
    std::uint32_t layer_count = 0;
    vkEnumerateInstanceLayerProperties(&layer_count, nullptr);
    std::vector<VkLayerProperties> layers(layer_count);
    vkEnumerateInstanceLayerProperties(&layer_count, layers.data());
    const bool have_validation = std::any_of(layers.begin(), layers.end(), [](const VkLayerProperties& l) {
        return std::strcmp(l.layerName, k_validation_layer) == 0;
    });
    validation = opts.validation || opts.sync_validation;
    if (validation && !have_validation)
        return Error{"validation was requested but VK_LAYER_KHRONOS_validation is not installed "
                     "(Debian: apt-get install vulkan-validationlayers)"};

    std::vector<const char*> exts;
    for (const auto& e : opts.instance_extensions) exts.push_back(e.c_str());
    if (validation) exts.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    std::vector<const char*> lyrs;
    if (validation) lyrs.push_back(k_validation_layer);

    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "ptvk";
    app.pEngineName = "ptvk";
    app.apiVersion = VK_API_VERSION_1_3;

    VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = enables;

    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    info.enabledExtensionCount = static_cast<std::uint32_t>(exts.size());
    info.ppEnabledExtensionNames = exts.data();
    info.enabledLayerCount = static_cast<std::uint32_t>(lyrs.size());
    info.ppEnabledLayerNames = lyrs.data();
    if (opts.sync_validation) info.pNext = &features;
    VkInstance instance = VK_NULL_HANDLE;
    PTVK_VK_TRY(vkCreateInstance(&info, nullptr, &instance), "vkCreateInstance");
    return instance;
}

// The messenger that counts (and prints) every validation warning and error.
Result<VkDebugUtilsMessengerEXT> make_messenger(VkInstance instance, Device::MessageSink* sink) {
    auto create_messenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
    VkDebugUtilsMessengerCreateInfoEXT mi{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    mi.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    mi.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    mi.pfnUserCallback = on_message;
    mi.pUserData = sink;
    if (!create_messenger) return Error{"vkCreateDebugUtilsMessengerEXT is unavailable"};
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    PTVK_VK_TRY(create_messenger(instance, &mi, nullptr, &messenger), "vkCreateDebugUtilsMessengerEXT");
    return messenger;
}

// The device `name` asks for (an index, or a substring of the device name).
Result<std::uint32_t> device_by_name(const std::vector<VkPhysicalDevice>& pds, const std::string& name) {
    const bool numeric = std::all_of(name.begin(), name.end(), [](char c) { return c >= '0' && c <= '9'; });
    std::string names;
    for (std::uint32_t i = 0; i < pds.size(); ++i) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(pds[i], &p);
        names += std::string(i ? ", " : "") + std::to_string(i) + ": " + p.deviceName;
        if ((numeric && std::to_string(i) == name) || (!numeric && std::string(p.deviceName).find(name) != std::string::npos))
            return i;
    }
    return Error{"--device '" + name + "' matches no Vulkan device (have " + names + ")"};
}

// The best-ranked Vulkan 1.3 device (type_rank: GPUs first, lavapipe last).
Result<std::uint32_t> best_device(const std::vector<VkPhysicalDevice>& pds) {
    std::int64_t chosen = -1;
    int best = 99;
    for (std::uint32_t i = 0; i < pds.size(); ++i) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(pds[i], &p);
        if (p.apiVersion < VK_API_VERSION_1_3) continue;
        const int rank = type_rank(p.deviceType);
        if (rank < best) {
            best = rank;
            chosen = i;
        }
    }
    if (chosen < 0) return Error{"no Vulkan 1.3 device found"};
    return static_cast<std::uint32_t>(chosen);
}

// Choose: explicit index or name substring, else the best-ranked type.
Result<std::pair<VkPhysicalDevice, std::uint32_t>> choose_physical_device(VkInstance instance, const std::string& name) {
    std::uint32_t n = 0;
    vkEnumeratePhysicalDevices(instance, &n, nullptr);
    if (n == 0) return Error{"no Vulkan device found (Debian: apt-get install mesa-vulkan-drivers for lavapipe)"};
    std::vector<VkPhysicalDevice> pds(n);
    vkEnumeratePhysicalDevices(instance, &n, pds.data());
    PTVK_TRY(const std::uint32_t chosen, name.empty() ? best_device(pds) : device_by_name(pds, name));
    return std::pair{pds[chosen], chosen};
}

// Names, versions, the timestamp period and the subgroup properties.
DeviceInfo read_device_info(VkPhysicalDevice physical, const VkPhysicalDeviceProperties& props, std::uint32_t index) {
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
    VkPhysicalDeviceSubgroupSizeControlProperties size_control{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_SIZE_CONTROL_PROPERTIES};
    driver.pNext = &subgroup;
    subgroup.pNext = &size_control;
    VkPhysicalDeviceProperties2 props2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    props2.pNext = &driver;
    vkGetPhysicalDeviceProperties2(physical, &props2);
    DeviceInfo info;
    info.name = props.deviceName;
    info.driver_name = driver.driverName;
    info.driver_info = driver.driverInfo;
    info.api_version = version_string(props.apiVersion);
    info.type = type_name(props.deviceType);
    info.index = index;
    info.timestamp_period_ns = props.limits.timestampPeriod;
    info.subgroup_size = subgroup.subgroupSize;
    info.subgroup_stages = subgroup.supportedStages;
    info.subgroup_ops = subgroup.supportedOperations;
    info.subgroup_min_size = size_control.minSubgroupSize ? size_control.minSubgroupSize : subgroup.subgroupSize;
    info.subgroup_max_size = size_control.maxSubgroupSize ? size_control.maxSubgroupSize : subgroup.subgroupSize;
    return info;
}

// The core, 1.2 and 1.3 feature structs, chained for vkGetPhysicalDeviceFeatures2
// and vkCreateDevice. Not copied or moved: the chain points into itself.
struct FeatureChain {
    VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    FeatureChain() {
        f2.pNext = &f12;
        f12.pNext = &f13;
    }
    FeatureChain(const FeatureChain&) = delete;
    FeatureChain& operator=(const FeatureChain&) = delete;
};

// Required features: name every missing one.
Result<void> check_required_features(const FeatureChain& have, const std::string& device_name) {
    std::string missing;
    auto need = [&](VkBool32 on, const char* name) {
        if (!on) missing += std::string(missing.empty() ? "" : ", ") + name;
    };
    need(have.f2.features.fragmentStoresAndAtomics, "fragmentStoresAndAtomics");
    need(have.f2.features.multiDrawIndirect, "multiDrawIndirect");
    need(have.f2.features.drawIndirectFirstInstance, "drawIndirectFirstInstance");
    need(have.f13.dynamicRendering, "dynamicRendering");
    need(have.f13.synchronization2, "synchronization2");
    need(have.f12.timelineSemaphore, "timelineSemaphore");
    if (!missing.empty()) return Error{"device '" + device_name + "' lacks required features: " + missing};
    return success();
}

// What the device is created with: the required features, and the
// optional ones the device has.
void choose_enabled_features(const FeatureChain& have, FeatureChain& e) {
    e.f13.dynamicRendering = VK_TRUE;
    e.f13.synchronization2 = VK_TRUE;
    e.f13.maintenance4 = have.f13.maintenance4;
    // Optional: the GPU radix sort asks for full subgroups where it can.
    e.f13.subgroupSizeControl = have.f13.subgroupSizeControl;
    e.f13.computeFullSubgroups = have.f13.subgroupSizeControl && have.f13.computeFullSubgroups;
    e.f12.timelineSemaphore = VK_TRUE;
    e.f12.bufferDeviceAddress = have.f12.bufferDeviceAddress;
    e.f12.drawIndirectCount = have.f12.drawIndirectCount;
    e.f12.shaderFloat16 = VK_FALSE;
    e.f2.features.fragmentStoresAndAtomics = VK_TRUE;
    e.f2.features.multiDrawIndirect = VK_TRUE;
    e.f2.features.drawIndirectFirstInstance = VK_TRUE;
    e.f2.features.shaderInt64 = have.f2.features.shaderInt64;
    // Optional: only the benchmark's raster baseline writes from a vertex shader.
    e.f2.features.vertexPipelineStoresAndAtomics = have.f2.features.vertexPipelineStoresAndAtomics;
}

// One queue family with graphics and compute.
Result<std::uint32_t> universal_queue_family(VkPhysicalDevice physical, const std::string& device_name) {
    std::uint32_t qn = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physical, &qn, nullptr);
    std::vector<VkQueueFamilyProperties> qf(qn);
    vkGetPhysicalDeviceQueueFamilyProperties(physical, &qn, qf.data());
    for (std::uint32_t i = 0; i < qn; ++i)
        if ((qf[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) && (qf[i].queueFlags & VK_QUEUE_COMPUTE_BIT) &&
            qf[i].timestampValidBits > 0)
            return i;
    return Error{"device '" + device_name + "' has no graphics+compute queue with timestamps"};
}

Result<VkDevice> make_logical_device(VkPhysicalDevice physical, std::uint32_t family, const FeatureChain& enabled,
                                     bool swapchain) {
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo qi{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    qi.queueFamilyIndex = family;
    qi.queueCount = 1;
    qi.pQueuePriorities = &priority;
    std::vector<const char*> exts;
    if (swapchain) exts.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    VkDeviceCreateInfo di{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    di.pNext = &enabled.f2;
    di.queueCreateInfoCount = 1;
    di.pQueueCreateInfos = &qi;
    di.enabledExtensionCount = static_cast<std::uint32_t>(exts.size());
    di.ppEnabledExtensionNames = exts.data();
    VkDevice device = VK_NULL_HANDLE;
    PTVK_VK_TRY(vkCreateDevice(physical, &di, nullptr, &device), "vkCreateDevice");
    return device;
}

}  // namespace

DeviceOptions device_options_from_env(DeviceOptions base) {
    if (env_flag("PTVK_VALIDATION")) base.validation = true;
    if (env_flag("PTVK_SYNC_VALIDATION")) base.sync_validation = true;
    if (const char* d = std::getenv("PTVK_DEVICE"); d && *d && base.device.empty()) base.device = d;
    return base;
}

Result<std::vector<std::string>> Device::list_devices() {
    DeviceOptions opts;
    bool validation = false;
    PTVK_TRY(VkInstance instance, make_instance(opts, validation));
    std::uint32_t n = 0;
    vkEnumeratePhysicalDevices(instance, &n, nullptr);
    std::vector<VkPhysicalDevice> pds(n);
    vkEnumeratePhysicalDevices(instance, &n, pds.data());
    std::vector<std::string> out;
    for (std::uint32_t i = 0; i < n; ++i) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(pds[i], &p);
        out.push_back(std::to_string(i) + ": " + p.deviceName + " (" + type_name(p.deviceType) + ")");
    }
    vkDestroyInstance(instance, nullptr);
    return out;
}

Result<std::unique_ptr<Device>> Device::create(const DeviceOptions& opts) {
    std::unique_ptr<Device> d(new Device());
    d->messages_->print = opts.print_messages;
    PTVK_TRY(d->instance_, make_instance(opts, d->validation_));
    if (d->validation_) {
        PTVK_TRY(d->messenger_, make_messenger(d->instance_, d->messages_.get()));
    }
    PTVK_TRY(const auto chosen, choose_physical_device(d->instance_, opts.device));
    d->physical_ = chosen.first;
    vkGetPhysicalDeviceProperties(d->physical_, &d->props_);
    vkGetPhysicalDeviceMemoryProperties(d->physical_, &d->mem_props_);
    d->info_ = read_device_info(d->physical_, d->props_, chosen.second);
    if (d->props_.apiVersion < VK_API_VERSION_1_3)
        return Error{"device '" + d->info_.name + "' supports Vulkan " + d->info_.api_version + "; ptvk needs 1.3"};

    FeatureChain have;
    vkGetPhysicalDeviceFeatures2(d->physical_, &have.f2);
    PTVK_CHECK_OK(check_required_features(have, d->info_.name));
    PTVK_TRY(d->queue_family_, universal_queue_family(d->physical_, d->info_.name));
    FeatureChain enabled;
    choose_enabled_features(have, enabled);
    d->info_.full_subgroups = enabled.f13.computeFullSubgroups == VK_TRUE;
    d->enabled_ = enabled.f2.features;
    PTVK_TRY(d->device_, make_logical_device(d->physical_, d->queue_family_, enabled, opts.swapchain));
    vkGetDeviceQueue(d->device_, d->queue_family_, 0, &d->queue_);
    d->memory_ = std::make_unique<MemoryTracker>(d->device_, d->mem_props_);
    if (d->info_.type == "cpu") keep_freed_heap_for_cpu_device();
    return d;
}

void Device::wait_idle() const { PTVK_VK_CHECK(vkDeviceWaitIdle(device_)); }

Device::~Device() {
    if (device_) {
        vkDeviceWaitIdle(device_);
        memory_.reset();
        vkDestroyDevice(device_, nullptr);
    }
    if (messenger_) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(instance_, messenger_, nullptr);
    }
    if (instance_) vkDestroyInstance(instance_, nullptr);
}

}  // namespace ptvk::vk
