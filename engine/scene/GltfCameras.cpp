#include "scene/GltfCameras.hpp"

#include <tiny_gltf.h>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace ptvk {

namespace gltf {

namespace {

// Value ranges from the camera schema (glTF 2.0 §5.12 to §5.14).
Result<void> read_perspective(const GltfSource& src, const tinygltf::PerspectiveCamera& p, const std::string& el,
                              GltfCamera& cam) {
    if (!all_finite({p.yfov, p.znear, p.zfar, p.aspectRatio})) return src.fail(el, "has a non-finite value");
    if (!(p.yfov > 0.0 && p.yfov < glm::pi<double>()))
        return src.fail(el + ".perspective.yfov", std::to_string(p.yfov) + " is not in (0, pi)");
    if (!(p.znear > 0.0)) return src.fail(el + ".perspective.znear", "must be positive");
    if (p.zfar != 0.0 && !(p.zfar > p.znear)) return src.fail(el + ".perspective.zfar", "must be greater than znear");
    if (p.aspectRatio < 0.0) return src.fail(el + ".perspective.aspectRatio", "must be positive");
    cam.yfov_rad = p.yfov;
    cam.aspect = p.aspectRatio;
    cam.znear = p.znear;
    cam.zfar = p.zfar;
    return success();
}

Result<void> read_orthographic(const GltfSource& src, const tinygltf::OrthographicCamera& o, const std::string& el,
                               GltfCamera& cam) {
    if (!all_finite({o.xmag, o.ymag, o.znear, o.zfar})) return src.fail(el, "has a non-finite value");
    // Zero is forbidden; a negative magnification mirrors the image, which
    // the engine's camera cannot express.
    if (!(o.xmag > 0.0) || !(o.ymag > 0.0))
        return src.fail(el + ".orthographic", "xmag and ymag must be positive (mirrored projections are not supported)");
    if (o.znear < 0.0) return src.fail(el + ".orthographic.znear", "must not be negative");
    if (!(o.zfar > o.znear)) return src.fail(el + ".orthographic.zfar", "must be greater than znear");
    cam.ortho = true;
    cam.xmag = o.xmag;
    cam.ymag = o.ymag;
    cam.znear = o.znear;
    cam.zfar = o.zfar;
    return success();
}

}  // namespace

Result<GltfCamera> read_node_camera(const GltfSource& src, std::size_t n, const glm::dmat4& world) {
    const tinygltf::Node& node = src.model.nodes[n];
    const std::vector<tinygltf::Camera>& cameras = src.model.cameras;
    if (static_cast<std::size_t>(node.camera) >= cameras.size())
        return src.fail(at("nodes", n) + ".camera", no_such("camera", node.camera, cameras.size(), "cameras"));
    const std::size_t ci = static_cast<std::size_t>(node.camera);
    const tinygltf::Camera& c = cameras[ci];
    const std::string el = at("cameras", ci);
    GltfCamera cam;
    cam.name = !c.name.empty() ? c.name : !node.name.empty() ? node.name : el;
    cam.node_name = node.name;
    cam.node = n;
    cam.camera = ci;
    cam.world = world;
    if (c.type == "perspective") {
        PTVK_CHECK_OK(read_perspective(src, c.perspective, el, cam));
    } else if (c.type == "orthographic") {
        PTVK_CHECK_OK(read_orthographic(src, c.orthographic, el, cam));
    } else {
        return src.fail(el + ".type", "'" + c.type + "' is not perspective or orthographic");
    }
    return cam;
}

}  // namespace gltf

CameraDesc camera_desc_from_gltf(const GltfCamera& camera, const glm::dmat4& world, double focus_distance) {
    CameraDesc d;
    d.projection = camera.ortho ? Projection::Orthographic : Projection::Perspective;
    // §3.10.1: the camera looks down its local -Z, +Y up, +X right. The
    // node's scale is not part of the view: only directions are taken.
    const glm::dvec3 eye(world * glm::dvec4(0.0, 0.0, 0.0, 1.0));
    glm::dvec3 forward(world * glm::dvec4(0.0, 0.0, -1.0, 0.0));
    glm::dvec3 up(world * glm::dvec4(0.0, 1.0, 0.0, 0.0));
    const double fl = glm::length(forward);
    const double ul = glm::length(up);
    forward = fl > 0.0 && std::isfinite(fl) ? forward / fl : glm::dvec3(0.0, 0.0, -1.0);
    up = ul > 0.0 && std::isfinite(ul) ? up / ul : glm::dvec3(0.0, 1.0, 0.0);
    const double dist = focus_distance > 0.0 && std::isfinite(focus_distance) ? focus_distance : 1.0;
    d.eye = eye;
    d.target = eye + forward * dist;
    d.up = up;
    if (camera.ortho) {
        d.ortho_height = 2.0 * camera.ymag;  // ymag is the half-height
    } else {
        d.fov_y_deg = glm::degrees(camera.yfov_rad);
    }
    d.near_plane = camera.znear;
    d.far_plane = camera.zfar;
    d.orbit = OrbitPath{};  // the glTF animation, not an orbit, moves this camera
    return d;
}

}  // namespace ptvk
