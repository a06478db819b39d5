#include "run/ReferenceCache.hpp"

#include <cstdlib>

namespace ptvk {

namespace fs = std::filesystem;

fs::path reference_cache_dir() {
    if (const char* d = std::getenv("PTVK_CACHE"); d && *d) return d;
    if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return fs::path(x) / "ptvk";
    if (const char* h = std::getenv("HOME"); h && *h) return fs::path(h) / ".cache" / "ptvk";
    return fs::temp_directory_path() / "ptvk-cache";
}

Result<RgbaImage> cached_reference(const RenderSetup& setup, const CameraState& camera, ReferenceOptions opt,
                                   bool* hit) {
    const TetMesh& mesh = setup.mesh();
    const TransferFunction tf = setup.scene().tf.resolved_for(mesh.scalar_range());
    opt.opaque = setup.context().opaque();
    const fs::path path = reference_cache_dir() / (reference_cache_key(mesh, tf, camera, opt) + ".exr");
    std::error_code ec;
    if (fs::exists(path, ec)) {
        auto img = read_exr(path);
        if (img && img->width == opt.width && img->height == opt.height) {
            if (hit) *hit = true;
            return img;
        }
    }
    if (hit) *hit = false;
    PTVK_TRY(RgbaImage img, render_reference(mesh, tf, camera, setup.origin(), opt));
    fs::create_directories(path.parent_path(), ec);
    if (!ec) (void)write_exr(path, img);
    return img;
}

}  // namespace ptvk
