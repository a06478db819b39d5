// CPU visibility sort of per-tet centroid keys: pass 2 of Marroquim et al.
// 2006 (Section 3.2). The paper sorts back to front by centroid depth with a
// bucket sort into ~20 slabs perpendicular to the view while the view moves,
// and with an exact O(n log n) merge sort for still frames (AdaptiveSorter).
// Centroid order is an approximation of visibility either way.
//
// Key convention: keys[i] is tet i's sort key, larger = farther from the eye
// (eye-space depth, or the distance to the eye in perspective).
// A NaN key marks a discarded tet (culled or degenerate); it is left out of
// the output. The output `order` lists the visible tets back to front
// (descending key). `order` is resized, so a caller that keeps it between
// frames pays no allocation after the first.
#pragma once

#include "core/Result.hpp"

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ptvk {

struct SortStats {
    double ms = 0.0;             // wall time of the sort() call
    std::uint32_t visible = 0;   // tets in the output (non-NaN keys)
};

class Sorter {
public:
    virtual ~Sorter() = default;
    // The canonical spec ("none", "bucket:20", "exact", "radix", "adaptive:20"):
    // make_sorter(name()) builds an equivalent sorter.
    virtual std::string_view name() const = 0;
    // Exact sorters are STABLE: equal keys keep ascending index order, and
    // -0.0 equals +0.0. The CPU sorters never fail; a device sort can (it
    // may need bigger buffers than the device can allocate).
    virtual Result<void> sort(std::span<const float> keys, std::vector<std::uint32_t>& order) = 0;
    // Renderer hint: the view is moving this frame (paper 3.2). Only the
    // adaptive policy acts on it.
    virtual void set_moving(bool /*moving*/) {}
    // Whether the last sort() produced the exact stable descending order.
    virtual bool last_was_exact() const = 0;
};

// Runs s.sort() and reports its time and the visible count.
Result<SortStats> timed_sort(Sorter& s, std::span<const float> keys, std::vector<std::uint32_t>& order);

// "none": the visible tets in index order (no sort; for measuring the cost of
// sorting and for order-independent debugging).
class IdentitySorter final : public Sorter {
public:
    std::string_view name() const override { return "none"; }
    Result<void> sort(std::span<const float> keys, std::vector<std::uint32_t>& order) override;
    bool last_was_exact() const override { return false; }
};

// The paper's slab bucket sort. Slabs of equal depth span [min, max] of the
// finite visible keys; a key goes to
//     bucket = min(slabs-1, uint((key - min) * (slabs / (max - min))))
// computed in double before the cast (PTINT casts first and so collapses to
// 3 buckets). Buckets are emitted far to near; inside a bucket, ascending
// index (counting sort, so also stable). max == min gives one bucket.
// +inf keys go to the farthest bucket, -inf to the nearest.
class BucketSorter final : public Sorter {
public:
    static constexpr std::uint32_t kMaxSlabs = 1u << 20;

    // slabs is clamped to [1, kMaxSlabs] (make_sorter rejects values outside).
    explicit BucketSorter(std::uint32_t slabs = 20);

    std::string_view name() const override { return name_; }
    Result<void> sort(std::span<const float> keys, std::vector<std::uint32_t>& order) override;
    bool last_was_exact() const override { return false; }

    std::uint32_t slabs() const { return slabs_; }
    // The bucket a key falls in, for the key range [min_key, max_key]
    // (bucket 0 = nearest). Monotone non-decreasing in key. Exactly the
    // function sort() uses.
    static std::uint32_t bucket_index(float key, float min_key, float max_key, std::uint32_t slabs);
    // From the last sort(): keys per bucket (index 0 = nearest) and the range.
    const std::vector<std::uint32_t>& bucket_counts() const { return counts_; }
    float last_min() const { return min_; }
    float last_max() const { return max_; }

private:
    std::string name_;
    std::uint32_t slabs_;
    std::vector<std::uint32_t> counts_;
    std::vector<std::uint32_t> offsets_;  // scratch
    float min_ = 0.0f;
    float max_ = 0.0f;
};

// Exact stable descending order: a bottom-up merge sort (the paper's still-
// frame sort) of (key, index) pairs, with insertion-sorted runs of 32 and a
// skip of merges whose halves are already in order, so that keys nearly
// sorted from a previous frame cost close to O(n). Scratch is reused.
class ExactSorter final : public Sorter {
public:
    std::string_view name() const override { return "exact"; }
    Result<void> sort(std::span<const float> keys, std::vector<std::uint32_t>& order) override;
    bool last_was_exact() const override { return true; }

    struct Item {
        float key;
        std::uint32_t index;
    };

private:
    std::vector<Item> items_;
    std::vector<Item> scratch_;
};

// Exact stable descending order by LSD radix sort: 3 passes of 11/11/10 bits
// over a 32-bit image of the key, skipping passes whose digit is the same for
// every key. Float -> uint: +0.0 and -0.0 are first made the same (+0.0), so
// they tie and keep index order like in ExactSorter; then the sign bit is
// flipped for positives and all bits for negatives (ascending uint order =
// ascending float order), and the result is inverted for descending order.
// LSD radix is stable, and the input is in ascending index order.
// Scratch buffers grow only when a call has more visible keys than any
// before: scratch_growths() counts those growths.
class RadixSorter final : public Sorter {
public:
    std::string_view name() const override { return "radix"; }
    Result<void> sort(std::span<const float> keys, std::vector<std::uint32_t>& order) override;
    bool last_was_exact() const override { return true; }

    // The descending-order image of a key (exposed for tests).
    static std::uint32_t descending_bits(float key);
    std::uint32_t scratch_growths() const { return growths_; }

private:
    std::vector<std::uint64_t> a_;
    std::vector<std::uint64_t> b_;
    std::uint32_t growths_ = 0;
};

// The paper's policy (3.2): bucket sort while the view moves, exact merge
// sort when it is still. Starts still.
class AdaptiveSorter final : public Sorter {
public:
    explicit AdaptiveSorter(std::uint32_t slabs = 20);

    std::string_view name() const override { return name_; }
    Result<void> sort(std::span<const float> keys, std::vector<std::uint32_t>& order) override;
    void set_moving(bool moving) override { moving_ = moving; }
    bool last_was_exact() const override { return last_exact_; }
    bool moving() const { return moving_; }

private:
    std::string name_;
    BucketSorter bucket_;
    ExactSorter exact_;
    bool moving_ = false;
    bool last_exact_ = false;
};

// The device-side sort (render/GpuRadixSorter.hpp). It needs a Vulkan
// device, so make_sorter does not build it; the renderer does.
inline constexpr std::string_view kGpuRadixSpec = "gpu-radix";

// Parses "none", "bucket", "bucket:N", "exact", "radix", "adaptive",
// "adaptive:N" (N = slab count, 1..BucketSorter::kMaxSlabs, default 20).
// Anything else is an error naming the spec ("gpu-radix" too: see
// check_sorter_spec).
Result<std::unique_ptr<Sorter>> make_sorter(std::string_view spec);
// Whether a scene may name `spec`: every make_sorter spec, and "gpu-radix".
Result<void> check_sorter_spec(std::string_view spec);

}  // namespace ptvk
