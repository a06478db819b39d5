// Exodus II (.exo, .e, .ex2) read through netCDF, with what the reader
// found beside the mesh: the blocks it skipped and the time step it took.
#pragma once

#include "core/Result.hpp"
#include "mesh/MeshLoader.hpp"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace ptvk {

struct ExodusSummary {
    std::size_t volume_blocks = 0;   // element blocks of tets, hexes, wedges, pyramids
    std::size_t skipped_blocks = 0;  // blocks with no volume (shells, quads, triangles, bars, beams, ...)
    std::size_t empty_blocks = 0;    // blocks with no elements (no num_el_in_blkN)
    std::size_t time_steps = 0;
    // The step whose variables were read (0-based), and its time_whole value;
    // meaningful only when time_steps > 0.
    std::size_t time_step = 0;
    double time = 0.0;
    // Element variables left out because some volume block does not define
    // them (the truth table elem_var_tab says so, or the array is absent).
    std::vector<std::string> skipped_element_variables;
};

Result<TetMesh> read_exodus(const std::string& name, std::string_view data, const MeshLoadOptions& opts,
                            ExodusSummary& summary);

}  // namespace ptvk
