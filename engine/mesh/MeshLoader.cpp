#include "mesh/MeshLoader.hpp"

#include "core/FileBytes.hpp"

#include <algorithm>
#include <cctype>

namespace ptvk {


Result<TetMesh> load_mesh_file(const std::filesystem::path& path, const MeshLoadOptions& opts, MeshSourceInfo* info) {
    const std::string name = path.string();
    const std::string ext = lower_extension(path);
    PTVK_TRY(std::string data, read_file_bytes(path));
    if (ext == ".off") return parse_off(name, data, opts);
    if (ext == ".inp") return parse_ucd(name, data, opts);
    if (ext == ".vtk") return parse_vtk_legacy(name, data, opts);
    if (ext == ".vtu") return parse_vtu(name, data, opts);
    if (ext == ".vts") return parse_vts(name, data, opts);
    if (ext == ".vtr") return parse_vtr(name, data, opts);
    if (ext == ".vti") return parse_vti(name, data, opts);
    if (ext == ".pvtu" || ext == ".pvts" || ext == ".pvtr" || ext == ".pvti")
        return parse_vtk_parallel(name, data, opts, info);
    if (ext == ".vtm") return parse_vtm(name, data, opts, info);
    if (ext == ".pvd") return parse_pvd(name, data, opts, info);
    if (ext == ".msh") return parse_gmsh(name, data, opts);
    if (ext == ".fld") return parse_avs_field(name, data, opts);
    if (ext == ".raw") return parse_raw_volume(name, data, opts);
    if (ext == ".exo" || ext == ".e" || ext == ".ex2") return parse_exodus(name, data, opts);
    if (ext == ".xyz" || ext == ".bin" || ext == ".x" || ext == ".p3d") {
        std::string q;
        if (!opts.q_file.empty()) {
            PTVK_TRY(q, read_file_bytes(opts.q_file));
        }
        return parse_plot3d(name, data, opts.q_file.string(), q, opts);
    }
    return Error::in_file(name, "unknown mesh format '" + ext +
                                    "' (expected .off .inp .vtk .vtu .vts .vtr .vti .pvtu .pvts .pvtr .pvti .vtm .pvd .msh .fld .exo .e .ex2 "
                                    ".raw, or PLOT3D .xyz/.bin/.x/.p3d)");
}

}  // namespace ptvk
