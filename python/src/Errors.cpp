#include "Errors.hpp"

#include <nanobind/nanobind.h>

#include <stdexcept>

namespace ptvk::py {

bool is_file_error(const std::string& m) {
    for (const char* s : {": cannot open", "is a directory, not a file", ": read failed", "cannot write",
                          "cannot create the output folder"})
        if (m.find(s) != std::string::npos) return true;
    return false;
}

void raise(const Error& e, Failure kind) {
    if (kind == Failure::Device && !is_file_error(e.message)) throw std::runtime_error(e.message);
    PyErr_SetString(is_file_error(e.message) ? PyExc_OSError : PyExc_ValueError, e.message.c_str());
    throw nanobind::python_error();
}

}  // namespace ptvk::py
