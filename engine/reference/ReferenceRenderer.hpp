// The exact reference renderer: CPU ray casting in double precision through
// every tet a pixel's ray crosses, with the emission-absorption integral of
// Williams & Max (1992) evaluated exactly for the piecewise-linear transfer
// function. It shares only TetMesh, CameraState, TransferFunction, the
// opaque glTF surfaces (GltfScene) and the closed-form segment integral of
// pt/OpticalModel with the PT path, so PT images can be measured against it.
//
// Per ray:
//   1. TetBvh finds the candidate tets; ray_tet_interval gives each crossing
//      its exact entry/exit parameter from the four face planes (zero-volume
//      tets are not in the BVH and contribute nothing).
//   2. The segments are sorted by entry parameter and composited front to
//      back; gaps between segments (non-convex meshes, holes, separate parts)
//      need no special case.
//   3. Inside a tet the scalar is linear along the ray. Each segment is split
//      wherever the scalar crosses a control point of the transfer function;
//      on each piece colour and tau are linear in the ray parameter, so
//      integrate_segment_linear (Moreland & Angel's closed form) is exact.
//      Steps (two control points with the same s) are exact too: pieces end
//      at the step and take the one-sided limit of their own side.
//
// Where rays start: a perspective ray starts at the EYE (t >= 0), not at the
// near plane, so a camera inside the mesh integrates from the eye itself; an
// orthographic ray starts on the near plane (depth 0), since orthographic
// near planes may lie behind the eye. Rays stop at the camera's far plane,
// as PT's draw does: the automatic far plane encloses the bounds, so only a
// user far plane that cuts the mesh changes anything.
//
// Compositing keeps the optical depth D in front of each piece and weights
// the piece's premultiplied emission by exp(-D); the pixel's alpha is
// 1 - exp(-D_total) (expm1). This equals C += (1-A) c, A += (1-A) a exactly
// in real arithmetic and keeps full relative precision for thin media.
#pragma once

#include "core/Result.hpp"
#include "image/ImageIo.hpp"
#include "mesh/TetMesh.hpp"
#include "reference/TetBvh.hpp"
#include "scene/Camera.hpp"
#include "scene/GltfScene.hpp"
#include "scene/Scene.hpp"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace ptvk {

struct ReferenceOptions {
    std::uint32_t width = 0, height = 0;
    std::uint32_t supersample = 1;  // per axis: s x s rays per pixel, averaged (1..64)
    unsigned threads = 0;           // 0 = hardware_concurrency
    bool progress = true;           // progress bar on stderr (only if it is a terminal and the run takes > 1 s)
    // Start perspective rays on the near plane instead of at the eye, as PT
    // does (it clips there): for comparisons where the near plane cuts the
    // mesh, so that the clipping itself is not counted as error.
    bool start_at_near_plane = false;
    // Opaque context geometry (a scene's glTF): each ray stops at the
    // nearest triangle and the surface, shaded as the opaque pass shades it
    // (base colour * (0.25 + 0.75 |n . l|), headlight), shows behind the
    // volume in front of it. Tested by brute force per ray: meant for
    // context geometry of modest size.
    const GltfScene* opaque = nullptr;
};

// The same image in double precision (premultiplied linear RGBA, row-major,
// top row first): render_reference rounds this to float.
struct ReferenceImage {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<glm::dvec4> pixels;
};

// One crossing of a ray through a tet: parameters and the scalar at both ends.
struct ReferenceSegment {
    double t0 = 0.0, t1 = 0.0;
    double s0 = 0.0, s1 = 0.0;
    std::uint32_t tet = 0;
};

// Per-thread scratch, reused from ray to ray; it grows to the largest number
// of crossings of one ray, never with the image size.
struct ReferenceScratch {
    std::vector<std::uint32_t> stack;
    std::vector<std::uint32_t> candidates;
    std::vector<ReferenceSegment> segments;
};

// The mesh in the recentred frame, its BVH and the transfer function ready
// for exact piecewise integration. Immutable after create: trace() may be
// called from many threads at once, each with its own scratch.
class ReferenceTracer {
public:
    // `tf` must already be in data units (TransferFunction::resolved), with
    // points sorted by s, finite, tau >= 0; `origin` is the recentring origin
    // the camera uses (normally mesh.bounds().center()).
    static Result<ReferenceTracer> create(const TetMesh& mesh, const TransferFunction& tf, const glm::dvec3& origin);

    // Premultiplied RGBA of the ray o + t d for t >= t_min, o in the
    // recentred frame and d of unit length (so t is in world units).
    // Afterwards scratch.segments holds the ray's crossings in the order
    // they were composited.
    // Only t_min <= t <= t_max counts (t_max: an opaque surface).
    glm::dvec4 trace(const glm::dvec3& o, const glm::dvec3& d, double t_min, ReferenceScratch& scratch,
                     double t_max = std::numeric_limits<double>::infinity()) const;

    // The exact integral of one segment of length l whose scalar goes
    // linearly from s0 (front) to s1 (back): premultiplied rgb, and the
    // optical depth in w (alpha = 1 - exp(-w)).
    glm::dvec4 integrate_segment(double s0, double s1, double l) const;

    const TetBvh& bvh() const { return bvh_; }

private:
    struct Interval {  // a piece of the TF where colour and tau are linear in s
        double s_lo, s_hi;
        glm::dvec3 c_lo, c_hi;
        double tau_lo, tau_hi;
    };
    void eval(double s_mid, double s, glm::dvec3& c, double& tau) const;

    std::vector<glm::dvec3> positions_;  // recentred
    std::vector<Tet> tets_;
    std::vector<double> scalar_;
    TetBvh bvh_;
    std::vector<double> breaks_;       // distinct control-point s, ascending
    std::vector<TfPoint> points_;      // with opacity_scale applied to tau
};

// A camera ray through NDC (x, y) (Vulkan: y down, depth 0..1), in the
// recentred frame: perspective rays start at the eye, orthographic ones on
// the near plane; dir has unit length.
struct ReferenceRay {
    glm::dvec3 origin{0.0};
    glm::dvec3 dir{0.0, 0.0, -1.0};
};
ReferenceRay reference_camera_ray(const CameraState& cam, const glm::dmat4& inv_view_proj, double ndc_x, double ndc_y,
                                  bool start_at_near_plane = false);

// Renders one ray per pixel centre (NDC ((x+0.5)/W*2-1, (y+0.5)/H*2-1)), or
// the average of an s x s grid of sub-pixel rays. Multithreaded over 16x16
// tiles taken from a shared counter; every pixel is computed independently
// in a fixed order, so the bits do not depend on the thread count.
Result<ReferenceImage> render_reference_double(const TetMesh& mesh, const TransferFunction& tf,
                                               const CameraState& cam, const glm::dvec3& origin,
                                               const ReferenceOptions& opt);
Result<RgbaImage> render_reference(const TetMesh& mesh, const TransferFunction& tf, const CameraState& cam,
                                   const glm::dvec3& origin, const ReferenceOptions& opt);

// A stable 64-bit FNV-1a hash (16 hex digits) of everything the image
// depends on: positions, tets and active scalar, TF points and opacity scale,
// the camera matrices and projection kind, the size and supersampling (not
// the thread count or progress flag, which do not change the bits), and a
// version of this algorithm. For caching references on disk.
std::string reference_cache_key(const TetMesh& mesh, const TransferFunction& tf, const CameraState& cam,
                                const ReferenceOptions& opt);

}  // namespace ptvk
