#include "pt/Sorter.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

namespace ptvk {

namespace {

// Shared by BucketSorter::bucket_index and the sort loop, so the two agree
// bit for bit. Multiplying in double BEFORE the cast is the point (PTINT
// casts (key - min) first and gets 3 buckets out of 100).
inline std::uint32_t bucket_of(float key, float lo, float hi, double scale, std::uint32_t slabs) {
    if (!(key > lo)) return 0;           // key <= min, including -inf
    if (!(key < hi)) return slabs - 1;   // key >= max, including +inf
    const double f = (static_cast<double>(key) - static_cast<double>(lo)) * scale;
    return std::min(slabs - 1, static_cast<std::uint32_t>(f));
}

inline double bucket_scale(float lo, float hi, std::uint32_t slabs) {
    const double range = static_cast<double>(hi) - static_cast<double>(lo);
    return range > 0.0 ? static_cast<double>(slabs) / range : 0.0;
}

std::uint32_t clamp_slabs(std::uint32_t slabs) { return std::clamp<std::uint32_t>(slabs, 1u, BucketSorter::kMaxSlabs); }

}  // namespace

Result<SortStats> timed_sort(Sorter& s, std::span<const float> keys, std::vector<std::uint32_t>& order) {
    const auto t0 = std::chrono::steady_clock::now();
    PTVK_CHECK_OK(s.sort(keys, order));
    const auto t1 = std::chrono::steady_clock::now();
    return SortStats{std::chrono::duration<double, std::milli>(t1 - t0).count(), static_cast<std::uint32_t>(order.size())};
}

// ---------------------------------------------------------------- identity

Result<void> IdentitySorter::sort(std::span<const float> keys, std::vector<std::uint32_t>& order) {
    order.clear();
    for (std::size_t i = 0; i < keys.size(); ++i)
        if (!std::isnan(keys[i])) order.push_back(static_cast<std::uint32_t>(i));
    return success();
}

// ---------------------------------------------------------------- bucket

BucketSorter::BucketSorter(std::uint32_t slabs)
    : name_("bucket:" + std::to_string(clamp_slabs(slabs))), slabs_(clamp_slabs(slabs)), counts_(slabs_, 0) {}

std::uint32_t BucketSorter::bucket_index(float key, float min_key, float max_key, std::uint32_t slabs) {
    slabs = clamp_slabs(slabs);
    return bucket_of(key, min_key, max_key, bucket_scale(min_key, max_key, slabs), slabs);
}

Result<void> BucketSorter::sort(std::span<const float> keys, std::vector<std::uint32_t>& order) {
    // Pass 1: range of the finite visible keys (infinities would make the
    // slab width infinite; they are clamped to the end buckets instead).
    float lo = std::numeric_limits<float>::infinity();
    float hi = -std::numeric_limits<float>::infinity();
    std::size_t visible = 0;
    for (const float k : keys) {
        if (std::isnan(k)) continue;
        ++visible;
        if (std::isinf(k)) continue;
        lo = std::min(lo, k);
        hi = std::max(hi, k);
    }
    if (lo > hi) lo = hi = 0.0f;  // no finite key
    min_ = lo;
    max_ = hi;
    const double scale = bucket_scale(lo, hi, slabs_);

    // Pass 2: histogram. Pass 3: scatter in index order into the bucket's
    // range, farthest bucket first. The bucket is recomputed rather than
    // stored: a subtraction and a multiply cost less than 4 bytes of
    // memory traffic per tet each way.
    std::fill(counts_.begin(), counts_.end(), 0u);
    for (const float k : keys)
        if (!std::isnan(k)) ++counts_[bucket_of(k, lo, hi, scale, slabs_)];
    // Offsets live in their own scratch so counts_ stays inspectable.
    std::vector<std::uint32_t>& offset = offsets_;
    offset.resize(slabs_);
    std::uint32_t running = 0;
    for (std::uint32_t b = slabs_; b-- > 0;) {
        offset[b] = running;
        running += counts_[b];
    }
    order.resize(visible);
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const float k = keys[i];
        if (std::isnan(k)) continue;
        order[offset[bucket_of(k, lo, hi, scale, slabs_)]++] = static_cast<std::uint32_t>(i);
    }
    return success();
}

// ---------------------------------------------------------------- exact (merge sort)

namespace {

using Item = ExactSorter::Item;

constexpr std::size_t kRun = 32;

// Stable: an element moves left only past strictly smaller keys.
void insertion_sort_desc(Item* a, std::size_t n) {
    for (std::size_t k = 1; k < n; ++k) {
        const Item x = a[k];
        std::size_t m = k;
        while (m > 0 && a[m - 1].key < x.key) {
            a[m] = a[m - 1];
            --m;
        }
        a[m] = x;
    }
}

// Stable merge of descending runs [lo,mid) and [mid,hi) of src into dst:
// on a tie the left (lower index) element goes first.
void merge_desc(const Item* src, Item* dst, std::size_t lo, std::size_t mid, std::size_t hi) {
    std::size_t i = lo, j = mid, o = lo;
    while (i < mid && j < hi) dst[o++] = (src[j].key > src[i].key) ? src[j++] : src[i++];
    while (i < mid) dst[o++] = src[i++];
    while (j < hi) dst[o++] = src[j++];
}

}  // namespace

Result<void> ExactSorter::sort(std::span<const float> keys, std::vector<std::uint32_t>& order) {
    items_.clear();
    items_.reserve(keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i)
        if (!std::isnan(keys[i])) items_.push_back({keys[i], static_cast<std::uint32_t>(i)});
    const std::size_t n = items_.size();
    if (scratch_.size() < n) scratch_.resize(n);

    for (std::size_t s = 0; s < n; s += kRun) insertion_sort_desc(items_.data() + s, std::min(kRun, n - s));
    Item* src = items_.data();
    Item* dst = scratch_.data();
    for (std::size_t width = kRun; width < n; width *= 2) {
        for (std::size_t lo = 0; lo < n; lo += 2 * width) {
            const std::size_t mid = std::min(lo + width, n);
            const std::size_t hi = std::min(lo + 2 * width, n);
            if (mid >= hi || !(src[mid].key > src[mid - 1].key))
                std::copy(src + lo, src + hi, dst + lo);  // already in order (or a lone run)
            else
                merge_desc(src, dst, lo, mid, hi);
        }
        std::swap(src, dst);
    }
    order.resize(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = src[i].index;
    return success();
}

// ---------------------------------------------------------------- radix

std::uint32_t RadixSorter::descending_bits(float key) {
    std::uint32_t u = std::bit_cast<std::uint32_t>(key);
    if (u == 0x80000000u) u = 0u;  // -0.0 -> +0.0: equal keys must tie
    u = (u & 0x80000000u) ? ~u : (u | 0x80000000u);  // ascending float -> ascending uint
    return ~u;                                       // descending
}

Result<void> RadixSorter::sort(std::span<const float> keys, std::vector<std::uint32_t>& order) {
    constexpr int kPasses = 3;
    constexpr std::array<int, kPasses> kShift{0, 11, 22};
    constexpr std::array<std::uint32_t, kPasses> kMask{0x7FFu, 0x7FFu, 0x3FFu};
    constexpr std::size_t kBins = 2048;

    std::size_t visible = 0;
    for (const float k : keys) visible += std::isnan(k) ? 0 : 1;
    if (a_.size() < visible) {
        a_.resize(visible);
        b_.resize(visible);
        ++growths_;
    }

    // Items are (descending key bits << 32) | index, so the sorted item also
    // carries its tet; histograms of all three digits in the same pass.
    std::array<std::array<std::uint32_t, kBins>, kPasses> hist{};
    std::size_t n = 0;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        if (std::isnan(keys[i])) continue;
        const std::uint32_t bits = descending_bits(keys[i]);
        a_[n++] = (static_cast<std::uint64_t>(bits) << 32) | static_cast<std::uint32_t>(i);
        for (int p = 0; p < kPasses; ++p) ++hist[p][(bits >> kShift[p]) & kMask[p]];
    }

    std::uint64_t* src = a_.data();
    std::uint64_t* dst = b_.data();
    for (int p = 0; p < kPasses; ++p) {
        if (n == 0) break;
        const std::uint32_t first = static_cast<std::uint32_t>(src[0] >> 32);
        if (hist[p][(first >> kShift[p]) & kMask[p]] == n) continue;  // one digit value: no-op pass
        std::array<std::uint32_t, kBins> offset;
        std::uint32_t running = 0;
        for (std::size_t d = 0; d < kBins; ++d) {
            offset[d] = running;
            running += hist[p][d];
        }
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint64_t item = src[i];
            const std::uint32_t digit = (static_cast<std::uint32_t>(item >> 32) >> kShift[p]) & kMask[p];
            dst[offset[digit]++] = item;
        }
        std::swap(src, dst);
    }
    order.resize(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(src[i]);
    return success();
}

// ---------------------------------------------------------------- adaptive

AdaptiveSorter::AdaptiveSorter(std::uint32_t slabs)
    : name_("adaptive:" + std::to_string(clamp_slabs(slabs))), bucket_(slabs) {}

Result<void> AdaptiveSorter::sort(std::span<const float> keys, std::vector<std::uint32_t>& order) {
    if (moving_) {
        PTVK_CHECK_OK(bucket_.sort(keys, order));
        last_exact_ = false;
    } else {
        PTVK_CHECK_OK(exact_.sort(keys, order));
        last_exact_ = true;
    }
    return success();
}

// ---------------------------------------------------------------- factory

namespace {

Error bad_spec(std::string_view spec, std::string_view why) {
    return Error{"bad sorter '" + std::string(spec) + "': " + std::string(why) +
                 " (expected none, bucket[:N], exact, radix or adaptive[:N], 1 <= N <= " +
                 std::to_string(BucketSorter::kMaxSlabs) + ")"};
}

// "" -> default 20; otherwise ":N" with N a plain decimal in range.
Result<std::uint32_t> parse_slabs(std::string_view spec, std::string_view rest) {
    if (rest.empty()) return 20u;
    if (rest.front() != ':') return bad_spec(spec, "unknown sorter");
    rest.remove_prefix(1);
    std::uint64_t n = 0;
    const char* end = rest.data() + rest.size();
    const auto [ptr, ec] = std::from_chars(rest.data(), end, n);
    if (rest.empty() || ec != std::errc{} || ptr != end) return bad_spec(spec, "slab count is not a number");
    if (n < 1 || n > BucketSorter::kMaxSlabs) return bad_spec(spec, "slab count out of range");
    return static_cast<std::uint32_t>(n);
}

}  // namespace

Result<std::unique_ptr<Sorter>> make_sorter(std::string_view spec) {
    using Ptr = std::unique_ptr<Sorter>;
    if (spec == "none") return Ptr(std::make_unique<IdentitySorter>());
    if (spec == "exact") return Ptr(std::make_unique<ExactSorter>());
    if (spec == "radix") return Ptr(std::make_unique<RadixSorter>());
    for (const std::string_view family : {std::string_view("bucket"), std::string_view("adaptive")}) {
        if (!spec.starts_with(family)) continue;
        PTVK_TRY(const std::uint32_t slabs, parse_slabs(spec, spec.substr(family.size())));
        if (family == "bucket") return Ptr(std::make_unique<BucketSorter>(slabs));
        return Ptr(std::make_unique<AdaptiveSorter>(slabs));
    }
    if (spec == kGpuRadixSpec)
        return bad_spec(spec, "runs on the device; the renderer builds it (GpuRadixSorter), make_sorter cannot");
    return bad_spec(spec, "unknown sorter");
}

Result<void> check_sorter_spec(std::string_view spec) {
    if (spec == kGpuRadixSpec) return success();
    PTVK_TRY(auto sorter, make_sorter(spec));
    (void)sorter;
    return success();
}

}  // namespace ptvk
