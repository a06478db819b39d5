// ptvk_shared.h: the one header shared by GLSL and C++. It holds the
// descriptor binding numbers, push-constant layouts and the encoding of the
// per-tet classification records. C++ checks every layout with
// static_assert in engine/pt/SharedLayout.hpp.
#ifndef PTVK_SHARED_H
#define PTVK_SHARED_H

#ifdef __cplusplus
#include <cstdint>
namespace ptvk::shared {
using uint = std::uint32_t;
struct vec4 { float x, y, z, w; };
struct mat4 { vec4 c[4]; };
#define PTVK_CONST inline constexpr
#define PTVK_FN inline constexpr
#else
#define PTVK_CONST const
#define PTVK_FN
#endif

// ---------------------------------------------------------------- case table
// One uint per ternary index (81 of them). The index is formed from the four
// cross-product sign tests of the paper (Section 3.1):
//   t1 = sign((p1-p0) x (p2-p0)), t2 = sign((p1-p0) x (p3-p0)),
//   t3 = sign((p2-p0) x (p3-p0)), t4 = sign((p1-p2) x (p1-p3))
//   index = 27*(t1+1) + 9*(t2+1) + 3*(t3+1) + (t4+1)
// Entry bits:
//   [0..2]  class: 0 = discard (not realisable, or more than two zero tests),
//           1..4 as in the paper's Figure 3
//   [3..5]  fan vertex count: class 1 -> 5, 2 -> 6, 3 -> 4, 4 -> 3
//   [6]     never in the table: PT_SLIVER_FAN (below)
//   [8..15] vertex permutation (a, b, c, d), 2 bits each: a | b<<2 | c<<4 | d<<6
// Meaning of the permutation, per class:
//   class 1: d projects strictly inside triangle abc.       fan: T, a, b, c, a
//   class 2: projected segments ab and cd cross.              fan: T, a, c, b, d, a
//   class 3: d projects strictly inside segment ab, c is off. fan: T=d, a, c, b
//   class 4: a and b project to the same point.               fan: T=a, c, d
// (T is the thick vertex.)
PTVK_CONST uint PT_CASE_COUNT = 81u;
PTVK_CONST uint PT_CLASS_MASK = 7u;
PTVK_CONST uint PT_FAN_SHIFT = 3u;
PTVK_CONST uint PT_FAN_MASK = 7u;
PTVK_CONST uint PT_ORDER_SHIFT = 8u;
// Set by the classification in the case word it hands the CPU (the case
// image, not PT_GEOM) when the tet's fan (class 1 to 3) has a piece whose
// thick vertex lies within two of the rasteriser's sub-pixel steps of its
// outline edge: the silhouette draw then draws that tet's fan triangles,
// not its outline (FanIndexStream.hpp, fan_silhouette_vertex.glsl).
PTVK_CONST uint PT_SLIVER_FAN = 64u;
// Also in that case word, for the silhouette draw's screen regions
// (engine/pt/ScreenRegions.hpp): the range of regions the tet's projected
// vertices touch, 4 bits each from bit PT_REGION_SHIFT, first and last
// column, first and last row (at most 16 regions a side).
PTVK_CONST uint PT_REGION_SHIFT = 16u;
PTVK_CONST uint PT_REGION_BITS = 4u;

// ---------------------------------------------------------------- records
// The classification pass writes, per tet, one texel of each image (colour
// attachments of the grid_width x grid_height classification pass) at
// (tet % grid_width, tet / grid_width):
//   image PT_GEOM (RGBA32F): x, y = thick-vertex parameters (below),
//       z = thickness l at the thick vertex in world units (0 from the
//           silhouette draw's classification, classify_case.frag: its
//           record gather rebuilds the thick segment itself),
//       w = uintBitsToFloat(case word): table entry | (index << 16)
//   image PT_KEY (R32F): sort key = distance from the eye to the centroid
//       (perspective) or eye-space depth (orthographic); larger is farther.
//       NaN marks a discarded tet.
// Thick-vertex parameters, with (a, b, c, d) the case's permutation and
// A..D the world positions; all parameters are in world space (perspective
// corrected), so the draw pass recovers exact 3D points:
//   class 1: (la, lb): Q = la*A + lb*B + (1-la-lb)*C lies on triangle abc
//            under d; the thick segment is D-Q.
//   class 2: (tab, tcd): Xab = A + tab*(B-A), Xcd = C + tcd*(D-C).
//   class 3: (tab, 0): Q = A + tab*(B-A); the thick segment is D-Q.
//   class 4: unused; the thick segment is A-B.
//   class 5: a vertex lies in front of the near plane (or behind the eye):
//            the tet is drawn as a screen rectangle bounding its part
//            beyond the near plane, and every fragment intersects its ray
//            with the tet exactly (fan size 4: the rectangle's corners).
// The front point is the one nearer the eye.
PTVK_CONST uint PT_CASE_INDEX_SHIFT = 16u;

// ---------------------------------------------------------------- draw
// Static index pattern of the fan draw: tet i of a chunk uses vertex ids
// 8*i + slot, slot 0 = thick vertex, slots 1..4 = outline (see
// fan_vertex.glsl); 4 triangles (0,1,2) (0,2,3) (0,3,4) (0,4,1).
PTVK_CONST uint PT_FAN_SLOTS = 8u;
PTVK_CONST uint PT_FAN_INDICES = 12u;
PTVK_CONST uint PT_FAN_CHUNK = 8192u;  // tets per draw: 8 * 8192 ids fit uint16
// The pulled draw's indexed indirect commands, one per chunk: chunk c of
// the `visible` sorted tets draws this many indices of the pattern (0 past
// the last visible tet) from vertex offset c * PT_FAN_CHUNK * PT_FAN_SLOTS.
// The CPU sorts (render/SortStage) and the device sort
// (radix_commands.comp) both write their commands with these.
PTVK_FN uint fan_chunk_index_count(uint c, uint visible) {
    const uint first = c * PT_FAN_CHUNK;
    return visible > first ? (visible - first < PT_FAN_CHUNK ? visible - first : PT_FAN_CHUNK) * PT_FAN_INDICES : 0u;
}
PTVK_FN uint fan_chunk_vertex_offset(uint c) { return c * PT_FAN_CHUNK * PT_FAN_SLOTS; }

// ---------------------------------------------------------------- bindings
// Set 0, shared by the classification and draw pipelines.
// Uniform texel buffer RGBA32F, one texel per vertex: xyz = position
// (recentred in double, then float), w = the selected scalar. One 16-byte
// fetch gives the fan vertex stage both.
PTVK_CONST uint BIND_VERTICES = 0u;
PTVK_CONST uint BIND_TETS = 2u;        // uniform texel buffer RGBA32UI: 4 vertex ids per tet
PTVK_CONST uint BIND_CASES = 3u;       // uniform buffer: the 81 case words (uvec4[21])
PTVK_CONST uint BIND_GEOM = 4u;        // storage image RGBA32F
PTVK_CONST uint BIND_KEY = 5u;         // unused since the key is a colour attachment (number kept free)
PTVK_CONST uint BIND_TF = 6u;          // combined sampler: 1D RGBA32F (rgb colour, tau)
PTVK_CONST uint BIND_PSI = 7u;         // combined sampler: 2D R32F psi table
PTVK_CONST uint BIND_ORDER = 8u;       // storage buffer: sorted visible tet ids
PTVK_CONST uint BIND_FRAME = 10u;      // uniform buffer: PtFrame
PTVK_CONST uint BIND_CAPTURE = 12u;    // storage buffer: vec4 clip position per fan vertex id (raster baseline only)
PTVK_CONST uint BIND_COUNTERS = 11u;   // storage buffer: uint[8], tets per class (0 = discarded, 5 = near plane, 6 = transparent)
// The TF's zero-opacity runs (engine/scene/TfTexels.hpp): uint[N + 1]
// prefix counts of the TF texels with tau > 0. Read by the classification
// to leave out transparent tets; rewritten with the TF, never with the mesh.
PTVK_CONST uint BIND_TF_OPAQUE = 15u;
// The indexed fan draw (render.draw = "indexed", fan_indexed.vert): the
// classification writes, as colour attachments beside PT_GEOM and PT_KEY,
// each tet's thick vertex in two RGBA32F images (clip position of the
// front point; the interpolants (sf, sb * r, A, r) of fan_vertex.glsl) and
// its case word (R32UI), which is copied out for the CPU to build the
// frame's index stream. The draw reads the thick vertex as storage images.
PTVK_CONST uint BIND_THICK = 16u;      // storage image RGBA32F: thick vertex clip position
PTVK_CONST uint BIND_THICK_RAY = 17u;  // storage image RGBA32F: thick vertex interpolants
// The silhouette draw (render.draw = "silhouette") reads each drawn tet's
// vertex inputs in draw order, where its vertex stage walks them one after
// the other (engine/render/DrawRecordPass.hpp): the CPU sort's order as a
// uniform texel buffer (R32UI, draw position -> tet), and per draw
// position, over the classification grid, the outline's vertex ids
// (RGBA32UI, the class minus 1 in x from bit PT_RECORD_CLASS_SHIFT) and
// the thick vertex's clip position and interpolants (RGBA32F each).
PTVK_CONST uint BIND_DRAW_ORDER = 18u;
PTVK_CONST uint BIND_RECORD_IDS = 19u;
PTVK_CONST uint BIND_RECORD_CLIP = 20u;
PTVK_CONST uint BIND_RECORD_RAY = 21u;
PTVK_CONST uint PT_RECORD_CLASS_SHIFT = 30u;  // vertex ids below 2^30 (PtRenderer::check_limits)
PTVK_CONST uint PT_COUNTER_SLOTS = 8u;
PTVK_CONST uint PT_COUNTER_TRANSPARENT = 6u;  // tets left out: scalar interval inside a zero-opacity run

// ---------------------------------------------------------------- GPU radix sort
// Set 0 of the radix-sort compute pipelines (their own layout; see
// engine/render/GpuRadixSorter.hpp). A stable LSD sort of (key, value) uint
// pairs, 8 bits per pass, reduce-then-scan: histogram per tile, one
// exclusive scan over [digit][tile], stable scatter (ranks inside a tile by
// subgroup ballots, Onesweep-style "warp-level multi-split").
PTVK_CONST uint RADIX_BIND_KEYS_IN = 0u;
PTVK_CONST uint RADIX_BIND_VALS_IN = 1u;
PTVK_CONST uint RADIX_BIND_KEYS_OUT = 2u;
PTVK_CONST uint RADIX_BIND_VALS_OUT = 3u;
PTVK_CONST uint RADIX_BIND_HIST = 4u;      // uint[256 * tiles], digit-major
PTVK_CONST uint RADIX_BIND_STATE = 5u;     // uint[4]: [0] = visible (non-NaN) keys
PTVK_CONST uint RADIX_BIND_COMMANDS = 6u;  // VkDrawIndexedIndirectCommand per fan chunk
PTVK_CONST uint RADIX_WG = 128u;           // invocations per workgroup (a multiple of every subgroup size)
PTVK_CONST uint RADIX_ITEMS = 16u;         // keys per invocation per tile
PTVK_CONST uint RADIX_TILE = 2048u;        // RADIX_WG * RADIX_ITEMS
PTVK_CONST uint RADIX_BITS = 8u;
PTVK_CONST uint RADIX_BINS = 256u;
PTVK_CONST uint RADIX_SCAN_WG = 256u;
// Key image of a NaN (discarded) key and of the padding past n: the largest
// uint, so both sort after every finite key (whose image is < 0xFF800001).
PTVK_CONST uint RADIX_DISCARD_KEY = 0xFFFFFFFFu;

struct PtRadixPush {
    uint n;        // keys
    uint n_pad;    // n rounded up to whole tiles
    uint tiles;
    uint shift;    // digit = (key >> shift) & 255
    uint chunks;   // fan draw chunks (radix_commands)
    uint pad0, pad1, pad2;
};

// ---------------------------------------------------------------- context geometry
// Scenes with a glTF (engine/scene/GltfScene.hpp) add to set 0: the opaque
// pass's vertices (vec4 position, vec4 normal; recentred world, like the
// tet mesh, so both use PtFrame's matrices) and, for the fan pass, the
// opaque depth. Scenes without one have neither binding.
PTVK_CONST uint BIND_OPAQUE_VERTICES = 14u;  // storage buffer
PTVK_CONST uint BIND_OPAQUE_DEPTH = 13u;     // combined sampler, D32_SFLOAT

// Colouring modes (specialization constant 0 of the draw fragment shader).
PTVK_CONST uint COLOUR_AVERAGE = 0u;
PTVK_CONST uint COLOUR_PREINTEGRATED = 1u;

// Per-frame uniforms of every PT pipeline (std140-compatible layout).
struct PtFrame {
    mat4 view;          // world (recentred) -> eye
    mat4 proj;          // eye -> clip (Vulkan depth 0..1)
    vec4 eye_ortho;     // xyz = eye position (recentred world), w = 1 if orthographic
    vec4 tf_range;      // u = (s - x) * y maps a vertex scalar to [0, 1] of the TF domain: (0, 1), as scalars are uploaded normalised in double; z = opacity scale, w unused
    uint tet_count;
    uint grid_width;
    uint visible_count;
    uint psi_size;
    vec4 clip_planes;   // x = near, y = far (eye-space distances)
    mat4 view_proj;     // proj * view, so a vertex costs one transform
    // The eye-space ray through a pixel, for the fan fragments (see
    // fan_common.glsl): ndc = gl_FragCoord.xy * pixel_ray.xy - 1, and the
    // ray per unit of view depth is ((ndc + ray_offset.xy) * ray_offset.zw, -1).
    vec4 pixel_ray;     // xy = 2 / framebuffer size (NDC per pixel), zw unused
    vec4 ray_offset;    // xy = (P20, P21), zw = (1/P00, 1/P11) or 0 if orthographic
    vec4 tf_texcoord;   // TF texture coordinate of u in [0, 1]: u * x + y, texel centres (x = (n-1)/n, y = 0.5/n)
    vec4 tf_cull;       // x = TF texels - 1, z = margin in texels, y and w unused (ClassifyPass's TF_CULL says whether to cull)
    uint vertex_count;  // mesh vertices: the first ids of the indexed fan draw (fan_indexed.vert)
    uint classified_count;  // tets the classification covers (device ids 0..n-1; <= tet_count)
    uint grid_shift;    // log2 grid_width: the grid is a power of two wide, so a tet's texel is a shift and a mask
    uint subpixel_steps;  // 2^subPixelPrecisionBits: the rasteriser snaps vertices to 1 / subpixel_steps of a pixel
    vec4 tf_constant;   // every TF texel when they are all equal (rgb colour, a = tau): FanPass's kConstantTf variant reads this, not the texture
    // The silhouette draw's screen regions (ScreenRegions.hpp): region
    // coordinate = (ndc + 1) * xy, widened by zw regions (the margin).
    vec4 region_scale;
    vec4 region_last;   // xy = the last region column and row, as floats; zw unused
};

#ifdef __cplusplus
}  // namespace ptvk::shared
#endif
#endif
