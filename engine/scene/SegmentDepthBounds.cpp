#include "scene/SegmentDepthBounds.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace ptvk {

std::vector<float> tet_diameters(std::span<const glm::dvec3> positions, std::span<const Tet> tets) {
    std::vector<float> out(tets.size());
    for (std::size_t i = 0; i < tets.size(); ++i) {
        double d2 = 0.0;
        for (int a = 0; a < 4; ++a)
            for (int b = a + 1; b < 4; ++b) {
                const glm::dvec3 e = positions[tets[i][b]] - positions[tets[i][a]];
                d2 = std::max(d2, glm::dot(e, e));
            }
        // Rounded up: a bound must not shrink in float.
        out[i] = d2 > 0.0 ? std::nextafter(static_cast<float>(std::sqrt(d2)), INFINITY) : 0.0f;
    }
    return out;
}

namespace {

// The least and largest tau of any texel range in O(1): a sparse table of
// minima and maxima over runs of 2^k texels.
class TexelTauRange {
public:
    explicit TexelTauRange(const TfTexels& t) {
        const std::uint32_t n = t.count();
        lo_.emplace_back(n);
        hi_.emplace_back(n);
        for (std::uint32_t i = 0; i < n; ++i) lo_[0][i] = hi_[0][i] = t.rgba[4 * i + 3];
        for (std::uint32_t w = 1; 2 * w <= n; w *= 2) {
            const auto& plo = lo_.back();
            const auto& phi = hi_.back();
            std::vector<float> l(n - 2 * w + 1), h(n - 2 * w + 1);
            for (std::uint32_t i = 0; i < l.size(); ++i) {
                l[i] = std::min(plo[i], plo[i + w]);
                h[i] = std::max(phi[i], phi[i + w]);
            }
            lo_.push_back(std::move(l));
            hi_.push_back(std::move(h));
        }
    }
    // {least, largest} tau over texels first..last.
    std::pair<float, float> over(TexelRange r) const {
        const std::uint32_t len = r.last - r.first + 1;
        int k = 0;
        while ((2u << k) <= len) ++k;
        const std::uint32_t b = r.last + 1 - (1u << k);
        return {std::min(lo_[k][r.first], lo_[k][b]), std::max(hi_[k][r.first], hi_[k][b])};
    }

private:
    std::vector<std::vector<float>> lo_, hi_;  // [k][i]: texels i .. i + 2^k - 1
};

}  // namespace

SegmentDepthBounds segment_depth_bounds(std::span<const Tet> tets, std::span<const std::uint32_t> ids,
                                        std::span<const double> u, std::span<const float> diameter,
                                        const TfTexels& texels, double opacity_scale) {
    const TexelTauRange range(texels);
    const std::uint32_t n = texels.count();
    SegmentDepthBounds b;
    for (const std::uint32_t i : ids) {
        // The classification's margin: one texel plus the rounding of u.
        const auto [tau_lo, tau_hi] = range.over(tet_texels_read(tets[i], u, 1.0, n));
        b.depth = std::max(b.depth, double(tau_hi) * diameter[i]);
        b.slope = std::max(b.slope, 0.5 * (double(tau_hi) - double(tau_lo)) * diameter[i]);
    }
    b.depth *= opacity_scale;
    b.slope *= opacity_scale;
    return b;
}

}  // namespace ptvk
