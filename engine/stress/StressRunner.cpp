#include "stress/StressRunner.hpp"

#include "image/ImageIo.hpp"
#include "pt/CpuClassifier.hpp"
#include "reference/ReferenceRenderer.hpp"
#include "render/HalfFloatDrift.hpp"
#include "run/RenderSetup.hpp"
#include "scene/Camera.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace ptvk::stress {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

struct Render {
    std::vector<float> pixels;
    FrameStats stats;
    HalfFloatDrift drift;
};

// One PT render of `setup`'s scene camera, with the RGBA16F drift predicted
// (or, for the blind-predictor mutant, predicted as if N were 1).
Result<Render> render_pt(RenderSetup& setup, const CameraState& cam, bool blind_drift) {
    const Scene& s = setup.scene();
    const TetMesh& mesh = setup.mesh();
    Render r;
    PTVK_TRY(r.stats, setup.renderer().render(cam));
    PTVK_TRY(r.pixels, setup.renderer().read_image());
    if (s.render.framebuffer == FramebufferFormat::Rgba16f) {
        PTVK_TRY(auto cls, setup.renderer().read_classification());
        r.drift = predict_half_float_drift(mesh, s, cam, setup.origin(), cls, r.pixels);
        if (blind_drift) {
            r.drift.depth_complexity = 1.0;
            r.drift.predicted = kHalfUnitRoundoff;
            r.drift.warn = false;
            r.drift.message.clear();
        }
    }
    return r;
}

// Pixels within one pixel of the reference's silhouette (covered next to
// uncovered), where coverage at the pixel centre is a coin toss.
std::vector<bool> silhouette_mask(const RgbaImage& ref) {
    const int w = int(ref.width), h = int(ref.height);
    std::vector<bool> skip(std::size_t(w) * h, false);
    auto covered = [&](int x, int y) { return ref.pixels[(std::size_t(y) * w + x) * 4 + 3] > 0.0f; };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int xx = std::clamp(x + dx, 0, w - 1), yy = std::clamp(y + dy, 0, h - 1);
                    if (covered(xx, yy) != covered(x, y)) skip[std::size_t(y) * w + x] = true;
                }
    return skip;
}

// Expected class counts: the CPU classifier in double without the float
// rounding term, i.e. the exact degeneracies of the mesh as seen.
std::array<std::uint32_t, 8> exact_class_counts(const TetMesh& mesh, const CameraState& cam, const glm::dvec3& origin,
                                               double zero_tol) {
    std::array<std::uint32_t, 8> n{};
    const CpuCamera cc{cam.view, cam.proj, cam.eye, cam.ortho};
    const auto& s = mesh.scalar();
    for (const Tet& t : mesh.tets) {
        std::array<glm::dvec3, 4> v;
        std::array<double, 4> sv{};
        for (int k = 0; k < 4; ++k) {
            v[k] = mesh.positions[t[k]] - origin;
            sv[k] = t[k] < s.size() ? s[t[k]] : 0.0;
        }
        ++n[classify_tet(v, sv, cc, zero_tol, 0.0).cls];
    }
    return n;
}

void fail(StressOutcome& o, const std::string& w) { o.failure += (o.failure.empty() ? "" : "; ") + w; }

// The checks of one render against the reference.
StressOutcome judge(const StressCase& c, const Render& r, const RgbaImage& ref, const std::vector<bool>& skip,
                    const std::array<std::uint32_t, 8>* exact_counts, std::uint64_t validation_messages) {
    StressOutcome o;
    double signal = 0.0, sq = 0.0;
    std::size_t counted = 0, wrong_pixels = 0;
    double max_alpha_error = 0.0;
    o.min_alpha = 1e300;
    o.max_alpha = -1e300;
    bool all_zero = true, colour_above_alpha = false;
    for (std::size_t p = 0; p < r.pixels.size() / 4; ++p) {
        const float* px = &r.pixels[4 * p];
        const float* rf = &ref.pixels[4 * p];
        bool finite = true;
        for (int k = 0; k < 4; ++k) {
            finite = finite && std::isfinite(px[k]);
            all_zero = all_zero && px[k] == 0.0f;
        }
        if (!finite) {
            ++o.nonfinite;
            continue;
        }
        o.min_alpha = std::min(o.min_alpha, double(px[3]));
        o.max_alpha = std::max(o.max_alpha, double(px[3]));
        // Premultiplied, colours <= 1: no channel may exceed alpha (beyond rounding).
        for (int k = 0; k < 3; ++k) colour_above_alpha = colour_above_alpha || px[k] > px[3] * (1.0 + 1e-5) + 1e-7;
        for (int k = 0; k < 4; ++k) signal = std::max(signal, std::abs(double(rf[k])));
        if (!skip.empty() && skip[p]) continue;
        max_alpha_error = std::max(max_alpha_error, std::abs(double(px[3]) - double(rf[3])));
        bool wrong = false;
        for (int k = 0; k < 4; ++k) wrong = wrong || std::abs(double(px[k]) - double(rf[k])) > 1e-3;
        wrong_pixels += wrong ? 1 : 0;
        for (int k = 0; k < 4; ++k) {
            const double e = std::abs(double(px[k]) - double(rf[k]));
            if (e > o.max_error) {
                o.max_error = e;
                o.worst_x = std::uint32_t(p % ref.width);
                o.worst_y = std::uint32_t(p / ref.width);
            }
            sq += e * e;
        }
        counted += 4;
    }
    o.rmse = counted ? std::sqrt(sq / double(counted)) : 0.0;
    o.bound = c.rel * signal + c.abs;
    o.warning = r.drift.message;
    if (o.nonfinite) fail(o, std::to_string(o.nonfinite) + " non-finite pixels");
    if (o.min_alpha < 0.0 || o.max_alpha > 1.0) fail(o, "alpha outside [0, 1]");
    if (colour_above_alpha) fail(o, "a colour channel above alpha (premultiplied)");
    if (c.exact) {
        if (!all_zero) fail(o, "the image is not exactly the background");
    } else if (!(o.max_error <= o.bound)) {
        fail(o, "max error above the bound");
    }
    if (c.alpha_bound > 0.0 && !(max_alpha_error <= c.alpha_bound)) {
        char b[96];
        std::snprintf(b, sizeof b, "alpha error %.3g above its bound %.3g", max_alpha_error, c.alpha_bound);
        fail(o, b);
    }
    if (c.max_wrong_pixels && wrong_pixels > c.max_wrong_pixels)
        fail(o, std::to_string(wrong_pixels) + " pixels off by > 1e-3, at most " + std::to_string(c.max_wrong_pixels) +
                    " allowed");
    for (auto [slot, count] : c.class_counts)
        if (r.stats.per_class[slot] != count)
            fail(o, "class " + std::to_string(slot) + ": " + std::to_string(r.stats.per_class[slot]) + " tets, expected " +
                        std::to_string(count));
    if (exact_counts)
        for (std::uint32_t k = 0; k < 6; ++k)
            if (r.stats.per_class[k] != (*exact_counts)[k])
                fail(o, "class " + std::to_string(k) + ": " + std::to_string(r.stats.per_class[k]) +
                            " tets, the exact degeneracies give " + std::to_string((*exact_counts)[k]));
    if (c.expect_half_float_warning && r.drift.warn != *c.expect_half_float_warning)
        fail(o, *c.expect_half_float_warning ? "RGBA16F drift not predicted" : "RGBA16F drift predicted");
    if (validation_messages > 0) fail(o, "Vulkan validation messages");
    o.passed = o.failure.empty();
    o.detail = std::to_string(wrong_pixels) + " pixels off by > 1e-3; tets per class (0..5):";
    for (std::uint32_t k = 0; k < 6; ++k) o.detail += " " + std::to_string(r.stats.per_class[k]);
    return o;
}

struct Variant {
    const Scene* scene;
    PtMutant mutant;
    bool blind_drift = false;
    std::string mutant_tag;  // file name suffix for PTVK_STRESS_DUMP
};

// PTVK_STRESS_DUMP=DIR: the PT and reference images of every render, for
// looking at where a case's error is (debugging only).
Result<void> dump_images(const StressCase& c, const Variant& v, const Render& r, const RgbaImage& ref) {
    const char* dir = std::getenv("PTVK_STRESS_DUMP");
    if (!dir) return success();
    std::string base = std::string(dir) + "/" + c.name;
    std::replace_if(base.begin() + std::ptrdiff_t(std::strlen(dir)) + 1, base.end(),
                    [](char ch) { return !std::isalnum(static_cast<unsigned char>(ch)); }, '_');
    base += v.mutant_tag;
    PTVK_CHECK_OK(write_exr(base + "_pt.exr", RgbaImage{ref.width, ref.height, r.pixels}));
    PTVK_CHECK_OK(write_exr(base + "_ref.exr", ref));
    return success();
}

// One render of a case (or its mutant) at one mesh, judged. The renderer
// and the reference share the setup's origin (the renderer's: 0 for the
// unrecentred mutant) and camera.
Result<StressOutcome> run_once(vk::Device& device, const StressCase& c, const TetMesh& mesh, const Variant& v,
                               double* pt_ms, double* reference_ms) {
    const std::uint64_t messages_before = device.message_count();
    auto t0 = Clock::now();
    PTVK_TRY(auto setup, RenderSetup::create_on(device, *v.scene, mesh, v.mutant));
    const CameraState cam = setup->frame_camera(0, 1);
    PTVK_TRY(Render r, render_pt(*setup, cam, v.blind_drift));
    if (pt_ms) *pt_ms += ms_since(t0);
    t0 = Clock::now();
    // The reference of the case's own scene: mutants change the renderer or
    // its precision settings, never the exact answer.
    ReferenceOptions opt;
    opt.width = c.scene.image.width;
    opt.height = c.scene.image.height;
    opt.progress = false;
    opt.start_at_near_plane = c.reference_from_near_plane;
    PTVK_TRY(RgbaImage ref,
             render_reference(mesh, c.scene.tf.resolved_for(mesh.scalar_range()), cam, setup->origin(), opt));
    if (reference_ms) *reference_ms += ms_since(t0);
    PTVK_CHECK_OK(dump_images(c, v, r, ref));
    const std::vector<bool> skip = c.skip_silhouettes ? silhouette_mask(ref) : std::vector<bool>{};
    std::array<std::uint32_t, 8> counts{};
    if (c.class_counts_from_exact_classifier)
        counts = exact_class_counts(mesh, cam, setup->origin(), c.scene.render.zero_tolerance);
    return judge(c, r, ref, skip, c.class_counts_from_exact_classifier ? &counts : nullptr,
                 device.message_count() - messages_before);
}

// Convergence: the error at each refinement, each within its bound, and
// falling at least as fast as refinement^-order (20% slack).
Result<StressOutcome> run_refined(vk::Device& device, const StressCase& c, const Variant& v, double* pt_ms,
                                  double* reference_ms) {
    StressOutcome all;
    all.passed = true;
    double prev_err = 0.0;
    std::uint32_t prev_n = 0;
    std::string errors;
    for (std::uint32_t n : c.refinements) {
        const TetMesh mesh = c.make_refined_mesh(n);
        StressCase level = c;
        // The bound of a level: rel * signal + abs / n (the method error of
        // one layer of n shrinks with it; see the case).
        level.abs = c.abs / n;
        PTVK_TRY(StressOutcome o, run_once(device, level, mesh, v, pt_ms, reference_ms));
        char b[64];
        std::snprintf(b, sizeof b, "%s%u: %.3g", errors.empty() ? "" : ", ", n, o.max_error);
        errors += b;
        if (!o.passed) fail(all, std::to_string(n) + " layers: " + o.failure);
        if (prev_n && !(o.max_error <= 1.2 * prev_err * std::pow(double(prev_n) / n, c.order))) {
            char m[160];
            std::snprintf(m, sizeof m, "error %.3g -> %.3g from %u to %u layers: slower than order %.0f", prev_err,
                          o.max_error, prev_n, n, c.order);
            fail(all, m);
        }
        prev_err = o.max_error;
        prev_n = n;
        all.max_error = o.max_error;  // the finest level's
        all.rmse = o.rmse;
        all.bound = o.bound;
        all.nonfinite += o.nonfinite;
        all.min_alpha = o.min_alpha;
        all.max_alpha = o.max_alpha;
    }
    all.passed = all.failure.empty();
    all.detail = "errors per level " + errors;
    if (!all.passed) all.failure += " (" + all.detail + ")";
    return all;
}

}  // namespace

Result<StressResult> run_stress_case(vk::Device& device, const StressCase& c) {
    StressResult r;
    r.group = c.group;
    r.name = c.name;
    r.why = c.why;
    r.exact = c.exact;
    std::optional<TetMesh> mesh;
    if (c.refinements.empty()) {
        mesh = c.make_mesh();
        PTVK_CHECK_OK(mesh->validate(c.name));
        r.tets = mesh->tet_count();
    }
    auto run = [&](const Variant& v) -> Result<StressOutcome> {
        if (!c.refinements.empty()) return run_refined(device, c, v, &r.pt_ms, &r.reference_ms);
        return run_once(device, c, *mesh, v, &r.pt_ms, &r.reference_ms);
    };
    PTVK_TRY(r.outcome, run(Variant{&c.scene, PtMutant{}, false, ""}));
    if (c.mutant) {
        std::optional<TetMesh> moved;
        if (c.mutant->edit_mesh && mesh) {
            moved = *mesh;
            c.mutant->edit_mesh(*moved);
            std::swap(mesh, moved);
        }
        Scene ms = c.scene;
        if (c.mutant->edit_scene) c.mutant->edit_scene(ms);
        r.mutant_name = c.mutant->name;
        PTVK_TRY(r.mutant, run(Variant{&ms, c.mutant->renderer, c.mutant->blind_drift_predictor, "_mutant"}));
    }
    return r;
}

}  // namespace ptvk::stress
