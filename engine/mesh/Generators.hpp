// Built-in mesh generators: the default scene and the tests need meshes
// with known structure and analytic scalars, without any data file.
#pragma once

#include "core/Result.hpp"
#include "mesh/CellSplit.hpp"
#include "mesh/TetMesh.hpp"

#include <array>
#include <string>

namespace ptvk {

// Scene-file names: "blobs", "ramp_x", "ramp_z", "constant", "radial"
// (engine/scene/SceneNames.hpp).
enum class GeneratorField { Blobs, RampX, RampZ, Constant, Radial };

struct GridGenerator {
    std::array<std::uint32_t, 3> cells{16, 16, 16};  // cells per axis (points = cells + 1)
    glm::dvec3 min{-1.0};
    glm::dvec3 max{1.0};
    HexSplit split = HexSplit::Six;
    GeneratorField field = GeneratorField::Blobs;
    double constant = 0.5;  // value of GeneratorField::Constant
};

// Field values lie in [0, 1]. Blobs: a sum of three Gaussians; ramps:
// linear along x or z from 0 at min to 1 at max; radial: 1 at the centre.
TetMesh generate_grid(const GridGenerator& g);

}  // namespace ptvk
