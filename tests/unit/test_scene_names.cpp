// SceneNames: one name table per enum a scene file names, and the scene
// loader reading every key through them (same spellings, same messages).
#include "scene/Scene.hpp"
#include "scene/SceneNames.hpp"
#include "SceneTestSupport.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

namespace ptvk {
namespace {

Result<Scene> parse_with(const std::string& set) { return test::parse_scene_text(test::kMinimalScene, {set}); }

template <class E>
void expect_round_trip() {
    std::set<std::string> seen;
    for (const EnumName<E>& e : name_table<E>()) {
        EXPECT_STREQ(to_name(e.value), e.name);
        EXPECT_EQ(from_name<E>(e.name), e.value) << e.name;
        EXPECT_TRUE(seen.insert(e.name).second) << "duplicate name " << e.name;
    }
    EXPECT_FALSE(from_name<E>("no such name").has_value());
    EXPECT_FALSE(from_name<E>("").has_value());
}

TEST(SceneNames, EveryTableRoundTripsWithUniqueNames) {
    expect_round_trip<Colouring>();
    expect_round_trip<FramebufferFormat>();
    expect_round_trip<DrawPath>();
    expect_round_trip<Projection>();
    expect_round_trip<HigherOrder>();
    expect_round_trip<MeshLoadOptions::NonFinite>();
    expect_round_trip<HexSplit>();
    expect_round_trip<GeneratorField>();
}

TEST(SceneNames, TheSceneFileSpellings) {
    EXPECT_STREQ(to_name(Colouring::Preintegrated), "preintegrated");
    EXPECT_STREQ(to_name(FramebufferFormat::Rgba16f), "rgba16f");
    EXPECT_STREQ(to_name(DrawPath::Pull), "pull");
    EXPECT_STREQ(to_name(Projection::Orthographic), "orthographic");
    EXPECT_STREQ(to_name(HigherOrder::Subdivide), "subdivide");
    EXPECT_STREQ(to_name(MeshLoadOptions::NonFinite::Drop), "drop");
    EXPECT_STREQ(to_name(HexSplit::Five), "five");
    EXPECT_STREQ(to_name(GeneratorField::RampZ), "ramp_z");
    EXPECT_STREQ(colouring_name(Colouring::Average), "average");
    EXPECT_STREQ(draw_path_name(DrawPath::Indexed), "indexed");
    EXPECT_EQ(name_list<Colouring>(), "average, preintegrated");
}

// Every name of a key's table, given with --set, reaches the scene.
template <class E, class Field>
void expect_key_reads_every_name(const std::string& key, Field field) {
    for (const EnumName<E>& e : name_table<E>()) {
        const Result<Scene> s = parse_with(key + "=" + e.name);
        ASSERT_TRUE(s.ok()) << key << "=" << e.name << ": " << s.error().message;
        EXPECT_EQ(field(*s), e.value) << key << "=" << e.name;
    }
}

TEST(SceneNames, TheLoaderReadsEveryNameOfEveryKey) {
    expect_key_reads_every_name<Colouring>("render.colouring", [](const Scene& s) { return s.render.colouring; });
    expect_key_reads_every_name<FramebufferFormat>("render.framebuffer",
                                                   [](const Scene& s) { return s.render.framebuffer; });
    expect_key_reads_every_name<DrawPath>("render.draw", [](const Scene& s) { return s.render.draw; });
    expect_key_reads_every_name<Projection>("camera.projection", [](const Scene& s) { return s.camera.projection; });
    expect_key_reads_every_name<HigherOrder>("mesh.higher_order",
                                             [](const Scene& s) { return s.mesh.options.higher_order; });
    expect_key_reads_every_name<MeshLoadOptions::NonFinite>("mesh.non_finite",
                                                            [](const Scene& s) { return s.mesh.options.non_finite; });
    expect_key_reads_every_name<HexSplit>("mesh.generator.split", [](const Scene& s) { return s.mesh.generator->split; });
    expect_key_reads_every_name<GeneratorField>("mesh.generator.field",
                                                [](const Scene& s) { return s.mesh.generator->field; });
}

TEST(SceneNames, AbsentKeysKeepTheDefaults) {
    const Result<Scene> s = parse_with("description=defaults");
    ASSERT_TRUE(s.ok()) << s.error().message;
    EXPECT_EQ(s->render.colouring, Colouring::Average);
    EXPECT_EQ(s->render.framebuffer, FramebufferFormat::Rgba32f);
    EXPECT_EQ(s->render.draw, DrawPath::Silhouette);
    EXPECT_EQ(s->camera.projection, Projection::Perspective);
    EXPECT_EQ(s->mesh.options.higher_order, HigherOrder::Corners);
    EXPECT_EQ(s->mesh.options.non_finite, MeshLoadOptions::NonFinite::Error);
    EXPECT_EQ(s->mesh.generator->split, HexSplit::Six);  // a generated grid splits in six
    EXPECT_EQ(s->mesh.generator->field, GeneratorField::Blobs);
}

// The message names the file, the JSON path and the table's names in order.
TEST(SceneNames, AWrongNameListsTheTableInOrder) {
    const struct {
        const char* set;
        const char* message;
    } cases[] = {
        {"render.colouring=fancy", "t.json: $.render.colouring: must be one of average, preintegrated, got 'fancy'"},
        {"render.framebuffer=rgb8", "t.json: $.render.framebuffer: must be one of rgba32f, rgba16f, got 'rgb8'"},
        {"render.draw=push", "t.json: $.render.draw: must be one of silhouette, indexed, pull, got 'push'"},
        {"camera.projection=fisheye",
         "t.json: $.camera.projection: must be one of perspective, orthographic, got 'fisheye'"},
        {"mesh.non_finite=keep", "t.json: $.mesh.non_finite: must be one of error, drop, got 'keep'"},
        {"mesh.generator.field=noise",
         "t.json: $.mesh.generator.field: must be one of blobs, ramp_x, ramp_z, constant, radial, got 'noise'"},
        {"render.colouring=3", "t.json: $.render.colouring: must be a string"},
    };
    for (const auto& c : cases) {
        const Result<Scene> s = parse_with(c.set);
        ASSERT_FALSE(s.ok()) << c.set;
        EXPECT_EQ(s.error().message, c.message);
    }
}

TEST(SceneNames, BenchListsTakeOnlyTheTablesNames) {
    const Result<Scene> ok = parse_with(R"(bench={"colouring":["preintegrated"],"framebuffer":["rgba16f","rgba32f"]})");
    ASSERT_TRUE(ok.ok()) << ok.error().message;
    EXPECT_EQ(ok->bench->framebuffer.size(), 2u);
    const Result<Scene> bad = parse_with(R"(bench={"framebuffer":["rgba32f","rgb8"]})");
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().message, "t.json: $.bench.framebuffer[1]: unknown value 'rgb8'");
}

}  // namespace
}  // namespace ptvk
