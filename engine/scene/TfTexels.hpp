// TfTexels: the transfer function as the draw pass samples it. The 1D TF
// texture holds N texels; texel i is the TF at scalar
//     s_i = lo + (hi - lo) * i / (N - 1)
// (rgb colour, tau without the opacity scale), and the shaders read it with
// linear filtering at texel coordinate x = u * (N - 1), u the scalar
// normalised to the domain and clamped to [0, 1] (shaders/pt_common.glsl,
// tf_u). A linear sample at x reads texels floor(x) and floor(x) + 1 only,
// so tau is exactly zero over a scalar interval whenever every texel those
// reads can touch holds tau = 0: `opaque_prefix` counts the texels with
// tau > 0 (prefix sums, N + 1 entries) so the classification pass answers
// "is this tet's scalar interval inside a zero-opacity run?" with two loads
// (classify.frag, tet_is_transparent). Both arrays come from the same float
// texels that are uploaded, never from the control points, so the linear
// filter at the ends of a zero run cannot leak opacity past the test.
#pragma once

#include "mesh/TetMesh.hpp"
#include "scene/Scene.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace ptvk {

struct TfTexels {
    std::vector<float> rgba;                  // 4 floats per texel
    std::vector<std::uint32_t> opaque_prefix; // [k] = texels with tau > 0 among 0..k-1; size N + 1
    std::uint32_t count() const { return static_cast<std::uint32_t>(rgba.size() / 4); }
};

// Samples `tf` (resolved or normalised; resolved here against [lo, hi], the
// domain of tf_domain) at its `resolution` texels.
TfTexels sample_tf_texels(const TransferFunction& tf, double lo, double hi);

// The texel range [first, last] that linear samples anywhere in the texel
// coordinate interval [x0, x1] can read, widened by `margin` texels on each
// side and clamped to [0, n - 1]. The same arithmetic as classify.frag.
struct TexelRange {
    std::uint32_t first, last;
};
TexelRange texels_read(double x0, double x1, double margin, std::uint32_t n);

// The texels that linear samples anywhere in a tet's scalar interval can
// read: its vertices' u (normalised to the TF domain, clamped to [0, 1]),
// widened by `margin` texels plus the float rounding of u (relative 1e-6,
// in texels), as classify.frag's tet_is_transparent widens it by one.
TexelRange tet_texels_read(const Tet& tet, std::span<const double> u, double margin, std::uint32_t n);

// Whether every texel in r has tau == 0 (by the prefix sums).
bool texels_transparent(const TfTexels& t, TexelRange r);

// The tets that the classification's transparency test could keep, as a
// stable partition of tet ids: `order` lists the candidates in ascending id,
// then the tets left out; the first `candidates` entries are what the
// classification pass needs to see. `u[v]` is vertex v's scalar normalised
// to the TF domain. A tet is left out only when its texel range is
// transparent with one texel more margin than classify.frag's
// tet_is_transparent uses (which the float rounding of u, at most a few
// ulps, cannot cross), so every tet left out here is one the shader would
// leave out too, and the image is the same bit for bit.
struct TetPartition {
    std::vector<std::uint32_t> order;
    std::uint32_t candidates = 0;
};
TetPartition partition_transparent_tets(std::span<const Tet> tets, std::span<const double> u, const TfTexels& t);

}  // namespace ptvk
