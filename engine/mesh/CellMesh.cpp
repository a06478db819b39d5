#include "mesh/CellMesh.hpp"

#include "mesh/LoaderSupport.hpp"

#include "mesh/VtkCells.hpp"

namespace ptvk {

namespace {

Result<void> check_layout(const std::string& name, const VtkCellInput& in) {
    const std::size_t nc = in.types.size();
    if (in.offsets.size() != nc + 1)
        return Error::in_file(name, "offsets has " + std::to_string(in.offsets.size()) + " entries for " +
                                        std::to_string(nc) + " cells (needs cells + 1)");
    if (in.offsets.front() != 0) return Error::in_file(name, "offsets[0] is " + std::to_string(in.offsets.front()) + ", not 0");
    for (std::size_t c = 0; c < nc; ++c)
        if (in.offsets[c + 1] < in.offsets[c] || in.offsets[c + 1] > in.connectivity.size())
            return Error::in_file(name, "cell " + std::to_string(c) + ": offsets[" + std::to_string(c + 1) + "] = " +
                                            std::to_string(in.offsets[c + 1]) + " is out of order or past the " +
                                            std::to_string(in.connectivity.size()) + " connectivity entries");
    for (const CellArray& a : in.arrays) {
        const std::size_t n = a.per_cell ? nc : in.positions.size();
        if (a.components == 0 || a.values.size() != n * a.components)
            return Error::in_file(name, std::string(a.per_cell ? "cell" : "point") + " array '" + a.name + "' has " +
                                            std::to_string(a.values.size()) + " values for " + std::to_string(n) +
                                            (a.per_cell ? " cells" : " points") + " of " + std::to_string(a.components) +
                                            " components");
    }
    return success();
}

}  // namespace

Result<TetMesh> mesh_from_vtk_cells(const std::string& name, VtkCellInput in, const MeshLoadOptions& opts) {
    PTVK_CHECK_OK(check_layout(name, in));
    vtk::CellArrays cells{std::move(in.offsets), std::move(in.connectivity), std::move(in.types)};
    for (std::size_t c = 0; c < cells.cell_count(); ++c)
        if (auto r = vtk::check_cell_type(cells.types[c], c); !r) return Error::in_file(name, r.error().message);
    TetMesh mesh;
    mesh.positions = std::move(in.positions);
    vtk::TetConversion conv;
    if (auto r = vtk::cells_to_tets(cells, mesh.positions, mesh.positions.size(), 0, opts.higher_order, mesh.tets, conv);
        !r)
        return Error::in_file(name, r.error().message);
    conv.derived.finish(mesh);  // vertices the splits added (centroids, derived nodes)
    if (mesh.tets.empty())
        return Error::in_file(name, "no 3D cells (" + std::to_string(conv.skipped_cells) +
                                        " cells of lower dimension were skipped), so there are zero tetrahedra");
    vtk::ScalarNamer namer;
    for (CellArray& a : in.arrays) {
        std::vector<double> values = a.components == 1 ? std::move(a.values) : vtk::tuple_magnitudes(a.values, a.components);
        const std::string field = a.components == 1 ? a.name : a.name + "_magnitude";
        if (a.per_cell) values = cell_to_point(mesh, vtk::cell_values_to_tets(values, conv.cell_first_tet, mesh.tets.size()));
        else conv.derived.extend(values);
        mesh.scalars.push_back({namer.unique(field), std::move(values)});
    }
    PTVK_CHECK_OK(finish_loaded_mesh(mesh, name, opts));
    return mesh;
}

}  // namespace ptvk
