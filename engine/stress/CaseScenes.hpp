// Scenes and transfer functions the stress cases share.
#pragma once

#include "scene/Scene.hpp"

#include <string>

namespace ptvk::stress {

TransferFunction flat_tf(glm::dvec3 c, double tau);
// Colour and tau both linear in s: partial pre-integration is exact up to
// its psi table (no control point inside a segment).
TransferFunction linear_tf(double tau0, double tau1);
Scene base_scene(Colouring c, TransferFunction tf, std::uint32_t size = 40);
// Looking down -z at the slab, slightly tilted so no face is edge-on.
void down_z(Scene& s, Projection p = Projection::Orthographic);
std::string sci(double v);

}  // namespace ptvk::stress
