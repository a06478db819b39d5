// ptvk._core: the native half of the Python module (python/ptvk is the
// other). It binds the engine libraries the ptvk binary links; no logic of
// the engine is repeated here.
#include "Bindings.hpp"

NB_MODULE(_core, m) {
    m.doc() = "ptvk engine bindings (use the ptvk package, not this module)";
    ptvk::py::bind_mesh(m);
    ptvk::py::bind_renderer(m);
    ptvk::py::bind_images(m);
}
