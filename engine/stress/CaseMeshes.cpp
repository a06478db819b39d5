#include "stress/CaseMeshes.hpp"

#include "pt/CaseTable.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace ptvk::stress {

TetMesh grid(std::array<std::uint32_t, 3> cells, glm::dvec3 lo, glm::dvec3 hi, GeneratorField field,
             double constant) {
    GridGenerator g;
    g.cells = cells;
    g.min = lo;
    g.max = hi;
    g.field = field;
    g.constant = constant;
    g.split = HexSplit::Six;
    return generate_grid(g);
}

// The unit test slab: x, y in [-1, 1], z in [0, d].
TetMesh slab(double d, GeneratorField field, std::uint32_t layers) {
    return grid({4, 4, layers}, {-1.0, -1.0, 0.0}, {1.0, 1.0, d}, field);
}

TetMesh transformed(TetMesh m, double scale, glm::dvec3 offset, glm::dvec3 axis_scale) {
    for (auto& p : m.positions) p = p * axis_scale * scale + offset;
    return m;
}

TetMesh single(std::array<glm::dvec3, 4> v, double scalar) {
    TetMesh m;
    m.positions.assign(v.begin(), v.end());
    m.tets = {{0, 1, 2, 3}};
    m.add_scalar("s", std::vector<double>(4, scalar));
    return m;
}

// Every class-3 and class-4 ternary pattern (24 + 12), each realised by a
// tet seen exactly edge-on along -z: 2D templates with a vertex on an edge
// or two vertices coincident (integer coordinates, exact in float), all 24
// relabellings and the mirror image, lifted to 3D with distinct depths.
// Laid out on a grid so no two overlap on screen.
TetMesh edge_on_tets() {
    using P = std::array<int, 2>;
    const std::array<std::array<P, 4>, 4> templates = {{
        {{{0, 0}, {4, 0}, {2, 0}, {0, 3}}},  // class 3: 2 inside 0-1
        {{{0, 0}, {4, 0}, {1, 0}, {3, 4}}},  // class 3, off vertex beyond the edge
        {{{0, 0}, {0, 0}, {2, 0}, {0, 2}}},  // class 4
        {{{2, 2}, {-1, 2}, {2, 2}, {4, -1}}},  // class 4
    }};
    auto sign = [](long long v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); };
    auto cross = [](P o, P a, P b) {
        return (long long)(a[0] - o[0]) * (b[1] - o[1]) - (long long)(a[1] - o[1]) * (b[0] - o[0]);
    };
    std::map<std::uint32_t, std::array<P, 4>> found;
    for (const auto& t : templates)
        for (int mirror = 0; mirror < 2; ++mirror) {
            std::array<int, 4> perm{0, 1, 2, 3};
            do {
                std::array<P, 4> p;
                for (int i = 0; i < 4; ++i) {
                    p[i] = t[perm[i]];
                    if (mirror) p[i][0] = -p[i][0];
                }
                const std::uint32_t idx = case_index(sign(cross(p[0], p[1], p[2])), sign(cross(p[0], p[1], p[3])),
                                                     sign(cross(p[0], p[2], p[3])), sign(cross(p[1], p[2], p[3])));
                const std::uint32_t cls = case_class(case_table()[idx]);
                if ((cls == 3 || cls == 4) && !found.count(idx)) found[idx] = p;
            } while (std::next_permutation(perm.begin(), perm.end()));
        }
    TetMesh m;
    std::vector<double> s;
    int slot = 0;
    for (const auto& [idx, p] : found) {
        const double ox = 8.0 * (slot % 6), oy = 8.0 * (slot / 6);
        ++slot;
        // Depths: distinct, and a non-zero volume (tried in turn).
        const std::array<std::array<double, 4>, 3> depths = {
            {{0.0, 1.0, 2.5, 1.5}, {2.0, 0.0, 1.0, 3.0}, {1.0, 3.0, 0.0, 2.0}}};
        for (const auto& z : depths) {
            std::array<glm::dvec3, 4> v;
            for (int i = 0; i < 4; ++i) v[i] = {ox + p[i][0], oy + p[i][1], z[i]};
            if (std::abs(signed_volume(v[0], v[1], v[2], v[3])) < 1e-9) continue;
            const auto base = static_cast<std::uint32_t>(m.positions.size());
            m.positions.insert(m.positions.end(), v.begin(), v.end());
            m.tets.push_back({base, base + 1, base + 2, base + 3});
            break;
        }
    }
    m.add_scalar("s", std::vector<double>(m.positions.size(), 0.5));
    return m;
}

// Three thin tets in a cycle of visibility (each passes over the next, as
// three sticks in a pinwheel): no order of whole tets is right.
TetMesh stick_cycle() {
    TetMesh m;
    std::vector<double> s;
    const double r = 1.0, L = 3.0, h = 0.3, w = 0.6, lift = 0.3;
    for (int k = 0; k < 3; ++k) {
        const double phi = 2.0 * std::numbers::pi * k / 3.0;
        const glm::dvec3 n(std::cos(phi), std::sin(phi), 0.0), d(-std::sin(phi), std::cos(phi), 0.0);
        const glm::dvec3 c = r * n;
        // The long edge rises along d, so where stick k crosses stick k+1
        // (at t = +1.73 r on k and -1.73 r on k+1) stick k is the higher one.
        const glm::dvec3 a = c - L * d + glm::dvec3(0, 0, -h * L), b = c + L * d + glm::dvec3(0, 0, h * L);
        const glm::dvec3 q0 = c + w * n + glm::dvec3(0, 0, lift), q1 = c - w * n + glm::dvec3(0, 0, lift);
        const auto base = static_cast<std::uint32_t>(m.positions.size());
        m.positions.insert(m.positions.end(), {a, b, q0, q1});
        m.tets.push_back({base, base + 1, base + 2, base + 3});
        for (int i = 0; i < 4; ++i) s.push_back(0.5 * k);
    }
    m.add_scalar("s", s);
    return m;
}

// A U shape: a block with a notch cut out of its top.
TetMesh notched_block() {
    TetMesh g = grid({10, 4, 8}, {-1.0, -0.5, -1.0}, {1.0, 0.5, 1.0}, GeneratorField::Blobs);
    std::vector<Tet> kept;
    for (const Tet& t : g.tets) {
        glm::dvec3 c(0.0);
        for (auto i : t) c += g.positions[i] * 0.25;
        if (!(std::abs(c.x) < 0.5 && c.z > -0.2)) kept.push_back(t);
    }
    g.tets = kept;
    return g;
}

TetMesh blobs() { return grid({8, 8, 8}, glm::dvec3(-1.0), glm::dvec3(1.0), GeneratorField::Blobs); }

}  // namespace ptvk::stress
