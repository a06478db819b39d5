#include "mesh/TetMesh.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ptvk {

double Bounds::diagonal() const { return glm::length(max - min); }

const std::vector<double>& TetMesh::scalar() const {
    static const std::vector<double> empty;
    if (scalars.empty()) return empty;
    return scalars[active_scalar].values;
}

Result<void> TetMesh::select_scalar(const std::string& name) {
    std::string names;
    for (std::size_t i = 0; i < scalars.size(); ++i) {
        if (scalars[i].name == name) {
            active_scalar = i;
            return success();
        }
        names += (i ? ", " : "") + std::string("'") + scalars[i].name + "'";
    }
    return Error{"no point scalar named '" + name + "' (available: " + (names.empty() ? "none" : names) + ")"};
}

std::size_t TetMesh::add_scalar(std::string name, std::vector<double> values) {
    for (std::size_t i = 0; i < scalars.size(); ++i)
        if (scalars[i].name == name) {
            scalars[i].values = std::move(values);
            return i;
        }
    scalars.push_back({std::move(name), std::move(values)});
    return scalars.size() - 1;
}

Bounds TetMesh::bounds() const {
    Bounds b;
    if (positions.empty()) return b;
    b.min = glm::dvec3(std::numeric_limits<double>::infinity());
    b.max = -b.min;
    for (const auto& p : positions) {
        b.min = glm::min(b.min, p);
        b.max = glm::max(b.max, p);
    }
    return b;
}

std::array<double, 2> TetMesh::scalar_range() const {
    const auto& s = scalar();
    if (s.empty()) return {0.0, 0.0};
    auto [lo, hi] = std::minmax_element(s.begin(), s.end());
    return {*lo, *hi};
}

Result<void> TetMesh::validate(const std::string& source) const {
    if (tets.empty()) return Error::in_file(source, "the mesh has zero tetrahedra");
    if (positions.empty()) return Error::in_file(source, "the mesh has no vertices");
    const auto n = positions.size();
    for (std::size_t t = 0; t < tets.size(); ++t)
        for (auto v : tets[t])
            if (v >= n)
                return Error::in_file(source, "tet " + std::to_string(t) + " references vertex " + std::to_string(v) +
                                                  ", but there are only " + std::to_string(n) + " vertices");
    for (std::size_t i = 0; i < n; ++i) {
        const auto& p = positions[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            return Error::in_file(source, "vertex " + std::to_string(i) + " has a non-finite coordinate");
    }
    for (const auto& f : scalars)
        if (f.values.size() != n)
            return Error::in_file(source, "scalar '" + f.name + "' has " + std::to_string(f.values.size()) +
                                              " values for " + std::to_string(n) + " vertices");
    if (!scalars.empty() && active_scalar >= scalars.size()) return Error::in_file(source, "active scalar out of range");
    if (!scalars.empty()) {
        const auto& f = scalars[active_scalar];
        for (std::size_t i = 0; i < n; ++i)
            if (!std::isfinite(f.values[i]))
                return Error::in_file(source, "the selected scalar '" + f.name + "' is not finite at vertex " +
                                                  std::to_string(i) + " (" + std::to_string(non_finite_count(f)) +
                                                  " non-finite values; mesh.non_finite \"drop\" leaves out the tets "
                                                  "that touch them)");
    }
    return success();
}

std::size_t non_finite_count(const ScalarField& f) {
    return static_cast<std::size_t>(
        std::count_if(f.values.begin(), f.values.end(), [](double v) { return !std::isfinite(v); }));
}

Result<void> drop_non_finite_tets(TetMesh& mesh, const std::string& source) {
    if (mesh.scalars.empty() || mesh.active_scalar >= mesh.scalars.size()) return success();
    auto& f = mesh.scalars[mesh.active_scalar];
    if (non_finite_count(f) == 0) return success();
    const std::size_t before = mesh.tets.size();
    std::erase_if(mesh.tets, [&](const Tet& t) {
        for (auto v : t)
            if (v < f.values.size() && !std::isfinite(f.values[v])) return true;
        return false;
    });
    mesh.dropped_non_finite_tets += before - mesh.tets.size();
    if (mesh.tets.empty())
        return Error::in_file(source, "every tet touches a vertex where the selected scalar '" + f.name +
                                          "' is not finite, so none is left to render");
    double lo = std::numeric_limits<double>::infinity();
    for (double v : f.values)
        if (std::isfinite(v)) lo = std::min(lo, v);
    for (double& v : f.values)
        if (!std::isfinite(v)) v = lo;
    return success();
}

double signed_volume(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
    return glm::dot(b - a, glm::cross(c - a, d - a)) / 6.0;
}

Degeneracy tet_degeneracy(const std::vector<glm::dvec3>& positions, const Tet& t, double* signed_vol) {
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
            if (t[i] == t[j]) return Degeneracy::RepeatedVertex;
    const glm::dvec3 p[4] = {positions[t[0]], positions[t[1]], positions[t[2]], positions[t[3]]};
    double longest = 0;
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) longest = std::max(longest, glm::length(p[i] - p[j]));
    const double v = signed_volume(p[0], p[1], p[2], p[3]);
    if (signed_vol) *signed_vol = v;
    return std::abs(v) > 1e-12 * longest * longest * longest ? Degeneracy::None : Degeneracy::ZeroVolume;
}

DegeneracyReport find_degenerate_tets(const TetMesh& mesh) {
    DegeneracyReport r;
    for (const auto& t : mesh.tets) {
        double v = 0.0;
        switch (tet_degeneracy(mesh.positions, t, &v)) {
            case Degeneracy::RepeatedVertex: ++r.repeated_vertex; break;
            case Degeneracy::ZeroVolume: ++r.zero_volume; break;
            case Degeneracy::None: (v > 0 ? r.positive : r.negative) += 1; break;
        }
    }
    return r;
}

std::uint64_t device_mesh_bytes(const TetMesh& mesh) {
    return mesh.positions.size() * (3 * sizeof(float) + sizeof(float)) + mesh.tets.size() * 4 * sizeof(std::uint32_t);
}

std::vector<float> to_device_positions(const TetMesh& mesh, const glm::dvec3& origin) {
    std::vector<float> out;
    out.reserve(mesh.positions.size() * 3);
    for (const auto& p : mesh.positions) {
        const glm::dvec3 q = p - origin;
        out.push_back(static_cast<float>(q.x));
        out.push_back(static_cast<float>(q.y));
        out.push_back(static_cast<float>(q.z));
    }
    return out;
}

}  // namespace ptvk
