// Golden-image tests: every scene in tests/golden/ renders within the
// tolerance stored next to it (<name>.tolerance) of its committed golden
// <name>.exr. A failure writes actual, expected and diff images under
// build/golden_failures/; a missing golden is a failure.
// scripts/update_goldens regenerates the goldens on purpose.
#include "VkTestSupport.hpp"

#include "core/FileBytes.hpp"
#include "image/ImageIo.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>

namespace ptvk::test {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> golden_names() {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(fs::path(PTVK_SOURCE_DIR) / "tests" / "golden"))
        if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

class GoldenTest : public VkTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(GoldenTest, MatchesCommittedImage) {
    const fs::path dir = fs::path(PTVK_SOURCE_DIR) / "tests" / "golden";
    const std::string name = GetParam();
    // A golden scene whose mesh is a file takes it from the data root.
    auto scene_text = read_file_bytes(dir / (name + ".json"));
    ASSERT_TRUE(scene_text.ok()) << scene_text.error().message;
    const auto scene_json = nlohmann::json::parse(*scene_text, nullptr, false);
    if (scene_json.is_object() && scene_json.contains("mesh") && scene_json["mesh"].contains("file")) {
        PTVK_NEED_SHARED_DATA(scene_json["mesh"]["file"].get<std::string>());
    }
    SceneLoadOptions opts;
    opts.data_roots = {shared_data_root()};
    auto scene = load_scene(dir / (name + ".json"), opts);
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    auto tol_text = read_file_bytes(dir / (name + ".tolerance"));
    ASSERT_TRUE(tol_text.ok()) << "every golden scene needs a tolerance file: " << tol_text.error().message;
    const auto tol = nlohmann::json::parse(*tol_text);
    const double max_abs = tol.at("max_abs"), fail_threshold = tol.at("fail_threshold"),
                 max_fail_fraction = tol.at("max_fail_fraction");

    // The scene as `ptvk render` sets it up (engine/run/RenderSetup.hpp).
    auto setup = RenderSetup::create_on(*device, *scene, std::nullopt);
    ASSERT_TRUE(setup.ok()) << setup.error().message;
    ASSERT_TRUE((*setup)->renderer().render((*setup)->frame_camera(0, 1)).ok());
    auto pixels = (*setup)->renderer().read_image();
    ASSERT_TRUE(pixels.ok());
    const RgbaImage actual{scene->image.width, scene->image.height, std::move(*pixels)};

    const fs::path golden = dir / (name + ".exr");
    const fs::path out_dir = fs::path(PTVK_BINARY_DIR) / "golden_failures";
    auto expected = read_exr(golden);
    if (!expected.ok()) {
        fs::create_directories(out_dir);
        (void)write_exr(out_dir / (name + ".actual.exr"), actual);
        FAIL() << "missing or unreadable golden " << golden << " (" << expected.error().message
               << "); run scripts/update_goldens to create it";
    }
    ASSERT_EQ(expected->width, actual.width);
    ASSERT_EQ(expected->height, actual.height);
    RgbaImage diff{actual.width, actual.height, std::vector<float>(actual.pixels.size())};
    double worst = 0;
    std::size_t failing = 0;
    const std::size_t n = std::size_t(actual.width) * actual.height;
    for (std::size_t i = 0; i < n; ++i) {
        double pixel_worst = 0;
        for (int c = 0; c < 4; ++c) {
            const double d = std::abs(double(actual.pixels[4 * i + c]) - expected->pixels[4 * i + c]);
            diff.pixels[4 * i + c] = c == 3 ? 1.0f : float(d);
            pixel_worst = std::max(pixel_worst, d);
        }
        worst = std::max(worst, pixel_worst);
        failing += pixel_worst > fail_threshold;
    }
    const double fraction = double(failing) / double(n);
    const bool ok = worst <= max_abs && fraction <= max_fail_fraction;
    if (!ok) {
        fs::create_directories(out_dir);
        (void)write_exr(out_dir / (name + ".actual.exr"), actual);
        (void)write_exr(out_dir / (name + ".expected.exr"), *expected);
        (void)write_exr(out_dir / (name + ".diff.exr"), diff);
    }
    EXPECT_TRUE(ok) << name << ": max abs " << worst << " (limit " << max_abs << "), failing pixels " << fraction
                    << " (limit " << max_fail_fraction << "); images written to " << out_dir;
}

INSTANTIATE_TEST_SUITE_P(Scenes, GoldenTest, ::testing::ValuesIn(golden_names()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace
}  // namespace ptvk::test
