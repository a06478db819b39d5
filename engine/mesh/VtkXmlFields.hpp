// VtkXmlFields: the <PointData> and <CellData> arrays of a VTK XML dataset,
// gathered over the <Piece>s of one file and turned into the engine's point
// scalars (a vector array becomes its magnitude, "NAME_magnitude"; cell
// data moves to the points through the tets, CellSplit's cell_to_point),
// and VtkXmlDataset, what every dataset reader returns before the scalar
// is selected and the mesh validated. Private to engine/mesh.
#pragma once

#include "core/Result.hpp"
#include "mesh/TetMesh.hpp"
#include "mesh/VtkXmlFile.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

namespace ptvk {

// One array as the file declares it (for the consistency checks of the
// parallel formats).
struct VtkXmlArrayDecl {
    std::string name;  // as written ("" if unnamed)
    bool per_cell = false;
    std::uint64_t ncomp = 1;
};

struct VtkXmlDataset {
    TetMesh mesh;  // scalars attached, none selected, not validated
    std::vector<VtkXmlArrayDecl> arrays;
    std::size_t skipped_cells = 0;  // cells of dimension < 3
    std::string no_volume;          // when there are zero tets: why, for the message
};

class VtkXmlFieldSet {
public:
    // Reads the numeric DataArrays of one <PointData> / <CellData> section
    // of piece `piece_index` (0-based, pieces in order), `count` tuples each.
    // Arrays are matched across pieces by name; a repeated name in one
    // section keeps the first array.
    Result<void> read(VtkXmlFile& file, const XmlNode& section, bool per_cell, std::uint64_t count,
                      std::size_t piece_index);

    // Adds the arrays present in all `npieces` pieces to `ds` as point
    // scalars. `cell_to_tets` maps one value per cell (all pieces, in
    // order) to one per tet of ds.mesh. `extend_points`, if set, is given
    // every point array first (for a reader whose cell splits add vertices
    // that need values too).
    void finish(std::size_t npieces, const std::function<std::vector<double>(const std::vector<double>&)>& cell_to_tets,
                VtkXmlDataset& ds, const std::function<void(std::vector<double>&)>& extend_points = {});

private:
    struct Pending {
        VtkXmlArrayDecl decl;
        std::string scalar_name;
        std::vector<double> values;
        std::size_t pieces = 0;  // pieces that had this array
    };
    std::vector<Pending> fields_;
    std::unordered_map<std::string, std::size_t> index_;
};

}  // namespace ptvk
