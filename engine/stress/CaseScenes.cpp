#include "stress/CaseScenes.hpp"

#include <cstdio>

namespace ptvk::stress {

TransferFunction flat_tf(glm::dvec3 c, double tau) {
    TransferFunction tf;
    tf.points = {{0.0, c, tau}, {1.0, c, tau}};
    tf.resolution = 256;
    return tf;
}

TransferFunction linear_tf(double tau0, double tau1) {
    TransferFunction tf;
    tf.points = {{0.0, {0.1, 0.3, 1.0}, tau0}, {1.0, {1.0, 0.6, 0.1}, tau1}};
    tf.resolution = 256;
    return tf;
}

Scene base_scene(Colouring c, TransferFunction tf, std::uint32_t size) {
    Scene s;
    s.image.width = s.image.height = size;
    s.render.colouring = c;
    s.render.sort = "exact";
    s.tf = std::move(tf);
    return s;
}

void down_z(Scene& s, Projection p) {
    s.camera.projection = p;
    s.camera.direction = glm::dvec3(0.05, -0.03, 1.0);
    s.camera.distance = 1.2;
    s.camera.fov_y_deg = 30.0;
}

std::string sci(double v) {
    char b[32];
    std::snprintf(b, sizeof(b), "%.0e", v);
    return b;
}

}  // namespace ptvk::stress
