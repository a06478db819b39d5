// Classification pass (Marroquim et al. 2006, Section 3.1). Each fragment
// classifies one tet: it leaves out a tet that is transparent under the TF,
// projects the four vertices, takes the four cross-product sign tests,
// looks up the case in the 81-entry table, and writes the thick-vertex
// parameters, the thickness and the sort key. Included by classify.frag
// (PT_WRITE_THICK 0) and classify_thick.frag (1, which also writes the
// indexed fan draw's thick vertex and case word).
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_ballot : require
#include "pt_common.glsl"

layout(std140, set = 0, binding = BIND_CASES) uniform Cases { uvec4 case_words[21]; };
layout(set = 0, binding = BIND_GEOM, rgba32f) writeonly uniform image2D geom_image;
layout(set = 0, binding = BIND_KEY, r32f) writeonly uniform image2D key_image;
layout(std430, set = 0, binding = BIND_COUNTERS) buffer Counters { uint class_counts[PT_COUNTER_SLOTS]; };
layout(std430, set = 0, binding = BIND_TF_OPAQUE) readonly buffer TfOpaque { uint tf_opaque_prefix[]; };
#if PT_WRITE_THICK
// The indexed fan draw reads each tet's thick vertex and the CPU its case
// word (ptvk_shared.h, BIND_THICK).
layout(std430, set = 0, binding = BIND_THICK) writeonly buffer Thick { vec4 thick[]; };
layout(std430, set = 0, binding = BIND_CASE_WORDS) writeonly buffer CaseWords { uint case_words_out[]; };
#endif

// Zero-test tolerance relative to the squared projected size: a cross
// product is "0" when |c| <= tol * S^2, S the longest projected edge. The
// ratio is scale invariant, so a tet viewed exactly edge-on reads as class
// 3 or 4 whatever its size or distance; float rounding of the projection is
// about 1e-7 * S^2, well inside the default 1e-6.
layout(constant_id = 0) const float ZERO_TOLERANCE = 1e-6;
// Count tets per class with one atomic per subgroup and class instead of
// one per tet (a hot spot: every fragment adds to the same 7 words), where
// the device has subgroup ballots in the fragment stage.
layout(constant_id = 1) const bool SUBGROUP_COUNTS = false;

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
    if (frame.tf_cull.y < 0.5) return false;
    const float lo = min(min(S.x, S.y), min(S.z, S.w)), hi = max(max(S.x, S.y), max(S.z, S.w));
    const float n1 = frame.tf_cull.x;
    const float margin = frame.tf_cull.z + n1 * 1e-6 * (1.0 + max(abs(lo), abs(hi)) * frame.tf_range.y);
    const float first = clamp(floor(tf_u(lo) * n1 - margin), 0.0, n1);
    const float last = clamp(floor(tf_u(hi) * n1 + margin) + 1.0, 0.0, n1);
    return tf_opaque_prefix[uint(last) + 1u] == tf_opaque_prefix[uint(first)];
}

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
    float S[4];
    for (int i = 0; i < 4; ++i) {
        const vec4 v = vertices[ids[i]];
        P[i] = v.xyz;
        S[i] = v.w;
    }
    if (tet_is_transparent(vec4(S[0], S[1], S[2], S[3]))) {
        // Left out: never sorted, never drawn (a NaN key, class 0).
        imageStore(geom_image, texel, vec4(0.0));
        imageStore(key_image, texel, vec4(uintBitsToFloat(0x7fc00000u)));
        count_class(PT_COUNTER_TRANSPARENT);
        return;
    }
    vec4 clip[4];
    vec2 p[4];
    bool behind = false;
    for (int i = 0; i < 4; ++i) {
        clip[i] = frame.view_proj * vec4(P[i], 1.0);
        // A vertex at or behind the near plane cannot be projected: the tet
        // is marked for the near-plane path (class 5) instead of being dropped.
        behind = behind || clip[i].z < 0.0 || clip[i].w <= 0.0;
        p[i] = clip[i].xy / clip[i].w;
    }
    const vec3 center = 0.25 * (P[0] + P[1] + P[2] + P[3]);
    const float key = frame.eye_ortho.w > 0.5 ? view_depth(center) : distance(center, frame.eye_ortho.xyz);
    if (behind) {
        imageStore(geom_image, texel, vec4(0.0, 0.0, 0.0, uintBitsToFloat(5u | (4u << PT_FAN_SHIFT))));
        imageStore(key_image, texel, vec4(key));
#if PT_WRITE_THICK
        case_words_out[tet] = 5u;
#endif
        count_class(5u);
        return;
    }

    float size2 = 0.0;
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) {
            const vec2 e = p[j] - p[i];
            size2 = max(size2, dot(e, e));
        }
    const float tol = ZERO_TOLERANCE * size2;
    const int t1 = ternary(cross2(p[1] - p[0], p[2] - p[0]), tol);
    const int t2 = ternary(cross2(p[1] - p[0], p[3] - p[0]), tol);
    const int t3 = ternary(cross2(p[2] - p[0], p[3] - p[0]), tol);
    const int t4 = ternary(cross2(p[1] - p[2], p[1] - p[3]), tol);
    const uint index = uint(27 * t1 + 9 * t2 + 3 * t3 + t4);
    const uint word = case_words[index / 4u][index % 4u];
    const uint cls = case_class(word);
    if (cls == 0u || !(size2 > 0.0)) {
        // Degenerate projection (all four on a line, or a point): nothing to draw.
        imageStore(geom_image, texel, vec4(0.0, 0.0, 0.0, uintBitsToFloat(index << PT_CASE_INDEX_SHIFT)));
        imageStore(key_image, texel, vec4(uintBitsToFloat(0x7fc00000u)));
        count_class(0u);
        return;
    }
    const uint a = case_vertex(word, 0u), b = case_vertex(word, 1u), c = case_vertex(word, 2u), d = case_vertex(word, 3u);
    vec2 params = vec2(0.0);
    // The thick segment X0 -> X0 + dX, dX formed from vertex differences so
    // that it carries eps * (tet size) rather than eps * (distance from the
    // origin), and the scalars s0, s1 at its ends.
    vec3 X0, dX;
    float s0, s1;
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
        dX = wl.x * (P[a] - P[d]) + wl.y * (P[b] - P[d]) + wl.z * (P[c] - P[d]);
        s0 = S[d];
        s1 = wl.x * S[a] + wl.y * S[b] + wl.z * S[c];
    } else if (cls == 2u) {
        // Segments ab and cd cross: each gets ITS OWN parameter (the flaw of
        // VTK and DiffTetVR is to reuse one for both).
        const vec2 r = p[b] - p[a], s = p[d] - p[c];
        const float den = cross2(r, s);
        const float u = clamp(cross2(p[c] - p[a], s) / den, 0.0, 1.0);
        const float v = clamp(cross2(p[c] - p[a], r) / den, 0.0, 1.0);
        params = vec2(world_param(u, clip[a].w, clip[b].w), world_param(v, clip[c].w, clip[d].w));
        X0 = mix(P[a], P[b], params.x);
        dX = (P[c] - P[a]) + params.y * (P[d] - P[c]) - params.x * (P[b] - P[a]);
        s0 = mix(S[a], S[b], params.x);
        s1 = mix(S[c], S[d], params.y);
    } else if (cls == 3u) {
        const vec2 r = p[b] - p[a];
        const float u = clamp(dot(p[d] - p[a], r) / dot(r, r), 0.0, 1.0);
        params = vec2(world_param(u, clip[a].w, clip[b].w), 0.0);
        X0 = P[d];
        dX = (P[a] - P[d]) + params.x * (P[b] - P[a]);
        s0 = S[d];
        s1 = mix(S[a], S[b], params.x);
    } else {
        X0 = P[a];
        dX = P[b] - P[a];
        s0 = S[a];
        s1 = S[b];
    }
    imageStore(geom_image, texel, vec4(params, length(dX), uintBitsToFloat(word | (index << PT_CASE_INDEX_SHIFT))));
    imageStore(key_image, texel, vec4(key));
#if PT_WRITE_THICK
    // The thick vertex exactly as fan_vertex.glsl makes it for slot 0: the
    // front end's clip position and (sf, sb * r, A, r).
    const float dz = -(frame.view[0][2] * dX.x + frame.view[1][2] * dX.y + frame.view[2][2] * dX.z);
    const bool first_is_front = dz >= 0.0;
    const vec3 front = first_is_front ? X0 : X0 + dX, back = first_is_front ? X0 + dX : X0;
    const vec4 clip_front = frame.view_proj * vec4(front, 1.0);
    const float inv_wb = 1.0 / clip_w(back);
    const float r = clip_front.w * inv_wb;
    const float sf = first_is_front ? s0 : s1, sb = first_is_front ? s1 : s0;
    thick[2u * tet] = clip_front;
    thick[2u * tet + 1u] = vec4(sf, sb * r, abs(dz) * inv_wb, r);
    case_words_out[tet] = word;
#endif
    count_class(cls);
}
