// The glTF reader's entry points: the checks before TinyGLTF
// (GltfGlb, GltfPrecheck, GltfBuffers), TinyGLTF itself (GltfTinyGltf),
// then the model read into a GltfScene: the node hierarchy (GltfNodes),
// meshes (GltfMeshes), cameras (GltfCameras) and camera animations
// (GltfAnimation), each part checked as it is read.
#include "scene/GltfScene.hpp"

#include "core/FileBytes.hpp"
#include "scene/GltfAnimation.hpp"
#include "scene/GltfBuffers.hpp"
#include "scene/GltfCameras.hpp"
#include "scene/GltfElement.hpp"
#include "scene/GltfGlb.hpp"
#include "scene/GltfMeshes.hpp"
#include "scene/GltfNodes.hpp"
#include "scene/GltfPrecheck.hpp"
#include "scene/GltfTinyGltf.hpp"

#include <nlohmann/json.hpp>

#include <glm/common.hpp>

#include <exception>
#include <limits>
#include <set>
#include <utility>

namespace ptvk {

namespace {

using json = nlohmann::json;
using gltf::GltfSource;

Bounds mesh_bounds(const std::vector<GltfMesh>& meshes) {
    Bounds b;
    bool first = true;
    for (const GltfMesh& mesh : meshes)
        for (const glm::dvec3& p : mesh.positions) {
            if (first) {
                b.min = b.max = p;
                first = false;
            } else {
                b.min = glm::min(b.min, p);
                b.max = glm::max(b.max, p);
            }
        }
    return b;
}

// The scene a checked TinyGLTF model describes: its default scene's meshes
// and cameras in node order, then the animations that move those cameras.
Result<GltfScene> read_model(const GltfSource& src) {
    GltfScene out;
    out.source = src.file;
    // §3.12: an asset whose required extension is not supported MUST NOT be loaded.
    if (!src.model.extensionsRequired.empty())
        return src.fail("extensionsRequired[0]",
                        "extension '" + src.model.extensionsRequired[0] + "' is not supported");
    PTVK_TRY(const gltf::GltfHierarchy h, gltf::read_hierarchy(src));
    gltf::GltfMeshReader meshes(src, h, out);
    for (const std::size_t n : h.order) {
        const tinygltf::Node& node = src.model.nodes[n];
        if (node.mesh >= 0) PTVK_CHECK_OK(meshes.read_node_mesh(n));
        if (node.camera >= 0) {
            PTVK_TRY(GltfCamera cam, gltf::read_node_camera(src, n, h.world[n]));
            out.cameras.push_back(std::move(cam));
        }
    }
    PTVK_CHECK_OK(gltf::check_animations(src));
    PTVK_TRY(out.camera_tracks, gltf::read_camera_tracks(src, h, out.cameras));
    out.bounds = mesh_bounds(out.meshes);
    return out;
}

// The JSON text as nlohmann parses it, its top level an object.
// `where` prefixes the messages of a .glb ("the JSON chunk: ").
Result<json> parse_json(std::string_view json_text, const std::string& name, const std::string& where) {
    PTVK_CHECK_OK(gltf::check_json_depth(json_text, name, 1));
    json root;
    try {
        root = json::parse(json_text.begin(), json_text.end());
    } catch (const json::exception& e) {
        // e.what() is "[json.exception.parse_error.101] parse error at line L, column C: ..."
        std::string msg = e.what();
        if (const std::size_t close = msg.find("] "); msg.rfind("[json.exception", 0) == 0 && close != std::string::npos)
            msg = msg.substr(close + 2);
        return Error::in_file(name, where + "malformed JSON: " + msg);
    }
    if (!root.is_object()) return Error::in_file(name, where + "the top level is not a JSON object");
    return root;
}

}  // namespace

Result<GltfScene> parse_gltf(std::string_view bytes, const std::string& name, const std::filesystem::path& base_dir,
                             bool binary) {
    // TinyGLTF takes lengths as unsigned int.
    if (bytes.size() > std::numeric_limits<unsigned int>::max())
        return Error::in_file(name, "larger than 4 GiB, which TinyGLTF cannot read");
    gltf::GlbParts glb;
    std::string_view json_text = bytes;
    if (binary) {
        PTVK_TRY(glb, gltf::parse_glb(bytes, name));
        json_text = glb.json;
    }
    PTVK_TRY(const json root, parse_json(json_text, name, binary ? "the JSON chunk: " : ""));
    std::error_code ec;
    const std::filesystem::path base = base_dir.empty() ? base_dir : std::filesystem::absolute(base_dir, ec);
    if (ec) return Error::in_file(name, "cannot resolve the folder " + base_dir.string() + ": " + ec.message());
    PTVK_TRY(std::set<std::string> files, gltf::check_buffers(root, name, base, binary ? &glb : nullptr));
    PTVK_CHECK_OK(gltf::check_json_elements(root, name));
    PTVK_TRY(const gltf::TinyGltfModel tiny, gltf::read_tinygltf(bytes, name, base, binary, std::move(files)));
    try {
        PTVK_TRY(GltfScene scene, read_model(GltfSource{tiny.model, name}));
        for (std::string& w : tiny.warnings(name)) scene.warnings.push_back(std::move(w));
        return scene;
    } catch (const std::exception& e) {  // allocation failure on a huge but valid file
        return Error::in_file(name, std::string("while reading the model: ") + e.what());
    }
}

Result<GltfScene> load_gltf(const std::string& path) {
    const std::string ext = lower_extension(path);
    if (ext != ".gltf" && ext != ".glb") return Error::in_file(path, "expected a .gltf or .glb file");
    PTVK_TRY(const std::string bytes, read_file_bytes(path));
    std::error_code ec;
    const std::filesystem::path abs = std::filesystem::absolute(path, ec);
    if (ec) return Error::in_file(path, "cannot resolve the path: " + ec.message());
    return parse_gltf(bytes, path, abs.parent_path(), ext == ".glb");
}

std::size_t GltfScene::triangle_count() const {
    std::size_t n = 0;
    for (const GltfMesh& m : meshes) n += m.triangle_count();
    return n;
}

std::optional<std::size_t> GltfScene::find_camera(std::string_view name) const {
    for (std::size_t i = 0; i < cameras.size(); ++i)
        if (cameras[i].name == name) return i;
    for (std::size_t i = 0; i < cameras.size(); ++i)
        if (!cameras[i].node_name.empty() && cameras[i].node_name == name) return i;
    return std::nullopt;
}

const CameraTrack* GltfScene::track_for(std::size_t camera, std::string_view animation_name) const {
    for (const CameraTrack& t : camera_tracks)
        if (t.camera == camera && (animation_name.empty() || t.animation_name == animation_name)) return &t;
    return nullptr;
}

}  // namespace ptvk
