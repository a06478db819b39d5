// Draw pass, vertex stage. Vertex id v = 8*i + slot is fan slot `slot` of
// the i-th visible tet in sorted order; a static uint16 index pattern
// (PT_FAN_SLOTS, PT_FAN_INDICES, PT_FAN_CHUNK in ptvk_shared.h) makes the 4
// triangles (0,1,2) (0,2,3) (0,3,4) (0,4,1) per tet and is replayed with
// vertexOffset for each chunk of tets, so the index buffer does not grow
// with the mesh, and each of the 5 slots is shaded once (indexed draws
// reuse shaded vertices). Classes with fewer triangles repeat a vertex,
// giving zero-area triangles that setup discards. A single draw per chunk instead of one draw per tet:
// lavapipe pays microseconds per draw but ~200 ns per triangle.
//
// Exact perspective: the rasterised triangle is the FRONT surface, so its
// attributes interpolate exactly with the ordinary perspective correction.
// The BACK surface is another plane through the same screen triangle; an
// attribute B of it is sent as B * r with r = w_front / w_back, and r
// itself, and their ratio in the fragment is exactly the back surface's
// perspective-correct value: sum(l_i B_i r_i / w_i) / sum(l_i r_i / w_i)
// = sum(l_i B_i / wb_i) / sum(l_i / wb_i). (The direct way, noperspective
// B / w_back and 1 / w_back, is broken by lavapipe's clipper, which
// mis-interpolates noperspective attributes of clipped triangles.)
//
// The thickness travels as one scalar, A = (z_back - z_front) / w_back with
// z the view depth: interpolated, it is 1 - z_f / z_b under perspective and
// z_b - z_f under orthographic projection, so the fragment recovers
// z_b - z_f = A / (r * gl_FragCoord.w) in both, and the segment length from
// the pixel's ray (fan_common.glsl). A vertex's z_b - z_f comes from the
// world-space difference of its two points, so a thin vertex sends exactly
// 0 and the thickness keeps its relative precision however thin the tet:
// interpolating the two points and taking their distance loses eps * |x|
// to cancellation (the stress suite's 1e-6 sliver: error 0.023 before,
// 0.002 now). One vec4 of interpolants (sf, sb * r, A, r) replaces nine
// floats; on lavapipe that measured the same speed.
#extension GL_GOOGLE_include_directive : require
#include "pt_common.glsl"

layout(set = 0, binding = BIND_GEOM, rgba32f) readonly uniform image2D geom_image;
layout(std430, set = 0, binding = BIND_ORDER) readonly buffer Order { uint order[]; };

#include "fan_vertex_outputs.glsl"

void main() {
    const uint vid = uint(gl_VertexIndex);
    const uint tet = order[vid >> 3u];
    const vec4 g = imageLoad(geom_image, tet_texel(tet));
    const uint word = floatBitsToUint(g.w);
    const uint cls = case_class(word);
    const uint slot = vid & 7u;  // 0..4
    v_near_tet = PT_NO_NEAR_TET;
    if (cls == 5u) {
        v_ray = vec4(0.0, 0.0, 0.0, 1.0);
        if (NEAR_PATH) near_plane_corner(tet, slot == 4u ? 0u : slot);  // slot 4 closes the fan on corner 0
        else gl_Position = vec4(2.0, 2.0, 0.0, 1.0);  // never drawn: the frame has no class-5 tet
        return;
    }
    // One straight-line path for every slot: llvmpipe shades vertices in
    // SIMD batches that mix thick and thin slots, so a branch would run
    // both sides. Each point is a weighted sum of the permuted vertices
    // A, B, C, D (a, b, c, d of the case), weights chosen per class/slot.
    const uvec4 ids = mesh_tet(tet);
    const uvec4 perm = uvec4(case_vertex(word, 0u), case_vertex(word, 1u), case_vertex(word, 2u), case_vertex(word, 3u));
    const vec4 VA = mesh_vertex(ids[perm.x]), VB = mesh_vertex(ids[perm.y]);
    const vec4 VC = mesh_vertex(ids[perm.z]), VD = mesh_vertex(ids[perm.w]);
    const vec3 A = VA.xyz, B = VB.xyz, C = VC.xyz, D = VD.xyz;
    const vec4 S = vec4(VA.w, VB.w, VC.w, VD.w);
    // Slot 0 is the thick vertex; slots 1..4 follow the outline, 3 bits each
    // (0..3 = a..d, 4 = the thick vertex again, which collapses a triangle):
    // class 1: a b c a, class 2: a c b d, class 3: a c b T, class 4: c d T T.
    // With the index pattern (0,1,2) (0,2,3) (0,3,4) (0,4,1) this is the
    // paper's fan for every class with 5 shaded vertices per tet.
    const uint packed = uvec4(0x88u, 0x650u, 0x850u, 0x91Au)[min(cls, 4u) - 1u];
    const uint k = slot == 0u ? 4u : (packed >> (3u * (slot - 1u))) & 7u;
    vec4 w0, w1;  // weights of X0 and X1 on (A, B, C, D)
    if (k == 4u) {
        // The thick segment X0-X1 (ptvk_shared.h, "Thick-vertex parameters").
        w0 = cls == 2u ? vec4(1.0 - g.x, g.x, 0.0, 0.0) : (cls == 4u ? vec4(1.0, 0.0, 0.0, 0.0) : vec4(0.0, 0.0, 0.0, 1.0));
        w1 = cls == 1u ? vec4(g.x, g.y, 1.0 - g.x - g.y, 0.0)
           : cls == 2u ? vec4(0.0, 0.0, 1.0 - g.y, g.y)
           : cls == 3u ? vec4(1.0 - g.x, g.x, 0.0, 0.0) : vec4(0.0, 1.0, 0.0, 0.0);
    } else {
        w0 = w1 = vec4(equal(uvec4(0u, 1u, 2u, 3u), uvec4(k)));
    }
    const vec3 X0 = w0.x * A + w0.y * B + w0.z * C + w0.w * D;
    const vec3 X1 = w1.x * A + w1.y * B + w1.z * C + w1.w * D;
    // X1 - X0 from vertex differences, sum (w1_k - w0_k) (V_k - D) (the
    // weights' differences sum to 0), so it carries eps * (tet size), not
    // eps * |X| (thin vertices: exactly 0). Its view depth: both points
    // lie on one ray from the eye (or one view line), so the sign orders
    // them front to back.
    const vec4 dw = w1 - w0;
    const vec3 dX = dw.x * (A - D) + dw.y * (B - D) + dw.z * (C - D);
    const float dz = -(frame.view[0][2] * dX.x + frame.view[1][2] * dX.y + frame.view[2][2] * dX.z);
    const bool first_is_front = dz >= 0.0;
    const vec3 front = first_is_front ? X0 : X1, back = first_is_front ? X1 : X0;
    const float sf = dot(first_is_front ? w0 : w1, S), sb = dot(first_is_front ? w1 : w0, S);
    gl_Position = frame.view_proj * vec4(front, 1.0);
    const float inv_wb = 1.0 / clip_w(back);
    const float r = gl_Position.w * inv_wb;
    v_ray = vec4(sf, sb * r, abs(dz) * inv_wb, r);
#if PT_CAPTURE
    captured[vid] = gl_Position;
#endif
}
