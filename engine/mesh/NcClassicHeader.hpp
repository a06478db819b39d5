// A bounds walk over the header of a classic netCDF file (CDF-1, CDF-2,
// CDF-5), done before netCDF opens it. netCDF 4.9.0's header reader
// allocates every name and attribute at the length the header states
// before checking it against the file (fuzz_exodus turned a 2 KB file into
// a multi-gigabyte calloc inside nc_open_mem) and divides by a zero
// dimension length that a later dimension of a variable may have (SIGFPE),
// so this walk checks each count and length against the bytes that remain,
// and each variable's dimension ids, and refuses such a header. It reads nothing else: netCDF still
// parses the file. Private to engine/mesh.
#pragma once

#include "core/Result.hpp"

#include <string>
#include <string_view>

namespace ptvk {

// `data` starts with "CDF" and the version byte 1, 2 or 5.
Result<void> check_classic_header(const std::string& name, std::string_view data);

}  // namespace ptvk
