#include "scene/GltfTinyGltf.hpp"

#include "core/FileBytes.hpp"

#include <cctype>
#include <exception>

namespace ptvk::gltf {

namespace {

struct FsContext {
    std::set<std::string> allowed;  // canonical paths of the checked buffer files
};

// Only the checked buffer files may be opened: TinyGLTF would otherwise
// also search the current directory ("."), and read every image file,
// although only material factors are used.
bool fs_file_exists(const std::string& path, void* user) {
    const auto* ctx = static_cast<const FsContext*>(user);
    std::error_code ec;
    const std::filesystem::path canon = std::filesystem::weakly_canonical(path, ec);
    return !ec && ctx->allowed.count(canon.string()) > 0;
}

std::string fs_expand(const std::string& path, void*) { return path; }

bool fs_read(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    if (!fs_file_exists(path, user)) {
        if (err) *err += "not a checked buffer file: " + path + "\n";
        return false;
    }
    auto bytes = read_file_bytes(path);
    if (!bytes) {
        if (err) *err += bytes.error().message + "\n";
        return false;
    }
    out->assign(bytes->begin(), bytes->end());
    return true;
}

bool fs_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "writing is disabled\n";
    return false;
}

// Textures are not drawn (the opaque pass uses the base colour factor), so
// image bytes are never decoded: no stb_image on untrusted data.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
    return true;
}

// TinyGLTF's messages are newline-separated and may quote a whole data URI:
// one line, each part cut short.
std::string tidy(const std::string& text, bool drop_image_lines) {
    std::string out;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(start, end - start);
        start = end + 1;
        while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
        if (line.empty()) continue;
        // Images are never opened (fs_file_exists), so TinyGLTF warns about
        // each one; those warnings say nothing about what ptvk uses.
        if (drop_image_lines && (line.find("image") != std::string::npos || line.rfind("File not found", 0) == 0))
            continue;
        if (line.size() > 200) line = line.substr(0, 200) + "...";
        out += (out.empty() ? "" : "; ") + line;
    }
    return out;
}

}  // namespace

Result<TinyGltfModel> read_tinygltf(std::string_view bytes, const std::string& name, const std::filesystem::path& base,
                                    bool binary, std::set<std::string> allowed_files) {
    FsContext ctx{std::move(allowed_files)};
    tinygltf::TinyGLTF gltf;
    gltf.SetImageLoader(&skip_image, nullptr);
    gltf.SetFsCallbacks(tinygltf::FsCallbacks{&fs_file_exists, &fs_expand, &fs_read, &fs_write, &ctx});
    TinyGltfModel out;
    std::string& err = out.err;
    std::string& warn = out.warn;
    bool ok = false;
    // TinyGLTF reports through err/warn, but nlohmann and the standard
    // library underneath it may throw: nothing escapes this function.
    try {
        if (binary)
            ok = gltf.LoadBinaryFromMemory(&out.model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                           static_cast<unsigned int>(bytes.size()), base.string());
        else
            ok = gltf.LoadASCIIFromString(&out.model, &err, &warn, bytes.data(),
                                          static_cast<unsigned int>(bytes.size()), base.string());
    } catch (const std::exception& e) {
        return Error::in_file(name, std::string("TinyGLTF: ") + e.what());
    }
    if (!ok) {
        std::string msg = tidy(err, false);
        if (msg.empty()) msg = "failed without a message";
        const std::string w = tidy(warn, true);
        return Error::in_file(name, "TinyGLTF: " + msg + (w.empty() ? "" : " (warnings: " + w + ")"));
    }
    return out;
}

std::vector<std::string> TinyGltfModel::warnings(const std::string& name) const {
    std::vector<std::string> out;
    for (const std::string& text : {err, warn}) {
        const std::string w = tidy(text, true);
        if (!w.empty()) out.push_back(name + ": TinyGLTF: " + w);
    }
    return out;
}

}  // namespace ptvk::gltf
