#include "render/GpuRadixSorter.hpp"

#include "pt/SharedLayout.hpp"
#include "vk/Check.hpp"
#include "vk/Sync.hpp"

#include <algorithm>

namespace ptvk {

namespace sh = shared;

namespace {

constexpr VkPipelineStageFlags2 kCompute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
constexpr VkAccessFlags2 kReadWrite = VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;

std::uint32_t tiles_for(std::uint32_t n) { return std::max(1u, (n + sh::RADIX_TILE - 1) / sh::RADIX_TILE); }

void compute_to_compute(VkCommandBuffer cmd) { vk::memory_barrier(cmd, kCompute, kReadWrite, kCompute, kReadWrite); }

}  // namespace

Result<std::unique_ptr<GpuRadixSorter>> GpuRadixSorter::create(vk::Device& device, const GpuRadixOptions& options) {
    const auto& info = device.info();
    // The scatter ranks keys with subgroup ballots and shuffles, and the
    // prep counts visible keys with a subgroup sum: name what is missing.
    const VkSubgroupFeatureFlags need = VK_SUBGROUP_FEATURE_BASIC_BIT | VK_SUBGROUP_FEATURE_BALLOT_BIT |
                                        VK_SUBGROUP_FEATURE_SHUFFLE_BIT | VK_SUBGROUP_FEATURE_ARITHMETIC_BIT;
    if (!(info.subgroup_stages & VK_SHADER_STAGE_COMPUTE_BIT) || (info.subgroup_ops & need) != need)
        return Error{"the gpu-radix sorter needs compute-stage subgroups with basic, ballot, shuffle and arithmetic "
                     "operations, which '" + info.name + "' lacks; use a CPU sorter (exact, radix, bucket)"};
    if (info.subgroup_min_size == 0 || info.subgroup_max_size > sh::RADIX_WG || sh::RADIX_WG % info.subgroup_max_size)
        return Error{"the gpu-radix sorter needs subgroups of at most " + std::to_string(sh::RADIX_WG) +
                     " invocations dividing the workgroup; '" + info.name + "' has " +
                     std::to_string(info.subgroup_min_size) + ".." + std::to_string(info.subgroup_max_size)};

    auto s = std::unique_ptr<GpuRadixSorter>(new GpuRadixSorter());
    s->device_ = &device;
    s->options_ = options;
    PTVK_TRY(auto pool, vk::CommandPool::create(device));
    s->pool_ = std::make_unique<vk::CommandPool>(std::move(pool));

    const VkShaderStageFlags cs = VK_SHADER_STAGE_COMPUTE_BIT;
    const VkDescriptorType sb = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    s->bindings_ = {{sh::RADIX_BIND_KEYS_IN, sb, cs},  {sh::RADIX_BIND_VALS_IN, sb, cs}, {sh::RADIX_BIND_KEYS_OUT, sb, cs},
                    {sh::RADIX_BIND_VALS_OUT, sb, cs}, {sh::RADIX_BIND_HIST, sb, cs},    {sh::RADIX_BIND_STATE, sb, cs}};
    if (options.draw_commands) s->bindings_.push_back({sh::RADIX_BIND_COMMANDS, sb, cs});
    PTVK_TRY(s->set_layout_, vk::create_set_layout(device, s->bindings_));
    PTVK_TRY(auto ab, vk::DescriptorSet::create(device, s->set_layout_, s->bindings_));
    PTVK_TRY(auto ba, vk::DescriptorSet::create(device, s->set_layout_, s->bindings_));
    s->set_ab_ = std::make_unique<vk::DescriptorSet>(std::move(ab));
    s->set_ba_ = std::make_unique<vk::DescriptorSet>(std::move(ba));
    VkDescriptorSetLayout layouts[] = {s->set_layout_};
    PTVK_TRY(s->layout_, vk::create_pipeline_layout(device, layouts, sizeof(sh::PtRadixPush)));

    // The scatter's shared table has a row per subgroup: size it for the
    // smallest subgroups the device may run, and ask for full subgroups so
    // a workgroup is exactly RADIX_WG / gl_SubgroupSize of them.
    const vk::SpecConstants scatter_spec{{sh::RADIX_WG / info.subgroup_min_size}};
    const VkPipelineShaderStageCreateFlags full =
        info.full_subgroups ? VK_PIPELINE_SHADER_STAGE_CREATE_REQUIRE_FULL_SUBGROUPS_BIT : 0;
    PTVK_TRY(s->prep_, vk::create_compute_pipeline(device, "radix_prep", s->layout_, "radix_prep.comp", {}, full));
    PTVK_TRY(s->histogram_,
             vk::create_compute_pipeline(device, "radix_histogram", s->layout_, "radix_histogram.comp"));
    PTVK_TRY(s->scan_, vk::create_compute_pipeline(device, "radix_scan", s->layout_, "radix_scan.comp"));
    PTVK_TRY(s->scatter_, vk::create_compute_pipeline(device, "radix_scatter", s->layout_, "radix_scatter.comp",
                                                      scatter_spec, full));
    if (options.draw_commands) {
        PTVK_TRY(s->commands_pipeline_,
                 vk::create_compute_pipeline(device, "radix_commands", s->layout_, "radix_commands.comp"));
    }
    PTVK_CHECK_OK(s->build(std::max(options.capacity, 1u), std::max(options.raw_capacity, options.capacity)));
    return s;
}

Result<void> GpuRadixSorter::build(std::uint32_t capacity, std::uint32_t raw_capacity) {
    vk::Device& dev = *device_;
    tiles_ = tiles_for(capacity);
    capacity_ = capacity;
    const VkDeviceSize padded = VkDeviceSize(tiles_) * sh::RADIX_TILE * 4;
    const VkDeviceSize raw = std::max<VkDeviceSize>(padded, VkDeviceSize(raw_capacity) * 4);
    const VkBufferUsageFlags ssbo =
        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
    PTVK_TRY(keys_a_, vk::Buffer::create(dev, padded, ssbo, vk::MemoryUse::DeviceLocal, "radix_sort"));
    PTVK_TRY(keys_b_, vk::Buffer::create(dev, raw, ssbo, vk::MemoryUse::DeviceLocal, "radix_sort"));
    PTVK_TRY(vals_a_, vk::Buffer::create(dev, padded, ssbo, vk::MemoryUse::DeviceLocal, "radix_sort"));
    PTVK_TRY(vals_b_, vk::Buffer::create(dev, padded, ssbo, vk::MemoryUse::DeviceLocal, "radix_sort"));
    PTVK_TRY(hist_, vk::Buffer::create(dev, VkDeviceSize(tiles_) * sh::RADIX_BINS * 4, ssbo,
                                       vk::MemoryUse::DeviceLocal, "radix_sort"));
    if (!state_.handle()) {
        PTVK_TRY(state_, vk::Buffer::create(dev, 16, ssbo, vk::MemoryUse::Readback, "radix_sort"));
    }
    const VkDescriptorType sb = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    if (options_.draw_commands) {
        const std::uint32_t chunks = (capacity + sh::PT_FAN_CHUNK - 1) / sh::PT_FAN_CHUNK;
        PTVK_TRY(commands_, vk::Buffer::create(dev, VkDeviceSize(std::max(chunks, 1u)) * sizeof(VkDrawIndexedIndirectCommand),
                                               VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT,
                                               vk::MemoryUse::DeviceLocal, "draw"));
    }
    for (int dir = 0; dir < 2; ++dir) {
        vk::DescriptorSet& set = dir == 0 ? *set_ab_ : *set_ba_;
        const vk::Buffer& kin = dir == 0 ? keys_a_ : keys_b_;
        const vk::Buffer& vin = dir == 0 ? vals_a_ : vals_b_;
        const vk::Buffer& kout = dir == 0 ? keys_b_ : keys_a_;
        const vk::Buffer& vout = dir == 0 ? vals_b_ : vals_a_;
        set.write_buffer(sh::RADIX_BIND_KEYS_IN, sb, kin);
        set.write_buffer(sh::RADIX_BIND_VALS_IN, sb, vin);
        set.write_buffer(sh::RADIX_BIND_KEYS_OUT, sb, kout);
        set.write_buffer(sh::RADIX_BIND_VALS_OUT, sb, vout);
        set.write_buffer(sh::RADIX_BIND_HIST, sb, hist_);
        set.write_buffer(sh::RADIX_BIND_STATE, sb, state_);
        if (options_.draw_commands) set.write_buffer(sh::RADIX_BIND_COMMANDS, sb, commands_);
    }
    upload_ = {};
    readback_ = {};
    return success();
}

void GpuRadixSorter::record(VkCommandBuffer cmd, std::uint32_t n) {
    n = std::min(n, capacity_);
    const std::uint32_t tiles = tiles_for(n);
    sh::PtRadixPush push{};
    push.n = n;
    push.n_pad = tiles * sh::RADIX_TILE;
    push.tiles = tiles;
    push.chunks = (n + sh::PT_FAN_CHUNK - 1) / sh::PT_FAN_CHUNK;

    auto bind = [&](VkPipeline p, const vk::DescriptorSet& set) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p);
        VkDescriptorSet ds = set.handle();
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &ds, 0, nullptr);
        vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_ALL, 0, sizeof(push), &push);
    };

    vkCmdFillBuffer(cmd, state_, 0, VK_WHOLE_SIZE, 0);
    // vkCmdFillBuffer is a transfer (copy-stage, for synchronization validation) write.
    vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, kCompute, kReadWrite);
    // Prep reads the raw float keys from b and writes key images and ids to a.
    bind(prep_, *set_ba_);
    vkCmdDispatch(cmd, push.n_pad / sh::RADIX_WG, 1, 1);
    compute_to_compute(cmd);
    for (std::uint32_t pass = 0; pass < kPasses; ++pass) {
        // a -> b, b -> a, a -> b, b -> a: the result ends in a (order()).
        const vk::DescriptorSet& set = pass % 2 == 0 ? *set_ab_ : *set_ba_;
        push.shift = pass * sh::RADIX_BITS;
        bind(histogram_, set);
        vkCmdDispatch(cmd, tiles, 1, 1);
        compute_to_compute(cmd);
        bind(scan_, set);
        vkCmdDispatch(cmd, 1, 1, 1);
        compute_to_compute(cmd);
        bind(scatter_, set);
        vkCmdDispatch(cmd, tiles, 1, 1);
        compute_to_compute(cmd);
    }
    if (options_.draw_commands && push.chunks > 0) {
        bind(commands_pipeline_, *set_ab_);
        vkCmdDispatch(cmd, (push.chunks + 63) / 64, 1, 1);
    }
    vk::memory_barrier(cmd, kCompute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
                           VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_HOST_BIT,
                       VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT |
                           VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_HOST_READ_BIT);
}

std::uint32_t GpuRadixSorter::visible_count() const {
    std::uint32_t v = 0;
    state_.read(&v, 4);
    return v;
}

Result<void> GpuRadixSorter::sort(std::span<const float> keys, std::vector<std::uint32_t>& order) {
    if (keys.size() > 0xffffffffull / 2) return Error{"gpu-radix: too many keys"};
    const auto n = static_cast<std::uint32_t>(keys.size());
    order.clear();
    last_device_ms_ = 0.0;
    if (n == 0) return success();
    if (n > capacity_) PTVK_CHECK_OK(build(n, std::max(n, options_.raw_capacity)));
    const VkDeviceSize bytes = VkDeviceSize(n) * 4;
    if (!upload_.handle() || upload_.size() < bytes) {
        PTVK_TRY(upload_, vk::Buffer::create(*device_, VkDeviceSize(capacity_) * 4, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                             vk::MemoryUse::Upload, "sort_io"));
        PTVK_TRY(readback_, vk::Buffer::create(*device_, VkDeviceSize(capacity_) * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                               vk::MemoryUse::Readback, "sort_io"));
    }
    upload_.write(keys.data(), bytes);
    PTVK_TRY(double up_ms, pool_->run_once([&](VkCommandBuffer cmd) {
        VkBufferCopy region{0, 0, bytes};
        vkCmdCopyBuffer(cmd, upload_, keys_b_, 1, &region);
        vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, kCompute, kReadWrite);
    }));
    (void)up_ms;
    PTVK_TRY(last_device_ms_, pool_->run_once([&](VkCommandBuffer cmd) { record(cmd, n); }));
    const std::uint32_t visible = visible_count();
    if (visible > n) return Error{"gpu-radix: the device counted more visible keys than it was given"};
    if (visible > 0) {
        PTVK_TRY(double down_ms, pool_->run_once([&](VkCommandBuffer cmd) {
            VkBufferCopy region{0, 0, VkDeviceSize(visible) * 4};
            vkCmdCopyBuffer(cmd, vals_a_, readback_, 1, &region);
            vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                               VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
        }));
        (void)down_ms;
        order.resize(visible);
        readback_.read(order.data(), VkDeviceSize(visible) * 4);
    }
    return success();
}

}  // namespace ptvk
