// What the explorer's `t` and `s` keys step through.
#include "app/Explorer.hpp"

#include <algorithm>

namespace ptvk::app {

// The presets' extinctions are relative to the scene TF's largest tau (per
// world unit), so a preset is about as opaque as the scene's on any mesh size.
std::vector<TfPreset> make_tf_presets(const TransferFunction& scene_tf) {
    double tau_max = 0;
    for (const auto& p : scene_tf.points) tau_max = std::max(tau_max, p.tau);
    if (!(tau_max > 0)) tau_max = 1.0;
    auto preset = [&](std::string name, std::vector<TfPoint> points) {
        TransferFunction tf;
        tf.normalized = true;
        tf.resolution = scene_tf.resolution;
        for (auto& p : points) p.tau *= tau_max;
        tf.points = std::move(points);
        return TfPreset{std::move(name), std::move(tf)};
    };
    std::vector<TfPreset> out;
    out.push_back({"scene", scene_tf});
    out.push_back(preset("grey ramp", {{0.0, {0, 0, 0}, 0.0}, {1.0, {1, 1, 1}, 1.0}}));
    out.push_back(preset("hot", {{0.0, {0, 0, 0}, 0.0}, {0.35, {0.9, 0.1, 0.0}, 0.2},
                                 {0.7, {1.0, 0.8, 0.1}, 0.5}, {1.0, {1, 1, 1}, 1.0}}));
    out.push_back(preset("cool-warm", {{0.0, {0.23, 0.30, 0.75}, 0.3}, {0.5, {0.86, 0.86, 0.86}, 0.02},
                                       {1.0, {0.71, 0.02, 0.15}, 1.0}}));
    out.push_back(preset("iso band 0.5", {{0.0, {0.2, 0.4, 1.0}, 0.0}, {0.44, {0.2, 0.4, 1.0}, 0.0},
                                          {0.5, {1.0, 0.9, 0.3}, 2.0}, {0.56, {1.0, 0.3, 0.2}, 0.0},
                                          {1.0, {1.0, 0.3, 0.2}, 0.0}}));
    return out;
}

namespace {

// The slab count of a bucket or adaptive spec, read by make_sorter (the one
// sorter-spec parser); 20 for any other spec.
std::uint32_t slabs_of(const std::string& spec) {
    const Result<std::unique_ptr<Sorter>> sorter = make_sorter(spec);
    if (!sorter) return 20;
    if (const auto* b = dynamic_cast<const BucketSorter*>(sorter->get())) return b->slabs();
    if (const auto* a = dynamic_cast<const AdaptiveSorter*>(sorter->get())) return a->slabs();
    return 20;
}

}  // namespace

// Spelled by the sorters themselves (Sorter::name, the canonical specs).
std::vector<std::string> sorter_cycle(const std::string& scene_sort) {
    const std::uint32_t slabs = slabs_of(scene_sort);
    return {std::string(AdaptiveSorter(slabs).name()), std::string(BucketSorter(slabs).name()),
            std::string(ExactSorter().name()), std::string(RadixSorter().name()), std::string(kGpuRadixSpec)};
}

std::string sort_used(const Sorter& s) {
    const auto* adaptive = dynamic_cast<const AdaptiveSorter*>(&s);
    if (!adaptive) return std::string(s.name());
    return adaptive->last_was_exact() ? std::string(ExactSorter().name())
                                      : std::string(BucketSorter(adaptive->slabs()).name());
}

}  // namespace ptvk::app
