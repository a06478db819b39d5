#version 460
// Classification pass (Marroquim et al. 2006, Section 3.1). Each fragment
// classifies one tet: it projects the four vertices, takes the four
// cross-product sign tests, looks up the case in the 81-entry table, and
// writes the thick-vertex parameters, the thickness and the sort key.
#extension GL_GOOGLE_include_directive : require
#include "pt_common.glsl"

layout(std140, set = 0, binding = BIND_CASES) uniform Cases { uvec4 case_words[21]; };
layout(set = 0, binding = BIND_GEOM, rgba32f) writeonly uniform image2D geom_image;
layout(set = 0, binding = BIND_KEY, r32f) writeonly uniform image2D key_image;
layout(std430, set = 0, binding = BIND_COUNTERS) buffer Counters { uint class_counts[PT_COUNTER_SLOTS]; };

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
// Stress-suite mutant (PtMutant::zero_tolerance_s2), 0 in every normal
// render: bit 1 = the S^2 term alone.
layout(constant_id = 1) const uint MUTANT = 0u;

float cross2(vec2 u, vec2 v) { return u.x * v.y - u.y * v.x; }
int ternary(float c, float tol) { return abs(c) <= tol ? 1 : (c > 0.0 ? 2 : 0); }

// World-space parameter of the point at screen parameter u on a segment
// whose ends have clip w wa and wb (perspective correction).
float world_param(float u, float wa, float wb) {
    const float den = u * wa + (1.0 - u) * wb;
    return den != 0.0 ? clamp(u * wa / den, 0.0, 1.0) : u;
}

void main() {
    const uint tet = uint(gl_FragCoord.y) * frame.grid_width + uint(gl_FragCoord.x);
    if (tet >= frame.tet_count) return;
    const ivec2 texel = tet_texel(tet);
    const uvec4 ids = tets[tet];
    vec3 P[4];
    vec4 clip[4];
    vec2 p[4];
    bool behind = false;
    for (int i = 0; i < 4; ++i) {
        P[i] = vertex_position(ids[i]);
        clip[i] = frame.view_proj * vec4(P[i], 1.0);
        // A vertex at or behind the near plane cannot be projected: the tet
        // is marked for the near-plane path (class 5) instead of being dropped.
        // (One definition with CpuClassifier: in front of the near plane,
        // clip z < 0, or at or behind the eye, w <= 0.)
        behind = behind || clip[i].z < 0.0 || clip[i].w <= 0.0;
        p[i] = clip[i].xy / clip[i].w;
    }
    const vec3 center = 0.25 * (P[0] + P[1] + P[2] + P[3]);
    const float key = frame.eye_ortho.w > 0.5 ? view_depth(center) : distance(center, frame.eye_ortho.xyz);
    if (behind) {
        imageStore(geom_image, texel, vec4(0.0, 0.0, 0.0, uintBitsToFloat(5u | (4u << PT_FAN_SHIFT))));
        imageStore(key_image, texel, vec4(key));
        atomicAdd(class_counts[5], 1u);
        return;
    }

    float size2 = 0.0, pmax = 0.0;
    for (int i = 0; i < 4; ++i) {
        pmax = max(pmax, max(abs(p[i].x), abs(p[i].y)));
        for (int j = i + 1; j < 4; ++j) {
            const vec2 e = p[j] - p[i];
            size2 = max(size2, dot(e, e));
        }
    }
    const float tol = ZERO_TOLERANCE * size2 +
                      ((MUTANT & 1u) != 0u ? 0.0 : 16.0 * PT_FLOAT_EPS * (pmax + 1.0) * sqrt(size2));
    const vec4 cr = vec4(cross2(p[1] - p[0], p[2] - p[0]), cross2(p[1] - p[0], p[3] - p[0]),
                         cross2(p[2] - p[0], p[3] - p[0]), cross2(p[1] - p[2], p[1] - p[3]));
    const int t1 = ternary(cr.x, tol), t2 = ternary(cr.y, tol), t3 = ternary(cr.z, tol), t4 = ternary(cr.w, tol);
    const uint index = uint(27 * t1 + 9 * t2 + 3 * t3 + t4);
    const uint word = case_words[index / 4u][index % 4u];
    const uint cls = case_class(word);
    if (cls == 0u || !(size2 > 0.0)) {
        // Degenerate projection (all four on a line, or a point): nothing to draw.
        imageStore(geom_image, texel, vec4(0.0, 0.0, 0.0, uintBitsToFloat(index << PT_CASE_INDEX_SHIFT)));
        imageStore(key_image, texel, vec4(uintBitsToFloat(0x7fc00000u)));
        atomicAdd(class_counts[0], 1u);
        return;
    }
    const uint a = case_vertex(word, 0u), b = case_vertex(word, 1u), c = case_vertex(word, 2u), d = case_vertex(word, 3u);
    vec2 params = vec2(0.0);
    vec3 X0, X1;  // the two ends of the thick segment
    if (cls == 1u) {
        // d inside triangle abc: screen barycentrics of d, then perspective
        // correction (weights divided by clip w) to world barycentrics.
        const float area = cross2(p[b] - p[a], p[c] - p[a]);
        float la = cross2(p[b] - p[d], p[c] - p[d]) / area;
        float lb = cross2(p[c] - p[d], p[a] - p[d]) / area;
        float lc = 1.0 - la - lb;
        vec3 wl = vec3(la / clip[a].w, lb / clip[b].w, lc / clip[c].w);
        wl /= (wl.x + wl.y + wl.z);
        params = wl.xy;
        X0 = P[d];
        X1 = wl.x * P[a] + wl.y * P[b] + wl.z * P[c];
    } else if (cls == 2u) {
        // Segments ab and cd cross: each gets ITS OWN parameter (the flaw of
        // VTK and DiffTetVR is to reuse one for both).
        const vec2 r = p[b] - p[a], s = p[d] - p[c];
        const float den = cross2(r, s);
        const float u = clamp(cross2(p[c] - p[a], s) / den, 0.0, 1.0);
        const float v = clamp(cross2(p[c] - p[a], r) / den, 0.0, 1.0);
        params = vec2(world_param(u, clip[a].w, clip[b].w), world_param(v, clip[c].w, clip[d].w));
        X0 = mix(P[a], P[b], params.x);
        X1 = mix(P[c], P[d], params.y);
    } else if (cls == 3u) {
        // Where line cd meets ab, from the affine dependency f = (c4, -c3,
        // c2, -c1) of the four points, perspective corrected: t = f_b w_a /
        // (f_b w_a + f_a w_b), exactly CpuClassifier's (one definition).
        const vec4 f = vec4(cr.w, -cr.z, cr.y, -cr.x);
        const float num = f[b] * clip[a].w, den = num + f[a] * clip[b].w;
        params = vec2(den != 0.0 ? clamp(num / den, 0.0, 1.0) : 0.5, 0.0);
        X0 = P[d];
        X1 = mix(P[a], P[b], params.x);
    } else {
        X0 = P[a];
        X1 = P[b];
    }
    const float l = distance(X0, X1);
    imageStore(geom_image, texel, vec4(params, l, uintBitsToFloat(word | (index << PT_CASE_INDEX_SHIFT))));
    imageStore(key_image, texel, vec4(key));
    atomicAdd(class_counts[cls], 1u);
}
