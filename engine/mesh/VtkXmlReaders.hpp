// The VTK XML dataset readers, as the parallel (.pvtu .pvts .pvtr .pvti),
// multiblock (.vtm) and time-series (.pvd) readers use them: each returns
// its dataset before a scalar is selected and the mesh validated, so that
// pieces and blocks can be checked and merged first. Private to engine/mesh.
#pragma once

#include "core/Result.hpp"
#include "mesh/MeshLoader.hpp"
#include "mesh/VtkXmlFields.hpp"

#include <string>
#include <string_view>

namespace ptvk {

Result<VtkXmlDataset> read_vtu_dataset(const std::string& name, std::string_view data, const MeshLoadOptions& opts);
Result<VtkXmlDataset> read_vts_dataset(const std::string& name, std::string_view data, const MeshLoadOptions& opts);
Result<VtkXmlDataset> read_vtr_dataset(const std::string& name, std::string_view data, const MeshLoadOptions& opts);
Result<VtkXmlDataset> read_vti_dataset(const std::string& name, std::string_view data, const MeshLoadOptions& opts);

// The last step of the serial readers: zero tets is an error that says
// what the file holds; then the scalar the options name is selected and
// the mesh validated.
Result<TetMesh> finish_dataset(const std::string& name, VtkXmlDataset ds, const MeshLoadOptions& opts);

}  // namespace ptvk
