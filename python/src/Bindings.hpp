// The parts of the _core extension module, one file each.
#pragma once

#include "mesh/TetMesh.hpp"

#include <nanobind/nanobind.h>

#include <memory>

namespace ptvk::py {

// A mesh shared by the Python objects that use it (a renderer keeps the
// mesh it was made from alive and unchanged: select_scalar copies).
struct Mesh {
    std::shared_ptr<const TetMesh> mesh;
};

void bind_mesh(nanobind::module_& m);
void bind_renderer(nanobind::module_& m);
void bind_images(nanobind::module_& m);

}  // namespace ptvk::py
