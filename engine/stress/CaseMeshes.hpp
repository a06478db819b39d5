// The stress suite's meshes: slabs, single tets, every edge-on case, a
// visibility cycle, a notched block, an axis-aligned grid seen edge-on.
#pragma once

#include "mesh/Generators.hpp"
#include "mesh/TetMesh.hpp"

#include <array>

namespace ptvk::stress {

TetMesh grid(std::array<std::uint32_t, 3> cells, glm::dvec3 lo, glm::dvec3 hi, GeneratorField field,
             double constant = 0.5);
// The unit test slab: x, y in [-1, 1], z in [0, d], `layers` cells deep.
TetMesh slab(double d, GeneratorField field, std::uint32_t layers = 2);
TetMesh transformed(TetMesh m, double scale, glm::dvec3 offset, glm::dvec3 axis_scale = glm::dvec3(1.0));
TetMesh single(std::array<glm::dvec3, 4> v, double scalar = 0.5);
// Every class-3 and class-4 ternary pattern (24 + 12), each a tet seen
// exactly edge-on along -z (integer coordinates), laid out on a grid.
TetMesh edge_on_tets();
// Three thin tets in a cycle of visibility: no order of whole tets is right.
TetMesh stick_cycle();
// A U shape: a block with a notch cut out of its top.
TetMesh notched_block();
// The 8^3 blob field on [-1, 1]^3.
TetMesh blobs();

}  // namespace ptvk::stress
