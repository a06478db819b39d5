// CpuClassifier: the double-precision reference of the GPU classification
// pass (Marroquim et al. 2006, Section 3.1 and Figure 4). Tests compare the
// GPU's PT_GEOM / PT_KEY records (ptvk_shared.h) against it.
//
// Unlike PTINT, the tests run on the perspective-divided positions (NDC), and
// every thick-vertex parameter is converted back to WORLD space with the
// perspective correction, so the thickness is a world length and the front
// and back scalars are the true values on the ray through the thick vertex.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstdint>

namespace ptvk {

// Vulkan clip conventions: clip = proj * view * (world, 1), depth 0..1, no y
// flip in proj. The eye space is right-handed and looks down -z (glm::lookAt),
// so the eye-space depth of a point is -(view * p).z.
struct CpuCamera {
    glm::dmat4 view;
    glm::dmat4 proj;
    glm::dvec3 eye;  // world position of the eye (used under perspective)
    bool ortho;
};

// Class of a tet with a vertex at clip w <= 0 (on or behind the eye plane):
// the four tests are meaningless there (the divide flips or blows up), so
// such tets are not classified; the GPU engine draws them with a separate
// near-plane path. Outside the 0..4 range of the table on purpose.
inline constexpr std::uint32_t kClassNearPlane = 5u;
// `index` of a tet whose tests were not evaluated (class kClassNearPlane).
inline constexpr std::uint32_t kNoCaseIndex = 81u;

struct CpuTetClass {
    std::uint32_t index;  // ternary case index of the four tests (ptvk_shared.h)
    std::uint32_t word;   // the table entry (0 = discard); the GPU's geom.w is
                          // word | index << PT_CASE_INDEX_SHIFT (gpu_word())
    std::uint32_t cls;    // case_class(word), or kClassNearPlane
    glm::dvec2 params;    // thick-vertex parameters in world space (ptvk_shared.h)
    double s_front, s_back;  // scalar at the front / back point
    double thickness;        // |back - front| in world units
    double key;              // sort key: eye distance / eye depth of the centroid
    glm::dvec3 front, back;  // world points of the thick segment, front nearer the eye
};

// Classifies one tet. A test counts as zero when
//     |cross| <= zero_tol * S^2,   S = the longest projected (NDC) edge.
// Why relative to S^2: a cross product of projected edge vectors scales with
// the square of the projection's size, so |cross| / S^2 is dimensionless --
// roughly the height of a vertex over the line through two others, as a
// fraction of the tet's projected size. The decision is therefore the same
// whether the mesh is in millimetres or kilometres and whether the camera is
// near or far (scale invariance); an absolute epsilon would call every small
// or distant tet degenerate and no large one.
//
// Zero area (S == 0, or all four points collinear within the tolerance) gives
// word 0; so does a sign pattern made unrealisable by the tolerance, which can
// only happen when every |cross| is within a few zero_tol * S^2, i.e. for a
// projection of negligible area. Discarded (word 0) and near-plane tets keep a
// finite key (the centroid's) and front = back = centroid, thickness 0, so the
// output never holds a NaN; the GPU marks discarded tets with a NaN key instead.
//
// One definition with the GPU (classify.frag): the tolerance also carries
// the rounding of the projection, 16 u (|p|max + 1) S with u the unit
// roundoff of the arithmetic the GPU classifies in (float; see the
// shader's comment for the derivation), and a vertex in front of the near
// plane (clip z < 0) sends the tet to the near-plane path as w <= 0 does.
// unit_roundoff = 0 leaves the scale-invariant term alone.
inline constexpr double kGpuUnitRoundoff = 1.0 / (1 << 24);
CpuTetClass classify_tet(const std::array<glm::dvec3, 4>& world, const std::array<double, 4>& scalar,
                         const CpuCamera& cam, double zero_tol, double unit_roundoff = kGpuUnitRoundoff);

// The sort key of a world point: distance to the eye under perspective,
// eye-space depth under ortho (larger is farther), as in PT_KEY.
double camera_key(const CpuCamera& cam, const glm::dvec3& p);

// The word the GPU stores in geom.w (as bits): entry | index << 16.
std::uint32_t gpu_word(const CpuTetClass& c);

}  // namespace ptvk
