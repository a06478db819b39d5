// How engine Errors reach Python: the CLI's message, as the exception a
// Python user expects for what went wrong (ValueError for bad input,
// OSError for a file that cannot be opened or written, RuntimeError for the
// device). Only the module's bindings throw; the engine never does.
#pragma once

#include "core/Result.hpp"

#include <utility>

namespace ptvk::py {

enum class Failure {
    Input,   // bad data or scene values: ValueError (OSError when it is a file's)
    Device,  // Vulkan device, renderer, read-back: RuntimeError
};

// True for the messages of files that cannot be opened, read or written
// (core/FileBytes and the image writers), which become OSError.
bool is_file_error(const std::string& message);

[[noreturn]] void raise(const Error& e, Failure kind);

template <class T>
T unwrap(Result<T>&& r, Failure kind) {
    if (!r) raise(r.error(), kind);
    return std::move(r).value();
}

inline void unwrap(Result<void>&& r, Failure kind) {
    if (!r) raise(r.error(), kind);
}

}  // namespace ptvk::py
