// FanIndexStream: the triangles of the indexed fan draw (render.draw =
// "indexed"), written by the CPU after the sort, in draw order. Vertex ids
// follow shaders/fan_indexed_vertex.glsl: a mesh vertex is its own id v
// (< V), tet t's thick vertex is V + t and corner k of a near-plane tet is
// V + T + 4t + k. Per class, with (a, b, c, d) the case's permutation of the
// tet's vertices and T its thick vertex (ptvk_shared.h), the paper's fans
// (Section 3.3, Figure 3) with no degenerate triangle:
//   class 1 (d inside abc):      T a b, T b c, T c a          3 triangles
//   class 2 (ab crosses cd):     T a c, T c b, T b d, T d a   4
//   class 3 (d on segment ab):   T a c, T c b                 2
//   class 4 (a, b coincide):     T c d                        1
//   class 5 (near plane):        q0 q1 q2, q0 q2 q3           2
// The first vertex of every triangle is T (or q0), the provoking vertex of
// the flat near-plane tet id.
//
// The silhouette draw (render.draw = "silhouette",
// shaders/fan_silhouette_vertex.glsl) writes only each tet's projected
// outline, whose first vertex P = V + i is the tet's provoking vertex (i
// its draw position, the index of t in the order: the vertex stage reads
// the tet's record i of render/DrawRecordPass), placed at its corner a and
// carrying its fan in screen space:
//   class 1 (outline abc):        P b c                        1 triangle
//   class 2 (outline acbd):       P c b, P b d                 2
//   class 3 (outline acb):        P c b                        1
//   class 4 (outline acd):        P c d                        1
//   class 5:                      as above                     2
// except a tet whose case word has PT_SLIVER_FAN (a piece thinner than the
// rasteriser's snap, classify_common.glsl): it writes its fan triangles,
// each with a provoking vertex of its own, piece k's P_k = V + 5T + 4i + k,
// placed at T and carrying only that piece:
//   class 1: P0 a b, P1 b c, P2 c a;  class 2: P0 a c, P1 c b, P2 b d,
//   P3 d a;  class 3: P0 a c, P1 c b.
#pragma once

#include "mesh/TetMesh.hpp"

#include <cstdint>
#include <span>

namespace ptvk {

// Most indices one tet can take (class 2), in the fan and the silhouette
// (a sliver fan's tet takes kFanIndicesPerTet there too).
inline constexpr std::uint32_t kFanIndicesPerTet = 12, kSilhouetteIndicesPerTet = 6;

// Vertex ids the silhouette draw uses for V mesh vertices and T tets: the
// mesh, the tets' provoking vertices, the near-plane corners and the sliver
// fans' piece vertices (the indexed fan draw uses the first 5T + V).
inline std::uint64_t silhouette_vertex_ids(std::uint32_t vertex_count, std::uint32_t tet_count) {
    return std::uint64_t(vertex_count) + 9ull * tet_count;
}

// The most indices the silhouette draw writes for `tets` tets of which
// `slivers` have PT_SLIVER_FAN (those at their full fan).
inline std::uint64_t silhouette_index_capacity(std::uint64_t tets, std::uint64_t slivers) {
    return kSilhouetteIndicesPerTet * (tets - slivers) + kFanIndicesPerTet * slivers;
}

// Writes the triangles of the tets in `order` (back to front) into `out`,
// which holds at least kFanIndicesPerTet * order.size() entries, and returns
// the number of indices written. `case_words[t]` is tet t's case word from
// the classification; a tet of class 0 (never in a sorted order) writes
// nothing.
std::uint32_t write_fan_indices(std::span<const std::uint32_t> order, const std::uint32_t* case_words,
                                std::span<const Tet> tets, std::uint32_t vertex_count, std::uint32_t* out);

// The same for the silhouette draw: `out` holds at least
// silhouette_index_capacity entries.
std::uint32_t write_silhouette_indices(std::span<const std::uint32_t> order, const std::uint32_t* case_words,
                                       std::span<const Tet> tets, std::uint32_t vertex_count, std::uint32_t* out);
// How many indices the silhouette draw writes for a tet of case word
// `word` (write_silhouette_indices): 3 a triangle, 6 for a near-plane tet,
// a sliver fan's full fan; 0 for a tet never drawn.
std::uint32_t silhouette_index_count(std::uint32_t word);

// The silhouette draw's triangles of the tets at `positions` (ascending
// indices into `order`, one screen region's: pt/ScreenRegions), with the
// same draw-position ids as above; `position_words[i]` is the case word of
// tet order[i] (read in draw order, where case_words[order[i]] would be a
// cache miss a tet).
std::uint32_t write_silhouette_indices_at(std::span<const std::uint32_t> order,
                                          std::span<const std::uint32_t> positions,
                                          const std::uint32_t* position_words, std::span<const Tet> tets,
                                          std::uint32_t vertex_count, std::uint32_t* out);

}  // namespace ptvk
