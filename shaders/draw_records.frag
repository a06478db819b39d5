#version 460
// The silhouette draw's per-tet vertex inputs in draw order
// (engine/render/DrawRecordPass.hpp): one fragment per draw position p over
// the classification grid gathers what the draw's per-tet vertex
// (fan_silhouette_vertex.glsl) reads of tet t = order[p], so that the
// vertex stage reads them one after the other. In the sort's order the
// tets' own records are scattered over the mesh's and the
// classification's arrays, tens of MiB that the vertex stage (one thread
// on llvmpipe) would read with a cache miss each; here the gather runs on
// the rasteriser's threads, and the fragments write whole 4x4 blocks.
// Written per position:
//   ids   the outline's corner vertex ids in outline order (fan slots 1 to
//         4 of fan_vertex.glsl; class 1 a b c a, class 2 a c b d, class 3
//         a c b b, class 4 c d d d), the class minus 1 in x from bit
//         PT_RECORD_CLASS_SHIFT
//   clip  the thick vertex's clip position
//   ray   its interpolants (sf, sb * r, A, r) (fan_vertex.glsl)
// A class-5 (near-plane) tet's record is not read: its corners are drawn
// by tet id (near_plane_corner.glsl).
// The thick vertex is made here from the classification's parameters
// (PT_GEOM) by the indexed draw's own functions (thick_vertex.glsl), so the
// classification writes no thick vertex for this draw: 32 bytes a tet
// fewer than the gathered copy would need beside it.
#extension GL_GOOGLE_include_directive : require
#include "pt_common.glsl"
#include "thick_vertex.glsl"

layout(set = 0, binding = BIND_GEOM, rgba32f) readonly uniform image2D geom_image;
layout(set = 0, binding = BIND_DRAW_ORDER) uniform usamplerBuffer draw_order;
// Stress-suite mutant bit 2 of the classification (thickness_from_positions:
// the thick segment as the difference of its two absolute end points);
// 0 in every normal render.
layout(constant_id = 0) const uint MUTANT = 0u;
layout(location = 0) out uvec4 out_ids;
layout(location = 1) out vec4 out_clip;
layout(location = 2) out vec4 out_ray;


void main() {
    const uint p = (uint(gl_FragCoord.y) << frame.grid_shift) | uint(gl_FragCoord.x);
    if (p >= frame.visible_count) return;  // past the drawn tets: never read
    const uint t = texelFetch(draw_order, int(p)).r;
    const vec4 g = imageLoad(geom_image, tet_texel(t));
    const uint word = floatBitsToUint(g.w);
    const uint cls = clamp(case_class(word), 1u, 4u);
    const uvec4 ids = mesh_tet(t);
    // The case's permuted vertices (a, b, c, d) and the thick segment from
    // the parameters: class 1 (la, lb), class 2 (tab, tcd), class 3 (tab).
    vec4 V[4];
    for (uint k = 0u; k < 4u; ++k) V[k] = mesh_vertex(pick(ids, case_vertex(word, k)));
    const vec3 wabc = cls == 1u ? vec3(g.x, g.y, 1.0 - g.x - g.y) : vec3(1.0 - g.x, g.x, 0.0);
    vec4 w0, w1;
    thick_weights(cls, wabc, g.y, w0, w1);
    vec3 X0, dX;
    float s0, s1;
    thick_segment(w0, w1, V[0].xyz, V[1].xyz, V[2].xyz, V[3].xyz, vec4(V[0].w, V[1].w, V[2].w, V[3].w),
                  (MUTANT & 2u) != 0u, X0, dX, s0, s1);
    // Outline corner k is case vertex (packed >> 2k) & 3.
    const uint outline = uvec4(0x24u, 0xD8u, 0x58u, 0xFEu)[cls - 1u];
    uvec4 corners;
    for (uint k = 0u; k < 4u; ++k) corners[k] = pick(ids, case_vertex(word, (outline >> (2u * k)) & 3u));
    corners.x |= (cls - 1u) << PT_RECORD_CLASS_SHIFT;
    out_ids = corners;
    thick_vertex(X0, dX, s0, s1, out_clip, out_ray);
}
