// RenderSetup (engine/run): the setup the commands, the Python module and
// the tests share. Cameras come from one origin, an orbit angle is an orbit
// view, a mesh given in memory is validated before any device is made, and
// the renderer draws the mesh it was given.
#include "VkTestSupport.hpp"
#include "run/ReferenceCache.hpp"
#include "run/RenderSetup.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <unistd.h>

namespace ptvk {
namespace {

Scene grid_scene() {
    Scene s = test::basic_scene(24, 16, Colouring::Average);
    GridGenerator g;
    g.cells = {3, 3, 3};
    g.min = glm::dvec3(10.0, 0.0, 0.0);  // off the origin, so recentring shows
    g.max = glm::dvec3(12.0, 1.0, 1.0);
    s.mesh.generator = g;
    return s;
}

void expect_same(const CameraState& a, const CameraState& b) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            EXPECT_NEAR(a.view[c][r], b.view[c][r], 1e-12) << c << "," << r;
            EXPECT_NEAR(a.proj[c][r], b.proj[c][r], 1e-12) << c << "," << r;
        }
}

class RenderSetupTest : public test::VkTest {};

TEST_F(RenderSetupTest, OrbitAngleIsTheOrbitViewAndCamerasShareTheRendererOrigin) {
    auto s = RenderSetup::create(grid_scene(), std::nullopt, vk::device_options_from_env({}));
    ASSERT_TRUE(s.ok()) << s.error().message;
    RenderSetup& r = **s;
    EXPECT_EQ(r.origin(), glm::dvec3(11.0, 0.5, 0.5));
    CameraDesc orbit = r.scene().camera;
    orbit.orbit.frames = 4;
    orbit.orbit.degrees = 360.0;
    expect_same(r.orbit_camera(90.0), r.camera(orbit, 1));
    expect_same(r.orbit_camera(0.0), r.frame_camera(0, 1));
    const CameraState direct =
        make_camera(r.scene().camera, r.mesh().bounds(), r.mesh().bounds(), glm::dvec3(11.0, 0.5, 0.5), 1.5);
    expect_same(r.frame_camera(0, 1), direct);
    EXPECT_EQ(r.default_frames(), 1u);
}

TEST_F(RenderSetupTest, AGivenMeshIsValidatedBeforeAnyDeviceAndThenRendered) {
    TetMesh bad;
    bad.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    bad.tets = {{0, 1, 2, 9}};
    auto p = RenderSetup::prepare(grid_scene(), bad);
    ASSERT_FALSE(p.ok());
    EXPECT_EQ(p.error().message, "the mesh given: tet 0 references vertex 9, but there are only 4 vertices");

    TetMesh one = bad;
    one.tets = {{0, 1, 2, 3}};
    one.add_scalar("s", {0.0, 1.0, 0.5, 0.25});
    auto s = RenderSetup::create(grid_scene(), one, vk::device_options_from_env({}));
    ASSERT_TRUE(s.ok()) << s.error().message;
    EXPECT_EQ((*s)->mesh().tet_count(), 1u);  // not the scene's generated grid
    EXPECT_EQ((*s)->origin(), glm::dvec3(0.5, 0.5, 0.5));
    auto st = (*s)->renderer().render((*s)->frame_camera(0, 1));
    ASSERT_TRUE(st.ok()) << st.error().message;
    EXPECT_EQ(st->visible, 1u);
    EXPECT_EQ((*s)->device().message_count(), 0u);
}

// What RenderSetup adds for the commands that run many renders: setups on
// a device the caller owns (ptvk stress, the tests), reconfigure (one
// configuration of ptvk bench's sweep) and the cached reference, taken
// around the renderer's own origin.
class SharedDeviceSetupTest : public test::VkTest {};

std::uint64_t device_bytes(vk::Device& d) {
    std::uint64_t total = 0;
    for (const auto& [purpose, bytes] : d.memory().bytes_by_purpose()) total += bytes;
    return total;
}

// PTVK_CACHE pointed at a fresh folder for the test's lifetime.
class ScopedCache {
public:
    ScopedCache() : dir_(std::filesystem::temp_directory_path() / ("ptvk-setup-test-" + std::to_string(::getpid()))) {
        std::filesystem::remove_all(dir_);
        if (const char* old = std::getenv("PTVK_CACHE")) old_ = old;
        ::setenv("PTVK_CACHE", dir_.c_str(), 1);
    }
    ~ScopedCache() {
        if (old_.empty()) ::unsetenv("PTVK_CACHE");
        else ::setenv("PTVK_CACHE", old_.c_str(), 1);
        std::filesystem::remove_all(dir_);
    }

private:
    std::filesystem::path dir_;
    std::string old_;
};

TEST_F(SharedDeviceSetupTest, SetupsOnTheCallersDeviceUseItAndLeaveItUsable) {
    {
        auto a = RenderSetup::create_on(*device, grid_scene(), std::nullopt);
        ASSERT_TRUE(a.ok()) << a.error().message;
        EXPECT_EQ(&(*a)->device(), device.get());
        EXPECT_EQ((*a)->origin(), (*a)->renderer().origin());
    }
    // The first setup is gone, its renderer with it; the device renders on.
    EXPECT_EQ(device_bytes(*device), 0u);
    auto b = RenderSetup::create_on(*device, grid_scene(), std::nullopt);
    ASSERT_TRUE(b.ok()) << b.error().message;
    ASSERT_TRUE((*b)->renderer().render((*b)->frame_camera(0, 1)).ok());
}

TEST_F(SharedDeviceSetupTest, TheMutantIsTheRenderersAndMovesTheOrigin) {
    PtMutant m;
    m.no_recentre = true;
    auto s = RenderSetup::create_on(*device, grid_scene(), std::nullopt, m);
    ASSERT_TRUE(s.ok()) << s.error().message;
    EXPECT_EQ((*s)->origin(), glm::dvec3(0.0));  // the renderer's, not the mesh centre
}

TEST_F(SharedDeviceSetupTest, ReconfigureIsAFreshRendererOfTheNewSizeOnTheSameOrigin) {
    Scene wide = grid_scene();
    wide.image.width = 40;
    wide.image.height = 10;
    wide.render.colouring = Colouring::Preintegrated;
    wide.render.psi_size = 64;
    std::uint64_t fresh_bytes = 0;
    {
        auto fresh = RenderSetup::create_on(*device, wide, std::nullopt);
        ASSERT_TRUE(fresh.ok()) << fresh.error().message;
        fresh_bytes = device_bytes(*device);
    }
    auto s = RenderSetup::create_on(*device, grid_scene(), std::nullopt);
    ASSERT_TRUE(s.ok()) << s.error().message;
    const glm::dvec3 origin = (*s)->origin();
    ASSERT_TRUE((*s)->reconfigure(wide.render, 40, 10).ok());
    EXPECT_EQ((*s)->origin(), origin);
    EXPECT_EQ((*s)->scene().image.width, 40u);
    EXPECT_DOUBLE_EQ((*s)->aspect(), 4.0);
    // Only the new renderer's bytes are left, as many as a fresh setup's.
    EXPECT_EQ(device_bytes(*device), fresh_bytes);
    ASSERT_TRUE((*s)->renderer().render((*s)->frame_camera(0, 1)).ok());
    auto px = (*s)->renderer().read_image();
    ASSERT_TRUE(px.ok()) << px.error().message;
    EXPECT_EQ(px->size(), std::size_t(40) * 10 * 4);
}

TEST_F(SharedDeviceSetupTest, CachedReferenceIsTakenAroundTheRenderersOriginAndReadBack) {
    ScopedCache cache;
    PtMutant m;
    m.no_recentre = true;  // origin 0, 11 units from the mesh centre
    auto s = RenderSetup::create_on(*device, grid_scene(), std::nullopt, m);
    ASSERT_TRUE(s.ok()) << s.error().message;
    const CameraState cam = (*s)->frame_camera(0, 1);
    ReferenceOptions opt;
    opt.width = 24;
    opt.height = 16;
    opt.progress = false;
    const Scene& sc = (*s)->scene();
    auto want = render_reference((*s)->mesh(), sc.tf.resolved_for((*s)->mesh().scalar_range()), cam, glm::dvec3(0.0), opt);
    ASSERT_TRUE(want.ok()) << want.error().message;
    double alpha = 0.0;
    for (std::size_t i = 3; i < want->pixels.size(); i += 4) alpha += want->pixels[i];
    ASSERT_GT(alpha, 1.0);  // the mesh is in view
    bool hit = true;
    auto first = cached_reference(**s, cam, opt, &hit);
    ASSERT_TRUE(first.ok()) << first.error().message;
    EXPECT_FALSE(hit);
    EXPECT_EQ(first->pixels, want->pixels);
    auto again = cached_reference(**s, cam, opt, &hit);
    ASSERT_TRUE(again.ok()) << again.error().message;
    EXPECT_TRUE(hit);
    EXPECT_EQ(again->pixels, want->pixels);
}

}  // namespace
}  // namespace ptvk
