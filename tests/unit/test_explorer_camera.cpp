// The explorer's orbit / zoom / pan controller (engine/app/ExplorerCamera):
// it starts at the scene camera, its motions keep the invariants a user
// expects (orbit keeps the distance, pan moves the point under the cursor
// with it, zoom scales), and its printed scene snippet reproduces its view
// bit for bit through the scene reader and make_camera, which is what lets
// `ptvk render` reproduce an explorer view.
#include "app/ExplorerCamera.hpp"
#include "scene/Camera.hpp"
#include "scene/Scene.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <filesystem>

namespace ptvk::app {
namespace {

// An off-centre box, so that the world and the recentred frames differ.
Bounds test_bounds() { return Bounds{{9.0, -6.0, 2.0}, {11.0, -4.0, 5.0}}; }

CameraDesc framed_desc(Projection p = Projection::Perspective) {
    CameraDesc d;
    d.projection = p;
    d.direction = {0.6, 0.45, 1.0};
    d.distance = 1.4;
    d.fov_y_deg = 35.0;
    d.orbit.frames = 8;  // dropped by the explorer: frame 0 is the start
    return d;
}

double max_abs_diff(const glm::dmat4& a, const glm::dmat4& b) {
    double m = 0;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) m = std::max(m, std::abs(a[c][r] - b[c][r]));
    return m;
}

// The pixel (x right, y down, in [0, w] x [0, h]) where world point p lands.
glm::dvec2 project(const CameraState& s, const glm::dvec3& p_world, const glm::dvec3& origin, double w, double h) {
    const glm::dvec4 clip = s.proj * s.view * glm::dvec4(p_world - origin, 1.0);
    const glm::dvec2 ndc(clip.x / clip.w, clip.y / clip.w);
    return {(ndc.x + 1.0) * 0.5 * w, (ndc.y + 1.0) * 0.5 * h};
}

double polar_angle_deg(const ExplorerCamera& c) {
    const glm::dvec3 off = glm::normalize(c.eye() - c.target());
    return glm::degrees(std::acos(glm::dot(off, glm::normalize(c.up()))));
}

TEST(ExplorerCamera, StartsAtTheSceneCamera) {
    const Bounds b = test_bounds();
    const glm::dvec3 origin = b.center();
    const ExplorerCamera cam(framed_desc(), b, b.center());
    const CameraState want = make_camera(framed_desc(), b, origin, 1.5, 0);
    const CameraState got = cam.state(b, origin, 1.5);
    EXPECT_LT(max_abs_diff(want.view, got.view), 1e-12);
    EXPECT_LT(max_abs_diff(want.proj, got.proj), 1e-12);
    EXPECT_NEAR(got.near_plane, want.near_plane, 1e-12);
    EXPECT_NEAR(got.far_plane, want.far_plane, 1e-12);
    EXPECT_EQ(cam.target(), b.center());
    EXPECT_FALSE(cam.desc().orbit.frames > 0);
}

TEST(ExplorerCamera, ExplicitSceneEyeIsKeptExactly) {
    const Bounds b = test_bounds();
    CameraDesc d;
    d.eye = glm::dvec3(14.25, -1.5, 9.125);
    d.target = glm::dvec3(10.5, -5.0, 3.0);
    const ExplorerCamera cam(d, b, b.center());
    EXPECT_EQ(cam.eye(), *d.eye);
    EXPECT_EQ(cam.target(), *d.target);
    const CameraState want = make_camera(d, b, b.center(), 1.0);
    const CameraState got = cam.state(b, b.center(), 1.0);
    EXPECT_EQ(max_abs_diff(want.view, got.view), 0.0);
    EXPECT_EQ(max_abs_diff(want.proj, got.proj), 0.0);
}

TEST(ExplorerCamera, OrbitKeepsTargetDistanceAndHeight) {
    ExplorerCamera cam(framed_desc(), test_bounds(), test_bounds().center());
    const glm::dvec3 target = cam.target(), eye0 = cam.eye();
    const double dist = cam.distance();
    cam.orbit(0.7, 0.0);
    EXPECT_EQ(cam.target(), target);
    EXPECT_NEAR(cam.distance(), dist, 1e-12 * dist);
    // Yaw turns about the up vector: the height along up is unchanged.
    EXPECT_NEAR(glm::dot(cam.eye() - target, cam.up()), glm::dot(eye0 - target, cam.up()), 1e-12 * dist);
    EXPECT_GT(glm::length(cam.eye() - eye0), 0.1 * dist);
    // A whole turn in small steps comes back.
    ExplorerCamera turn(framed_desc(), test_bounds(), test_bounds().center());
    for (int i = 0; i < 100; ++i) turn.orbit(2.0 * glm::pi<double>() / 100.0, 0.0);
    EXPECT_LT(glm::length(turn.eye() - eye0), 1e-9 * dist);
}

TEST(ExplorerCamera, PitchRaisesTheEyeAndStopsShortOfThePoles) {
    ExplorerCamera cam(framed_desc(), test_bounds(), test_bounds().center());
    const double a0 = polar_angle_deg(cam), dist = cam.distance();
    cam.orbit(0.0, glm::radians(10.0));
    EXPECT_NEAR(polar_angle_deg(cam), a0 - 10.0, 1e-9);
    EXPECT_NEAR(cam.distance(), dist, 1e-12 * dist);
    cam.orbit(0.0, 100.0);
    EXPECT_NEAR(polar_angle_deg(cam), 1.0, 1e-9);
    cam.orbit(0.0, -100.0);
    EXPECT_NEAR(polar_angle_deg(cam), 179.0, 1e-9);
    const CameraState s = cam.state(test_bounds(), test_bounds().center(), 1.0);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_TRUE(std::isfinite(s.view[c][r]));
}

TEST(ExplorerCamera, ZoomScalesTheDistanceWithinLimits) {
    const Bounds b = test_bounds();
    const double radius = 0.5 * b.diagonal();
    ExplorerCamera cam(framed_desc(), b, b.center());
    const double dist = cam.distance();
    const glm::dvec3 dir = glm::normalize(cam.eye() - cam.target());
    cam.zoom(0.5);
    EXPECT_NEAR(cam.distance(), 0.5 * dist, 1e-12 * dist);
    EXPECT_LT(glm::length(glm::normalize(cam.eye() - cam.target()) - dir), 1e-12);
    cam.zoom(1e-30);
    EXPECT_NEAR(cam.distance(), 1e-4 * radius, 1e-12 * radius);
    cam.zoom(1e30);
    EXPECT_NEAR(cam.distance(), 1e4 * radius, 1e-6 * radius);
    const double before = cam.distance();
    cam.zoom(0.0);
    cam.zoom(std::nan(""));
    EXPECT_EQ(cam.distance(), before);
}

TEST(ExplorerCamera, OrthographicZoomScalesTheViewHeight) {
    const Bounds b = test_bounds();
    ExplorerCamera cam(framed_desc(Projection::Orthographic), b, b.center());
    const CameraState s0 = cam.state(b, b.center(), 1.0);
    const double dist = cam.distance();
    cam.zoom(0.5);
    const CameraState s1 = cam.state(b, b.center(), 1.0);
    EXPECT_NEAR(s1.proj[0][0], 2.0 * s0.proj[0][0], 1e-12 * std::abs(s0.proj[0][0]));
    EXPECT_NEAR(s1.proj[1][1], 2.0 * s0.proj[1][1], 1e-12 * std::abs(s0.proj[1][1]));
    EXPECT_EQ(cam.distance(), dist);
}

void expect_pan_follows_cursor(Projection p) {
    const Bounds b = test_bounds();
    const glm::dvec3 origin = b.center();
    const double w = 300, h = 200;
    ExplorerCamera cam(framed_desc(p), b, b.center());
    const glm::dvec3 target0 = cam.target();
    const glm::dvec3 view0 = cam.target() - cam.eye();
    const glm::dvec2 at0 = project(cam.state(b, origin, w / h), target0, origin, w, h);
    EXPECT_NEAR(at0.x, w / 2, 1e-9);
    EXPECT_NEAR(at0.y, h / 2, 1e-9);
    cam.pan(12.0, -7.0, static_cast<std::uint32_t>(h));
    // The point that was at the centre moved with the cursor.
    const glm::dvec2 at1 = project(cam.state(b, origin, w / h), target0, origin, w, h);
    EXPECT_NEAR(at1.x, w / 2 + 12.0, 1e-6);
    EXPECT_NEAR(at1.y, h / 2 - 7.0, 1e-6);
    // Eye and target moved together: same view direction.
    EXPECT_LT(glm::length(cam.target() - cam.eye() - view0), 1e-12 * glm::length(view0));
    EXPECT_GT(glm::length(cam.target() - target0), 0.0);
}

TEST(ExplorerCamera, PanMovesThePointUnderTheCursorWithIt) {
    expect_pan_follows_cursor(Projection::Perspective);
    expect_pan_follows_cursor(Projection::Orthographic);
}

TEST(ExplorerCamera, ResetReturnsToTheSceneCamera) {
    const ExplorerCamera home(framed_desc(), test_bounds(), test_bounds().center());
    ExplorerCamera cam = home;
    cam.orbit(0.3, 0.2);
    cam.zoom(0.7);
    cam.pan(5, 9, 100);
    EXPECT_FALSE(cam == home);
    cam.reset();
    EXPECT_TRUE(cam == home);
}

TEST(ExplorerCamera, UpParallelToTheViewIsReplacedLikeMakeCamera) {
    const Bounds b = test_bounds();
    CameraDesc d;
    d.target = b.center();
    d.eye = b.center() + glm::dvec3(0.0, 5.0, 0.0);  // straight above, up = +y
    ExplorerCamera cam(d, b, b.center());
    EXPECT_EQ(cam.up(), make_camera(d, b, b.center(), 1.0).up);
    cam.orbit(0.4, 0.3);
    cam.pan(3, 4, 64);
    EXPECT_TRUE(std::isfinite(cam.eye().x) && std::isfinite(cam.eye().y) && std::isfinite(cam.eye().z));
}

// Scene text with `snippet` as its camera.
Result<Scene> scene_with(const std::string& snippet) {
    const std::string text = R"({ "version": 1,
      "mesh": { "generator": { "type": "grid", "cells": [2, 2, 2] } },
      "transfer_function": { "points": [ { "s": 0, "color": [1, 1, 1], "tau": 1 } ] }, )" +
                             snippet + "}";
    return parse_scene(text, "snippet.json", std::filesystem::temp_directory_path());
}

TEST(ExplorerCamera, SceneSnippetReproducesTheViewExactly) {
    const Bounds b = test_bounds();
    const glm::dvec3 origin = b.center();
    for (Projection p : {Projection::Perspective, Projection::Orthographic}) {
        ExplorerCamera cam(framed_desc(p), b, b.center());
        cam.orbit(0.123456789, -0.3);
        cam.zoom(0.777);
        cam.pan(3.3, -1.7, 97);
        const std::string snippet = cam.scene_snippet();
        ASSERT_EQ(snippet.rfind("\"camera\": {", 0), 0u) << snippet;
        auto scene = scene_with(snippet);
        ASSERT_TRUE(scene.ok()) << scene.error().message << "\n" << snippet;
        const CameraState want = cam.state(b, origin, 4.0 / 3.0);
        const CameraState got = make_camera(scene->camera, b, origin, 4.0 / 3.0);
        EXPECT_EQ(max_abs_diff(want.view, got.view), 0.0) << snippet;
        EXPECT_EQ(max_abs_diff(want.proj, got.proj), 0.0) << snippet;
        EXPECT_EQ(scene->camera.projection, p);
    }
}

}  // namespace
}  // namespace ptvk::app
