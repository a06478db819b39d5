#include "core/FileBytes.hpp"

#include <cctype>

#include <cerrno>
#include <cstring>
#include <fstream>

namespace ptvk {

Result<std::string> read_file_bytes(const std::filesystem::path& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        return Error::in_file(path.string(), "is a directory, not a file");
    std::ifstream in(path, std::ios::binary);
    if (!in) return Error::in_file(path.string(), std::string("cannot open: ") + std::strerror(errno));
    std::string data;
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    if (size < 0) return Error::in_file(path.string(), "cannot determine file size");
    in.seekg(0, std::ios::beg);
    data.resize(static_cast<std::size_t>(size));
    if (size > 0 && !in.read(data.data(), size)) return Error::in_file(path.string(), "read failed");
    return data;
}

std::string lower_extension(const std::filesystem::path& path) {
    std::string e = path.extension().string();
    for (auto& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

int hex_digit_value(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

}  // namespace ptvk
