// MeshLoader: every file format the engine reads, behind one entry point.
// Each format also has an in-memory parse_* function (used by the file
// loader and by the fuzz targets). All of them return a validated TetMesh
// or an Error that names the file and the line or byte offset.
#pragma once

#include "core/Result.hpp"
#include "mesh/CellSplit.hpp"
#include "mesh/TetMesh.hpp"

#include <array>
#include <filesystem>
#include <string>
#include <string_view>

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
    // Quadratic tets: false keeps the corners, true subdivides into 8.
    bool subdivide_quadratic = false;
    // Exodus II: the 0-based time step whose variables become scalars;
    // -1 takes the last one.
    std::int64_t time_step = -1;
};

// Picks the format from the extension (.off .inp .vtk .vtu .msh .xyz/.bin
// with a q file, .raw, .fld, .exo/.e/.ex2) and loads it.
Result<TetMesh> load_mesh_file(const std::filesystem::path& path, const MeshLoadOptions& opts = {});

// In-memory parsers. `name` is what error messages print.
Result<TetMesh> parse_off(const std::string& name, std::string_view data, const MeshLoadOptions& opts = {});
Result<TetMesh> parse_ucd(const std::string& name, std::string_view data, const MeshLoadOptions& opts = {});
Result<TetMesh> parse_vtk_legacy(const std::string& name, std::string_view data, const MeshLoadOptions& opts = {});
Result<TetMesh> parse_vtu(const std::string& name, std::string_view data, const MeshLoadOptions& opts = {});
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
