// libFuzzer target for the VTK XML files that name other files: parallel
// headers (parse_vtk_parallel), multiblock (parse_vtm) and time series
// (parse_pvd), dispatched on the <VTKFile type=...> the input names. The
// header is fuzzed; the files it may name are a fixed set written once to
// a private folder (a.vtu, b.vts, c.vtp and the header's own name, so a
// header naming itself is fuzzed too). Inputs that could name a file
// outside that folder (an absolute path, "..", a character reference that
// might spell either) are skipped: the target must not read the machine.
#include "mesh/MeshLoader.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include <unistd.h>

namespace {

const char* kTet = R"(<VTKFile type="UnstructuredGrid"><UnstructuredGrid><Piece NumberOfPoints="4" NumberOfCells="1">
<PointData><DataArray type="Float32" Name="s" format="ascii">0 1 2 3</DataArray></PointData>
<Points><DataArray type="Float32" NumberOfComponents="3" format="ascii">0 0 0 1 0 0 0 1 0 0 0 1</DataArray></Points>
<Cells><DataArray type="Int32" Name="connectivity" format="ascii">0 1 2 3</DataArray>
<DataArray type="Int32" Name="offsets" format="ascii">4</DataArray>
<DataArray type="UInt8" Name="types" format="ascii">10</DataArray></Cells></Piece></UnstructuredGrid></VTKFile>)";

const char* kGrid = R"(<VTKFile type="StructuredGrid"><StructuredGrid WholeExtent="0 1 0 1 0 1"><Piece Extent="0 1 0 1 0 1">
<PointData><DataArray type="Float64" Name="s" format="ascii">0 1 2 3 4 5 6 7</DataArray></PointData>
<Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">0 0 0 1 0 0 0 1 0 1 1 0 0 0 1 1 0 1 0 1 1 1 1 1</DataArray></Points>
</Piece></StructuredGrid></VTKFile>)";

std::filesystem::path g_dir;

void write(const std::filesystem::path& p, const char* text) { std::ofstream(p, std::ios::binary) << text; }

// A quote followed by '/' (not the "/>" that ends a tag) may start an
// absolute path; "..", '\\' and character references may climb out.
bool names_outside(std::string_view t) {
    for (std::size_t i = 0; i + 1 < t.size(); ++i)
        if ((t[i] == '"' || t[i] == '\'') && t[i + 1] == '/' && (i + 2 >= t.size() || t[i + 2] != '>')) return true;
    return t.find("..") != std::string_view::npos || t.find("&#") != std::string_view::npos ||
           t.find('\\') != std::string_view::npos;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    g_dir = std::filesystem::temp_directory_path() / ("ptvk_fuzz_vtkxml_" + std::to_string(::getpid()));
    std::filesystem::create_directories(g_dir);
    write(g_dir / "a.vtu", kTet);
    write(g_dir / "b.vts", kGrid);
    write(g_dir / "c.vtp", "<VTKFile type=\"PolyData\"/>");
    std::atexit([] {
        std::error_code ec;
        std::filesystem::remove_all(g_dir, ec);
    });
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    if (names_outside(text)) return 0;
    const std::size_t type = text.find("type=\"");
    const std::string_view kind = type == std::string_view::npos ? std::string_view{} : text.substr(type + 6, 4);
    const std::string ext = kind == "Coll" ? "fuzz.pvd" : kind == "vtkM" ? "fuzz.vtm" : "fuzz.pvtu";
    // The header is also on disk under its own name, for headers naming themselves.
    const std::filesystem::path header = g_dir / ext;
    std::ofstream(header, std::ios::binary).write(text.data(), static_cast<std::streamsize>(text.size()));
    ptvk::MeshLoadOptions opts;
    if (size % 3 == 1) opts.blocks.push_back({"", static_cast<std::int64_t>(size % 5)});
    if (size % 3 == 2) opts.time_step = static_cast<std::int64_t>(size % 4);
    ptvk::MeshSourceInfo info;
    ptvk::Result<ptvk::TetMesh> r = kind == "Coll"   ? ptvk::parse_pvd(header.string(), text, opts, &info)
                                    : kind == "vtkM" ? ptvk::parse_vtm(header.string(), text, opts, &info)
                                                     : ptvk::parse_vtk_parallel(header.string(), text, opts, &info);
    if (r.ok() && r->tets.empty()) __builtin_trap();  // a loaded mesh always passed validate()
    return 0;
}
