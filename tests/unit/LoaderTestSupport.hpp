// Shared helpers for the mesh loader tests (test_loader_*.cpp): test data
// paths, loading a file with one parse_* function, error-message checks and
// a few mesh measurements the loaders' tests compare against.
#pragma once

#include "SharedDataSupport.hpp"

#include "core/FileBytes.hpp"
#include "core/Result.hpp"
#include "mesh/MeshLoader.hpp"
#include "mesh/TetMesh.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <utility>

namespace ptvk::test {

// Files committed under tests/data.
inline std::string test_data_path(const std::string& rel) { return std::string(PTVK_TEST_DATA) + "/" + rel; }

// The whole file, or "" after a failed expectation.
inline std::string bytes_of(const std::string& path) {
    auto r = read_file_bytes(path);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
    return r.ok() ? std::move(r).value() : std::string();
}

// Reads `path` and parses it with `parse` (one of the parse_* functions),
// so a test sees read errors and parse errors the same way.
template <class Parse>
Result<TetMesh> load_with(Parse parse, const std::string& path, const MeshLoadOptions& opts = {}) {
    auto bytes = read_file_bytes(path);
    if (!bytes.ok()) return std::move(bytes).error();
    return parse(path, *bytes, opts);
}

// Parses inline `text` that must fail, under the file name `name`; returns
// the error message ("" after a failed expectation if it loaded).
template <class Parse>
std::string parse_error(Parse parse, const std::string& name, const std::string& text,
                        const MeshLoadOptions& opts = {}) {
    auto r = parse(name, text, opts);
    EXPECT_FALSE(r.ok()) << "expected an error for:\n" << text;
    return r.ok() ? std::string() : r.error().message;
}

// The error message of a result that should have failed.
inline std::string error_of(const Result<TetMesh>& r) {
    return r.ok() ? std::string("<no error>") : r.error().message;
}

// EXPECT_HAS(text, part): `part` occurs in `text` (prints both if not).
inline ::testing::AssertionResult has_substr(const std::string& text, const std::string& part) {
    if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "'" << part << "' not found in: " << text;
}
#define EXPECT_HAS(text, part) EXPECT_TRUE(::ptvk::test::has_substr((text), (part)))

// The point scalar called `name`, or nullptr.
inline const ScalarField* field(const TetMesh& m, const std::string& name) {
    for (const auto& f : m.scalars)
        if (f.name == name) return &f;
    return nullptr;
}

// The index of the vertex exactly at `p` (loaders may reorder vertices).
inline std::size_t vertex_at(const TetMesh& m, glm::dvec3 p) {
    for (std::size_t i = 0; i < m.vertex_count(); ++i)
        if (m.positions[i] == p) return i;
    ADD_FAILURE() << "no vertex at " << p.x << " " << p.y << " " << p.z;
    return 0;
}

inline double total_abs_volume(const TetMesh& m) {
    double v = 0;
    for (const auto& t : m.tets)
        v += std::abs(signed_volume(m.positions[t[0]], m.positions[t[1]], m.positions[t[2]], m.positions[t[3]]));
    return v;
}

// Area of the faces that belong to one tet only. For a conforming split of
// the mixed-cell file this is exactly the outer surface of the four cells;
// a cell split that disagrees with its neighbour on a shared face leaves
// internal triangles unpaired and adds their area.
inline double unpaired_face_area(const TetMesh& m) {
    std::map<std::array<std::uint32_t, 3>, int> faces;
    static constexpr int f[4][3] = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
    for (const auto& t : m.tets)
        for (const auto& k : f) {
            std::array<std::uint32_t, 3> tri = {t[k[0]], t[k[1]], t[k[2]]};
            std::sort(tri.begin(), tri.end());
            ++faces[tri];
        }
    double area = 0;
    for (const auto& [tri, n] : faces) {
        EXPECT_LE(n, 2);
        if (n == 1)
            area += 0.5 * glm::length(glm::cross(m.positions[tri[1]] - m.positions[tri[0]],
                                                 m.positions[tri[2]] - m.positions[tri[0]]));
    }
    return area;
}

inline double triangle_area(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
    return 0.5 * glm::length(glm::cross(b - a, c - a));
}

// Outer surface of hex + prism + pyramid + tet in mixed_cells.*.
inline double mixed_cells_surface() {
    const glm::dvec3 f(1, 0, 1), j(2, 0, 1), g(1, 1, 1), l(1.3, 0.3, 2);
    return 4.0 + (0.5 + 1.0 + std::sqrt(2.0)) + 2.0 * std::sqrt(1.25) + triangle_area(f, j, l) +
           triangle_area(j, g, l) + triangle_area(g, f, l);
}

// The mixed_cells.* file (hex, prism, pyramid, tet) split into tets:
// hex (5 or 6) + prism 3 + pyramid 2 + tet 1, each of clearly positive
// volume, together filling hex 1 + prism 1/2 + pyramid 1/3 + tet 1/6 and
// bounded by exactly the cells' outer surface.
inline void expect_mixed_cells_split(const TetMesh& m) {
    EXPECT_EQ(m.vertex_count(), 12u);
    EXPECT_GE(m.tet_count(), 11u);
    EXPECT_LE(m.tet_count(), 12u);
    double sum = 0;
    for (const auto& t : m.tets) {
        const double v =
            std::abs(signed_volume(m.positions[t[0]], m.positions[t[1]], m.positions[t[2]], m.positions[t[3]]));
        EXPECT_GT(v, 1e-6);
        sum += v;
    }
    EXPECT_NEAR(sum, 2.0, 1e-12);
    EXPECT_NEAR(unpaired_face_area(m), mixed_cells_surface(), 1e-12);
}

// The cell data "pressure" of mixed_cells.* (hex 5, prism 7, pyramid 9,
// tet 11) moved to the vertices: a vertex of one cell only takes that
// cell's value.
inline void expect_mixed_cells_pressure(const TetMesh& m, const ScalarField& p) {
    EXPECT_DOUBLE_EQ(p.values[vertex_at(m, {0, 0, 0})], 5.0);      // hex only
    EXPECT_DOUBLE_EQ(p.values[vertex_at(m, {2, 0, 0})], 7.0);      // prism only
    EXPECT_DOUBLE_EQ(p.values[vertex_at(m, {0.5, 2, 0.5})], 9.0);  // pyramid apex
    EXPECT_DOUBLE_EQ(p.values[vertex_at(m, {1.3, 0.3, 2})], 11.0);  // tet apex
}

}  // namespace ptvk::test
