// ParaView data collection (.pvd), a time series (ParaView's
// vtkPVDReader; VTK File Formats, XML section lists the type "Collection"):
//
//   <VTKFile type="Collection" version="0.1">
//     <Collection>
//       <DataSet timestep="0.5" group="" part="0" file="run/step_0.vtu"/>
//
// The distinct timestep values, in increasing order, are the time steps;
// the DataSets of one step (its parts) are merged like the blocks of a
// .vtm (VtkXmlCollection), parts with no volume skipped and counted.
// opts.time_step picks a step by index (-1: the first), opts.time by its value
// (within 1e-9 relative); a value that is not a step is an error listing
// the steps. `ptvk render --frames` steps through them (README).
#include "core/TextReader.hpp"
#include "mesh/LoaderSupport.hpp"
#include "mesh/VtkXmlCollection.hpp"
#include "mesh/VtkXmlFile.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace ptvk {

namespace {

struct Entry {
    const XmlNode* node;
    double time;
};

std::string list_times(const std::vector<double>& times) {
    std::string s;
    for (std::size_t i = 0; i < times.size() && i < 20; ++i) {
        char buf[40];
        std::snprintf(buf, sizeof buf, "%s%zu: %.9g", i ? ", " : "", i, times[i]);
        s += buf;
    }
    if (times.size() > 20) s += ", ... (" + std::to_string(times.size()) + " steps)";
    return s;
}

Result<std::size_t> pick_step(const std::string& name, const std::vector<double>& times, const MeshLoadOptions& opts) {
    if (opts.time_step >= 0 && opts.time)
        return Error::in_file(name, "give a time step or a time, not both");
    if (opts.time) {
        for (std::size_t i = 0; i < times.size(); ++i)
            if (std::abs(times[i] - *opts.time) <= 1e-9 * std::max(1.0, std::abs(times[i]))) return i;
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.9g", *opts.time);
        return Error::in_file(name, std::string("no time step at time ") + buf + " (the steps are " + list_times(times) + ")");
    }
    const std::size_t i = opts.time_step < 0 ? 0 : static_cast<std::size_t>(opts.time_step);
    if (i >= times.size())
        return Error::in_file(name, "time step " + std::to_string(i) + " does not exist: there are " +
                                        std::to_string(times.size()) + " (" + list_times(times) + ")");
    return i;
}

}  // namespace

Result<TetMesh> parse_pvd(const std::string& name, std::string_view data, const MeshLoadOptions& opts,
                          MeshSourceInfo* info) {
    PTVK_TRY(VtkXmlFile f, VtkXmlFile::parse(name, data, {"Collection"}));
    const XmlNode* coll = f.child(f.root(), "Collection");
    if (!coll) return f.err(f.root(), "<VTKFile> has no <Collection>");
    std::vector<Entry> entries;
    for (const XmlNode* n : f.doc().children(*coll, "DataSet")) {
        double t = 0.0;
        if (auto ts = xml_attr(*n, "timestep"); ts && !ts->empty()) {
            auto v = parse_double(*ts);
            if (!v || !std::isfinite(*v)) return f.err(*n, "timestep must be a finite number, got " + quote_token(*ts));
            t = *v;
        }
        entries.push_back({n, t});
    }
    if (entries.empty()) return f.err(*coll, "<Collection> holds no <DataSet>");
    std::vector<double> times;
    for (const auto& e : entries) times.push_back(e.time);
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    PTVK_TRY(std::size_t step, pick_step(name, times, opts));

    const MeshLoadOptions member = member_options(opts);
    MeshSourceInfo local;
    std::set<std::filesystem::path> seen;
    std::vector<TetMesh> parts;
    for (const auto& e : entries) {
        if (e.time != times[step]) continue;
        PTVK_TRY(std::filesystem::path path, resolve_member(name, *e.node, "file", seen));
        if (path.extension() == ".pvd") return f.err(*e.node, "a .pvd may not name another .pvd");
        auto m = load_collection_member(path, member, 0);
        if (!m) return f.err(*e.node, "time step " + std::to_string(step) + ": " + m.error().message);
        if (!m->volume) {
            ++local.blocks_skipped;
            local.skipped.push_back(path.string() + ": " + m->why_not);
            continue;
        }
        local.pieces += m->info.pieces;
        local.blocks_read += std::max<std::size_t>(1, m->info.blocks_read);
        local.blocks_skipped += m->info.blocks_skipped;
        parts.push_back(std::move(m->mesh));
    }
    if (parts.empty())
        return Error::in_file(name, "time step " + std::to_string(step) + " holds no volume (" +
                                        (local.skipped.empty() ? std::string("no datasets") : local.skipped[0]) + ")");
    PTVK_TRY(TetMesh mesh, merge_parts(name, std::move(parts)));
    PTVK_CHECK_OK(finish_loaded_mesh(mesh, name, opts));
    if (info) {
        *info = std::move(local);
        info->times = std::move(times);
        info->time_index = step;
    }
    return mesh;
}

}  // namespace ptvk
