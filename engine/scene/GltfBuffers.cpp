#include "scene/GltfBuffers.hpp"

#include "core/FileBytes.hpp"  // hex_digit_value
#include "scene/GltfElement.hpp"

#include <cctype>
#include <cstdint>

namespace ptvk::gltf {

namespace {

using json = nlohmann::json;

// The URI decoding TinyGLTF applies to buffer URIs (dlib::urldecode, which
// also maps '+' to a space), so the file checked here is the file it opens.
Result<std::string> decode_uri(const std::string& uri, const std::string& file, const std::string& element) {
    const auto hex = hex_digit_value;
    std::string out;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '+') {
            out += ' ';
        } else if (uri[i] == '%') {
            if (i + 2 >= uri.size() || hex(uri[i + 1]) < 0 || hex(uri[i + 2]) < 0)
                return element_error(file, element, "uri " + quote(uri) + " has a malformed percent escape");
            out += static_cast<char>(hex(uri[i + 1]) * 16 + hex(uri[i + 2]));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

bool is_base64_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '+' || c == '/';
}

// A buffer with no uri: only buffers[0] of a .glb, which is its BIN chunk.
Result<void> check_bin_chunk_buffer(std::size_t i, std::uint64_t byte_length, const std::string& file,
                                    const std::string& el, const GlbParts* glb) {
    if (glb == nullptr || i != 0)
        return element_error(file, el, "has no uri (only buffers[0] of a .glb may use the BIN chunk, §4.4.3.3)");
    if (!glb->has_bin) return element_error(file, el, "has no uri and the GLB has no BIN chunk");
    if (byte_length > glb->bin_size)
        return element_error(file, el, "byteLength " + std::to_string(byte_length) + " exceeds the GLB's BIN chunk (" +
                                           std::to_string(glb->bin_size) + " bytes)");
    return success();
}

// A base64 data: URI (RFC 2397) of one of the two media types glTF
// allows; the decoded length must be byteLength exactly.
Result<void> check_data_uri(const std::string& uri, std::uint64_t byte_length, const std::string& file,
                            const std::string& el) {
    static const std::string prefixes[] = {"data:application/octet-stream;base64,",
                                           "data:application/gltf-buffer;base64,"};
    std::size_t start = std::string::npos;
    for (const std::string& p : prefixes)
        if (uri.rfind(p, 0) == 0) start = p.size();
    if (start == std::string::npos)
        return element_error(file, el, "a data: URI must be base64 application/octet-stream or application/gltf-buffer");
    std::size_t chars = 0;
    std::size_t padding = 0;
    for (std::size_t k = start; k < uri.size(); ++k) {
        const char c = uri[k];
        if (c == '=' && padding < 2) {
            ++padding;
        } else if (padding == 0 && is_base64_char(c)) {
            ++chars;
        } else {
            return element_error(file, el,
                                 "the data: URI has a character that is not base64 at position " + std::to_string(k));
        }
    }
    if (chars % 4 == 1) return element_error(file, el, "the data: URI's base64 text is truncated");
    // Four characters carry three bytes; a tail of 2 or 3 carries 1 or 2.
    const std::uint64_t decoded = std::uint64_t(chars) / 4 * 3 + (chars % 4 == 0 ? 0 : chars % 4 - 1);
    if (decoded != byte_length)
        return element_error(file, el, "the data: URI decodes to " + std::to_string(decoded) +
                                           " bytes but byteLength is " + std::to_string(byte_length));
    return success();
}

// A relative file reference beside the glTF, holding byteLength bytes;
// returns its canonical path.
Result<std::string> check_buffer_file(const std::string& uri, std::uint64_t byte_length, const std::string& file,
                                      const std::filesystem::path& base_dir, const std::string& el) {
    const std::size_t colon = uri.find(':');
    if (!uri.empty() && (uri[0] == '/' || uri[0] == '\\' || (colon != std::string::npos && colon < uri.find('/'))))
        return element_error(file, el, "uri " + quote(uri) + " is not a relative file reference");
    if (uri.empty()) return element_error(file, el, "uri is empty");
    if (base_dir.empty())
        return element_error(file, el, "names the file " + quote(uri) + ", but there is no folder to look in");
    PTVK_TRY(const std::string decoded, decode_uri(uri, file, el));
    const std::filesystem::path p = base_dir / decoded;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec))
        return element_error(file, el, "file " + quote(uri) + " not found (looked for " + quote(p.string()) + ")");
    const std::uintmax_t size = std::filesystem::file_size(p, ec);
    if (ec) return element_error(file, el, "cannot read the size of " + quote(p.string()) + ": " + ec.message());
    if (size != byte_length)
        return element_error(file, el, quote(uri) + " holds " + std::to_string(size) + " bytes but byteLength is " +
                                           std::to_string(byte_length));
    const std::filesystem::path canon = std::filesystem::weakly_canonical(p, ec);
    if (ec) return element_error(file, el, "cannot resolve " + quote(p.string()) + ": " + ec.message());
    return canon.string();
}

}  // namespace

Result<std::set<std::string>> check_buffers(const json& root, const std::string& file,
                                            const std::filesystem::path& base_dir, const GlbParts* glb) {
    std::set<std::string> files;
    const auto it = root.find("buffers");
    if (it == root.end()) return files;
    if (!it->is_array()) return element_error(file, "buffers", "is not an array");
    for (std::size_t i = 0; i < it->size(); ++i) {
        const json& b = (*it)[i];
        const std::string el = at("buffers", i);
        if (!b.is_object()) return element_error(file, el, "is not a JSON object");
        const auto len_it = b.find("byteLength");
        if (len_it == b.end() || !len_it->is_number_integer() || len_it->get<std::int64_t>() < 1)
            return element_error(file, el, "byteLength is missing or not a positive integer");
        const std::uint64_t byte_length = static_cast<std::uint64_t>(len_it->get<std::int64_t>());
        const auto uri_it = b.find("uri");
        if (uri_it == b.end()) {
            PTVK_CHECK_OK(check_bin_chunk_buffer(i, byte_length, file, el, glb));
            continue;
        }
        if (!uri_it->is_string()) return element_error(file, el, "uri is not a string");
        const std::string uri = uri_it->get<std::string>();
        if (uri.rfind("data:", 0) == 0) {
            PTVK_CHECK_OK(check_data_uri(uri, byte_length, file, el));
            continue;
        }
        PTVK_TRY(std::string canon, check_buffer_file(uri, byte_length, file, base_dir, el));
        files.insert(std::move(canon));
    }
    return files;
}

}  // namespace ptvk::gltf
