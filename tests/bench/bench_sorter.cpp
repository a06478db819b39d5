// Sorter throughput (pass 2 of Marroquim et al. 2006, Section 3.2) for mesh
// sizes around Blunt/Post (0.2M), Fuel (1.5M) and Brain (5M tets).
// Plain main(): prints a table, asserts nothing about time.
//
// Built with the project as build/tests/ptvk_bench_sorter (use the Release
// tree for figures). Run: build/tests/ptvk_bench_sorter [repeats=3]
// It also runs the device sort (gpu-radix) on the default Vulkan device
// (PTVK_DEVICE / lavapipe): once including the key upload and the order
// readback (what the Sorter interface costs), once the device work alone
// (what a frame with the sort on the device pays).
//
// Key sets:
//   random        uniform depths: the first frame, or a mesh in arbitrary order.
//   nearly sorted keys whose index order is already back to front up to a
//                 small jitter (1% of the depth range), as for a mesh reordered
//                 by a previous frame's sort after a small rotation.
#include "pt/Sorter.hpp"
#include "render/GpuRadixSorter.hpp"
#include "vk/Device.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

std::vector<float> random_keys(std::size_t n, std::mt19937& rng) {
    std::uniform_real_distribution<float> depth(1.0f, 10.0f);
    std::vector<float> k(n);
    for (float& v : k) v = depth(rng);
    return k;
}

std::vector<float> nearly_sorted_keys(std::size_t n, std::mt19937& rng) {
    std::vector<float> k = random_keys(n, rng);
    std::sort(k.begin(), k.end(), [](float a, float b) { return a > b; });
    std::normal_distribution<float> jitter(0.0f, 0.09f);  // 1% of the 9-unit range
    for (float& v : k) v += jitter(rng);
    return k;
}

// std::stable_sort of indices, for scale.
class StdStableSorter final : public ptvk::Sorter {
public:
    std::string_view name() const override { return "std::stable_sort"; }
    bool last_was_exact() const override { return true; }
    ptvk::Result<void> sort(std::span<const float> keys, std::vector<std::uint32_t>& order) override {
        order.clear();
        for (std::uint32_t i = 0; i < keys.size(); ++i)
            if (keys[i] == keys[i]) order.push_back(i);
        std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return keys[a] > keys[b]; });
        return ptvk::success();
    }
};

// A sort that fails (a device out of memory) ends the benchmark with its message.
double must(const ptvk::Result<ptvk::SortStats>& r) {
    if (!r) {
        std::fprintf(stderr, "%s\n", r.error().message.c_str());
        std::exit(1);
    }
    return r->ms;
}

}  // namespace

int main(int argc, char** argv) {
    const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
    std::vector<std::unique_ptr<ptvk::Sorter>> sorters;
    for (const char* spec : {"none", "bucket:20", "bucket:100", "radix", "exact"}) {
        auto r = ptvk::make_sorter(spec);
        if (!r) {
            std::fprintf(stderr, "%s\n", r.error().message.c_str());
            return 1;
        }
        sorters.push_back(std::move(r).value());
    }
    sorters.push_back(std::make_unique<StdStableSorter>());
    auto device = ptvk::vk::Device::create(ptvk::vk::device_options_from_env({}));
    if (!device) {
        std::fprintf(stderr, "no Vulkan device for gpu-radix: %s\n", device.error().message.c_str());
        return 1;
    }
    auto gpu = ptvk::GpuRadixSorter::create(**device, {5000000u, 5000000u, false});
    if (!gpu) {
        std::fprintf(stderr, "%s\n", gpu.error().message.c_str());
        return 1;
    }
    ptvk::GpuRadixSorter* gpu_sorter = gpu->get();
    sorters.push_back(std::move(gpu).value());
    std::printf("device: %s (%s), subgroup size %u\n", (*device)->info().name.c_str(),
                (*device)->info().driver_info.c_str(), (*device)->info().subgroup_size);

    std::mt19937 rng(2006);
    std::printf("best of %d runs after one warm-up (scratch allocated)\n\n", repeats);
    std::printf("%-10s %-14s %-18s %10s %12s %s\n", "tets", "keys", "sorter", "ms", "Mkeys/s", "exact order");
    for (const std::size_t n : {200000u, 1500000u, 5000000u}) {
        for (const bool nearly : {false, true}) {
            const std::vector<float> keys = nearly ? nearly_sorted_keys(n, rng) : random_keys(n, rng);
            std::vector<std::uint32_t> reference;
            std::vector<std::uint32_t> order;
            for (auto& s : sorters) {
                must(ptvk::timed_sort(*s, keys, order));  // warm-up: scratch and order grow here
                double best = 1e300;
                double best_device = 1e300;
                for (int r = 0; r < repeats; ++r) {
                    best = std::min(best, must(ptvk::timed_sort(*s, keys, order)));
                    if (s.get() == gpu_sorter) best_device = std::min(best_device, gpu_sorter->last_device_ms());
                }
                if (s->name() == "radix") reference = order;
                std::string check = "-";
                if (s->last_was_exact()) check = (order == reference) ? "= radix" : "DIFFERS from radix";
                std::printf("%-10zu %-14s %-18.*s %10.2f %12.1f %s\n", n, nearly ? "nearly sorted" : "random",
                            static_cast<int>(s->name().size()), s->name().data(), best, static_cast<double>(n) / (best * 1e3), check.c_str());
                if (s.get() == gpu_sorter)
                    std::printf("%-10zu %-14s %-18s %10.2f %12.1f (device work only)\n", n,
                                nearly ? "nearly sorted" : "random", "gpu-radix", best_device,
                                static_cast<double>(n) / (best_device * 1e3));
            }
        }
    }
    sorters.clear();  // the device sort's objects go before their device
    return 0;
}
