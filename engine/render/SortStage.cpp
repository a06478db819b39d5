#include "render/SortStage.hpp"

#include "core/Timing.hpp"
#include "pt/FanIndexStream.hpp"
#include "pt/Sorter.hpp"
#include "render/ClassifyPass.hpp"
#include "render/GpuRadixSorter.hpp"
#include "vk/Check.hpp"
#include "vk/Commands.hpp"

#include <algorithm>
#include <cstring>

namespace ptvk {

namespace sh = shared;
using R = RenderResource;

void SortStage::declare(PassGraph& graph, bool gpu_sort, DrawPath draw, bool mapped_readback) {
    // With the device sort the keys never leave the device: no readback,
    // no CPU sort.
    if (gpu_sort) {
        graph.add({"sort_gpu_radix", {R::Key}, {R::RadixBuffers, R::Order, R::DrawCommand}});
        return;
    }
    // Read in place, the keys need no copy and no readback buffer.
    const R keys = mapped_readback ? R::Key : R::KeyReadback;
    if (!mapped_readback) graph.add({"readback_keys", {R::Key}, {R::KeyReadback}});
    if (draw == DrawPath::Silhouette)
        graph.add({"sort_cpu", {keys, R::CaseWords}, {R::IndexStream, R::Order}});
    else if (draw == DrawPath::Indexed)
        graph.add({"sort_cpu", {keys, R::CaseWords}, {R::IndexStream}});
    else
        graph.add({"sort_cpu", {keys}, {R::Order, R::DrawCommand}});
}

SortStage::~SortStage() = default;

Result<std::unique_ptr<SortStage>> SortStage::create(const PassContext& ctx, std::span<const Tet> tets) {
    std::unique_ptr<SortStage> s(new SortStage());
    vk::Device& dev = ctx.dev();
    const std::uint32_t n = ctx.tet_count;
    const VkDeviceSize texels = VkDeviceSize(ctx.grid_w) * ctx.grid_h;
    s->indexed_ = ctx.uses(R::IndexStream);
    s->silhouette_ = ctx.draw == DrawPath::Silhouette;
    s->tets_ = tets;
    if (s->silhouette_ && ctx.scene->render.screen_regions)
        s->regions_ = std::make_unique<ScreenRegions>(ctx.scene->image.width, ctx.scene->image.height);
    if (ctx.uses(R::RadixBuffers)) {
        GpuRadixOptions go;
        go.capacity = n;
        go.raw_capacity = static_cast<std::uint32_t>(texels);  // the key image is copied whole
        go.draw_commands = true;
        PTVK_TRY(auto gs, GpuRadixSorter::create(dev, go));
        s->gpu_sorter_ = gs.get();
        s->sorter_ = std::move(gs);
        PTVK_TRY(s->cmd_sort_, ctx.pool->allocate());
        PTVK_TRY(s->fence_, vk::create_fence(dev));
        return s;
    }
    PTVK_TRY(s->sorter_, make_sorter(ctx.scene->render.sort));
    s->mapped_ = ctx.mapped_readback;
    if (!s->mapped_) {
        PTVK_TRY(s->key_readback_, vk::Buffer::create(dev, texels * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                      vk::MemoryUse::Readback, "sort"));
    }
    s->order_host_.reserve(n);
    if (s->indexed_) {
        if (!s->mapped_) {
            PTVK_TRY(s->case_words_, vk::Buffer::create(dev, texels * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                        vk::MemoryUse::Readback, "sort"));
        }
        // The silhouette's with room for 1/64 of the tets as sliver fans
        // (W1 has 0.06%); reserve_indices grows it past that.
        const std::uint64_t indices = s->silhouette_ ? silhouette_index_capacity(n, n / 64)
                                                     : std::uint64_t(n) * kFanIndicesPerTet;
        PTVK_TRY(s->index_stream_, vk::Buffer::create(dev, VkDeviceSize(indices) * 4, VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                                                      vk::MemoryUse::Upload, "draw"));
        if (ctx.uses(R::Order)) {
            PTVK_TRY(s->order_, vk::Buffer::create(dev, VkDeviceSize(n) * 4, VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT,
                                                   vk::MemoryUse::Upload, "sort"));
            PTVK_TRY(s->order_view_, vk::create_texel_view(dev, s->order_, VK_FORMAT_R32_UINT, n, "draw order"));
        }
    } else {
        PTVK_TRY(s->order_, vk::Buffer::create(dev, VkDeviceSize(n) * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                               vk::MemoryUse::Upload, "sort"));
        const std::uint32_t chunks = (n + sh::PT_FAN_CHUNK - 1) / sh::PT_FAN_CHUNK;
        PTVK_TRY(s->commands_, vk::Buffer::create(dev, VkDeviceSize(chunks) * sizeof(VkDrawIndexedIndirectCommand),
                                                  VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT, vk::MemoryUse::Upload, "draw"));
    }
    return s;
}

void SortStage::add_bindings(const PassContext& ctx, std::vector<vk::Binding>& out) const {
    if (!ctx.uses(R::Order)) return;
    if (order_view_) out.push_back({sh::BIND_DRAW_ORDER, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, kAllStages});
    else out.push_back({sh::BIND_ORDER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kAllStages});
}

void SortStage::write_descriptors(const PassContext& ctx, vk::DescriptorSet& set) const {
    if (!ctx.uses(R::Order)) return;
    if (order_view_) set.write_texel_buffer(sh::BIND_DRAW_ORDER, order_view_);
    else set.write_buffer(sh::BIND_ORDER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                          gpu_sorter_ ? gpu_sorter_->order() : order_.handle());
}

void SortStage::record_copies(VkCommandBuffer cmd, const ClassifyPass& classify, std::uint32_t count) const {
    const std::uint32_t rows = classify.rows_for(count);
    // Read in place: the classification's host-read barrier is all
    // (ClassifyPass::record_done).
    if (rows == 0 || mapped_) return;
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {classify.grid_w(), rows, 1};
    // The device sort reads the keys where they are copied; the CPU sorters
    // read them (and the indexed draw its case words) from mapped memory.
    std::vector<VkImage> copied{classify.key_image()};
    if (indexed_) copied.push_back(classify.case_image());
    vk::to_transfer_source(cmd, copied, true);
    vkCmdCopyImageToBuffer(cmd, classify.key_image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           gpu_sorter_ ? gpu_sorter_->raw_keys() : key_readback_.handle(), 1, &region);
    if (indexed_)
        vkCmdCopyImageToBuffer(cmd, classify.case_image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, case_words_.handle(), 1,
                               &region);
    vk::to_transfer_source(cmd, copied, false);
    if (gpu_sorter_)
        vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    else
        vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

Result<void> SortStage::sort(const PassContext& ctx, const ClassifyPass& classify, std::uint32_t count,
                              FrameStats& st, shared::PtFrame& f) {
    pending_ = {};
    cpu_list_pending_ = false;
    if (count == 0) {
        // Every tet left out: nothing to sort or draw.
        st.sorter = std::string(sorter_->name());
        st.per_class = {};
        pending_.indexed = indexed_;
        pending_.index_stream = index_stream_;
    } else if (gpu_sorter_) {
        PTVK_TRY(pending_, run_on_device(ctx, classify, count, st));
    } else {
        PTVK_CHECK_OK(sort_on_cpu(ctx, classify, count, st));
        cpu_list_pending_ = true;
    }
    st.per_class[sh::PT_COUNTER_TRANSPARENT] += ctx.tet_count - count;
    f.visible_count = st.visible;
    return success();
}

Result<FanDrawList> SortStage::draw_list(const PassContext& ctx, FrameStats& st) {
    if (!cpu_list_pending_) return pending_;
    cpu_list_pending_ = false;
    const auto t0 = Clock::now();
    FanDrawList list;
    PTVK_TRY(list, write_cpu_list(ctx, st));
    st.upload_ms += ms_since(t0);
    return list;
}

// The first `count` texels of a host-mapped classification image: in
// place when its rows are packed (grid_w texels a row, as lavapipe lays
// them), else gathered row by row into `scratch`.
template <class T>
const T* SortStage::mapped_texels(const vk::Image& image, std::uint32_t count, std::vector<T>& scratch) {
    image.invalidate();
    const auto* base = static_cast<const char*>(image.mapped());
    const std::size_t row = std::size_t(image.width()) * sizeof(T);
    if (image.row_pitch() == row) return reinterpret_cast<const T*>(base);
    scratch.resize(count);
    for (std::uint32_t done = 0, y = 0; done < count; ++y) {
        const std::uint32_t n = std::min(image.width(), count - done);
        std::memcpy(scratch.data() + done, base + y * image.row_pitch(), std::size_t(n) * sizeof(T));
        done += n;
    }
    return scratch.data();
}

// The first `count` keys, and with the indexed draws the case words into
// frame_words_: in place from the classification's mapped images, or
// copied out of the readback buffers.
const float* SortStage::read_keys(const ClassifyPass& classify, std::uint32_t count) {
    frame_words_ = nullptr;
    if (mapped_) {
        if (indexed_) frame_words_ = mapped_texels(classify.case_host(), count, case_host_);
        return mapped_texels(classify.key_host(), count, keys_host_);
    }
    keys_host_.resize(count);
    key_readback_.read(keys_host_.data(), VkDeviceSize(count) * 4);
    if (indexed_) {
        case_host_.resize(count);
        case_words_.read(case_host_.data(), VkDeviceSize(count) * 4);
        frame_words_ = case_host_.data();
    }
    return keys_host_.data();
}

// Keys -> order -> draw commands on the device, with nothing read back but
// the counters. Its own submission so the CPU clock times it (lavapipe's
// timestamps miss compute).
Result<FanDrawList> SortStage::run_on_device(const PassContext& ctx, const ClassifyPass& classify,
                                             std::uint32_t count, FrameStats& st) {
    PTVK_VK_CHECK(vkResetCommandBuffer(cmd_sort_, 0));
    vk::begin_commands(cmd_sort_);
    gpu_sorter_->record(cmd_sort_, count);
    vk::end_commands(cmd_sort_);
    st.sort_ms = vk::submit_and_wait(ctx.dev(), cmd_sort_, fence_);
    classify.counters().read(st.per_class.data(), sizeof(st.per_class));
    st.visible = gpu_sorter_->visible_count();
    st.sorter = std::string(gpu_sorter_->name());
    st.key_readback = "device";
    // Every chunk the sort wrote: those past the visible tets have zero
    // indices.
    FanDrawList list;
    list.commands = gpu_sorter_->commands();
    list.draws = (count + sh::PT_FAN_CHUNK - 1) / sh::PT_FAN_CHUNK;
    return list;
}

// Read the keys back, sort, and write the order into mapped memory.
Result<void> SortStage::sort_on_cpu(const PassContext& ctx, const ClassifyPass& classify, std::uint32_t count,
                                    FrameStats& st) {
    auto t0 = Clock::now();
    const float* keys = read_keys(classify, count);
    st.key_readback = mapped_ ? "mapped" : "copied";
    if (indexed_) {
        // The indexed classification counts nothing on the device: its case
        // words (class bits, or the slot of a tet left out) are read here.
        st.per_class = {};
        std::uint32_t slivers = 0;
        for (std::uint32_t i = 0; i < count; ++i) {
            ++st.per_class[frame_words_[i] & sh::PT_CLASS_MASK];
            slivers += (frame_words_[i] & sh::PT_SLIVER_FAN) != 0;
        }
        if (silhouette_) st.sliver_fans = slivers_ = slivers;
    } else {
        classify.counters().read(st.per_class.data(), sizeof(st.per_class));
    }
    st.readback_ms = ms_since(t0);
    t0 = Clock::now();
    PTVK_CHECK_OK(sorter_->sort(std::span<const float>(keys, count), order_host_));
    // Stress-suite mutants: one bucket (the visible tets in index order), or
    // the order reversed.
    if (ctx.mutant.one_bucket_sort) std::sort(order_host_.begin(), order_host_.end());
    if (ctx.mutant.reversed_sort) std::reverse(order_host_.begin(), order_host_.end());
    st.sort_ms = ms_since(t0);
    st.sorter = std::string(sorter_->name());
    st.visible = static_cast<std::uint32_t>(order_host_.size());
    t0 = Clock::now();
    // The pulled draw reads the order, and so does the silhouette's gather
    // of its draw records, which may start before the index stream is
    // written (PtRenderer).
    if ((!indexed_ || order_view_) && !order_host_.empty()) order_.write(order_host_.data(), order_host_.size() * 4);
    st.upload_ms = ms_since(t0);
    return success();
}

// The draw commands (pulled draw) or the index stream (indexed draws) of
// the sorted order, into mapped memory.
Result<FanDrawList> SortStage::write_cpu_list(const PassContext& ctx, FrameStats& st) {
    FanDrawList list;
    if (indexed_) {
        // The frame's triangles (or outlines) in draw order (FanIndexStream.hpp).
        list.indexed = true;
        // By screen region when the order is an exact one, which scatters a
        // tile's triangles; a bucket order keeps mesh order within a slab,
        // coherent on the screen already, where one draw measured faster.
        if (regions_ && sorter_->last_was_exact()) {
            PTVK_TRY(list.index_count, write_region_indices(ctx, list));
            st.region_draws = static_cast<std::uint32_t>(list.regions.size());
        } else if (silhouette_) {
            PTVK_CHECK_OK(reserve_indices(ctx, silhouette_index_capacity(order_host_.size(), slivers_)));
            list.index_count = write_silhouette_indices(order_host_, frame_words_, tets_, ctx.vertex_count,
                                                        static_cast<std::uint32_t*>(index_stream_.mapped()));
        } else {
            list.index_count = write_fan_indices(order_host_, frame_words_, tets_, ctx.vertex_count,
                                                 static_cast<std::uint32_t*>(index_stream_.mapped()));
        }
        list.index_stream = index_stream_;
        index_stream_.flush();
    } else {
        list.commands = commands_;
        list.draws = write_fan_commands(st.visible);
    }
    return list;
}

// The silhouette's triangles region by region (pt/ScreenRegions): each
// region's tets back to front, drawn under its scissor. When the regions'
// listings would take more than twice the indices of one draw (big tets on
// a small screen, or many near-plane tets, which every region lists), one
// draw over the whole screen writes each tet once instead.
Result<std::uint32_t> SortStage::write_region_indices(const PassContext& ctx, FanDrawList& list) {
    regions_->bin(order_host_, frame_words_);
    // Each region's exact share of the stream; at most twice the room of
    // one draw (reserve_indices' bound).
    const std::uint32_t* words = regions_->position_words();
    const std::uint32_t n_regions = regions_->count();
    std::vector<std::uint64_t> first(n_regions + 1, 0);
    for (std::uint32_t r = 0; r < n_regions; ++r) {
        std::uint64_t n = 0;
        for (std::uint32_t i : regions_->positions(r)) n += silhouette_index_count(words[i]);
        first[r + 1] = first[r] + n;
    }
    const std::uint64_t whole = silhouette_index_capacity(order_host_.size(), slivers_);
    const bool split = first[n_regions] <= 2 * whole;
    PTVK_CHECK_OK(reserve_indices(ctx, split ? first[n_regions] : whole));
    auto* out = static_cast<std::uint32_t*>(index_stream_.mapped());
    if (!split) return write_silhouette_indices(order_host_, frame_words_, tets_, ctx.vertex_count, out);
    for (std::uint32_t r = 0; r < n_regions; ++r) {
        if (first[r + 1] == first[r]) continue;
        write_silhouette_indices_at(order_host_, regions_->positions(r), words, tets_, ctx.vertex_count, out + first[r]);
        list.regions.push_back({static_cast<std::uint32_t>(first[r]), static_cast<std::uint32_t>(first[r + 1] - first[r]),
                                regions_->rect(r)});
    }
    return static_cast<std::uint32_t>(first[n_regions]);
}

// The silhouette draw's index stream (made with room for 1/64 of the tets
// as sliver fans) grows when a frame's sliver fans, which write their full
// fan, or its screen regions' tets listed twice need more; the last frame's
// draw is done (submit_and_wait).
Result<void> SortStage::reserve_indices(const PassContext& ctx, std::uint64_t indices) {
    if (indices * 4 <= index_stream_.size()) return success();
    const std::uint64_t most = 2 * std::uint64_t(ctx.tet_count) * kFanIndicesPerTet;
    const std::uint64_t grown = std::min(most, indices + indices / 32);  // room for a few more next frame
    PTVK_TRY(index_stream_, vk::Buffer::create(ctx.dev(), grown * 4, VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                                               vk::MemoryUse::Upload, "draw"));
    return success();
}

// One indexed indirect command per chunk of PT_FAN_CHUNK visible tets
// (ptvk_shared.h; fan.vert turns the vertex id back into the order slot).
std::uint32_t SortStage::write_fan_commands(std::uint32_t visible) {
    const std::uint32_t draws = (visible + sh::PT_FAN_CHUNK - 1) / sh::PT_FAN_CHUNK;
    for (std::uint32_t c = 0; c < draws; ++c) {
        const VkDrawIndexedIndirectCommand cmd{sh::fan_chunk_index_count(c, visible), 1u, 0u,
                                               static_cast<std::int32_t>(sh::fan_chunk_vertex_offset(c)), 0u};
        commands_.write(&cmd, sizeof(cmd), VkDeviceSize(c) * sizeof(cmd));
    }
    return draws;
}

}  // namespace ptvk
