// RenderSetup (engine/run): the setup ptvk render and the Python module
// share. Cameras come from one origin, an orbit angle is an orbit view, a
// mesh given in memory is validated before any device is made, and the
// renderer draws the mesh it was given.
#include "VkTestSupport.hpp"
#include "run/RenderSetup.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace ptvk
