// The silhouette draw's vertex stage (render.draw = "silhouette"). The fan
// of a tet (Section 3.3, Figure 3) has 1 to 4 triangles around its thick
// vertex T; together they cover exactly the tet's projected outline, which
// takes fewer triangles: 1 for classes 1, 3 and 4, 2 for class 2
// (FanIndexStream.hpp, write_silhouette_indices; a tet with a piece
// thinner than the rasteriser's snap keeps its fan, below). On llvmpipe the draw's
// front end (vertex fetch, clipping, triangle setup) is single-threaded and
// each triangle shades its own partly covered 4x4 blocks, so half the
// triangles, each twice as large, is most of the draw's cost.
//
// The fragment stage then finds which piece of the fan its pixel lies in
// and interpolates the fan's interpolants over that piece itself
// (fan_common.glsl, silhouette_segment): the same piecewise-linear
// functions the rasteriser interpolates over the fan, so the image is the
// fan's to float rounding. It needs the fan in screen space, which one
// vertex per tet carries as flat outputs (fan_silhouette_interface.glsl):
//   id < V                  mesh vertex id (an outline corner; no flats)
//   V <= id < V + T         the tet at draw position id - V: placed at its
//                           corner a (class 4: at T, as the fan's one
//                           triangle T c d), the first vertex of each of
//                           its triangles (the provoking vertex), with the
//                           tet's fan as flats
//   V + T <= id < V + 5T    corner (id - V - T) % 4 of near-plane tet
//                           (id - V - T) / 4 (near_plane_corner.glsl)
//   V + 5T <= id            piece (id - V - 5T) % 4 of the sliver-fan tet
//                           at draw position (id - V - 5T) / 4
//                           (PT_SLIVER_FAN): placed at T,
//                           the first vertex of that fan triangle, with
//                           only that piece as flats, so the rasteriser
//                           covers the piece and the fragment stage, finding
//                           one piece, interpolates it as the fan would.
// The outline corners, per class ((a, b, c, d) the case's permutation):
// class 1 a b c a (3 pieces), class 2 a c b d (4), class 3 a c b (2, T on
// ab), class 4 c d (1) - fan_vertex.glsl's slots 1 to 4.
// A drawn tet's outline corner ids and thick vertex are read from its draw
// record (draw_records.frag), by draw position: in draw order the records
// lie one after the other, where the tets' own records, read by tet id in
// the sort's order, would cost a cache miss each in this stage, which runs
// on the submitting thread alone on llvmpipe.
#extension GL_GOOGLE_include_directive : require
#include "pt_common.glsl"

// The drawn tets' records in draw order (draw_records.frag).
layout(set = 0, binding = BIND_RECORD_IDS, rgba32ui) readonly uniform uimage2D record_ids;
layout(set = 0, binding = BIND_RECORD_CLIP, rgba32f) readonly uniform image2D record_clip;
layout(set = 0, binding = BIND_RECORD_RAY, rgba32f) readonly uniform image2D record_ray;

#define PT_SILHOUETTE_IO flat out
#include "fan_silhouette_interface.glsl"
layout(constant_id = 0) const bool NEAR_PATH = false;  // see fan_common.glsl
#if PT_CAPTURE
// Raster-only baseline (benchmarks): every vertex id's clip position.
layout(std430, set = 0, binding = BIND_CAPTURE) writeonly buffer Capture { vec4 captured[]; };
#endif

#include "near_plane_corner.glsl"

// h of a clip position (fan_silhouette_interface.glsl).
float corner_h(vec4 clip) {
    const float h_ortho = clip.z / clip.w, h_persp = 1.0 / clip.w;
    return frame_is_ortho() ? h_ortho : h_persp;  // a select (pt_frame.glsl)
}

void main() {
    const uint id = uint(gl_VertexIndex);
    const uint thin = frame.vertex_count, near_first = frame.vertex_count + frame.tet_count;
    const uint piece_first = near_first + 4u * frame.tet_count;
    v_near_tet = PT_NO_NEAR_TET;
    v_thick = v_thick_ray = v_inv_area = vec4(0.0);
    for (int k = 0; k < 4; ++k) v_corner[k] = vec4(0.0);
    if (id >= near_first && id < piece_first) {
        if (NEAR_PATH) near_plane_corner((id - near_first) >> 2u, (id - near_first) & 3u);
        else gl_Position = vec4(2.0, 2.0, 0.0, 1.0);  // never drawn: the frame has no class-5 tet
    } else {
        // A piece vertex takes the per-tet path with its tet's fan cut
        // down to its piece (llvmpipe runs every branch under a mask, so a
        // branch of its own would cost every vertex batch its loads).
        const bool per_tet = id >= thin, piece = id >= piece_first;
        const uint p = piece ? (id - piece_first) >> 2u : per_tet ? id - thin : 0u;  // draw position
        const ivec2 texel = tet_texel(p);
        uvec4 corners = imageLoad(record_ids, texel);
        const uint cls = (corners.x >> PT_RECORD_CLASS_SHIFT) + 1u;
        corners.x &= (1u << PT_RECORD_CLASS_SHIFT) - 1u;
        // One statement places a mesh vertex and a tet's corner a (outline
        // corner 0), so the two clip positions are the same bits and
        // neighbouring outlines meet without cracks.
        gl_Position = frame.view_proj * vec4(vertex_position(per_tet ? corners.x : id), 1.0);
        if (per_tet) {
            const vec4 tc = imageLoad(record_clip, texel), tr = imageLoad(record_ray, texel);
            const vec2 T = tc.xy / tc.w;
            // Class 4 (a and b on one pixel point, within the zero test):
            // the fan's one triangle T c d, T at the front of the two; a
            // sliver fan's piece: its fan triangle, at T too.
            if (cls == 4u || piece) gl_Position = tc;
            // The record's corners are the outline's (a b c a, a c b d,
            // a c b b, c d d d); piece k: corners k and k + 1.
            const uint k = (id - piece_first) & 3u;
            if (piece) {
                const uint u = pick(corners, k), v = pick(corners, (k + 1u) & 3u);
                corners.xy = uvec2(u, v);
            }
            const uint pieces = piece ? 1u : uvec4(3u, 4u, 2u, 1u)[cls - 1u];
            v_thick = vec4(T, corner_h(tc), tr.x);
            v_thick_ray = vec4(tr.yzw, 0.0);
            vec2 d[4];
            for (int k = 0; k < 4; ++k) {
                const vec4 V = mesh_vertex(corners[k]);
                const vec4 c = frame.view_proj * vec4(V.xyz, 1.0);
                d[k] = c.xy / c.w - T;
                v_corner[k] = vec4(d[k], corner_h(c), V.w);
            }
            // A piece whose area is within rounding of 0 (its two spokes on
            // one line: T at a corner, or a sliver) holds no pixel; its
            // inverse area would overflow the barycentrics.
            for (int k = 0; k < 4; ++k) {
                const vec2 u = d[k], v = d[(k + 1) & 3];
                const float area = cross2(u, v);
                const bool sliver = abs(area) <= 8.0 * PT_FLOAT_EPS * sqrt(dot(u, u) * dot(v, v));
                v_inv_area[k] = uint(k) < pieces && !sliver ? 1.0 / area : 0.0;
            }
        }
        // The rasteriser clips at the far plane by the silhouette's own
        // depth, which is not the front surface's: depth goes to the far
        // plane at most, and the fragment stage cuts at the far plane
        // (FAR_CUT, which every frame whose far plane cuts the mesh has).
        gl_Position.z = min(gl_Position.z, gl_Position.w);
    }
#if PT_CAPTURE
    captured[id] = gl_Position;
#endif
}
