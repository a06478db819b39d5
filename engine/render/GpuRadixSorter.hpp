// GpuRadixSorter: the optional device-side visibility sort ("sort":
// "gpu-radix"). A stable LSD radix sort of (key image, tet id) pairs, 4
// passes of 8 bits, each pass reduce-then-scan (histogram per tile, one
// exclusive scan, stable scatter ranked by subgroup ballots); see
// shaders/radix_*.comp.
//
// Two ways to use it:
//   * the renderer's path, which never leaves the device: the caller copies
//     the classification's float keys into raw_keys(), record() sorts them
//     and (optionally) writes the indirect fan-draw commands, and the draw
//     reads order() directly. Discarded (NaN) keys sort to the end, so the
//     first `visible` entries are the visible tets back to front, and the
//     commands cover exactly those (a compacted command list).
//   * the Sorter interface (tests, benchmarks): upload, sort, read back.
// Both produce exactly ExactSorter's order: descending key, ties (and -0.0
// against +0.0) in ascending index order.
//
// Every buffer holds one 32-bit word per key, so for any mesh PtRenderer
// accepts (its 16-byte tet records already fit maxStorageBufferRange) the
// sort's storage buffers fit too; no device addresses are needed.
#pragma once

#include "core/Result.hpp"
#include "pt/Sorter.hpp"
#include "vk/Buffer.hpp"
#include "vk/Commands.hpp"
#include "vk/Descriptors.hpp"
#include "vk/Device.hpp"
#include "vk/Pipeline.hpp"

#include <memory>

namespace ptvk {

struct GpuRadixOptions {
    std::uint32_t capacity = 0;       // most keys one sort handles
    std::uint32_t raw_capacity = 0;   // words raw_keys() holds (>= capacity; the key image's texel count)
    bool draw_commands = false;       // also build the fan-draw commands (PtRenderer)
};

class GpuRadixSorter final : public Sorter {
public:
    static constexpr std::uint32_t kPasses = 4;

    static Result<std::unique_ptr<GpuRadixSorter>> create(vk::Device& device, const GpuRadixOptions& options);

    std::string_view name() const override { return "gpu-radix"; }
    bool last_was_exact() const override { return true; }
    // Sorter interface: uploads the keys, sorts on the device, reads the
    // order back. An input bigger than any before grows the buffers; a
    // device that cannot allocate them gives an Error.
    Result<void> sort(std::span<const float> keys, std::vector<std::uint32_t>& order) override;
    // Milliseconds of the last sort's device work alone (CPU clock
    // around its submission: lavapipe's timestamps do not bracket compute).
    double last_device_ms() const { return last_device_ms_; }

    // Device path. Before record(): n float keys in raw_keys() words 0..n-1,
    // made visible to compute-shader reads. record() leaves order() (and
    // commands()) ready for vertex-shader and indirect reads, and
    // visible_count() readable by the host after the submission completes.
    void record(VkCommandBuffer cmd, std::uint32_t n);
    VkBuffer raw_keys() const { return keys_b_; }
    VkBuffer order() const { return vals_a_; }
    VkBuffer commands() const { return commands_; }
    std::uint32_t visible_count() const;
    std::uint32_t capacity() const { return capacity_; }

private:
    GpuRadixSorter() = default;
    Result<void> build(std::uint32_t capacity, std::uint32_t raw_capacity);

    vk::Device* device_ = nullptr;
    GpuRadixOptions options_;
    std::uint32_t capacity_ = 0;
    std::uint32_t tiles_ = 0;
    vk::Buffer keys_a_, keys_b_, vals_a_, vals_b_, hist_, state_, commands_;
    vk::Buffer upload_, readback_;  // Sorter-interface path only
    std::vector<vk::Binding> bindings_;
    vk::DescriptorSetLayout set_layout_;
    std::unique_ptr<vk::DescriptorSet> set_ab_, set_ba_;  // a -> b and b -> a
    vk::PipelineLayout layout_;
    vk::Pipeline prep_, histogram_, scan_, scatter_, commands_pipeline_;
    std::unique_ptr<vk::CommandPool> pool_;
    double last_device_ms_ = 0.0;
};

}  // namespace ptvk
