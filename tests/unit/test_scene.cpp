// Scene files: strict keys with JSON paths, --set overrides, path
// resolution against the scene folder and the data roots, the transfer
// function and the camera.
#include "scene/Camera.hpp"
#include "scene/Scene.hpp"
#include "SceneTestSupport.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <filesystem>
#include <fstream>

namespace ptvk {
namespace {

using test::kMinimalScene;

Result<Scene> parse(const std::string& text, std::vector<std::string> sets = {}) {
    return test::parse_scene_text(text, std::move(sets));
}

TEST(Scene, MinimalSceneHasDefaults) {
    auto s = parse(kMinimalScene);
    ASSERT_TRUE(s.ok()) << s.error().message;
    ASSERT_TRUE(s->mesh.generator.has_value());
    EXPECT_EQ(s->mesh.generator->cells[2], 4u);
    EXPECT_EQ(s->image.width, 512u);
    EXPECT_EQ(s->render.sort, "exact");
    EXPECT_EQ(s->render.colouring, Colouring::Average);
}

TEST(Scene, UnknownKeyNamesItsPath) {
    std::string text = kMinimalScene;
    text.insert(text.rfind('}'), R"(, "camera": { "fovy": 30 })");
    auto s = parse(text);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("t.json: $.camera.fovy: unknown key"), std::string::npos) << s.error().message;
}

TEST(Scene, NestedUnknownKeyInAnArrayNamesItsIndex) {
    std::string text = kMinimalScene;
    const auto at = text.find("\"tau\": 3");
    text.insert(at, "\"alpha\": 2, ");
    auto s = parse(text);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("$.transfer_function.points[1].alpha: unknown key"), std::string::npos)
        << s.error().message;
}

TEST(Scene, VersionIsRequiredAndChecked) {
    auto a = parse(R"({ "mesh": {}, "transfer_function": {} })");
    ASSERT_FALSE(a.ok());
    EXPECT_NE(a.error().message.find("version"), std::string::npos);
    std::string v2 = kMinimalScene;
    v2.replace(v2.find("\"version\": 1"), 12, "\"version\": 7");
    auto b = parse(v2);
    ASSERT_FALSE(b.ok());
    EXPECT_NE(b.error().message.find("unsupported scene version 7"), std::string::npos);
}

TEST(Scene, InvalidJsonGivesTheLine) {
    auto s = parse("{\n  \"version\": 1,\n  \"mesh\": ,\n}");
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("t.json:3:"), std::string::npos) << s.error().message;
}

TEST(Scene, SetOverridesAnyValue) {
    auto s = parse(kMinimalScene, {"image.width=64", "render.sort=bucket:8", "mesh.generator.cells=[5,5,5]",
                               "camera.projection=orthographic"});
    ASSERT_TRUE(s.ok()) << s.error().message;
    EXPECT_EQ(s->image.width, 64u);
    EXPECT_EQ(s->render.sort, "bucket:8");
    EXPECT_EQ(s->mesh.generator->cells[0], 5u);
    EXPECT_EQ(s->camera.projection, Projection::Orthographic);
}

// The render switches that default to on (render.screen_regions,
// render.mapped_readback): each on by default, off with --set, and only a
// boolean (a reader that ignored its key would leave it on).
TEST(Scene, RenderSwitchesAreBooleansOnByDefault) {
    const std::pair<std::string, bool RenderOptions::*> switches[] = {
        {"screen_regions", &RenderOptions::screen_regions}, {"mapped_readback", &RenderOptions::mapped_readback}};
    for (const auto& [key, member] : switches) {
        auto on = parse(kMinimalScene);
        ASSERT_TRUE(on.ok()) << on.error().message;
        EXPECT_TRUE(on->render.*member) << key;
        auto off = parse(kMinimalScene, {"render." + key + "=false"});
        ASSERT_TRUE(off.ok()) << off.error().message;
        EXPECT_FALSE(off->render.*member) << key;
        for (const std::string bad_value : {"4", "\"yes\""}) {
            auto bad = parse(kMinimalScene, {"render." + key + "=" + bad_value});
            ASSERT_FALSE(bad.ok()) << key << " = " << bad_value;
            EXPECT_NE(bad.error().message.find("$.render." + key), std::string::npos) << bad.error().message;
        }
    }
}

TEST(Scene, SetOfAnUnknownKeyIsAnError) {
    auto s = parse(kMinimalScene, {"image.widht=64"});
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("$.image.widht: unknown key"), std::string::npos) << s.error().message;
    auto bad = parse(kMinimalScene, {"no_equals_sign"});
    ASSERT_FALSE(bad.ok());
}

TEST(Scene, WrongTypesAndRangesAreErrors) {
    for (const char* set : {"image.width=0", "image.width=\"big\"", "camera.fov_y_deg=500", "render.colouring=fancy",
                            "transfer_function.points=[]", "mesh.generator.max=[-2,0,0]"}) {
        auto s = parse(kMinimalScene, {set});
        EXPECT_FALSE(s.ok()) << set;
        if (!s.ok()) {
            EXPECT_NE(s.error().message.find("t.json: $."), std::string::npos) << s.error().message;
        }
    }
}

TEST(Scene, UnsortedControlPointsAreAnError) {
    auto s = parse(kMinimalScene, {R"(transfer_function.points=[{"s":1},{"s":0}])"});
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("sorted"), std::string::npos);
}

TEST(Scene, PathsResolveAgainstTheSceneFolderThenTheDataRoots) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "ptvk_scene_test";
    fs::create_directories(dir / "scenes");
    fs::create_directories(dir / "data" / "set");
    std::ofstream(dir / "data" / "set" / "m.off") << "1 1\n";
    std::ofstream(dir / "scenes" / "local.off") << "1 1\n";
    const std::string body =
        R"(, "transfer_function": { "points": [ { "s": 0 } ] } })";
    {
        std::ofstream(dir / "scenes" / "a.json") << R"({ "version": 1, "mesh": { "file": "local.off" })" << body;
        auto s = load_scene(dir / "scenes" / "a.json");
        ASSERT_TRUE(s.ok()) << s.error().message;
        EXPECT_EQ(fs::weakly_canonical(s->mesh.file), fs::weakly_canonical(dir / "scenes" / "local.off"));
    }
    {
        std::ofstream(dir / "scenes" / "b.json") << R"({ "version": 1, "mesh": { "file": "set/m.off" })" << body;
        auto missing = load_scene(dir / "scenes" / "b.json");
        ASSERT_FALSE(missing.ok());
        EXPECT_NE(missing.error().message.find("cannot find 'set/m.off'"), std::string::npos);
        SceneLoadOptions o;
        o.data_roots = {dir / "data"};
        auto found = load_scene(dir / "scenes" / "b.json", o);
        ASSERT_TRUE(found.ok()) << found.error().message;
        EXPECT_EQ(fs::weakly_canonical(found->mesh.file), fs::weakly_canonical(dir / "data" / "set" / "m.off"));
    }
    fs::remove_all(dir);
}

TEST(TransferFunction, PiecewiseLinearAndClampedAtTheEnds) {
    TransferFunction tf;
    tf.points = {{0.0, {0, 0, 0}, 0.0}, {1.0, {1, 0, 0}, 2.0}, {1.0, {0, 1, 0}, 10.0}, {2.0, {0, 0, 1}, 4.0}};
    EXPECT_DOUBLE_EQ(tf.tau_at(-5.0), 0.0);
    EXPECT_DOUBLE_EQ(tf.tau_at(0.5), 1.0);
    EXPECT_DOUBLE_EQ(tf.tau_at(1.5), 7.0);  // after the step at s = 1
    EXPECT_DOUBLE_EQ(tf.tau_at(9.0), 4.0);
    EXPECT_DOUBLE_EQ(tf.color_at(0.25).r, 0.25);
    tf.opacity_scale = 3.0;
    EXPECT_DOUBLE_EQ(tf.tau_at(0.5), 3.0);
    TransferFunction n;
    n.points = {{0.0, {1, 1, 1}, 1.0}, {1.0, {1, 1, 1}, 5.0}};
    const TransferFunction r = n.resolved(10.0, 20.0);
    EXPECT_DOUBLE_EQ(r.points[1].s, 20.0);
    EXPECT_DOUBLE_EQ(r.tau_at(15.0), 3.0);
}

TEST(Camera, FramesTheBoundsAndOrbits) {
    Bounds b{{-1, -1, -1}, {1, 1, 1}};
    CameraDesc d;
    const CameraState c0 = make_camera(d, b, b.center(), 1.0, 0);
    // The target projects to the centre of the image.
    const glm::dvec4 t = c0.proj * c0.view * glm::dvec4(0, 0, 0, 1);
    EXPECT_NEAR(t.x / t.w, 0.0, 1e-12);
    EXPECT_NEAR(t.y / t.w, 0.0, 1e-12);
    EXPECT_GT(c0.near_plane, 0.0);
    EXPECT_LT(c0.near_plane, glm::length(c0.eye) - std::sqrt(3.0));
    d.orbit.frames = 4;
    const CameraState c1 = make_camera(d, b, b.center(), 1.0, 1);
    EXPECT_NEAR(glm::length(c1.eye), glm::length(c0.eye), 1e-12);
    EXPECT_NEAR(glm::dot(c1.eye - c0.eye, d.orbit.axis), 0.0, 1e-12);  // rotated about the y axis
    EXPECT_GT(glm::length(c1.eye - c0.eye), 0.1);
}

}  // namespace
}  // namespace ptvk
