// MeshLoader: every file format the engine reads, behind one entry point.
// Each format also has an in-memory parse_* function (used by the file
// loader and by the fuzz targets). All of them return a validated TetMesh
// or an Error that names the file and the line or byte offset.
#pragma once

#include "core/Result.hpp"
#include "mesh/CellSplit.hpp"
#include "mesh/HigherOrder.hpp"
#include "mesh/TetMesh.hpp"

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ptvk {

struct MeshLoadOptions {
    // Point scalar to select ("" = the first one in the file).
    std::string scalar;
    // Structured data (PLOT3D, volumes): hexahedron split pattern.
    HexSplit split = HexSplit::Five;
    // PLOT3D: solution file (may be empty) and the variable or derived
    // quantity to use: density, momentum_x|y|z, energy, velocity_magnitude,
    // pressure, ...
    std::filesystem::path q_file;
    std::string q_variable = "density";
    // PLOT3D: "auto" detects; "little" or "big" forces.
    std::string endian = "auto";
    // Raw volumes: dimensions, voxel type (uint8, int8, uint16, int16,
    // uint32, int32, float32, float64), spacing and header bytes to skip.
    std::array<std::uint32_t, 3> raw_dims{0, 0, 0};
    std::string raw_type = "uint8";
    std::array<double, 3> spacing{1.0, 1.0, 1.0};
    std::uint64_t raw_header_bytes = 0;
    // Quadratic and Lagrange cells: keep the linear corner cell, or
    // subdivide at the mid-edge/face/body nodes (HigherOrder.hpp).
    HigherOrder higher_order = HigherOrder::Corners;
    // A NaN or Inf in the selected point scalar: an error naming the array
    // and the first vertex, or drop every tet touching such a vertex
    // (counted in TetMesh::dropped_non_finite_tets). Other arrays may hold
    // non-finite values either way.
    enum class NonFinite { Error, Drop } non_finite = NonFinite::Error;
    // .vtm: the blocks to read (empty = every block). A name selects every
    // dataset with that name or inside a block of that name; an index the
    // dataset's position among all datasets of the file, in document
    // order, from 0.
    struct BlockSelector {
        std::string name;
        std::int64_t index = -1;  // used when name is empty
    };
    std::vector<BlockSelector> blocks;
    // Time series (.pvd, Exodus II): the 0-based time step, in increasing
    // time; -1 takes the format's default (.pvd the first, Exodus the last).
    std::int64_t time_step = -1;
    // .pvd: the time step by its time value instead (not with time_step).
    std::optional<double> time;
};

// What a loaded file was made of, beyond the mesh (for `ptvk info` and the
// time-series render): zeros for the single-file formats.
struct MeshSourceInfo {
    std::size_t pieces = 0;          // .pvtu .pvts .pvtr .pvti: piece files read
    std::size_t blocks_read = 0;     // .vtm (and .pvd parts): volume datasets merged
    std::size_t blocks_skipped = 0;  // datasets that hold no volume (polydata, 2D), not fatal
    std::vector<std::string> skipped;  // "file: why" for each skipped dataset
    std::vector<double> times;         // .pvd: every time step, increasing
    std::size_t time_index = 0;        // .pvd: the step loaded
};

// Picks the format from the extension (.off .inp .vtk .vtu .vts .vtr .vti
// .pvtu .pvts .pvtr .pvti .vtm .pvd .msh .xyz/.bin with a q file, .raw,
// .fld, .exo/.e/.ex2) and loads it. `info`, if given, receives what the file was made of.
Result<TetMesh> load_mesh_file(const std::filesystem::path& path, const MeshLoadOptions& opts = {},
                               MeshSourceInfo* info = nullptr);

// In-memory parsers. `name` is what error messages print.
Result<TetMesh> parse_off(const std::string& name, std::string_view data, const MeshLoadOptions& opts = {});
Result<TetMesh> parse_ucd(const std::string& name, std::string_view data, const MeshLoadOptions& opts = {});
Result<TetMesh> parse_vtk_legacy(const std::string& name, std::string_view data, const MeshLoadOptions& opts = {});
Result<TetMesh> parse_vtu(const std::string& name, std::string_view data, const MeshLoadOptions& opts = {});
// VTK XML structured datasets: curvilinear, rectilinear and image grids.
Result<TetMesh> parse_vts(const std::string& name, std::string_view data, const MeshLoadOptions& opts = {});
Result<TetMesh> parse_vtr(const std::string& name, std::string_view data, const MeshLoadOptions& opts = {});
Result<TetMesh> parse_vti(const std::string& name, std::string_view data, const MeshLoadOptions& opts = {});
// The VTK XML files that name other files: parallel headers (.pvtu .pvts
// .pvtr .pvti: every piece), multiblock (.vtm) and time series (.pvd).
// `name` is the header's path; the files it names are read relative to it.
Result<TetMesh> parse_vtk_parallel(const std::string& name, std::string_view data, const MeshLoadOptions& opts = {},
                                   MeshSourceInfo* info = nullptr);
Result<TetMesh> parse_vtm(const std::string& name, std::string_view data, const MeshLoadOptions& opts = {},
                          MeshSourceInfo* info = nullptr);
Result<TetMesh> parse_pvd(const std::string& name, std::string_view data, const MeshLoadOptions& opts = {},
                          MeshSourceInfo* info = nullptr);
Result<TetMesh> parse_gmsh(const std::string& name, std::string_view data, const MeshLoadOptions& opts = {});
// PLOT3D: q may be empty; the coordinates "x", "y", "z" are always offered
// as point scalars, so a grid without a solution still renders.
Result<TetMesh> parse_plot3d(const std::string& xyz_name, std::string_view xyz, const std::string& q_name,
                             std::string_view q, const MeshLoadOptions& opts = {});
Result<TetMesh> parse_raw_volume(const std::string& name, std::string_view data, const MeshLoadOptions& opts);
Result<TetMesh> parse_avs_field(const std::string& name, std::string_view data, const MeshLoadOptions& opts = {});
// Exodus II (netCDF classic, 64-bit offset, CDF-5 or netCDF-4); read_exodus
// in ExodusLoader.hpp also reports the skipped blocks and the time step.
Result<TetMesh> parse_exodus(const std::string& name, std::string_view data, const MeshLoadOptions& opts = {});

// A structured volume of scalars (x fastest) with spacing, as tets.
TetMesh volume_to_tets(std::array<std::uint32_t, 3> dims, std::array<double, 3> spacing,
                       std::vector<double> values, HexSplit split, std::string scalar_name);

}  // namespace ptvk
