#include "scene/GltfGlb.hpp"

#include <bit>
#include <cstring>

namespace ptvk::gltf {

// glTF binary data is little-endian (glTF 2.0 §3.6.2.2); the container's
// fields, like the accessors, are read with memcpy into native integers.
static_assert(std::endian::native == std::endian::little, "the glTF reader assumes a little-endian host");

namespace {

constexpr std::uint32_t k_magic_gltf = 0x46546C67u;  // "glTF"
constexpr std::uint32_t k_chunk_json = 0x4E4F534Au;  // "JSON"
constexpr std::uint32_t k_chunk_bin = 0x004E4942u;   // "BIN\0"

std::uint32_t read_u32le(std::string_view bytes, std::size_t offset) {
    std::uint32_t v = 0;
    std::memcpy(&v, bytes.data() + offset, 4);
    return v;
}

std::string hex32(std::uint32_t v) {
    static const char* digits = "0123456789ABCDEF";
    std::string s = "0x";
    for (int shift = 28; shift >= 0; shift -= 4) s += digits[(v >> shift) & 0xFu];
    return s;
}

// The 12-byte header (§4.4.2): magic, version, length.
Result<void> check_header(std::string_view bytes, const std::string& name) {
    const std::uint64_t size = bytes.size();
    if (size < 12)
        return Error::at_byte(name, 0, "too short for a GLB header (12 bytes); the file has " + std::to_string(size));
    if (read_u32le(bytes, 0) != k_magic_gltf)
        return Error::at_byte(name, 0, "not a GLB file: the magic is not 'glTF'");
    const std::uint32_t version = read_u32le(bytes, 4);
    if (version != 2) return Error::at_byte(name, 4, "GLB version " + std::to_string(version) + "; only 2 is supported");
    const std::uint32_t length = read_u32le(bytes, 8);
    if (length != size)
        return Error::at_byte(name, 8, "the header says " + std::to_string(length) + " bytes but the file holds " +
                                           std::to_string(size) + " (glTF 2.0 §4.4.2)");
    return success();
}

// The first chunk (§4.4.3.1), which must be JSON; returns its bytes.
Result<std::string_view> json_chunk(std::string_view bytes, const std::string& name) {
    const std::uint64_t size = bytes.size();
    if (size < 20) return Error::at_byte(name, 12, "no JSON chunk after the header");
    const std::uint32_t json_length = read_u32le(bytes, 12);
    const std::uint32_t json_type = read_u32le(bytes, 16);
    if (json_type != k_chunk_json)
        return Error::at_byte(name, 16, "the first chunk has type " + hex32(json_type) + ", not JSON (0x4E4F534A)");
    if (json_length == 0) return Error::at_byte(name, 12, "the JSON chunk is empty");
    if (json_length > size - 20)
        return Error::at_byte(name, 12, "the JSON chunk's " + std::to_string(json_length) +
                                            " bytes run past the end of the file (" + std::to_string(size - 20) +
                                            " left)");
    if (json_length % 4 != 0)
        return Error::at_byte(name, 12, "the JSON chunk length " + std::to_string(json_length) +
                                            " is not a multiple of 4 (chunks are 4-byte aligned, §4.4.3.1)");
    return bytes.substr(20, json_length);
}

// The optional second chunk at byte `off`, which must be BIN; returns its length.
Result<std::uint64_t> bin_chunk(std::string_view bytes, const std::string& name, std::uint64_t off) {
    const std::uint64_t size = bytes.size();
    if (size - off < 8) return Error::at_byte(name, off, "a truncated chunk header after the JSON chunk");
    const std::uint32_t bin_length = read_u32le(bytes, static_cast<std::size_t>(off));
    const std::uint32_t bin_type = read_u32le(bytes, static_cast<std::size_t>(off + 4));
    // §4.4.3.1 says unknown chunks are to be ignored, but TinyGLTF rejects
    // any second chunk that is not BIN, so say so precisely.
    if (bin_type != k_chunk_bin)
        return Error::at_byte(name, off + 4,
                              "the second chunk has type " + hex32(bin_type) + "; only BIN (0x004E4942) is supported");
    if (bin_length == 0) return Error::at_byte(name, off, "the BIN chunk is empty");
    if (bin_length > size - off - 8)
        return Error::at_byte(name, off, "the BIN chunk's " + std::to_string(bin_length) +
                                             " bytes run past the end of the file (" +
                                             std::to_string(size - off - 8) + " left)");
    if (bin_length % 4 != 0)
        return Error::at_byte(name, off, "the BIN chunk length " + std::to_string(bin_length) +
                                             " is not a multiple of 4 (§4.4.3.1)");
    return std::uint64_t(bin_length);
}

}  // namespace

// The GLB container (glTF 2.0 §4.4): a 12-byte header (magic, version,
// length), then chunks of (length, type, data), the first JSON, an optional
// second BIN.
Result<GlbParts> parse_glb(std::string_view bytes, const std::string& name) {
    PTVK_CHECK_OK(check_header(bytes, name));
    GlbParts parts;
    PTVK_TRY(parts.json, json_chunk(bytes, name));
    const std::uint64_t off = 20 + std::uint64_t(parts.json.size());
    if (off == bytes.size()) return parts;
    PTVK_TRY(parts.bin_size, bin_chunk(bytes, name, off));
    parts.has_bin = true;
    return parts;
}

}  // namespace ptvk::gltf
