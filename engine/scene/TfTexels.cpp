#include "scene/TfTexels.hpp"

#include <algorithm>
#include <cmath>

namespace ptvk {

TfTexels sample_tf_texels(const TransferFunction& tf_in, double lo, double hi) {
    const TransferFunction tf = tf_in.resolved(lo, hi);
    const std::uint32_t n = tf.resolution;
    TfTexels t;
    t.rgba.resize(std::size_t(n) * 4);
    t.opaque_prefix.assign(std::size_t(n) + 1, 0);
    for (std::uint32_t i = 0; i < n; ++i) {
        const double s = lo + (hi - lo) * double(i) / double(n - 1);
        const glm::dvec3 c = tf.color_at(s);
        t.rgba[4 * i + 0] = static_cast<float>(c.r);
        t.rgba[4 * i + 1] = static_cast<float>(c.g);
        t.rgba[4 * i + 2] = static_cast<float>(c.b);
        // tau without the opacity scale: the scale is a uniform, so the
        // explorer can change it without a re-upload.
        const float tau = static_cast<float>(tf.tau_at(s) / std::max(tf.opacity_scale, 1e-300));
        t.rgba[4 * i + 3] = tau;
        t.opaque_prefix[i + 1] = t.opaque_prefix[i] + (tau > 0.0f ? 1u : 0u);
    }
    return t;
}

TexelRange texels_read(double x0, double x1, double margin, std::uint32_t n) {
    const double top = double(n - 1);
    const double a = std::clamp(std::floor(x0 - margin), 0.0, top);
    const double b = std::clamp(std::floor(x1 + margin) + 1.0, 0.0, top);
    return {static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b)};
}

bool texels_transparent(const TfTexels& t, TexelRange r) {
    return t.opaque_prefix[r.last + 1] == t.opaque_prefix[r.first];
}

TexelRange tet_texels_read(const Tet& tet, std::span<const double> u, double margin, std::uint32_t n) {
    double lo = u[tet[0]], hi = lo;
    for (int k = 1; k < 4; ++k) {
        lo = std::min(lo, u[tet[k]]);
        hi = std::max(hi, u[tet[k]]);
    }
    lo = std::clamp(lo, 0.0, 1.0);
    hi = std::clamp(hi, 0.0, 1.0);
    const double n1 = double(n - 1);
    return texels_read(lo * n1, hi * n1, margin + n1 * 1e-6 * (1.0 + std::max(std::abs(lo), std::abs(hi))), n);
}

TetPartition partition_transparent_tets(std::span<const Tet> tets, std::span<const double> u, const TfTexels& t) {
    TetPartition p;
    p.order.resize(tets.size());
    const std::uint32_t n = t.count();
    std::vector<std::uint32_t> left_out;
    std::uint32_t kept = 0;
    for (std::uint32_t i = 0; i < tets.size(); ++i) {
        // The shader's margin (one texel plus the rounding of u) and one more texel.
        if (texels_transparent(t, tet_texels_read(tets[i], u, 2.0, n)))
            left_out.push_back(i);
        else
            p.order[kept++] = i;
    }
    std::copy(left_out.begin(), left_out.end(), p.order.begin() + kept);
    p.candidates = kept;
    return p;
}

}  // namespace ptvk
