// TetMesh: the engine's one mesh type. Positions are double on the CPU and
// become float only after recentring (see to_device_positions), because a
// mesh far from the origin (offset 1e6, extent 1e-2) loses all precision in
// float otherwise. Vertex orientation is never assumed: data such as Spx mix
// both orientations and contain zero-volume tets.
#pragma once

#include "core/Result.hpp"

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ptvk {

using Tet = std::array<std::uint32_t, 4>;

struct ScalarField {
    std::string name;
    std::vector<double> values;  // one per vertex
};

struct Bounds {
    glm::dvec3 min{0.0};
    glm::dvec3 max{0.0};
    glm::dvec3 center() const { return 0.5 * (min + max); }
    glm::dvec3 extent() const { return max - min; }
    double diagonal() const;
};

struct TetMesh {
    std::vector<glm::dvec3> positions;
    std::vector<Tet> tets;
    std::vector<ScalarField> scalars;  // point scalars
    std::size_t active_scalar = 0;
    // Tets the loader left out because they touch a vertex whose selected
    // scalar is NaN or Inf (MeshLoadOptions::non_finite = Drop).
    std::uint64_t dropped_non_finite_tets = 0;

    std::size_t vertex_count() const { return positions.size(); }
    std::size_t tet_count() const { return tets.size(); }

    // The selected scalar field; an empty span of zeros if there is none.
    const std::vector<double>& scalar() const;
    // Selects a field by name; error lists the available names.
    Result<void> select_scalar(const std::string& name);
    // Adds (or replaces) a point scalar field; returns its index.
    std::size_t add_scalar(std::string name, std::vector<double> values);

    Bounds bounds() const;
    // [min, max] of the active scalar (0,0 when there is none).
    std::array<double, 2> scalar_range() const;

    // Structural checks: at least one tet, every index in range, every
    // position and the selected scalar finite (other fields may hold NaN or
    // Inf: they are listed, never rendered), each field one value per
    // vertex. `source` names the file in the error.
    Result<void> validate(const std::string& source) const;
};

// How many values of a field are NaN or Inf.
std::size_t non_finite_count(const ScalarField& f);

// Leaves out every tet that touches a vertex whose selected scalar is not
// finite (counted in dropped_non_finite_tets) and sets those values, now
// used by no tet, to the smallest finite value so that the scalar range is
// the range of the rendered data. An error if no tet is left.
Result<void> drop_non_finite_tets(TetMesh& mesh, const std::string& source);

// Signed volume of a tet (positive for a right-handed vertex order).
double signed_volume(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d);

struct DegeneracyReport {
    std::size_t repeated_vertex = 0;  // a vertex index appears twice
    std::size_t zero_volume = 0;      // distinct indices, but |V| <= eps * L^3 (coplanar)
    std::size_t positive = 0;         // orientation counts, for information
    std::size_t negative = 0;
    std::size_t total() const { return repeated_vertex + zero_volume; }
};

// How a tet is degenerate: the one test the mesh report, the reference's
// BVH and the renderer's upload share. Relative tolerance in double:
// |V| <= 1e-12 * (longest edge)^3.
enum class Degeneracy { None, RepeatedVertex, ZeroVolume };
Degeneracy tet_degeneracy(const std::vector<glm::dvec3>& positions, const Tet& tet, double* signed_vol = nullptr);

// Counts degenerate tets.
DegeneracyReport find_degenerate_tets(const TetMesh& mesh);

// Device-side bytes the mesh takes when uploaded (float positions, one float
// scalar, uint32 x4 tets), excluding per-frame storage.
std::uint64_t device_mesh_bytes(const TetMesh& mesh);

// Recentres in double, then converts to float: returns xyz triples relative
// to `origin` (normally bounds().center()).
std::vector<float> to_device_positions(const TetMesh& mesh, const glm::dvec3& origin);

}  // namespace ptvk
