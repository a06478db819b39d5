// The exact CPU reference of a run, cached on disk: a file per hash of
// (mesh, transfer function, camera, options) (reference_cache_key), so
// `ptvk reference` and `ptvk bench` compute each image once.
#pragma once

#include "core/Result.hpp"
#include "image/ImageIo.hpp"
#include "reference/ReferenceRenderer.hpp"
#include "run/RenderSetup.hpp"
#include "scene/Camera.hpp"

#include <filesystem>

namespace ptvk {

// $PTVK_CACHE, else $XDG_CACHE_HOME/ptvk, else ~/.cache/ptvk, else a
// ptvk-cache folder in the system's temporary directory.
std::filesystem::path reference_cache_dir();

// The reference of `setup`'s mesh and transfer function for `camera`, at
// the size and supersampling in `opt`, around the renderer's origin and
// with the setup's opaque glTF geometry. A cached image of the right size
// is read back (`*hit` true); otherwise it is rendered and written to the
// cache (a cache that cannot be written is only slower).
Result<RgbaImage> cached_reference(const RenderSetup& setup, const CameraState& camera, ReferenceOptions opt,
                                   bool* hit = nullptr);

}  // namespace ptvk
