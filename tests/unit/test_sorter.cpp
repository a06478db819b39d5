// Visibility sorters (Sorter.hpp, paper Section 3.2): exact sorters against
// std::stable_sort with a greater-than comparator on the visible (non-NaN)
// indices; the bucket sorter's invariants (permutation, far-to-near buckets,
// ascending index inside a bucket, all slabs used: the PTINT regression); the
// adaptive policy; the factory.
#include "pt/Sorter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace {

using ptvk::BucketSorter;
using Order = std::vector<std::uint32_t>;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

Order reference_order(const std::vector<float>& keys) {
    Order idx;
    for (std::uint32_t i = 0; i < keys.size(); ++i)
        if (!std::isnan(keys[i])) idx.push_back(i);
    std::stable_sort(idx.begin(), idx.end(), [&](std::uint32_t a, std::uint32_t b) { return keys[a] > keys[b]; });
    return idx;
}

struct KeySet {
    std::string name;
    std::vector<float> keys;
};

// The inputs every sorter is run on.
std::vector<KeySet> key_sets() {
    std::mt19937 rng(12345);
    std::uniform_real_distribution<float> uni(-100.0f, 100.0f);
    std::vector<KeySet> sets;
    for (std::size_t n : {0u, 1u, 2u, 7u, 1000u, 100003u}) {
        KeySet s{"random n=" + std::to_string(n), {}};
        for (std::size_t i = 0; i < n; ++i) s.keys.push_back(uni(rng));
        sets.push_back(std::move(s));
    }
    {
        KeySet s{"many ties", {}};
        std::uniform_int_distribution<int> few(0, 9);
        for (int i = 0; i < 20000; ++i) s.keys.push_back(static_cast<float>(few(rng)) * 0.5f - 2.0f);
        sets.push_back(std::move(s));
    }
    sets.push_back({"all equal", std::vector<float>(5000, 3.25f)});
    {
        KeySet asc{"ascending", {}}, desc{"descending", {}};
        for (int i = 0; i < 5000; ++i) asc.keys.push_back(static_cast<float>(i) * 0.01f - 10.0f);
        desc.keys.assign(asc.keys.rbegin(), asc.keys.rend());
        sets.push_back(std::move(asc));
        sets.push_back(std::move(desc));
    }
    {
        // +0.0 and -0.0 compare equal: they must tie (index order) in the
        // exact sorters, which the radix bit mapping has to respect.
        KeySet s{"signed zeros", {}};
        std::uniform_int_distribution<int> pick(0, 4);
        const float vals[5] = {0.0f, -0.0f, 1.0f, -1.0f, 0.0f};
        for (int i = 0; i < 3000; ++i) s.keys.push_back(vals[pick(rng)]);
        sets.push_back(std::move(s));
    }
    {
        KeySet s{"NaNs mixed in", {}};
        std::uniform_int_distribution<int> pick(0, 3);
        for (int i = 0; i < 30001; ++i) s.keys.push_back(pick(rng) == 0 ? kNaN : uni(rng));
        sets.push_back(std::move(s));
    }
    sets.push_back({"all NaN", std::vector<float>(100, kNaN)});
    sets.push_back({"one visible among NaN", {kNaN, kNaN, 2.0f, kNaN}});
    {
        // Extremes of the float range: infinities, denormals, huge values.
        KeySet s{"extremes", {kInf,  -kInf, 1e-45f, -1e-45f, 3e38f, -3e38f, 1e-38f, 0.0f,
                              -0.0f, kInf,  -kInf,  kNaN,    1e-45f, 5.0f,  -3e38f}};
        for (int i = 0; i < 500; ++i) s.keys.push_back(std::ldexp(uni(rng), static_cast<int>(i % 200) - 100));
        sets.push_back(std::move(s));
    }
    return sets;
}

// ---------------------------------------------------------------- exact sorters

void expect_exact(ptvk::Sorter& sorter) {
    Order order;
    for (const KeySet& s : key_sets()) {
        ASSERT_TRUE(sorter.sort(s.keys, order));
        ASSERT_EQ(order, reference_order(s.keys)) << sorter.name() << " on " << s.name;
        EXPECT_TRUE(sorter.last_was_exact());
    }
}

TEST(Sorter, ExactMatchesStableSort) {
    ptvk::ExactSorter s;
    expect_exact(s);
}

TEST(Sorter, RadixMatchesStableSort) {
    ptvk::RadixSorter s;
    expect_exact(s);
}

TEST(Sorter, ExactSortersOnNearlySortedKeys) {
    // A mesh stored roughly front to back or back to front: runs already in
    // order (the merge skip path) with local disorder.
    std::mt19937 rng(7);
    std::normal_distribution<float> jitter(0.0f, 3.0f);
    std::vector<float> keys(70001);
    for (std::size_t i = 0; i < keys.size(); ++i) keys[i] = static_cast<float>(keys.size() - i) + jitter(rng);
    ptvk::ExactSorter exact;
    ptvk::RadixSorter radix;
    Order a, b;
    ASSERT_TRUE(exact.sort(keys, a));
    ASSERT_TRUE(radix.sort(keys, b));
    const Order want = reference_order(keys);
    EXPECT_EQ(a, want);
    EXPECT_EQ(b, want);
    std::reverse(keys.begin(), keys.end());
    ASSERT_TRUE(exact.sort(keys, a));
    ASSERT_TRUE(radix.sort(keys, b));
    EXPECT_EQ(a, reference_order(keys));
    EXPECT_EQ(b, reference_order(keys));
}

TEST(Sorter, RadixKeyMapping) {
    using ptvk::RadixSorter;
    EXPECT_EQ(RadixSorter::descending_bits(0.0f), RadixSorter::descending_bits(-0.0f));
    // Descending: a larger float gives a smaller image, over the whole range.
    const std::vector<float> ascending = {-kInf, -3e38f, -1.0f, -1e-38f, -1e-45f, 0.0f,
                                          1e-45f, 1e-38f, 1.0f,  3e38f,  kInf};
    for (std::size_t i = 0; i + 1 < ascending.size(); ++i)
        EXPECT_GT(RadixSorter::descending_bits(ascending[i]), RadixSorter::descending_bits(ascending[i + 1]))
            << ascending[i] << " vs " << ascending[i + 1];
}

TEST(Sorter, RadixReusesScratch) {
    ptvk::RadixSorter s;
    std::vector<float> keys(50000);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> uni(0.0f, 1.0f);
    for (float& k : keys) k = uni(rng);
    Order order;
    ASSERT_TRUE(s.sort(keys, order));
    EXPECT_EQ(s.scratch_growths(), 1u);
    const std::uint32_t* data = order.data();
    for (int frame = 0; frame < 5; ++frame) {
        for (float& k : keys) k = uni(rng);
        ASSERT_TRUE(s.sort(keys, order));
        ASSERT_TRUE(s.sort(std::span<const float>(keys).first(1000), order));  // fewer keys: still no growth
    }
    EXPECT_EQ(s.scratch_growths(), 1u);
    EXPECT_EQ(order.data(), data);  // the caller's vector is reused too
    keys.resize(60000, 0.5f);
    ASSERT_TRUE(s.sort(keys, order));
    EXPECT_EQ(s.scratch_growths(), 2u);
    EXPECT_EQ(order, reference_order(keys));
}

// ---------------------------------------------------------------- bucket sorter

void expect_valid_bucket_order(const BucketSorter& s, const std::vector<float>& keys, const Order& order,
                               const std::string& what) {
    // A permutation of the visible tets.
    Order sorted = order;
    std::sort(sorted.begin(), sorted.end());
    Order visible;
    for (std::uint32_t i = 0; i < keys.size(); ++i)
        if (!std::isnan(keys[i])) visible.push_back(i);
    ASSERT_EQ(sorted, visible) << what;
    // Buckets far to near, ascending index inside a bucket.
    std::vector<std::uint32_t> counts(s.slabs(), 0);
    for (std::size_t k = 0; k < order.size(); ++k) {
        const std::uint32_t bk = BucketSorter::bucket_index(keys[order[k]], s.last_min(), s.last_max(), s.slabs());
        ASSERT_LT(bk, s.slabs());
        ++counts[bk];
        if (k == 0) continue;
        const std::uint32_t prev = BucketSorter::bucket_index(keys[order[k - 1]], s.last_min(), s.last_max(), s.slabs());
        ASSERT_LE(bk, prev) << what << " at " << k;
        if (bk == prev) {
            ASSERT_LT(order[k - 1], order[k]) << what << " at " << k;
        }
    }
    EXPECT_EQ(counts, s.bucket_counts()) << what;
}

TEST(Sorter, BucketOrderInvariants) {
    for (std::uint32_t slabs : {1u, 2u, 20u, 100u, 1000u}) {
        BucketSorter s(slabs);
        Order order;
        for (const KeySet& set : key_sets()) {
            ASSERT_TRUE(s.sort(set.keys, order));
            expect_valid_bucket_order(s, set.keys, order, set.name + " slabs " + std::to_string(slabs));
            EXPECT_FALSE(s.last_was_exact());
        }
    }
}

TEST(Sorter, BucketRangeIgnoresNaNAndInfinity) {
    BucketSorter s(20);
    Order order;
    const std::vector<float> keys = {kNaN, 4.0f, -kInf, 1.0f, kInf, 2.5f, kNaN};
    ASSERT_TRUE(s.sort(keys, order));
    EXPECT_EQ(s.last_min(), 1.0f);
    EXPECT_EQ(s.last_max(), 4.0f);
    // +inf shares the farthest bucket with the max key, -inf the nearest
    // with the min key; index order inside each.
    EXPECT_EQ(order, (Order{1, 4, 5, 2, 3}));
    EXPECT_EQ(s.bucket_counts()[19], 2u);
    EXPECT_EQ(s.bucket_counts()[0], 2u);
}

TEST(Sorter, BucketUsesEverySlabForUniformKeys) {
    // The PTINT flaw: casting (key - min) to an integer before multiplying by
    // slabs/(max - min) leaves most buckets empty (3 of 100 in PTINT).
    std::mt19937 rng(99);
    std::uniform_real_distribution<float> uni(0.0f, 1.0f);
    for (const auto& [lo, hi] : {std::pair{0.0f, 1.0f}, std::pair{-3.0f, -2.5f}, std::pair{10.0f, 1e6f}}) {
        std::vector<float> keys(200000);
        for (float& k : keys) k = lo + (hi - lo) * uni(rng);
        for (std::uint32_t slabs : {20u, 100u}) {
            BucketSorter s(slabs);
            Order order;
            ASSERT_TRUE(s.sort(keys, order));
            const double expected = static_cast<double>(keys.size()) / slabs;
            for (std::uint32_t b = 0; b < slabs; ++b) {
                EXPECT_GT(s.bucket_counts()[b], 0u) << "bucket " << b << " of " << slabs << " empty for [" << lo << ", " << hi << "]";
                EXPECT_NEAR(s.bucket_counts()[b], expected, 0.1 * expected) << "bucket " << b;
            }
        }
    }
}

TEST(Sorter, BucketIndexFunction) {
    // Equal slabs of the range; the max key goes to the last slab; monotone.
    EXPECT_EQ(BucketSorter::bucket_index(0.0f, 0.0f, 1.0f, 20), 0u);
    EXPECT_EQ(BucketSorter::bucket_index(0.049f, 0.0f, 1.0f, 20), 0u);
    EXPECT_EQ(BucketSorter::bucket_index(0.051f, 0.0f, 1.0f, 20), 1u);
    EXPECT_EQ(BucketSorter::bucket_index(0.5f, 0.0f, 1.0f, 20), 10u);
    EXPECT_EQ(BucketSorter::bucket_index(0.999f, 0.0f, 1.0f, 20), 19u);
    EXPECT_EQ(BucketSorter::bucket_index(1.0f, 0.0f, 1.0f, 20), 19u);
    EXPECT_EQ(BucketSorter::bucket_index(7.0f, 7.0f, 7.0f, 20), 0u);  // max == min: one bucket
    EXPECT_EQ(BucketSorter::bucket_index(-kInf, 0.0f, 1.0f, 20), 0u);
    EXPECT_EQ(BucketSorter::bucket_index(kInf, 0.0f, 1.0f, 20), 19u);
    std::vector<float> keys(100000);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> uni(-1e4f, 1e4f);
    for (float& k : keys) k = uni(rng);
    std::sort(keys.begin(), keys.end());
    for (std::size_t i = 1; i < keys.size(); ++i)
        ASSERT_LE(BucketSorter::bucket_index(keys[i - 1], keys.front(), keys.back(), 37),
                  BucketSorter::bucket_index(keys[i], keys.front(), keys.back(), 37));
}

TEST(Sorter, BucketAllEqualIsOneBucketInIndexOrder) {
    BucketSorter s(20);
    Order order;
    const std::vector<float> keys = {2.0f, 2.0f, kNaN, 2.0f, 2.0f};
    ASSERT_TRUE(s.sort(keys, order));
    EXPECT_EQ(order, (Order{0, 1, 3, 4}));
    EXPECT_EQ(s.bucket_counts()[0], 4u);
}

// ---------------------------------------------------------------- none / adaptive

TEST(Sorter, IdentityKeepsVisibleInIndexOrder) {
    ptvk::IdentitySorter s;
    Order order;
    ASSERT_TRUE(s.sort(std::vector<float>{3.0f, kNaN, 1.0f, 2.0f, kNaN}, order));
    EXPECT_EQ(order, (Order{0, 2, 3}));
    EXPECT_FALSE(s.last_was_exact());
}

TEST(Sorter, AdaptiveBucketsWhileMovingExactWhenStill) {
    std::vector<float> keys(20000);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> uni(0.0f, 50.0f);
    for (float& k : keys) k = uni(rng);
    keys[17] = kNaN;
    ptvk::AdaptiveSorter adaptive(20);
    BucketSorter bucket(20);
    Order a, b;
    ASSERT_TRUE(adaptive.sort(keys, a));  // starts still
    EXPECT_TRUE(adaptive.last_was_exact());
    EXPECT_EQ(a, reference_order(keys));
    adaptive.set_moving(true);
    ASSERT_TRUE(adaptive.sort(keys, a));
    ASSERT_TRUE(bucket.sort(keys, b));
    EXPECT_FALSE(adaptive.last_was_exact());
    EXPECT_EQ(a, b);
    EXPECT_NE(a, reference_order(keys));  // 20 slabs cannot order 20000 keys exactly
    adaptive.set_moving(false);
    ASSERT_TRUE(adaptive.sort(keys, a));
    EXPECT_TRUE(adaptive.last_was_exact());
    EXPECT_EQ(a, reference_order(keys));
}

// ---------------------------------------------------------------- factory

TEST(Sorter, FactoryParsesSpecs) {
    const std::pair<const char*, const char*> good[] = {
        {"none", "none"},       {"bucket", "bucket:20"},     {"bucket:7", "bucket:7"},
        {"bucket:1", "bucket:1"}, {"exact", "exact"},        {"radix", "radix"},
        {"adaptive", "adaptive:20"}, {"adaptive:64", "adaptive:64"}, {"bucket:1048576", "bucket:1048576"}};
    for (const auto& [spec, name] : good) {
        auto r = ptvk::make_sorter(spec);
        ASSERT_TRUE(r.ok()) << spec << ": " << r.error().message;
        EXPECT_EQ((*r)->name(), name);
        auto again = ptvk::make_sorter((*r)->name());  // name() is a valid spec
        ASSERT_TRUE(again.ok());
        EXPECT_EQ((*again)->name(), name);
    }
    auto b7 = ptvk::make_sorter("bucket:7");
    ASSERT_TRUE(b7.ok());
    const auto* bucket = dynamic_cast<const BucketSorter*>(b7->get());
    ASSERT_NE(bucket, nullptr);
    EXPECT_EQ(bucket->slabs(), 7u);

    for (const char* bad : {"", "Bucket", "bucket:", "bucket:0", "bucket:-3", "bucket:20x", "bucket: 5",
                            "bucket:1048577", "bucket:99999999999999999999", "bucketx", "exact:3", "radix:8",
                            "adaptive:", "merge", "none "}) {
        auto r = ptvk::make_sorter(bad);
        ASSERT_FALSE(r.ok()) << "'" << bad << "' accepted";
        EXPECT_NE(r.error().message.find("'" + std::string(bad) + "'"), std::string::npos) << r.error().message;
    }
}

TEST(Sorter, TimedSortReportsVisibleCount) {
    ptvk::RadixSorter s;
    Order order;
    const auto timed = ptvk::timed_sort(s, std::vector<float>{1.0f, kNaN, 0.5f}, order);
    ASSERT_TRUE(timed);
    const ptvk::SortStats st = *timed;
    EXPECT_EQ(st.visible, 2u);
    EXPECT_GE(st.ms, 0.0);
    EXPECT_EQ(order, (Order{0, 2}));
}

}  // namespace
