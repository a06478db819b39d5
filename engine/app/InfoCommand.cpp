// `ptvk info FILE|SCENE`: counts, bounds, scalar range, degenerate tets and
// the device bytes the mesh would take.
#include "app/Cli.hpp"
#include "mesh/TetMesh.hpp"

#include <cstdio>

namespace ptvk::app {

namespace {
Result<TetMesh> load_for_info(const CommonArgs& a, std::string& label, MeshSourceInfo& info) {
    const std::filesystem::path p = a.positional[0];
    if (p.extension() == ".json") {
        PTVK_TRY(Scene scene, load_scene(p, scene_options(a)));
        label = scene.mesh.describe();
        return load_scene_mesh(scene.mesh, &info);
    }
    label = p.string();
    MeshLoadOptions opts;
    opts.scalar = extra_value(a, "--scalar");
    opts.q_file = extra_value(a, "--q");
    if (auto v = extra_value(a, "--q-variable"); !v.empty()) opts.q_variable = v;
    if (extra_value(a, "--split") == "six") opts.split = HexSplit::Six;
    if (extra_value(a, "--higher-order") == "subdivide") opts.higher_order = HigherOrder::Subdivide;
    return load_mesh_file(p, opts, &info);
}

// The lines for the files made of other files (pieces, blocks, time steps).
void print_source_info(const MeshSourceInfo& info) {
    if (info.pieces > 0) std::printf("pieces:      %zu\n", info.pieces);
    if (info.blocks_read > 1 || info.blocks_skipped > 0) {
        std::printf("blocks:      %zu read, %zu skipped (no volume)\n", info.blocks_read, info.blocks_skipped);
        for (const auto& s : info.skipped) std::printf("  skipped %s\n", s.c_str());
    }
    if (!info.times.empty())
        std::printf("time step:   %zu of %zu (time %g)\n", info.time_index, info.times.size(), info.times[info.time_index]);
}

Result<int> run_info(const CommonArgs& a) {
    std::string label;
    MeshSourceInfo info;
    PTVK_TRY(const TetMesh m, load_for_info(a, label, info));
    const Bounds b = m.bounds();
    const auto range = m.scalar_range();
    const DegeneracyReport d = find_degenerate_tets(m);
    std::printf("mesh:        %s\n", label.c_str());
    std::printf("vertices:    %zu\n", m.vertex_count());
    std::printf("tets:        %zu\n", m.tet_count());
    print_source_info(info);
    std::printf("bounds:      [%g, %g] x [%g, %g] x [%g, %g]\n", b.min.x, b.max.x, b.min.y, b.max.y, b.min.z, b.max.z);
    std::printf("scalars:    ");
    for (std::size_t i = 0; i < m.scalars.size(); ++i)
        std::printf(" %s%s", m.scalars[i].name.c_str(), i == m.active_scalar ? "*" : "");
    std::printf("\n");
    std::printf("scalar range: [%g, %g] (%s)\n", range[0], range[1],
                m.scalars.empty() ? "none" : m.scalars[m.active_scalar].name.c_str());
    // Arrays that are not rendered may hold NaN or Inf; say which.
    for (const auto& f : m.scalars)
        if (const std::size_t bad = non_finite_count(f); bad > 0)
            std::printf("non-finite:  %s: %zu of %zu values (as the selected scalar: an error, or mesh.non_finite \"drop\")\n", f.name.c_str(), bad,
                        f.values.size());
    if (m.dropped_non_finite_tets > 0)
        std::printf("dropped:     %llu tets touching a non-finite selected scalar (mesh.non_finite \"drop\")\n",
                    static_cast<unsigned long long>(m.dropped_non_finite_tets));
    std::printf("degenerate:  %zu (repeated vertex %zu, zero volume %zu)\n", d.total(), d.repeated_vertex, d.zero_volume);
    std::printf("orientation: %zu positive, %zu negative\n", d.positive, d.negative);
    const auto bytes = device_mesh_bytes(m);
    std::printf("device mesh bytes: %llu (%.1f B/tet)\n", static_cast<unsigned long long>(bytes),
                double(bytes) / double(m.tet_count()));
    return 0;
}

}  // namespace

int cmd_info(int argc, char** argv) {
    return run_subcommand("info", argc, argv, {"--scalar", "--q", "--q-variable", "--split", "--higher-order"}, {}, 1,
                          "usage: ptvk info FILE|SCENE.json [--scalar NAME] [--q QFILE] [--q-variable V] [--split "
                          "five|six] [--higher-order corners|subdivide]\n",
                          run_info);
}

}  // namespace ptvk::app
