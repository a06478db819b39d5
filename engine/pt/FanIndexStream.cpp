#include "pt/FanIndexStream.hpp"

#include "ptvk_shared.h"

namespace ptvk {

namespace {

// Visits `order`: a near-plane tet writes its two corner triangles, a tet
// of class 1 to 4 what `per_class(word, a, b, c, d, tri)` writes with
// tri(u, v) = the triangle (T, u, v), T = V + j (the thick or provoking
// vertex), or tri(u, v, k) = (V + 5T + 4j + k, u, v) (a sliver fan's piece
// k); (a, b, c, d) are the case's permutation of its vertices. j is the
// tet's id t, or with `by_position` its draw position (its index in
// `order`: the silhouette draw reads its records in draw order).
// `positions`: the indices into `order` to visit, ascending; empty: all.
// `words_by_position`: case_words[i] is the word of order[i], not of tet i.
template <class PerClass>
std::uint32_t write_indices(std::span<const std::uint32_t> order, std::span<const std::uint32_t> positions,
                            const std::uint32_t* case_words, std::span<const Tet> tets, std::uint32_t vertex_count,
                            std::uint32_t* out, bool by_position, bool words_by_position, PerClass per_class) {
    namespace sh = shared;
    const auto tet_count = static_cast<std::uint32_t>(tets.size());
    std::uint32_t* const begin = out;
    const std::size_t n = positions.empty() ? order.size() : positions.size();
    for (std::size_t visit = 0; visit < n; ++visit) {
        const std::uint32_t i = positions.empty() ? static_cast<std::uint32_t>(visit) : positions[visit];
        const std::uint32_t t = order[i];
        // `order` is depth order, so tets[t] is a random read (W1: 622,938 of
        // them a frame); fetched 16 visits ahead, the region streams' writing
        // took 11 against 15 ms.
        if (visit + 16 < n) {
            const std::uint32_t ahead = order[positions.empty() ? visit + 16 : positions[visit + 16]];
            __builtin_prefetch(&tets[ahead]);
            if (!words_by_position) __builtin_prefetch(case_words + ahead);
        }
        const std::uint32_t word = case_words[words_by_position ? i : t];
        const std::uint32_t cls = word & sh::PT_CLASS_MASK;
        if (cls == 5) {
            const std::uint32_t q = vertex_count + tet_count + 4 * t;
            const std::uint32_t tri[6] = {q, q + 1, q + 2, q, q + 2, q + 3};
            for (std::uint32_t v : tri) *out++ = v;
            continue;
        }
        if (cls < 1 || cls > 4) continue;
        const Tet& ids = tets[t];
        auto vertex = [&](std::uint32_t k) { return ids[(word >> (sh::PT_ORDER_SHIFT + 2 * k)) & 3u]; };
        const std::uint32_t j = by_position ? i : t;
        const std::uint32_t T = vertex_count + j, pieces = vertex_count + 5 * tet_count + 4 * j;
        auto tri = [&](std::uint32_t u, std::uint32_t v, int piece = -1) {
            out[0] = piece < 0 ? T : pieces + std::uint32_t(piece);
            out[1] = u;
            out[2] = v;
            out += 3;
        };
        per_class(word, vertex(0), vertex(1), vertex(2), vertex(3), tri);
    }
    return static_cast<std::uint32_t>(out - begin);
}

}  // namespace

std::uint32_t write_fan_indices(std::span<const std::uint32_t> order, const std::uint32_t* case_words,
                                std::span<const Tet> tets, std::uint32_t vertex_count, std::uint32_t* out) {
    return write_indices(order, {}, case_words, tets, vertex_count, out, false, false,
                         [](std::uint32_t word, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d,
                            auto& tri) {
                             switch (word & shared::PT_CLASS_MASK) {
                             case 1: tri(a, b); tri(b, c); tri(c, a); break;
                             case 2: tri(a, c); tri(c, b); tri(b, d); tri(d, a); break;
                             case 3: tri(a, c); tri(c, b); break;
                             default: tri(c, d); break;  // class 4
                             }
                         });
}

namespace {
// The first vertex V + i (i the draw position) is the provoking vertex at
// corner a (class 4: T); a sliver fan's pieces have their own, at T.
void silhouette_of(std::uint32_t word, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d, auto& tri) {
    const std::uint32_t cls = word & shared::PT_CLASS_MASK;
    if ((word & shared::PT_SLIVER_FAN) && cls <= 3) {
        switch (cls) {
        case 1: tri(a, b, 0); tri(b, c, 1); tri(c, a, 2); break;
        case 2: tri(a, c, 0); tri(c, b, 1); tri(b, d, 2); tri(d, a, 3); break;
        default: tri(a, c, 0); tri(c, b, 1); break;  // class 3
        }
        return;
    }
    switch (cls) {
    case 1: tri(b, c); break;
    case 2: tri(c, b); tri(b, d); break;
    case 3: tri(c, b); break;
    default: tri(c, d); break;  // class 4
    }
}
}  // namespace

std::uint32_t silhouette_index_count(std::uint32_t word) {
    const std::uint32_t cls = word & shared::PT_CLASS_MASK;
    if (cls == 5) return 6;
    if (cls < 1 || cls > 4) return 0;
    const bool sliver = (word & shared::PT_SLIVER_FAN) && cls <= 3;
    constexpr std::uint32_t fan[4] = {3, 4, 2, 1}, outline[4] = {1, 2, 1, 1};  // triangles
    return 3 * (sliver ? fan[cls - 1] : outline[cls - 1]);
}

std::uint32_t write_silhouette_indices(std::span<const std::uint32_t> order, const std::uint32_t* case_words,
                                       std::span<const Tet> tets, std::uint32_t vertex_count, std::uint32_t* out) {
    return write_indices(order, {}, case_words, tets, vertex_count, out, true, false,
                         [](std::uint32_t word, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d,
                            auto& tri) { silhouette_of(word, a, b, c, d, tri); });
}

std::uint32_t write_silhouette_indices_at(std::span<const std::uint32_t> order,
                                          std::span<const std::uint32_t> positions,
                                          const std::uint32_t* position_words, std::span<const Tet> tets,
                                          std::uint32_t vertex_count, std::uint32_t* out) {
    return write_indices(order, positions, position_words, tets, vertex_count, out, true, true,
                         [](std::uint32_t word, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d,
                            auto& tri) { silhouette_of(word, a, b, c, d, tri); });
}

}  // namespace ptvk
