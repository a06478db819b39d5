#include "stress/Mutants.hpp"

#include "stress/CaseScenes.hpp"

namespace ptvk::stress {

namespace {
StressMutant renderer(std::string name, void (*set)(PtMutant&)) {
    StressMutant m;
    m.name = std::move(name);
    set(m.renderer);
    return m;
}
StressMutant scene(std::string name, std::function<void(Scene&)> edit) {
    StressMutant m;
    m.name = std::move(name);
    m.edit_scene = std::move(edit);
    return m;
}
}  // namespace

StressMutant psi_transposed() {
    return renderer("psi table transposed", [](PtMutant& m) { m.psi_transposed = true; });
}
StressMutant psi_no_tail() {
    return renderer("psi without its tail", [](PtMutant& m) { m.psi_no_tail = true; });
}
StressMutant psi_series_flipped() {
    return renderer("psi series, slope sign flipped", [](PtMutant& m) { m.psi_series_flipped = true; });
}
StressMutant plain_float_exp() {
    return renderer("1 - exp(-x) in plain float", [](PtMutant& m) { m.plain_float_exp = true; });
}
StressMutant raw_scalars() {
    return renderer("scalars not normalised", [](PtMutant& m) { m.raw_scalars = true; });
}
StressMutant near_path_off() {
    return renderer("near-plane path off", [](PtMutant& m) { m.near_path_off = true; });
}
StressMutant thickness_from_positions() {
    return renderer("thickness from absolute positions", [](PtMutant& m) { m.thickness_from_positions = true; });
}
StressMutant far_cut_off() {
    return renderer("far plane not cut", [](PtMutant& m) { m.far_cut_off = true; });
}
StressMutant one_bucket_sort() {
    return renderer("one-bucket sort", [](PtMutant& m) { m.one_bucket_sort = true; });
}
StressMutant reversed_sort() {
    return renderer("sort reversed", [](PtMutant& m) { m.reversed_sort = true; });
}
StressMutant no_zero_tolerance_rounding() {
    return renderer("zero test without rounding term", [](PtMutant& m) { m.zero_tolerance_s2 = true; });
}
StressMutant unrecentred_offset(double offset) {
    StressMutant m = renderer(offset == 0.0 ? std::string("not recentred") : "offset " + sci(offset) + ", not recentred",
                              [](PtMutant& r) { r.no_recentre = true; });
    // Along the diagonal, the camera moved with the mesh: the exact image
    // is the same, the float one is not.
    const glm::dvec3 shift(offset);
    m.edit_mesh = [shift](TetMesh& mesh) {
        for (auto& p : mesh.positions) p += shift;
    };
    m.edit_scene = [shift](Scene& s) {
        if (s.camera.eye) *s.camera.eye += shift;
        if (s.camera.target) *s.camera.target += shift;
    };
    return m;
}
StressMutant no_zero_tolerance() {
    StressMutant m = renderer("no zero-test tolerance", [](PtMutant& r) { r.zero_tolerance_s2 = true; });
    m.edit_scene = [](Scene& s) { s.render.zero_tolerance = 0.0; };
    return m;
}
StressMutant rgba16f() {
    return scene("RGBA16F accumulation", [](Scene& s) { s.render.framebuffer = FramebufferFormat::Rgba16f; });
}
StressMutant coarse_psi_table(std::uint32_t n) {
    return scene("psi table " + std::to_string(n) + "^2", [n](Scene& s) { s.render.psi_size = n; });
}
StressMutant coarse_tf(std::uint32_t texels) {
    return scene("TF texture of " + std::to_string(texels) + " texels",
                 [texels](Scene& s) { s.tf.resolution = texels; });
}
StressMutant blind_drift_predictor() {
    StressMutant m;
    m.name = "drift predictor blind to depth (N = 1)";
    m.blind_drift_predictor = true;
    return m;
}

}  // namespace ptvk::stress
