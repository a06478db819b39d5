// The member files and merging of VtkXmlCollection.hpp.
#include "mesh/VtkXmlCollection.hpp"

#include "core/FileBytes.hpp"
#include "mesh/VtkXmlReaders.hpp"

#include <algorithm>
#include <cctype>
#include <limits>

namespace ptvk {


MeshLoadOptions member_options(const MeshLoadOptions& opts) {
    MeshLoadOptions m = opts;
    m.scalar.clear();
    m.blocks.clear();
    m.time_step = -1;
    m.time.reset();
    return m;
}

Result<std::filesystem::path> resolve_member(const std::string& header, const XmlNode& n, std::string_view key,
                                             std::set<std::filesystem::path>& seen) {
    auto rel = xml_attr(n, key);
    if (!rel || rel->empty())
        return Error::at_line(header, n.line, "<" + std::string(n.name) + "> has no " + std::string(key) + " file name");
    std::filesystem::path p(*rel);
    if (p.is_relative()) p = std::filesystem::path(header).parent_path() / p;
    p = p.lexically_normal();
    if (!seen.insert(p).second)
        return Error::at_line(header, n.line,
                              "<" + std::string(n.name) + "> names '" + *rel + "', which an earlier element names too");
    return p;
}

Result<CollectionMember> load_collection_member(const std::filesystem::path& path, const MeshLoadOptions& opts,
                                                int depth) {
    CollectionMember m;
    const std::string ext = lower_extension(path), name = path.string();
    if (ext == ".vtp" || ext == ".pvtp" || ext == ".vtt") {
        m.why_not = ext == ".vtt" ? "a table" : "polygonal data (surfaces, lines), not a volume";
        return m;
    }
    Result<VtkXmlDataset> ds = Error{""};
    if (ext == ".vtu" || ext == ".vts" || ext == ".vtr" || ext == ".vti") {
        PTVK_TRY(std::string data, read_file_bytes(path));
        if (ext == ".vtu") ds = read_vtu_dataset(name, data, opts);
        else if (ext == ".vts") ds = read_vts_dataset(name, data, opts);
        else if (ext == ".vtr") ds = read_vtr_dataset(name, data, opts);
        else ds = read_vti_dataset(name, data, opts);
        if (!ds) return std::move(ds).error();
        if (ds->mesh.tets.empty()) {
            m.why_not = ds->no_volume;
            return m;
        }
        PTVK_CHECK_OK(ds->mesh.validate(name));
        m.mesh = std::move(ds->mesh);
        m.volume = true;
        return m;
    }
    if (ext == ".vtm") {
        if (depth + 1 > kMaxCollectionDepth)
            return Error::in_file(name, "multiblock files nest more than " + std::to_string(kMaxCollectionDepth) +
                                            " deep (do two files name each other?)");
        PTVK_TRY(std::string data, read_file_bytes(path));
        PTVK_TRY(m.mesh, parse_vtm_at(name, data, opts, &m.info, depth + 1));
        m.volume = true;
        return m;
    }
    if (ext == ".pvtu" || ext == ".pvts" || ext == ".pvtr" || ext == ".pvti") {
        PTVK_TRY(std::string data, read_file_bytes(path));
        PTVK_TRY(m.mesh, parse_vtk_parallel(name, data, opts, &m.info));
        m.volume = true;
        return m;
    }
    return Error::in_file(name, "a collection member of type '" + ext +
                                    "' is not supported (expected .vtu .vts .vtr .vti, their .p* forms or .vtm; "
                                    ".vtp and .vtt are skipped)");
}

Result<TetMesh> merge_parts(const std::string& name, std::vector<TetMesh> parts) {
    if (parts.size() == 1) return std::move(parts[0]);
    std::uint64_t total = 0;
    for (const auto& p : parts) total += p.positions.size();
    if (total >= std::numeric_limits<std::uint32_t>::max())
        return Error::in_file(name, "the parts have " + std::to_string(total) +
                                        " points together, more than 32-bit indices can address");
    TetMesh out;
    out.positions.reserve(total);
    std::vector<std::string> keep;
    for (const auto& f : parts[0].scalars) {
        bool everywhere = true;
        for (const auto& p : parts)
            everywhere &= std::any_of(p.scalars.begin(), p.scalars.end(), [&](const auto& g) { return g.name == f.name; });
        if (everywhere) keep.push_back(f.name);
    }
    for (const auto& k : keep) out.scalars.push_back({k, {}});
    for (auto& p : parts) {
        const auto base = static_cast<std::uint32_t>(out.positions.size());
        out.positions.insert(out.positions.end(), p.positions.begin(), p.positions.end());
        for (auto t : p.tets) out.tets.push_back({t[0] + base, t[1] + base, t[2] + base, t[3] + base});
        for (std::size_t k = 0; k < keep.size(); ++k)
            for (auto& f : p.scalars)
                if (f.name == keep[k]) out.scalars[k].values.insert(out.scalars[k].values.end(), f.values.begin(), f.values.end());
        p = TetMesh{};
    }
    return out;
}

}  // namespace ptvk
