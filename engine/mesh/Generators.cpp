#include "mesh/Generators.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace ptvk {

static double field_value(const GridGenerator& g, const glm::dvec3& p) {
    const glm::dvec3 u = (p - g.min) / (g.max - g.min);  // in [0,1]^3
    switch (g.field) {
        case GeneratorField::RampX: return u.x;
        case GeneratorField::RampZ: return u.z;
        case GeneratorField::Constant: return g.constant;
        case GeneratorField::Radial: {
            const double r = glm::length(u - glm::dvec3(0.5)) / std::sqrt(0.75);
            return std::clamp(1.0 - r, 0.0, 1.0);
        }
        case GeneratorField::Blobs: {
            const glm::dvec3 c[3] = {{0.3, 0.35, 0.4}, {0.7, 0.6, 0.45}, {0.45, 0.7, 0.7}};
            const double w[3] = {1.0, 0.8, 0.6};
            const double s[3] = {0.16, 0.12, 0.1};
            double v = 0;
            for (int i = 0; i < 3; ++i) {
                const glm::dvec3 d = u - c[i];
                v += w[i] * std::exp(-glm::dot(d, d) / (2 * s[i] * s[i]));
            }
            return std::clamp(v, 0.0, 1.0);
        }
    }
    return 0.0;
}

TetMesh generate_grid(const GridGenerator& g) {
    TetMesh m;
    const std::array<std::uint32_t, 3> dims{g.cells[0] + 1, g.cells[1] + 1, g.cells[2] + 1};
    std::vector<double> values;
    values.reserve(std::size_t(dims[0]) * dims[1] * dims[2]);
    for (std::uint32_t k = 0; k < dims[2]; ++k)
        for (std::uint32_t j = 0; j < dims[1]; ++j)
            for (std::uint32_t i = 0; i < dims[0]; ++i) {
                const glm::dvec3 t(double(i) / g.cells[0], double(j) / g.cells[1], double(k) / g.cells[2]);
                const glm::dvec3 p = g.min + t * (g.max - g.min);
                m.positions.push_back(p);
                values.push_back(field_value(g, p));
            }
    split_structured(dims, g.split, nullptr, m.tets);
    m.add_scalar("value", std::move(values));
    return m;
}

}  // namespace ptvk
