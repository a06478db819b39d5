#include "pt/FanIndexStream.hpp"

#include "ptvk_shared.h"

namespace ptvk {

std::uint32_t write_fan_indices(std::span<const std::uint32_t> order, const std::uint32_t* case_words,
                                std::span<const Tet> tets, std::uint32_t vertex_count, std::uint32_t* out) {
    namespace sh = shared;
    const auto tet_count = static_cast<std::uint32_t>(tets.size());
    std::uint32_t* const begin = out;
    for (const std::uint32_t t : order) {
        const std::uint32_t word = case_words[t];
        const std::uint32_t cls = word & sh::PT_CLASS_MASK;
        const std::uint32_t T = vertex_count + t;
        if (cls == 5) {
            const std::uint32_t q = vertex_count + tet_count + 4 * t;
            const std::uint32_t tri[6] = {q, q + 1, q + 2, q, q + 2, q + 3};
            for (std::uint32_t i : tri) *out++ = i;
            continue;
        }
        const Tet& ids = tets[t];
        auto vertex = [&](std::uint32_t k) { return ids[(word >> (sh::PT_ORDER_SHIFT + 2 * k)) & 3u]; };
        const std::uint32_t a = vertex(0), b = vertex(1), c = vertex(2), d = vertex(3);
        auto tri = [&](std::uint32_t u, std::uint32_t v) {
            out[0] = T;
            out[1] = u;
            out[2] = v;
            out += 3;
        };
        switch (cls) {
        case 1: tri(a, b); tri(b, c); tri(c, a); break;
        case 2: tri(a, c); tri(c, b); tri(b, d); tri(d, a); break;
        case 3: tri(a, c); tri(c, b); break;
        case 4: tri(c, d); break;
        default: break;
        }
    }
    return static_cast<std::uint32_t>(out - begin);
}

std::uint32_t write_silhouette_indices(std::span<const std::uint32_t> order, const std::uint32_t* case_words,
                                       std::span<const Tet> tets, std::uint32_t vertex_count, std::uint32_t* out) {
    namespace sh = shared;
    const auto tet_count = static_cast<std::uint32_t>(tets.size());
    std::uint32_t* const begin = out;
    for (const std::uint32_t t : order) {
        const std::uint32_t word = case_words[t];
        const std::uint32_t cls = word & sh::PT_CLASS_MASK;
        if (cls == 5) {
            const std::uint32_t q = vertex_count + tet_count + 4 * t;
            const std::uint32_t tri[6] = {q, q + 1, q + 2, q, q + 2, q + 3};
            for (std::uint32_t i : tri) *out++ = i;
            continue;
        }
        if (cls < 1 || cls > 4) continue;
        const Tet& ids = tets[t];
        auto vertex = [&](std::uint32_t k) { return ids[(word >> (sh::PT_ORDER_SHIFT + 2 * k)) & 3u]; };
        const std::uint32_t P = vertex_count + t, b = vertex(1), c = vertex(2), d = vertex(3);
        auto tri = [&](std::uint32_t u, std::uint32_t v) {
            out[0] = P;
            out[1] = u;
            out[2] = v;
            out += 3;
        };
        switch (cls) {
        case 1: tri(b, c); break;
        case 2: tri(c, b); tri(b, d); break;
        case 3: tri(c, b); break;
        default: tri(c, d); break;  // class 4
        }
    }
    return static_cast<std::uint32_t>(out - begin);
}

}  // namespace ptvk
