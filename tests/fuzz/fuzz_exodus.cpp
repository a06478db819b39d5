// libFuzzer target for parse_exodus over netCDF's in-memory open
// (nc_open_mem): any classic, 64-bit-offset or CDF-5 input must return a
// mesh or an error, never crash, hang or allocate without bound. Inputs
// with the HDF5 signature (netCDF-4) are left out: their parsing is
// libhdf5's, not ours, and HDF5's reader is not hardened against hostile
// files (its CVE list is long); fuzzing it here would test Debian's HDF5.
#include "mesh/MeshLoader.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    if (bytes.substr(0, 4) == std::string_view("\x89HDF", 4)) return 0;
    ptvk::MeshLoadOptions opts;
    auto r = ptvk::parse_exodus("fuzz.exo", bytes, opts);
    if (r.ok()) (void)r->tet_count();
    return 0;
}
