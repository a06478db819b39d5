// The indexed fan draw's vertex stage (render.draw = "indexed"). Where the
// pulled fan (fan_vertex.glsl) rebuilds all five slots of a tet in every
// frame from the order, the classification texel, the tet and its four
// vertices, in sort order, here each vertex id names a precomputed vertex
// and the CPU writes the frame's triangles as an index stream
// (engine/render/FanIndexStream.hpp):
//   id < V                  mesh vertex id: a thin vertex of every tet that
//                           uses it (front = back, so r = 1 and A = 0);
//   V <= id < V + T         the thick vertex of tet id - V, written by the
//                           classification (classify_common.glsl);
//   V + T <= id             corner (id - V - T) % 4 of near-plane tet
//                           (id - V - T) / 4 (near_plane_corner.glsl).
// The interpolants are fan_vertex.glsl's: a thin vertex there has w0 = w1,
// so sf = sb = its scalar, r = 1 and A = 0, which is what it sends here.
// Only as many triangles as the class needs are drawn (3 for class 1, not
// 4 with a degenerate one), and a vertex shared by neighbouring tets is
// transformed once per batch, not once per tet and slot.
#extension GL_GOOGLE_include_directive : require
#include "pt_common.glsl"

layout(set = 0, binding = BIND_THICK, rgba32f) readonly uniform image2D thick_clip;
layout(set = 0, binding = BIND_THICK_RAY, rgba32f) readonly uniform image2D thick_ray;

#include "fan_vertex_outputs.glsl"

void main() {
    const uint id = uint(gl_VertexIndex);
    const uint thin = frame.vertex_count, near_first = frame.vertex_count + frame.tet_count;
    v_near_tet = PT_NO_NEAR_TET;
    if (id < thin) {
        const vec4 v = mesh_vertex(id);
        gl_Position = frame.view_proj * vec4(v.xyz, 1.0);
        v_ray = vec4(v.w, v.w, 0.0, 1.0);
    } else if (id < near_first) {
        const uint t = id - thin;
        gl_Position = imageLoad(thick_clip, tet_texel(t));
        v_ray = imageLoad(thick_ray, tet_texel(t));
    } else if (NEAR_PATH) {
        const uint c = id - near_first;
        v_ray = vec4(0.0, 0.0, 0.0, 1.0);
        near_plane_corner(c >> 2u, c & 3u);
    } else {
        gl_Position = vec4(2.0, 2.0, 0.0, 1.0);  // never drawn: the frame has no class-5 tet
        v_ray = vec4(0.0);
    }
#if PT_CAPTURE
    captured[id] = gl_Position;
#endif
}
