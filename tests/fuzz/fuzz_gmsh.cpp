// libFuzzer target for parse_gmsh: any input must return a mesh or an error,
// never crash, hang or allocate without bound.
#include "mesh/MeshLoader.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    ptvk::MeshLoadOptions opts;
    // Odd-sized inputs also exercise the quadratic-tet subdivision.
    opts.higher_order = (size & 1) != 0 ? ptvk::HigherOrder::Subdivide : ptvk::HigherOrder::Corners;
    auto r = ptvk::parse_gmsh("fuzz.msh", std::string_view(reinterpret_cast<const char*>(data), size), opts);
    if (r.ok()) (void)r->tet_count();
    return 0;
}
