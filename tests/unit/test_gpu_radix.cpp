// The device radix sort (render/GpuRadixSorter): its order must be
// IDENTICAL to std::stable_sort by descending key (ties and -0.0/+0.0 in
// ascending index order, NaN keys left out), not merely sorted; it must be
// left out of scenes that do not ask for it; and an image sorted on the
// device must match the image sorted by the CPU exact sort.
#include "VkTestSupport.hpp"

#include "mesh/Generators.hpp"
#include "mesh/MeshLoader.hpp"
#include "pt/SharedLayout.hpp"
#include "pt/Sorter.hpp"
#include "render/GpuRadixSorter.hpp"
#include "vk/Pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <random>

namespace ptvk {
namespace {

using test::VkTest;

std::vector<std::uint32_t> stable_reference(const std::vector<float>& keys) {
    std::vector<std::uint32_t> idx;
    for (std::uint32_t i = 0; i < keys.size(); ++i)
        if (!std::isnan(keys[i])) idx.push_back(i);
    // a > b is false for -0.0 vs +0.0, so they tie, as the sorters promise.
    std::stable_sort(idx.begin(), idx.end(), [&](std::uint32_t a, std::uint32_t b) { return keys[a] > keys[b]; });
    return idx;
}

std::unique_ptr<GpuRadixSorter> make_gpu_sorter(vk::Device& device, std::uint32_t capacity) {
    auto s = GpuRadixSorter::create(device, {capacity, capacity, false});
    EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
    return s.ok() ? std::move(*s) : nullptr;
}

void expect_identical(GpuRadixSorter& sorter, const std::vector<float>& keys, const std::string& what) {
    std::vector<std::uint32_t> got;
    auto r = sorter.sort(keys, got);
    ASSERT_TRUE(r.ok()) << what << ": " << r.error().message;
    const auto want = stable_reference(keys);
    ASSERT_EQ(got.size(), want.size()) << what;
    std::size_t first_bad = want.size();
    for (std::size_t i = 0; i < want.size(); ++i)
        if (got[i] != want[i]) {
            first_bad = i;
            break;
        }
    EXPECT_EQ(first_bad, want.size()) << what << ": first difference at position " << first_bad << " (got "
                                      << (first_bad < got.size() ? got[first_bad] : 0) << ", want "
                                      << (first_bad < want.size() ? want[first_bad] : 0) << ")";
}

TEST_F(VkTest, GpuRadixOrderIsExactlyStableSortForEverySize) {
    auto sorter = make_gpu_sorter(*device, 1);  // grows on demand
    ASSERT_TRUE(sorter);
    std::mt19937 rng(7);
    // Distances to the eye: positive, clustered like real centroid keys,
    // with many exact ties (quantised) so stability is exercised.
    std::uniform_int_distribution<int> q(0, 5000);
    for (std::uint32_t n : {1u, 2u, 7u, 1000u, (1u << 16) + 3u, 1000000u}) {
        std::vector<float> keys(n);
        for (auto& k : keys) k = 3.0f + float(q(rng)) * 1e-3f;
        expect_identical(*sorter, keys, "n = " + std::to_string(n));
    }
    EXPECT_GE(sorter->capacity(), 1000000u);
}

TEST_F(VkTest, GpuRadixOrderOnAdversarialKeys) {
    auto sorter = make_gpu_sorter(*device, 5000);
    ASSERT_TRUE(sorter);
    const std::uint32_t n = 4099;  // two full tiles and a partial one
    std::vector<float> keys(n, 1.5f);
    expect_identical(*sorter, keys, "all keys equal");
    for (std::uint32_t i = 0; i < n; ++i) keys[i] = float(i);
    expect_identical(*sorter, keys, "ascending");
    for (std::uint32_t i = 0; i < n; ++i) keys[i] = float(n - i);
    expect_identical(*sorter, keys, "descending (already back to front)");
    for (std::uint32_t i = 0; i < n; ++i) keys[i] = (i % 3 == 0) ? 0.0f : (i % 3 == 1 ? -0.0f : (i % 2 ? 1.0f : -1.0f));
    expect_identical(*sorter, keys, "negative and positive zero");
    // Orthographic depths can be negative; infinities and NaN (discarded
    // tets) must neither crash nor leak into the order.
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-1e6f, 1e6f);
    for (std::uint32_t i = 0; i < n; ++i) keys[i] = u(rng);
    keys[5] = INFINITY;
    keys[6] = -INFINITY;
    keys[7] = NAN;
    keys[4000] = -NAN;
    keys[100] = std::numeric_limits<float>::denorm_min();
    keys[101] = -std::numeric_limits<float>::denorm_min();
    keys[102] = std::numeric_limits<float>::max();
    expect_identical(*sorter, keys, "mixed signs, infinities, NaN, denormals");
    std::vector<float> all_nan(300, NAN);
    expect_identical(*sorter, all_nan, "every key discarded");
}

TEST_F(VkTest, GpuRadixAgreesWithTheCpuExactSorters) {
    auto sorter = make_gpu_sorter(*device, 30000);
    ASSERT_TRUE(sorter);
    std::mt19937 rng(3);
    std::normal_distribution<float> g(10.0f, 2.0f);
    std::vector<float> keys(30000);
    for (auto& k : keys) k = g(rng);
    for (std::size_t i = 0; i < keys.size(); i += 97) keys[i] = NAN;
    std::vector<std::uint32_t> want, got;
    for (const char* spec : {"exact", "radix"}) {
        auto cpu = make_sorter(spec);
        ASSERT_TRUE(cpu.ok());
        ASSERT_TRUE((*cpu)->sort(keys, want));
        ASSERT_TRUE(sorter->sort(keys, got));
        EXPECT_EQ(got, want) << spec;
    }
}

// The radix pipelines and buffers exist only in a scene that sorts on the
// device, counted by the pipeline registry and the allocation tracker.
TEST_F(VkTest, GpuRadixIsLeftOutUnlessSelected) {
    GridGenerator g;
    g.cells = {4, 4, 4};
    const TetMesh mesh = generate_grid(g);
    const auto& reg = vk::PipelineRegistry::instance();
    const char* radix_pipelines[] = {"radix_prep", "radix_histogram", "radix_scan", "radix_scatter", "radix_commands"};
    for (const char* spec : {"exact", "bucket", "radix", "adaptive", "gpu-radix"}) {
        const std::uint64_t allocations_before = device->memory().allocation_count();
        Scene s = test::basic_scene(16, 16, Colouring::Average);
        s.render.sort = spec;
        auto r = PtRenderer::create(*device, mesh, s);
        ASSERT_TRUE(r.ok()) << spec << ": " << r.error().message;
        const auto mem = device->memory().bytes_by_purpose();
        const bool gpu = std::string(spec) == "gpu-radix";
        for (const char* p : radix_pipelines) EXPECT_EQ(reg.count(p), gpu ? 1 : 0) << spec << " " << p;
        EXPECT_EQ(mem.count("radix_sort"), gpu ? 1u : 0u) << spec;
        if (gpu) {
            // 4 key/value arrays of whole tiles, the histogram, the counter.
            const std::uint64_t tiles = (mesh.tet_count() + shared::RADIX_TILE - 1) / shared::RADIX_TILE;
            EXPECT_GE(mem.at("radix_sort"), tiles * shared::RADIX_TILE * 16 + tiles * 256 * 4);
            // No key readback and no host-visible order: the CPU sort's buffers are absent.
            const auto names = (*r)->resource_names();
            EXPECT_EQ(std::count(names.begin(), names.end(), "key_readback"), 0);
            EXPECT_EQ(std::count(names.begin(), names.end(), "radix_buffers"), 1);
        } else {
            const auto names = (*r)->resource_names();
            EXPECT_EQ(std::count(names.begin(), names.end(), "radix_buffers"), 0);
        }
        EXPECT_GT(device->memory().allocation_count(), allocations_before);
    }
    for (const char* p : radix_pipelines) EXPECT_EQ(reg.count(p), 0) << p << " outlived its renderer";
}

// Sorting on the device changes nothing in the image: the same order feeds
// the same draw, so the images are identical to the CPU exact sort's.
void expect_same_image_as_exact(vk::Device& device, const TetMesh& mesh, Scene s, const std::string& what) {
    // The device sort always pulls its fans: compare like with like, so
    // that only the sort can differ (the indexed draw's own equivalence is
    // test_fan_paths.cpp's).
    s.render.draw = DrawPath::Pull;
    s.render.sort = "exact";
    auto cpu = test::render_scene_once(device, mesh, s);
    ASSERT_TRUE(cpu.ok()) << what << ": " << cpu.error().message;
    s.render.sort = "gpu-radix";
    auto gpu = test::render_scene_once(device, mesh, s);
    ASSERT_TRUE(gpu.ok()) << what << ": " << gpu.error().message;
    EXPECT_EQ(gpu->stats.sorter, "gpu-radix");
    EXPECT_EQ(gpu->stats.visible, cpu->stats.visible) << what;
    EXPECT_EQ(gpu->stats.per_class, cpu->stats.per_class) << what;
    ASSERT_EQ(gpu->pixels.size(), cpu->pixels.size());
    double worst = 0.0;
    std::size_t covered = 0;
    for (std::size_t i = 0; i < gpu->pixels.size(); ++i) {
        worst = std::max(worst, double(std::abs(gpu->pixels[i] - cpu->pixels[i])));
        if (i % 4 == 3 && cpu->pixels[i] > 0.01f) ++covered;
    }
    EXPECT_EQ(worst, 0.0) << what << ": the device-sorted image differs from the CPU-sorted one";
    EXPECT_GT(covered, gpu->pixels.size() / 4 / 10) << what << ": the test image is nearly empty";
}

TEST_F(VkTest, GpuRadixImageMatchesExactSortOnASyntheticMesh) {
    GridGenerator g;
    g.cells = {10, 9, 8};
    g.field = GeneratorField::Blobs;
    const TetMesh mesh = generate_grid(g);
    for (Colouring c : {Colouring::Average, Colouring::Preintegrated}) {
        Scene s = test::basic_scene(64, 64, c);
        s.tf.points = {{0.0, {0.1, 0.3, 1.0}, 0.5}, {0.6, {1.0, 0.8, 0.2}, 3.0}, {1.0, {1.0, 0.1, 0.1}, 6.0}};
        expect_same_image_as_exact(*device, mesh, s, c == Colouring::Average ? "grid, average" : "grid, preint");
    }
}

TEST_F(VkTest, GpuRadixImageMatchesExactSortOnSpx) {
    PTVK_NEED_SHARED_DATA("spx/spx.inp");
    const std::filesystem::path file = test::shared_data_path("spx/spx.inp");
    if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is not here";
    auto mesh = load_mesh_file(file);
    ASSERT_TRUE(mesh.ok()) << mesh.error().message;
    Scene s = test::basic_scene(96, 96, Colouring::Preintegrated);
    s.tf.points = {{0.0, {0.0, 0.0, 0.0}, 0.0}, {0.5, {0.2, 0.6, 1.0}, 4.0}, {1.0, {1.0, 0.9, 0.3}, 12.0}};
    expect_same_image_as_exact(*device, *mesh, s, "spx");
}

}  // namespace
}  // namespace ptvk
