// The point and cell arrays of VtkXmlFields.hpp.
#include "mesh/VtkXmlFields.hpp"

#include "mesh/CellSplit.hpp"
#include "mesh/LoaderSupport.hpp"
#include "mesh/VtkCells.hpp"
#include "mesh/VtkXmlReaders.hpp"

namespace ptvk {

Result<void> VtkXmlFieldSet::read(VtkXmlFile& file, const XmlNode& section, bool per_cell, std::uint64_t count,
                                  std::size_t piece_index) {
    std::size_t unnamed = 0;
    for (auto ci : section.children) {
        const XmlNode& n = file.doc().nodes[ci];
        if (n.name != "DataArray") continue;
        PTVK_TRY(DataArrayInfo a, file.array_info(n));
        if (a.is_string) continue;  // names, not numbers
        const std::string written = a.name;
        if (a.name.empty()) a.name = std::string(per_cell ? "cell_array_" : "point_array_") + std::to_string(unnamed++);
        if (count > (std::uint64_t(1) << 40)) return file.err(n, "DataArray '" + a.name + "' has too many tuples");
        const std::string what = "DataArray '" + a.name + "'";
        PTVK_TRY(std::vector<double> v, file.read_values<double>(a, count * a.ncomp, what, false));
        std::string fname = a.ncomp > 1 ? a.name + "_magnitude" : a.name;
        std::vector<double> mag = vtk::tuple_magnitudes(v, a.ncomp);
        // An array that is not in every piece is dropped at the end.
        const std::string key = (per_cell ? "c:" : "p:") + fname;
        auto it = index_.find(key);
        if (it == index_.end()) {
            if (piece_index > 0) continue;
            it = index_.emplace(key, fields_.size()).first;
            fields_.push_back({{written, per_cell, a.ncomp}, fname, {}, 0});
        }
        Pending& f = fields_[it->second];
        if (f.pieces != piece_index) continue;
        f.values.insert(f.values.end(), mag.begin(), mag.end());
        ++f.pieces;
    }
    return success();
}

void VtkXmlFieldSet::finish(std::size_t npieces,
                            const std::function<std::vector<double>(const std::vector<double>&)>& cell_to_tets,
                            VtkXmlDataset& ds, const std::function<void(std::vector<double>&)>& extend_points) {
    vtk::ScalarNamer namer;
    for (auto& f : fields_) {
        if (f.pieces != npieces) continue;  // an array missing from some piece
        ds.arrays.push_back(f.decl);
        if (f.decl.per_cell) {
            std::vector<double> at_points = cell_to_point(ds.mesh, cell_to_tets(f.values));
            ds.mesh.scalars.push_back({namer.unique(f.scalar_name), std::move(at_points)});
        } else {
            if (extend_points) extend_points(f.values);
            ds.mesh.scalars.push_back({namer.unique(f.scalar_name), std::move(f.values)});
        }
    }
}

Result<TetMesh> finish_dataset(const std::string& name, VtkXmlDataset ds, const MeshLoadOptions& opts) {
    if (ds.mesh.tets.empty()) return Error::in_file(name, ds.no_volume);
    PTVK_CHECK_OK(finish_loaded_mesh(ds.mesh, name, opts));
    return std::move(ds.mesh);
}

}  // namespace ptvk
