// Shared helpers for tests that need a Vulkan device. The validation layer
// is on whenever PTVK_VALIDATION=1 (ctest sets it for every test), and any
// validation message fails the test that produced it.
#pragma once

#include "SharedDataSupport.hpp"

#include "mesh/TetMesh.hpp"
#include "render/PtRenderer.hpp"
#include "run/RenderSetup.hpp"
#include "scene/Camera.hpp"
#include "scene/Scene.hpp"
#include "vk/Device.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_inverse.hpp>

#include <memory>

namespace ptvk::test {

class VkTest : public ::testing::Test {
protected:
    void SetUp() override {
        vk::DeviceOptions o = vk::device_options_from_env({});
        auto d = vk::Device::create(o);
        ASSERT_TRUE(d.ok()) << d.error().message;
        device = std::move(*d);
    }
    void TearDown() override {
        if (!device) return;
        EXPECT_EQ(device->message_count(), 0u) << "Vulkan validation reported messages; first: "
                                               << (device->messages().empty() ? "" : device->messages()[0]);
    }
    std::unique_ptr<vk::Device> device;
};

// A scene with a two-point linear TF over the normalized scalar range.
inline Scene basic_scene(std::uint32_t w, std::uint32_t h, Colouring colouring) {
    Scene s;
    s.image.width = w;
    s.image.height = h;
    s.render.colouring = colouring;
    s.render.sort = "exact";
    s.tf.points = {{0.0, {1.0, 0.5, 0.25}, 2.0}, {1.0, {1.0, 0.5, 0.25}, 2.0}};
    s.tf.resolution = 256;
    return s;
}

// The tilted view down onto the test slab (z in [0, d], x and y in
// [-1, 1]) that the slab tests share: the eye slightly off the z axis, so
// no face is seen exactly edge-on, and a view that stays inside the slab.
inline void look_down_at_slab(Scene& s) {
    s.camera.eye = glm::dvec3(0.05, -0.03, 3.0);
    s.camera.target = glm::dvec3(0.0);
    s.camera.fov_y_deg = 12.0;
    s.camera.ortho_height = 0.8;
}

// Sets up the scene as `ptvk render` does (engine/run/RenderSetup.hpp) on
// the test's device, renders one frame from its camera and reads the image
// back.
struct Rendered {
    CameraState cam;
    FrameStats stats;
    std::vector<float> pixels;
};
inline Result<Rendered> render_scene_once(vk::Device& device, const TetMesh& mesh, const Scene& s) {
    PTVK_TRY(auto setup, RenderSetup::create_on(device, s, mesh));
    Rendered out;
    out.cam = setup->frame_camera(0, 1);
    PTVK_TRY(out.stats, setup->renderer().render(out.cam));
    PTVK_TRY(out.pixels, setup->renderer().read_image());
    return out;
}

// World-space ray through the centre of pixel (x, y) for a camera made by
// make_camera (recentred frame).
struct Ray {
    glm::dvec3 origin, dir;
};
inline Ray pixel_ray(const CameraState& cam, std::uint32_t x, std::uint32_t y, std::uint32_t w, std::uint32_t h) {
    const glm::dmat4 inv = glm::inverse(cam.proj * cam.view);
    const double nx = (x + 0.5) / w * 2.0 - 1.0, ny = (y + 0.5) / h * 2.0 - 1.0;
    glm::dvec4 a = inv * glm::dvec4(nx, ny, 0.0, 1.0), b = inv * glm::dvec4(nx, ny, 1.0, 1.0);
    a /= a.w;
    b /= b.w;
    return {glm::dvec3(a), glm::normalize(glm::dvec3(b - a))};
}

}  // namespace ptvk::test
