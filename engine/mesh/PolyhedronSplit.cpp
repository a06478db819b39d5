#include "mesh/PolyhedronSplit.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <string>

namespace ptvk {

PolygonFaces prism_faces(std::span<const std::uint32_t> v) {
    const std::size_t n = v.size() / 2;
    PolygonFaces f;
    std::vector<std::uint32_t> base(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n));
    std::reverse(base.begin(), base.end());  // outward: the base normal points at the top
    f.add_face(base);
    f.add_face(v.subspan(n, n));
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1) % n;
        const std::uint32_t side[4] = {v[i], v[j], v[n + j], v[n + i]};
        f.add_face(side);
    }
    return f;
}

Result<void> split_star_cell(const PolygonFaces& faces, std::span<const glm::dvec3> pos, DerivedPoints& derived,
                             std::vector<Tet>& out) {
    if (faces.face_count() < 4)
        return Error{"has " + std::to_string(faces.face_count()) + " faces; a closed cell needs at least 4"};
    std::vector<std::uint32_t> distinct = faces.ids;
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    glm::dvec3 centre(0.0), lo(pos[distinct[0]]), hi(lo);
    for (auto id : distinct) {
        centre += pos[id];
        lo = glm::min(lo, pos[id]);
        hi = glm::max(hi, pos[id]);
    }
    centre /= static_cast<double>(distinct.size());
    const double size = glm::length(hi - lo);
    const double eps = 1e-12 * size * size * size;

    // Fan triangles, each with its cone volume against the centroid.
    struct Fan {
        std::uint32_t a, b, c;
    };
    std::vector<Fan> fans;
    int sign = 0;
    for (std::size_t f = 0; f < faces.face_count(); ++f) {
        const std::size_t b = faces.first[f], n = faces.first[f + 1] - b;
        if (n < 3) return Error{"face " + std::to_string(f) + " has " + std::to_string(n) + " vertices (at least 3)"};
        const std::uint32_t* ids = faces.ids.data() + b;
        const std::size_t k = static_cast<std::size_t>(std::min_element(ids, ids + n) - ids);
        for (std::size_t i = 1; i + 1 < n; ++i) {
            const Fan t{ids[k], ids[(k + i) % n], ids[(k + i + 1) % n]};
            const double v = signed_volume(centre, pos[t.a], pos[t.b], pos[t.c]);
            const int s = v > eps ? 1 : v < -eps ? -1 : 0;
            if (s == 0 || (sign != 0 && s != sign))
                return Error{"is not star-shaped from its centroid (face " + std::to_string(f) + ", fan triangle " +
                             std::to_string(i - 1) + " has cone volume " + std::to_string(v) +
                             (s == 0 ? ", flat" : ", against the other faces' orientation") +
                             "), so it cannot be split around its centroid"};
            sign = s;
            fans.push_back(t);
        }
    }
    std::vector<DerivedPoints::Weight> w;
    for (auto id : distinct) w.emplace_back(id, 1.0 / static_cast<double>(distinct.size()));
    const std::uint32_t c = derived.add(w);
    for (const auto& t : fans) {
        if (sign > 0)
            out.push_back({c, t.a, t.b, t.c});
        else
            out.push_back({c, t.a, t.c, t.b});
    }
    return success();
}

}  // namespace ptvk
