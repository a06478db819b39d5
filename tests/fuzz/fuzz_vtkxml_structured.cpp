// libFuzzer target for the structured VTK XML readers (parse_vts,
// parse_vtr, parse_vti), dispatched on the <VTKFile type=...> the input
// names: extents, coordinates, image geometry and the shared DataArray
// decoding (XmlTokenizer, VtkXmlPayload, VtkXmlFile).
#include "mesh/MeshLoader.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    ptvk::MeshLoadOptions opts;
    opts.split = size % 2 == 1 ? ptvk::HexSplit::Six : ptvk::HexSplit::Five;
    const std::size_t type = text.find("type=\"");
    const std::string_view kind = type == std::string_view::npos ? std::string_view{} : text.substr(type + 6, 5);
    ptvk::Result<ptvk::TetMesh> r = kind == "Image" ? ptvk::parse_vti("fuzz.vti", text, opts)
                                    : kind == "Recti" ? ptvk::parse_vtr("fuzz.vtr", text, opts)
                                                      : ptvk::parse_vts("fuzz.vts", text, opts);
    if (r.ok() && r->tets.empty()) __builtin_trap();  // a loaded mesh always passed validate()
    return 0;
}
