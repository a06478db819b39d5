// libFuzzer target for the legacy VTK loader (parse_vtk_legacy). The first
// byte picks the options, so both the quadratic subdivision and both
// structured splits are reached; the rest is the file.
#include "mesh/MeshLoader.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    ptvk::MeshLoadOptions opts;
    if (size > 0 && data[0] == 0xff) {
        opts.higher_order = ptvk::HigherOrder::Subdivide;
        opts.split = ptvk::HexSplit::Six;
        ++data;
        --size;
    }
    auto r = ptvk::parse_vtk_legacy("fuzz.vtk", std::string_view(reinterpret_cast<const char*>(data), size), opts);
    if (r.ok() && r->tets.empty()) __builtin_trap();  // a loaded mesh always passed validate()
    return 0;
}
