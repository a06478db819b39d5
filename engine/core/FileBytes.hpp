// Whole-file reads. Mesh files are read into memory once; every count that
// a header declares is then checked against the bytes actually present
// before anything is allocated, so a lying header cannot cause an
// unbounded allocation.
#pragma once

#include "core/Result.hpp"

#include <filesystem>
#include <string>

namespace ptvk {

// Reads the file as bytes. Fails with a clear error if it cannot be opened.
Result<std::string> read_file_bytes(const std::filesystem::path& path);

// The extension with its dot, lower-cased (".VTU" -> ".vtu"): how the
// loaders and the scene reader pick a format.
std::string lower_extension(const std::filesystem::path& path);

// The value of a hexadecimal digit, or -1 (percent escapes: VTK legacy array
// names, glTF URIs).
int hex_digit_value(char c);

}  // namespace ptvk
