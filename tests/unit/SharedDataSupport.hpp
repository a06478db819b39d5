// The real data sets outside the repository (../shared/data on the
// project's machines; absent on a plain clone). Tests that need one start
// with PTVK_NEED_SHARED_DATA("spx/spx.inp"): without the file they skip,
// naming the path they looked for and how to point PTVK_DATA at a copy.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace ptvk::test {

// $PTVK_DATA when set (the same variable `ptvk` reads as a data root), else
// the build's default, PTVK_SHARED_DATA (CMake cache PTVK_SHARED_DATA_DIR).
inline std::string shared_data_root() {
    if (const char* env = std::getenv("PTVK_DATA"); env && *env) return env;
    return PTVK_SHARED_DATA;
}

inline std::string shared_data_path(const std::string& rel) { return shared_data_root() + "/" + rel; }

// Why a test that needs `rel` under the data root cannot run; "" if it can.
inline std::string missing_shared_data(const std::string& rel) {
    const std::string path = shared_data_path(rel);
    if (std::filesystem::exists(path)) return {};
    return "needs the outside data set " + path +
           ", which is missing: set PTVK_DATA to the folder that holds it (the project's shared/data), "
           "or configure with -DPTVK_SHARED_DATA_DIR=...";
}

}  // namespace ptvk::test

// The one skip of every test that needs outside data (a statement; use it
// at the top of the test body).
#define PTVK_NEED_SHARED_DATA(rel)                                                                           \
    if (const std::string ptvk_missing_data_ = ::ptvk::test::missing_shared_data(rel); !ptvk_missing_data_.empty()) \
    GTEST_SKIP() << ptvk_missing_data_
