#include "scene/GltfAnimation.hpp"

#include "scene/GltfAccessors.hpp"

#include <tiny_gltf.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <utility>

namespace ptvk::gltf {

namespace {

// The stored paths are capped because a deep chain of camera nodes would
// otherwise cost nodes^2.
constexpr std::uint64_t k_max_track_poses = std::uint64_t(1) << 18;
constexpr std::size_t k_no_camera = std::numeric_limits<std::size_t>::max();

// One animation's samplers, decoded once each: a sampler may move many
// cameras (through a common ancestor).
using SamplerCache = std::map<int, std::shared_ptr<const GltfSampler>>;

Result<GltfInterpolation> read_interpolation(const GltfSource& src, const std::string& name, const std::string& el) {
    if (name == "LINEAR") return GltfInterpolation::Linear;
    if (name == "STEP") return GltfInterpolation::Step;
    if (name == "CUBICSPLINE") return GltfInterpolation::CubicSpline;
    return src.fail(el + ".interpolation", "'" + name + "' is not LINEAR, STEP or CUBICSPLINE");
}

// The input: FLOAT scalars, finite and (§3.11) strictly increasing.
Result<std::vector<double>> read_times(const GltfSource& src, int input, const std::string& el) {
    const std::string iel = el + ".input";
    const AccessorRule time_rule{TINYGLTF_TYPE_SCALAR, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false};
    PTVK_TRY(const AccessorView in, accessor_view(src, input, iel, time_rule));
    std::vector<double> times(in.count);
    for (std::size_t i = 0; i < in.count; ++i) {
        times[i] = in.component(i, 0);
        if (!std::isfinite(times[i]))
            return src.fail(accessor_element(iel, input), "time " + std::to_string(i) + " is not finite");
        if (i > 0 && !(times[i] > times[i - 1]))
            return src.fail(accessor_element(iel, input), "time " + std::to_string(i) + " (" +
                                                               std::to_string(times[i]) +
                                                               ") is not greater than the one before");
    }
    return times;
}

// The output: FLOAT VEC3 for translation and scale; VEC4 rotations may
// also be normalised integers (§3.11). One element per time, three for
// CUBICSPLINE; rotation keys are renormalised.
Result<std::vector<glm::dvec4>> read_values(const GltfSource& src, int output, const std::string& el,
                                            std::size_t time_count, bool rotation, bool cubic) {
    const std::string oel = el + ".output";
    AccessorRule rule{TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false};
    if (rotation)
        rule = {TINYGLTF_TYPE_VEC4,
                {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                 TINYGLTF_COMPONENT_TYPE_SHORT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                true};
    PTVK_TRY(const AccessorView ov, accessor_view(src, output, oel, rule));
    const std::size_t want = time_count * (cubic ? 3 : 1);
    const std::string oacc = accessor_element(oel, output);
    if (ov.count != want)
        return src.fail(oacc, "has " + std::to_string(ov.count) + " elements; expected " + std::to_string(want) +
                                  (cubic ? " (in-tangent, value, out-tangent per input time)" : " (one per input time)"));
    const std::size_t comps = rotation ? 4 : 3;
    std::vector<glm::dvec4> values(ov.count, glm::dvec4(0.0));
    for (std::size_t i = 0; i < ov.count; ++i) {
        glm::dvec4& v = values[i];
        for (std::size_t c = 0; c < comps; ++c) v[static_cast<glm::length_t>(c)] = ov.component(i, c);
        if (!all_finite(v)) return src.fail(oacc, "element " + std::to_string(i) + " is not finite");
        // Rotation keys are unit quaternions; tangents (cubic elements
        // 0 and 2 of each key) are not.
        if (rotation && (!cubic || i % 3 == 1)) {
            const double len = glm::length(v);
            if (!(len > 1e-12)) return src.fail(oacc, "element " + std::to_string(i) + " is a zero quaternion");
            v /= len;
        }
    }
    return values;
}

Result<GltfSampler> read_sampler(const GltfSource& src, std::size_t a, int si, const std::string& path) {
    const tinygltf::AnimationSampler& s = src.model.animations[a].samplers[static_cast<std::size_t>(si)];
    const std::string el = at("animations", a) + "." + at("samplers", static_cast<std::size_t>(si));
    GltfSampler out;
    out.rotation = path == "rotation";
    PTVK_TRY(out.interpolation, read_interpolation(src, s.interpolation, el));
    PTVK_TRY(out.times, read_times(src, s.input, el));
    const bool cubic = out.interpolation == GltfInterpolation::CubicSpline;
    PTVK_TRY(out.values, read_values(src, s.output, el, out.times.size(), out.rotation, cubic));
    return out;
}

// channels_of[n]: animation a's TRS channels on node n of the scene (all
// empty when it moves none).
std::vector<std::vector<std::size_t>> scene_channels(const GltfSource& src, const GltfHierarchy& h, std::size_t a) {
    const tinygltf::Animation& anim = src.model.animations[a];
    std::vector<std::vector<std::size_t>> channels_of(src.model.nodes.size());
    for (std::size_t c = 0; c < anim.channels.size(); ++c) {
        const tinygltf::AnimationChannel& ch = anim.channels[c];
        if (ch.target_node < 0 || ch.target_path == "weights") continue;
        const std::size_t n = static_cast<std::size_t>(ch.target_node);
        if (!h.in_scene[n]) continue;
        channels_of[n].push_back(c);
    }
    return channels_of;
}

// Node pn at rest, with the tracks of animation a's channels on it.
Result<GltfNodePose> animated_pose(const GltfSource& src, const GltfHierarchy& h, std::size_t a, std::size_t pn,
                                   const std::vector<std::size_t>& channels, SamplerCache& samplers) {
    const tinygltf::Animation& anim = src.model.animations[a];
    const NodeTrs& rest = h.trs[pn];
    GltfNodePose pose;
    pose.node = pn;
    pose.has_matrix = rest.has_matrix;
    pose.matrix = rest.matrix;
    pose.translation = rest.translation;
    pose.rotation = rest.rotation;
    pose.scale = rest.scale;
    for (const std::size_t c : channels) {
        const tinygltf::AnimationChannel& ch = anim.channels[c];
        const std::string cel = at("animations", a) + "." + at("channels", c);
        // §3.11: an animated node has TRS properties only.
        if (pose.has_matrix)
            return src.fail(at("nodes", pn), "has a matrix but " + cel + " animates its " + ch.target_path +
                                                 " (only TRS nodes may be animated, §3.11)");
        std::shared_ptr<const GltfSampler>& s = samplers[ch.sampler];
        if (!s) {
            PTVK_TRY(GltfSampler decoded, read_sampler(src, a, ch.sampler, ch.target_path));
            s = std::make_shared<const GltfSampler>(std::move(decoded));
        } else if (s->rotation != (ch.target_path == "rotation")) {
            return src.fail(cel, "shares its sampler between a rotation and a translation or scale");
        }
        if (ch.target_path == "translation") pose.translation_track = s;
        else if (ch.target_path == "rotation") pose.rotation_track = s;
        else pose.scale_track = s;
    }
    return pose;
}

// Animation a's tracks, appended to `out`. Flags pushed down the hierarchy
// (parents first) find the cameras it moves in O(nodes); `poses` counts
// the stored path nodes of every animation against k_max_track_poses.
Result<void> read_animation_tracks(const GltfSource& src, const GltfHierarchy& h,
                                   const std::vector<std::size_t>& camera_of, std::size_t a, std::uint64_t& poses,
                                   std::vector<CameraTrack>& out) {
    const tinygltf::Animation& anim = src.model.animations[a];
    const std::vector<std::vector<std::size_t>> channels_of = scene_channels(src, h, a);
    if (std::all_of(channels_of.begin(), channels_of.end(), [](const auto& c) { return c.empty(); }))
        return success();
    std::vector<char> moved(src.model.nodes.size(), 0);  // n or an ancestor is animated
    SamplerCache samplers;
    for (const std::size_t n : h.order) {
        moved[n] = static_cast<char>(!channels_of[n].empty() || (h.parent[n] >= 0 && moved[h.parent[n]]));
        if (!moved[n] || camera_of[n] == k_no_camera) continue;
        std::vector<std::size_t> path;
        for (int p = static_cast<int>(n); p >= 0; p = h.parent[static_cast<std::size_t>(p)])
            path.push_back(static_cast<std::size_t>(p));
        std::reverse(path.begin(), path.end());
        poses += path.size();
        if (poses > k_max_track_poses)
            return src.fail(at("animations", a),
                            "animated camera paths exceed " + std::to_string(k_max_track_poses) + " nodes in all");
        CameraTrack track;
        track.camera = camera_of[n];
        track.animation = a;
        track.animation_name = anim.name.empty() ? at("animations", a) : anim.name;
        for (const std::size_t pn : path) {
            PTVK_TRY(GltfNodePose pose, animated_pose(src, h, a, pn, channels_of[pn], samplers));
            track.path.push_back(std::move(pose));
        }
        out.push_back(std::move(track));
    }
    return success();
}

}  // namespace

Result<void> check_animations(const GltfSource& src) {
    const tinygltf::Model& m = src.model;
    for (std::size_t a = 0; a < m.animations.size(); ++a) {
        const tinygltf::Animation& anim = m.animations[a];
        std::set<std::pair<int, std::string>> targets;
        for (std::size_t c = 0; c < anim.channels.size(); ++c) {
            const tinygltf::AnimationChannel& ch = anim.channels[c];
            const std::string el = at("animations", a) + "." + at("channels", c);
            if (ch.sampler < 0 || static_cast<std::size_t>(ch.sampler) >= anim.samplers.size())
                return src.fail(el + ".sampler", no_such("sampler", ch.sampler, anim.samplers.size(), "samplers"));
            // §3.11: a channel without a target node is to be ignored.
            if (ch.target_node < 0) continue;
            if (static_cast<std::size_t>(ch.target_node) >= m.nodes.size())
                return src.fail(el + ".target.node", no_such("node", ch.target_node, m.nodes.size(), "nodes"));
            const std::string& path = ch.target_path;
            if (path != "translation" && path != "rotation" && path != "scale" && path != "weights")
                return src.fail(el + ".target.path", "'" + path + "' is not translation, rotation, scale or weights");
            if (!targets.insert({ch.target_node, path}).second)
                return src.fail(el, "a second channel for nodes[" + std::to_string(ch.target_node) + "] " + path +
                                        " (§3.11 allows one)");
        }
    }
    return success();
}

Result<std::vector<CameraTrack>> read_camera_tracks(const GltfSource& src, const GltfHierarchy& h,
                                                    const std::vector<GltfCamera>& cameras) {
    std::vector<std::size_t> camera_of(src.model.nodes.size(), k_no_camera);
    for (std::size_t ci = 0; ci < cameras.size(); ++ci) camera_of[cameras[ci].node] = ci;
    std::vector<CameraTrack> tracks;
    std::uint64_t poses = 0;
    for (std::size_t a = 0; a < src.model.animations.size(); ++a)
        PTVK_CHECK_OK(read_animation_tracks(src, h, camera_of, a, poses, tracks));
    return tracks;
}

}  // namespace ptvk::gltf
