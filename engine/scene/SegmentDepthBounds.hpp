// SegmentDepthBounds: how large, and how unequal, the two optical depths of
// a fan fragment's ray segment can be under a TF. Partial pre-integration
// (fan_common.glsl, segment_weights) integrates tau linear from a = tau_f l
// at the front to b = tau_b l at the back, where l is the segment's length
// and tau_f, tau_b are TF samples at its end scalars. Within one tet l is at
// most the tet's longest edge (a tet's diameter), and every sample lies in
// the tau range of the texels the tet's scalar interval can read
// (TfTexels.hpp, texels_read with the shader's one-texel margin). So over
// the tets the draw may see,
//     q = (a + b) / 2 <= depth = max tau_hi * diameter,
//     g = (b - a) / 2, |g| <= slope = max (tau_hi - tau_lo) * diameter / 2,
// both with the opacity scale. FanPass compiles in Psi's series in g
// (kPsiSeries) when these bounds allow it, and reads the psi table otherwise.
#pragma once

#include "mesh/TetMesh.hpp"
#include "scene/TfTexels.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace ptvk {

struct SegmentDepthBounds {
    double depth = 0.0;  // bound on q = (a + b) / 2
    double slope = 0.0;  // bound on |g| = |b - a| / 2
};

// Each tet's longest edge, in double, rounded up to float (0 for a tet
// whose ids are all equal).
std::vector<float> tet_diameters(std::span<const glm::dvec3> positions, std::span<const Tet> tets);

// The bounds over the tets `ids` of `tets`; `u[v]` is vertex v's scalar
// normalised to the TF domain, `diameter[i]` tet i's (tet_diameters).
SegmentDepthBounds segment_depth_bounds(std::span<const Tet> tets, std::span<const std::uint32_t> ids,
                                        std::span<const double> u, std::span<const float> diameter,
                                        const TfTexels& texels, double opacity_scale);

}  // namespace ptvk
