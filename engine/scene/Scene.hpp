// Scene: everything one experiment needs, read from a versioned JSON scene
// file (see README "Scene files"). Unknown keys are errors that give their
// JSON path; `--set a.b=value` overrides any value before validation;
// relative paths are resolved against the scene file's folder, then against
// the data roots (--data DIR, then $PTVK_DATA).
#pragma once

#include "core/Result.hpp"
#include "mesh/Generators.hpp"
#include "mesh/MeshLoader.hpp"

#include <glm/vec3.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ptvk {

struct MeshSource {
    // Exactly one of file / generator.
    std::filesystem::path file;  // resolved, absolute
    std::optional<GridGenerator> generator;
    MeshLoadOptions options;     // q_file is resolved too
    std::string describe() const;
};

struct TfPoint {
    double s = 0.0;                 // scalar value (data units, or [0,1] if normalized)
    glm::dvec3 color{1.0};          // linear RGB
    double tau = 0.0;               // extinction per world unit
};

// Piecewise-linear transfer function: colour and extinction are linear in s
// between control points and constant beyond the ends (Williams & Max).
struct TransferFunction {
    std::vector<TfPoint> points;    // sorted by s
    bool normalized = true;         // s given in [0,1] of the mesh's scalar range
    double opacity_scale = 1.0;     // multiplies every tau
    std::uint32_t resolution = 256; // texels of the 1D texture
    // Colour and tau at scalar value s (after the domain is resolved).
    glm::dvec3 color_at(double s) const;
    double tau_at(double s) const;
    // Converts normalized control points to data units for [lo, hi].
    TransferFunction resolved(double lo, double hi) const;
    // The same for a mesh's scalar range; a constant scalar gets [lo, lo+1]
    // so the normalized domain never collapses.
    TransferFunction resolved_for(const std::array<double, 2>& range) const;
};

// [lo, hi] of a scalar range as the TF's domain: [lo, lo+1] when constant.
std::array<double, 2> tf_domain(const std::array<double, 2>& range);

enum class Projection { Perspective, Orthographic };

struct OrbitPath {
    std::uint32_t frames = 0;       // 0 = no orbit
    glm::dvec3 axis{0.0, 1.0, 0.0};
    double degrees = 360.0;
};

struct CameraDesc {
    Projection projection = Projection::Perspective;
    // When `eye` is absent, the camera frames the mesh bounds from
    // `direction` (from target towards the eye) at `distance` diagonals.
    std::optional<glm::dvec3> eye;
    std::optional<glm::dvec3> target;
    glm::dvec3 direction{0.6, 0.4, 1.0};
    double distance = 1.6;          // in bounding-box diagonals
    glm::dvec3 up{0.0, 1.0, 0.0};
    double fov_y_deg = 40.0;
    double ortho_height = 0.0;      // 0 = fit the bounds
    double near_plane = 0.0;        // 0 = automatic from the bounds
    double far_plane = 0.0;
    OrbitPath orbit;
};

enum class Colouring { Average, Preintegrated };
// The scene-file spelling, "average" or "preintegrated": to_name
// (scene/SceneNames.hpp), which holds every enum's names.
const char* colouring_name(Colouring c);
enum class FramebufferFormat { Rgba32f, Rgba16f };
// How the fan draw gets its vertices (engine/render/PtRenderer.hpp):
// "silhouette", the default, draws an index stream the CPU writes after the
// sort over vertices the classification precomputes, with only each tet's
// projected outline (1 or 2 triangles instead of 1 to 4; a tet with a
// piece thinner than the rasteriser's snap, its fan), its fragments
// finding their piece of the fan themselves
// (shaders/fan_silhouette_vertex.glsl; about 121 device B/tet); "indexed"
// draws the paper's fan triangles the same way (about 145); "pull"
// rebuilds every fan vertex in the vertex stage from the sorted order (the
// lean path, under 64 B/tet). The device sort (gpu-radix) always pulls.
enum class DrawPath { Silhouette, Indexed, Pull };
// The scene-file spelling, "silhouette", "indexed" or "pull": to_name
// (SceneNames.hpp).
const char* draw_path_name(DrawPath d);

struct RenderOptions {
    Colouring colouring = Colouring::Average;
    std::uint32_t psi_size = 512;
    std::string sort = "exact";     // Sorter spec: none, bucket[:N], exact, radix, adaptive[:N]
    FramebufferFormat framebuffer = FramebufferFormat::Rgba32f;
    // Zero test tolerance of the classification, relative to the squared
    // projected size of the tet (see shaders/classify.frag).
    double zero_tolerance = 1e-6;
    DrawPath draw = DrawPath::Silhouette;
    // Leave out, in the classification, every tet whose scalar interval
    // lies in a run of the TF where tau is zero (it contributes exactly
    // nothing); reported as "transparent".
    bool cull_transparent = true;
    // The silhouette draw region by region of the screen, each under its
    // scissor, in the frames whose sort is exact (pt/ScreenRegions.hpp: the
    // same image, drawn faster on llvmpipe); false draws the whole screen
    // at once.
    bool screen_regions = true;
    // A CPU sort reads the classification's keys and case words in place,
    // from linear host-visible images, where the device's memory is the
    // host's (lavapipe; vk::linear_attachments_mappable), instead of
    // through copies into readback buffers; false always copies. The
    // report's key_readback says which ran ("mapped", "copied", or
    // "device" for the device sort).
    bool mapped_readback = true;
    // Benchmarks: also build the raster-only baseline (the same triangles
    // with trivial shaders; PtRenderer::render_raster_baseline).
    bool raster_baseline = false;
};

struct ImageDesc {
    std::uint32_t width = 512;
    std::uint32_t height = 512;
    glm::dvec3 background{0.0};
};

// The sweep `ptvk bench` runs (scene key "bench"); every axis is a list.
struct BenchDesc {
    std::vector<std::string> colouring{"average", "preintegrated"};
    std::vector<std::uint32_t> psi_size{512};
    std::vector<std::string> sort{"bucket:20", "exact"};
    std::vector<std::string> framebuffer{"rgba32f"};
    std::vector<std::array<std::uint32_t, 2>> size{{256, 256}};
    std::uint32_t views = 4;          // views on the camera orbit (the scene's orbit axis and degrees)
    std::uint32_t warmup = 1;
    std::uint32_t repeats = 3;
    std::uint32_t reference_supersample = 1;
    bool raster_baseline = true;
    std::filesystem::path output;     // folder for results.{json,csv,md}; "" = bench_<scene name>
};

struct OutputDesc {
    std::filesystem::path image;    // "" = none; .exr or .png
    std::filesystem::path report;   // "" = next to the image, .json
};

// Opaque context geometry and cameras from a glTF 2.0 file (scene key
// "context"; engine/scene/GltfScene.hpp, engine/scene/SceneContext.hpp).
struct ContextDesc {
    std::filesystem::path gltf;     // .gltf or .glb, relative to the scene file
    bool geometry = true;           // draw its triangle meshes as opaque surfaces
    std::string camera;             // "" = the scene's own camera; else a glTF camera (or its node) by name
    std::string animation;          // "" = none; else the animation that moves that camera drives the frames
};

struct Scene {
    std::filesystem::path path;     // the scene file ("" for built-in)
    std::string description;
    MeshSource mesh;
    TransferFunction tf;
    CameraDesc camera;
    ImageDesc image;
    RenderOptions render;
    OutputDesc output;
    std::optional<BenchDesc> bench;
    std::optional<ContextDesc> context;
};

struct SceneLoadOptions {
    std::vector<std::string> overrides;              // "a.b=value"
    std::vector<std::filesystem::path> data_roots;   // --data; $PTVK_DATA is appended
};

Result<Scene> load_scene(const std::filesystem::path& path, const SceneLoadOptions& opts = {});
// Parses scene JSON text; `base_dir` resolves relative paths.
Result<Scene> parse_scene(const std::string& text, const std::string& name, const std::filesystem::path& base_dir,
                          const SceneLoadOptions& opts = {});

// Loads or generates the scene's mesh, with the scalar selected.
Result<TetMesh> load_scene_mesh(const MeshSource& source, MeshSourceInfo* info = nullptr);

// The mesh as every renderer (render, bench, reference, explore) takes it:
// load_scene_mesh, then a mesh without a point scalar is refused, naming
// the file and what the transfer function needs, unless the transfer
// function is constant (the same colour and tau at every control point),
// which needs no scalar.
Result<TetMesh> load_render_mesh(const Scene& scene, MeshSourceInfo* info = nullptr);

// True if the transfer function gives one colour and tau whatever s is.
bool is_constant(const TransferFunction& tf);

}  // namespace ptvk
