// SortStage: pass 2 of Marroquim et al. 2006 (Section 3.2), the visibility
// order of the classified tets, and what the fan draw needs from it.
//
// Three forms, one per scene:
//   * CPU sorter, pulled draw: the keys are copied to host memory
//     (readback_keys) or, where the device's memory is the host's, read in
//     place from the classification's mapped image (PassContext::
//     mapped_readback), sorted (pt/Sorter), and the order plus one indirect
//     command per chunk of PT_FAN_CHUNK visible tets written to mapped
//     buffers;
//   * CPU sorter, indexed draw: the case words come back with the keys, and
//     the sorted tets' triangles are written as an index stream
//     (pt/FanIndexStream); the silhouette draw's also the order, as a
//     uniform texel buffer, for the gather of its draw records
//     (render/DrawRecordPass);
//   * "gpu-radix": the keys are copied into the device sort's buffers and
//     never leave the device; the sort writes the order and the commands
//     itself (shaders/radix_commands.comp), with the same command
//     functions of ptvk_shared.h as write_fan_commands.
#pragma once

#include "core/Result.hpp"
#include "mesh/TetMesh.hpp"
#include "pt/ScreenRegions.hpp"
#include "pt/SharedLayout.hpp"
#include "render/PassContext.hpp"
#include "render/PtRenderer.hpp"
#include "vk/Buffer.hpp"
#include "vk/Image.hpp"
#include "vk/Sync.hpp"

#include <memory>
#include <vector>

namespace ptvk {

class ClassifyPass;
class GpuRadixSorter;
class Sorter;

// What the fan draw reads from the sort: an index stream with its length,
// or the indirect commands and how many there are. The silhouette's stream
// is drawn region by region, each range under its scissor, when `regions`
// is not empty (pt/ScreenRegions).
struct RegionDraw {
    std::uint32_t first_index = 0, index_count = 0;
    ScreenRect scissor;
};
struct FanDrawList {
    bool indexed = false;
    VkBuffer index_stream = VK_NULL_HANDLE;
    std::uint32_t index_count = 0;
    std::vector<RegionDraw> regions;
    VkBuffer commands = VK_NULL_HANDLE;
    std::uint32_t draws = 0;
};

class SortStage {
public:
    // mapped_readback: the CPU sort reads the classification's images in
    // place (PassContext::mapped_readback), with no readback pass.
    static void declare(PassGraph& graph, bool gpu_sort, DrawPath draw, bool mapped_readback);
    // `tets`: the tets as uploaded (the indexed draw names their vertices).
    static Result<std::unique_ptr<SortStage>> create(const PassContext& ctx, std::span<const Tet> tets);
    ~SortStage();
    void add_bindings(const PassContext& ctx, std::vector<vk::Binding>& out) const;
    void write_descriptors(const PassContext& ctx, vk::DescriptorSet& set) const;

    // In the classification's submission: copies the keys (and case words)
    // of device tets 0 .. count-1 where the sort reads them.
    void record_copies(VkCommandBuffer cmd, const ClassifyPass& classify, std::uint32_t count) const;
    // After that submission: sorts those `count` tets, writes the order
    // where the device reads it, and fills `st` (sort times, classes, the
    // visible count, the sorter's name) and `f.visible_count`. The tets
    // past `count` were left out before the classification (transparent):
    // they are counted as such.
    Result<void> sort(const PassContext& ctx, const ClassifyPass& classify, std::uint32_t count, FrameStats& st,
                      shared::PtFrame& f);
    // Then what the fan draw reads. A CPU sort writes it here (the index
    // stream or the indirect commands, into st.upload_ms), which may run
    // while the device gathers the silhouette's draw records in the order
    // sort() wrote: it writes nothing that the gather reads.
    Result<FanDrawList> draw_list(const PassContext& ctx, FrameStats& st);
    Sorter& sorter() { return *sorter_; }

private:
    SortStage() = default;
    Result<FanDrawList> run_on_device(const PassContext& ctx, const ClassifyPass& classify, std::uint32_t count,
                                      FrameStats& st);
    Result<void> sort_on_cpu(const PassContext& ctx, const ClassifyPass& classify, std::uint32_t count,
                             FrameStats& st);
    Result<FanDrawList> write_cpu_list(const PassContext& ctx, FrameStats& st);
    const float* read_keys(const ClassifyPass& classify, std::uint32_t count);
    Result<std::uint32_t> write_region_indices(const PassContext& ctx, FanDrawList& list);
    std::uint32_t write_fan_commands(std::uint32_t visible);
    template <class T>
    static const T* mapped_texels(const vk::Image& image, std::uint32_t count, std::vector<T>& scratch);
    Result<void> reserve_indices(const PassContext& ctx, std::uint64_t indices);

    std::unique_ptr<Sorter> sorter_;
    GpuRadixSorter* gpu_sorter_ = nullptr;  // sorter_, when it is the device sort
    VkCommandBuffer cmd_sort_ = VK_NULL_HANDLE;
    vk::Fence fence_;
    bool indexed_ = false, silhouette_ = false;
    bool mapped_ = false;  // the keys and case words read in place (PassContext::mapped_readback)
    vk::Buffer key_readback_, case_words_, index_stream_, order_, commands_;
    vk::BufferView order_view_;  // the silhouette draw's order as texels (after order_: destroyed first)
    std::span<const Tet> tets_;
    std::unique_ptr<ScreenRegions> regions_;  // the silhouette draw's
    std::uint32_t slivers_ = 0;               // this frame's sliver fans (silhouette)
    FanDrawList pending_;                     // sort()'s list for draw_list(), but a CPU sort's
    bool cpu_list_pending_ = false;           // draw_list() writes the CPU sort's list
    std::vector<float> keys_host_;                // copied keys, or a mapped image's gathered rows
    std::vector<std::uint32_t> order_host_, case_host_;  // case_host_ likewise for the case words
    const std::uint32_t* frame_words_ = nullptr;  // this frame's case words by tet id (either of the above)
};

}  // namespace ptvk
