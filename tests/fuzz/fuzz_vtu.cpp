// libFuzzer target for the VTK XML loader (parse_vtu): XML tokenizer,
// base64, appended data, zlib blocks and the cell conversion.
#include "mesh/MeshLoader.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    ptvk::MeshLoadOptions opts;
    opts.higher_order = size % 2 == 1 ? ptvk::HigherOrder::Subdivide : ptvk::HigherOrder::Corners;
    auto r = ptvk::parse_vtu("fuzz.vtu", std::string_view(reinterpret_cast<const char*>(data), size), opts);
    if (r.ok() && r->tets.empty()) __builtin_trap();  // a loaded mesh always passed validate()
    return 0;
}
