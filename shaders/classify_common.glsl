// Classification pass (Marroquim et al. 2006, Section 3.1). Each fragment
// classifies one tet: it leaves out a tet that is transparent under the TF,
// projects the four vertices, takes the four cross-product sign tests,
// looks up the case in the 81-entry table, and writes the thick-vertex
// parameters, the thickness and the sort key. Included by classify.frag
// (PT_WRITE_THICK 0), classify_thick.frag (1, which also writes the
// indexed fan draw's thick vertex and case word) and classify_case.frag
// (2, the silhouette draw's: the case word and the sliver-fan test).
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_ballot : require
#include "pt_common.glsl"
#include "thick_vertex.glsl"

layout(std140, set = 0, binding = BIND_CASES) uniform Cases { uvec4 case_words[21]; };
// The outputs are colour attachments, one texel per tet (the paper's two
// RGBA32F render targets, Section 3.1): llvmpipe writes them as whole 4x4
// blocks, where storage-image or buffer stores scatter lane by lane.
layout(location = 0) out vec4 out_geom;  // PT_GEOM record (ptvk_shared.h)
layout(location = 1) out float out_key;  // PT_KEY: sort key, NaN = left out
layout(std430, set = 0, binding = BIND_COUNTERS) buffer Counters { uint class_counts[PT_COUNTER_SLOTS]; };
layout(std430, set = 0, binding = BIND_TF_OPAQUE) readonly buffer TfOpaque { uint tf_opaque_prefix[]; };
#if PT_WRITE_THICK == 1
// The indexed fan draw reads each tet's thick vertex and the CPU its case
// word (ptvk_shared.h, BIND_THICK).
layout(location = 2) out vec4 out_thick_clip;
layout(location = 3) out vec4 out_thick_ray;
layout(location = 4) out uint out_case;
#elif PT_WRITE_THICK == 2
// The silhouette draw: the case word alone (its record gather makes the
// thick vertex, draw_records.frag).
layout(location = 2) out uint out_case;
#endif

// Zero-test tolerance: a cross product is "0" when
//   |c| <= ZERO_TOLERANCE * S^2 + 16 eps (|p|max + 1) S,
// S the longest projected edge, |p|max the largest NDC coordinate of the
// four. The first term is scale invariant (a tet seen edge-on reads as
// class 3 or 4 whatever its size); the second is what float rounding
// really is: each p = clip.xy / clip.w carries a few eps * (|p| + 1)
// (the division, and the transform's terms of NDC size ~1), so a difference
// of two carries twice that and a cross product of two such edges 4 eps
// (|p| + 1) S. Off the screen centre that is far above 1e-6 S^2 for a small
// tet (S = 5e-4 at a 4K pixel, |p| = 0.9: 3e-11 against 2.5e-13), and exact
// degeneracies of axis-aligned grids became class 1/2 slivers (CpuClassifier
// uses the same formula; the stress suite's "edge-on grid off-centre, 4K").
layout(constant_id = 0) const float ZERO_TOLERANCE = 1e-6;
// Stress-suite mutants (PtMutant), 0 in every normal render: bit 1 = the
// zero test's S^2 term alone (zero_tolerance_s2); bit 2 = the thick segment
// as the difference of its two absolute end points (thickness_from_positions).
layout(constant_id = 1) const uint MUTANT = 0u;
// Count tets per class with one atomic per subgroup and class instead of
// one per tet (a hot spot: every fragment adds to the same 7 words), where
// the device has subgroup ballots in the fragment stage.
layout(constant_id = 2) const bool SUBGROUP_COUNTS = false;
// Whether culling is on (render.cull_transparent) and the frame's TF has a
// texel of tau = 0: else no tet is left out, and the test below is compiled out
// (ClassifyPass's variants; llvmpipe would run its two lookups per lane).
layout(constant_id = 3) const bool TF_CULL = true;
// Whether the draw reads PT_SLIVER_FAN (the silhouette draw; the indexed
// draw's fans need no test: ClassifyPass).
layout(constant_id = 4) const bool SLIVER_FANS = true;

void count_class(uint slot) {
    if (SUBGROUP_COUNTS) {
        for (uint k = 0u; k < 7u; ++k) {
            const uint n = subgroupBallotBitCount(subgroupBallot(slot == k));
            if (n > 0u && subgroupElect()) atomicAdd(class_counts[k], n);
        }
    } else {
        atomicAdd(class_counts[slot], 1u);
    }
}

// Whether the tet contributes exactly nothing: its scalar interval lies in a
// run of the TF where tau is zero. Every scalar a fragment of this tet can
// sample (the fan's interpolants, the near-plane path's exact entry and
// exit, the cut at an opaque surface) lies in [min S, max S] up to float
// rounding, and a linear TF sample at texel coordinate x reads texels
// floor(x) and floor(x) + 1; the texel range below covers those reads with
// a margin of one texel plus the rounding of s (relative 1e-6 of |s|, in
// texels). With tau = 0 on every such texel, alpha = 0 and the emitted
// colour is 0 in both colourings (average: C * alpha; partial
// pre-integration: zeta = 1 and Psi(0, 0) = 1), so the blend leaves the
// pixel bit for bit as it was. The arithmetic is TfTexels.hpp's
// texels_read.
bool tet_is_transparent(vec4 S) {
    if (!TF_CULL) return false;
    const float lo = min(min(S.x, S.y), min(S.z, S.w)), hi = max(max(S.x, S.y), max(S.z, S.w));
    const float n1 = frame.tf_cull.x;
    const float margin = frame.tf_cull.z + n1 * 1e-6 * (1.0 + max(abs(lo), abs(hi)) * frame.tf_range.y);
    const float first = clamp(floor(tf_u(lo) * n1 - margin), 0.0, n1);
    const float last = clamp(floor(tf_u(hi) * n1 + margin) + 1.0, 0.0, n1);
    return tf_opaque_prefix[uint(last) + 1u] == tf_opaque_prefix[uint(first)];
}


// Element k (0..3) of four values by selects: a local array indexed by a
// per-lane value is a gather lane by lane on llvmpipe.
vec4 pick(vec4 v0, vec4 v1, vec4 v2, vec4 v3, uint k) { return k < 2u ? (k == 0u ? v0 : v1) : (k == 2u ? v2 : v3); }
float pick(vec4 v, uint k) { return k < 2u ? (k == 0u ? v.x : v.y) : (k == 2u ? v.z : v.w); }
int ternary(float c, float tol) { return abs(c) <= tol ? 1 : (c > 0.0 ? 2 : 0); }


#if PT_WRITE_THICK
// Whether a fan of class 1 to 3 has a piece (T, u, v) whose thick vertex
// lies within two of the rasteriser's sub-pixel steps of the piece's
// outline edge uv (PT_SLIVER_FAN). Each of the three points moves by up to
// half a step on each axis when the rasteriser snaps it, so the coverage of
// such a sliver (and of the neighbour whose outline runs along its spoke,
// a mesh edge) is the snapped geometry's, not the float one's; the
// silhouette draw's fragments choose their piece on float positions, and
// there that can give a pixel to the sliver that the neighbour's snapped
// outline leaves out, and the neighbour's share of the ray is lost (Spx's
// golden view: a piece 0.0024 px high, one pixel 7e-3 dark in alpha). The
// silhouette draw draws such a tet's fan triangles instead, whose coverage
// is the rasteriser's own, as the fans' is. The outline edges per class:
// 1 ab, bc, ca; 2 ac, cb, bd, da; 3 ac, cb (T on ba). Window pixels.
bool sliver_fan(uint cls, vec2 T, vec2 pa, vec2 pb, vec2 pc, vec2 pd) {
    const vec2 px = 1.0 / frame.pixel_ray.xy;  // pixels per NDC unit
    const vec2 t = T * px, a = pa * px, b = pb * px, c = pc * px, d = pd * px;
    const bool c1 = cls == 1u, c2 = cls == 2u;
    vec2 u[4], v[4];
    u[0] = a;
    v[0] = c1 ? b : c;
    u[1] = c1 ? b : c;
    v[1] = c1 ? c : b;
    u[2] = c1 ? c : c2 ? b : c;
    v[2] = c1 ? a : c2 ? d : b;
    u[3] = c2 ? d : u[2];
    v[3] = c2 ? a : v[2];
    // height = |[u - t x v - t]| / |v - u| < 2 steps, squared.
    const float steps2 = 4.0 / (float(frame.subpixel_steps) * float(frame.subpixel_steps));
    bool thin = false;
    for (int k = 0; k < 4; ++k) {
        const vec2 e = v[k] - u[k];
        const float twice_area = cross2(u[k] - t, v[k] - t);
        thin = thin || twice_area * twice_area < steps2 * dot(e, e);
    }
    return cls >= 1u && cls <= 3u && thin;
}
#endif

#if PT_WRITE_THICK == 2
// The range of the silhouette draw's screen regions (engine/pt/
// ScreenRegions.hpp) that the bounding box of the projected vertices (NDC),
// widened by the frame's margin, touches: first and last column, first and
// last row, PT_REGION_BITS each. A box that is not finite (never for a
// tet in front of the eye; kept exact anyway) takes every region.
uint screen_regions(vec2 pa, vec2 pb, vec2 pc, vec2 pd) {
    const vec2 lo = min(min(pa, pb), min(pc, pd)), hi = max(max(pa, pb), max(pc, pd));
    const vec2 last = frame.region_last.xy;
    vec2 r0 = clamp(floor((lo + 1.0) * frame.region_scale.xy - frame.region_scale.zw), vec2(0.0), last);
    vec2 r1 = clamp(floor((hi + 1.0) * frame.region_scale.xy + frame.region_scale.zw), vec2(0.0), last);
    if (any(isnan(lo)) || any(isnan(hi)) || any(isinf(lo)) || any(isinf(hi))) {
        r0 = vec2(0.0);
        r1 = last;
    }
    const uvec2 a = uvec2(r0), b = uvec2(r1);
    return a.x | (b.x << PT_REGION_BITS) | (a.y << (2u * PT_REGION_BITS)) | (b.y << (3u * PT_REGION_BITS));
}
#endif

// The four vertices' clip positions and NDC xy. A vertex at or behind the
// near plane cannot be projected: `behind` marks the tet for the
// near-plane path (class 5) instead of dropping it. (One definition with
// CpuClassifier: in front of the near plane, clip z < 0, or at or behind
// the eye, w <= 0.)
bool project(vec3 P[4], out vec4 clip[4], out vec2 p[4]) {
    bool behind = false;
    for (int i = 0; i < 4; ++i) {
        clip[i] = frame.view_proj * vec4(P[i], 1.0);
        behind = behind || clip[i].z < 0.0 || clip[i].w <= 0.0;
        p[i] = clip[i].xy / clip[i].w;
    }
    return behind;
}

// The zero test's tolerance (ZERO_TOLERANCE above) and S^2, the longest
// projected edge squared.
float zero_tolerance(vec2 p[4], out float size2) {
    float pmax = 0.0;
    size2 = 0.0;
    for (int i = 0; i < 4; ++i) {
        pmax = max(pmax, max(abs(p[i].x), abs(p[i].y)));
        for (int j = i + 1; j < 4; ++j) {
            const vec2 e = p[j] - p[i];
            size2 = max(size2, dot(e, e));
        }
    }
    return ZERO_TOLERANCE * size2 +
           ((MUTANT & 1u) != 0u ? 0.0 : 16.0 * PT_FLOAT_EPS * (pmax + 1.0) * sqrt(size2));
}

// The four cross-product sign tests (Section 3.1): [p1-p0 x p2-p0],
// [p1-p0 x p3-p0], [p2-p0 x p3-p0], [p1-p2 x p1-p3].
vec4 case_crosses(vec2 p[4]) {
    return vec4(cross2(p[1] - p[0], p[2] - p[0]), cross2(p[1] - p[0], p[3] - p[0]), cross2(p[2] - p[0], p[3] - p[0]),
                cross2(p[1] - p[2], p[1] - p[3]));
}

// The case table's index of the four tests' outcomes (0 negative, 1 zero,
// 2 positive), in base 3.
uint case_index(vec4 cr, float tol) {
    return uint(27 * ternary(cr.x, tol) + 9 * ternary(cr.y, tol) + 3 * ternary(cr.z, tol) + ternary(cr.w, tol));
}

// The thick vertex's world-space (perspective-correct) weights for a tet of
// class 1 to 3 whose permuted vertices (a, b, c, d) have (p.x, p.y, w, 1/w)
// ra..rd: wabc the weights of a, b, c, tcd the parameter on cd, and u
// ab's screen parameter (class 2). Screen-space parameters are two ratios
// over one denominator:
//   class 1, d inside triangle abc: the barycentrics of d,
//     la = [bd x cd] / [ba x ca], lb = [cd x ad] / [ba x ca];
//   class 2, segments ab and cd cross (each gets ITS OWN parameter; the
//     flaw of VTK and DiffTetVR is to reuse one):
//     u = [ca x cd] / [ab x cd], v = [ca x ab] / [ab x cd];
//   class 3, d on segment ab: where line cd meets ab, from the affine
//     dependency f = (c4, -c3, c2, -c1) of the four points (the cross
//     products cr), perspective corrected below:
//     t = f_b w_a / (f_b w_a + f_a w_b), exactly CpuClassifier's (one
//     definition).
// The classes share one straight-line path with their differences in
// selects: llvmpipe runs every class's branch under a mask.
void thick_parameters(uint cls, uvec4 perm, vec4 cr, vec4 ra, vec4 rb, vec4 rc, vec4 rd, out vec3 wabc,
                      out float tcd, out float u) {
    const vec2 pa = ra.xy, pb = rb.xy, pc = rc.xy, pd = rd.xy;
    const vec4 iw = vec4(ra.w, rb.w, rc.w, rd.w);
    const bool c1 = cls == 1u;
    const vec2 ab = pb - pa;
    const vec2 x1 = c1 ? pb - pd : pc - pa, y1 = c1 ? pc - pd : pd - pc;
    const vec2 x2 = c1 ? pc - pd : pc - pa, y2 = c1 ? pa - pd : ab;
    const float n1 = cross2(x1, y1);
    const float n2 = cross2(x2, y2);
    const float den = cross2(ab, c1 ? pc - pa : pd - pc);
    const float q1 = n1 / den, q2 = n2 / den;
    // Screen weights divided by clip w, renormalised. Class 1 weighs a, b,
    // c by (la, lb, 1 - la - lb); classes 2 and 3 weigh a, b by (1 - u, u),
    // and class 2 also c, d by (1 - v, v).
    u = clamp(q1, 0.0, 1.0);
    const float v = clamp(q2, 0.0, 1.0);
    const vec3 sw = c1 ? vec3(q1, q2, 1.0 - q1 - q2) : vec3(1.0 - u, u, 0.0);
    wabc = sw * iw.xyz;
    wabc /= (wabc.x + wabc.y + wabc.z);
    if (cls == 3u) {
        const vec4 f = vec4(cr.w, -cr.z, cr.y, -cr.x);
        const float num = pick(f, perm.y) * ra.z, den3 = num + pick(f, perm.x) * rb.z;
        const float t = den3 != 0.0 ? clamp(num / den3, 0.0, 1.0) : 0.5;
        wabc = vec3(1.0 - t, t, 0.0);
    }
    const vec2 wcd = vec2((1.0 - v) * iw.z, v * iw.w);
    tcd = wcd.y / (wcd.x + wcd.y);
}

void main() {
    const uint tet = (uint(gl_FragCoord.y) << frame.grid_shift) | uint(gl_FragCoord.x);
    if (tet >= frame.classified_count) return;
    const uvec4 ids = mesh_tet(tet);
    vec3 P[4];
    float S[4];
    for (int i = 0; i < 4; ++i) {
        const vec4 v = mesh_vertex(ids[i]);
        P[i] = v.xyz;
        S[i] = v.w;
    }
    // One exit: llvmpipe runs every branch of a fragment shader under a
    // mask, so each output is written once, at the end, and the class is
    // counted once.
    vec4 geom = vec4(0.0);
    float key = uintBitsToFloat(0x7fc00000u);  // NaN: never sorted, never drawn
    uint slot;                                 // counter slot: class, 0, 5 or PT_COUNTER_TRANSPARENT
#if PT_WRITE_THICK == 1
    vec4 thick_clip = vec4(0.0), thick_ray = vec4(0.0);
#endif
    bool sliver = false;
    uint regions = 0u;  // the silhouette's screen-region range (PT_REGION_SHIFT)
    vec4 clip[4];
    vec2 p[4];
    const bool behind = project(P, clip, p);
    const vec3 center = 0.25 * (P[0] + P[1] + P[2] + P[3]);
    const float depth_ortho = view_depth(center), depth_persp = distance(center, frame.eye_ortho.xyz);
    const float depth = frame_is_ortho() ? depth_ortho : depth_persp;  // a select (pt_frame.glsl)
    if (tet_is_transparent(vec4(S[0], S[1], S[2], S[3]))) {
        slot = PT_COUNTER_TRANSPARENT;
    } else if (behind) {
        geom = vec4(0.0, 0.0, 0.0, uintBitsToFloat(5u | (4u << PT_FAN_SHIFT)));
        key = depth;
        slot = 5u;
    } else {
        float size2;
        const float tol = zero_tolerance(p, size2);
        const vec4 cr = case_crosses(p);
        const uint index = case_index(cr, tol);
        const uint word = case_words[index / 4u][index % 4u];
        const uint cls = case_class(word);
        if (cls == 0u || !(size2 > 0.0)) {
            // Degenerate projection (all four on a line, or a point): nothing to draw.
            geom = vec4(0.0, 0.0, 0.0, uintBitsToFloat(index << PT_CASE_INDEX_SHIFT));
            slot = 0u;
        } else {
            // The case's permutation (a, b, c, d), applied once.
            const uvec4 perm = uvec4(case_vertex(word, 0u), case_vertex(word, 1u), case_vertex(word, 2u),
                                     case_vertex(word, 3u));
            // Each vertex as (x, y, z, s) and (p.x, p.y, w, 1 / w).
            vec4 Q[4], R[4];
            for (int i = 0; i < 4; ++i) {
                Q[i] = vec4(P[i], S[i]);
                R[i] = vec4(p[i], clip[i].w, 1.0 / clip[i].w);
            }
            const vec4 ra = pick(R[0], R[1], R[2], R[3], perm.x), rb = pick(R[0], R[1], R[2], R[3], perm.y);
            const vec4 rc = pick(R[0], R[1], R[2], R[3], perm.z), rd = pick(R[0], R[1], R[2], R[3], perm.w);
            vec3 wabc;
            float tcd, u;
            thick_parameters(cls, perm, cr, ra, rb, rc, rd, wabc, tcd, u);
            const vec2 params = cls == 1u   ? wabc.xy
                                : cls == 2u ? vec2(wabc.y, tcd)
                                : cls == 3u ? vec2(wabc.y, 0.0)
                                            : vec2(0.0);
            vec3 X0 = vec3(0.0), dX = vec3(0.0);
            float s0 = 0.0, s1 = 0.0;
#if PT_WRITE_THICK != 2
            const vec4 qa = pick(Q[0], Q[1], Q[2], Q[3], perm.x), qb = pick(Q[0], Q[1], Q[2], Q[3], perm.y);
            const vec4 qc = pick(Q[0], Q[1], Q[2], Q[3], perm.z), qd = pick(Q[0], Q[1], Q[2], Q[3], perm.w);
            vec4 w0, w1;
            thick_weights(cls, wabc, tcd, w0, w1);
            thick_segment(w0, w1, qa.xyz, qb.xyz, qc.xyz, qd.xyz, vec4(qa.w, qb.w, qc.w, qd.w), (MUTANT & 2u) != 0u,
                          X0, dX, s0, s1);
#endif
            // The thickness; 0 in the silhouette draw's classification,
            // whose record gather rebuilds the thick segment from the
            // parameters (draw_records.frag) and nothing reads it here:
            // left out, so are the picks of the world positions it alone
            // needs (W1: 1.2 ms of the pass, median of 6 paired rounds).
            geom = vec4(params, length(dX), uintBitsToFloat(word | (index << PT_CASE_INDEX_SHIFT)));
            key = depth;
            slot = cls;
#if PT_WRITE_THICK == 1
            thick_vertex(X0, dX, s0, s1, thick_clip, thick_ray);
#elif PT_WRITE_THICK == 2
            // The thick vertex's screen position, where the thick segment
            // projects to a point: d (classes 1 and 3), or where ab and cd
            // cross (class 2, at ab's screen parameter u). Within rounding
            // of the projection of its front end that the record gather
            // computes (draw_records.frag), and a sliver's test is a
            // threshold of two sub-pixel steps.
            const vec2 pa = ra.xy, pb = rb.xy, pc = rc.xy, pd = rd.xy;
            sliver = SLIVER_FANS && sliver_fan(cls, cls == 2u ? pa + u * (pb - pa) : pd, pa, pb, pc, pd);
            regions = screen_regions(pa, pb, pc, pd);
#endif
        }
    }
    out_geom = geom;
    out_key = key;
#if PT_WRITE_THICK
#if PT_WRITE_THICK == 1
    out_thick_clip = thick_clip;
    out_thick_ray = thick_ray;
#endif
    // The CPU counts the classes from these (the indexed draw reads them
    // back anyway): the case word with PT_SLIVER_FAN, or the counter slot
    // of a tet not drawn.
    out_case = slot >= 1u && slot <= 4u
                   ? (floatBitsToUint(geom.w) & 0xffffu) | (sliver ? PT_SLIVER_FAN : 0u) | (regions << PT_REGION_SHIFT)
                   : slot;
#else
    count_class(slot);
#endif
}
