// VTK XML multiblock (.vtm, vtkXMLMultiBlockDataWriter; VTK File Formats,
// XML section, "vtkMultiBlockDataSet"):
//
//   <VTKFile type="vtkMultiBlockDataSet" version="1.0">
//     <vtkMultiBlockDataSet>
//       <Block index="0" name="fluid">             (nested to any depth)
//         <DataSet index="0" name="inlet" file="dir/dir_0_0.vtu"/>
//       </Block>
//       <Piece index="1"> <DataSet .../> </Piece>  (a vtkMultiPieceDataSet)
//       <DataSet index="2" name="wall" file="dir/dir_2.vtp"/>
//
// Every <DataSet>, however deep, is a leaf; its file (relative to the .vtm)
// is read by extension. Leaves that hold no volume (polydata, 2D grids, a
// DataSet with no file) are skipped and counted, not fatal; at least one
// volume must remain. opts.blocks selects leaves: a name matches the
// leaf's own name or that of any enclosing Block/Piece, an index the
// leaf's position among all DataSets in document order (from 0). The
// volumes are merged (VtkXmlCollection: common scalars, points not merged).
#include "mesh/LoaderSupport.hpp"
#include "mesh/VtkXmlCollection.hpp"
#include "mesh/VtkXmlFile.hpp"

#include <algorithm>
#include <set>

namespace ptvk {

namespace {

struct Leaf {
    const XmlNode* node;
    std::vector<std::string> names;  // its own, then its enclosing blocks'
};

// The DataSet leaves under `root`, in document order (iteratively: the
// tokenizer bounds the depth, but no recursion is needed).
std::vector<Leaf> collect_leaves(const XmlDocument& doc, const XmlNode& root) {
    std::vector<Leaf> out;
    struct Frame {
        const XmlNode* node;
        std::size_t next;
        std::vector<std::string> names;
    };
    std::vector<Frame> stack{{&root, 0, {}}};
    while (!stack.empty()) {
        Frame& f = stack.back();
        if (f.next == f.node->children.size()) {
            stack.pop_back();
            continue;
        }
        const XmlNode& c = doc.nodes[f.node->children[f.next++]];
        std::vector<std::string> names = f.names;
        if (auto nm = xml_attr(c, "name"); nm && !nm->empty()) names.insert(names.begin(), *nm);
        if (c.name == "DataSet") out.push_back({&c, std::move(names)});
        else if (c.name == "Block" || c.name == "Piece") stack.push_back({&c, 0, std::move(names)});
    }
    return out;
}

std::string describe_leaves(const std::vector<Leaf>& leaves) {
    std::string s;
    for (std::size_t i = 0; i < leaves.size() && i < 20; ++i)
        s += (i ? ", " : "") + std::to_string(i) + (leaves[i].names.empty() ? "" : " '" + leaves[i].names[0] + "'");
    if (leaves.size() > 20) s += ", ...";
    return s;
}

// Which leaves the selectors pick; a selector that picks none is an error.
Result<std::vector<bool>> select_leaves(const VtkXmlFile& f, const std::vector<Leaf>& leaves,
                                        const std::vector<MeshLoadOptions::BlockSelector>& sel) {
    std::vector<bool> pick(leaves.size(), sel.empty());
    for (const auto& s : sel) {
        bool any = false;
        for (std::size_t i = 0; i < leaves.size(); ++i) {
            const bool hit = s.name.empty() ? static_cast<std::int64_t>(i) == s.index
                                            : std::find(leaves[i].names.begin(), leaves[i].names.end(), s.name) !=
                                                  leaves[i].names.end();
            if (hit) pick[i] = any = true;
        }
        if (!any)
            return Error::in_file(f.name(), "no block " + (s.name.empty() ? std::to_string(s.index) : "named '" + s.name + "'") +
                                                " (the datasets are: " + describe_leaves(leaves) + ")");
    }
    return pick;
}

}  // namespace

Result<TetMesh> parse_vtm_at(const std::string& name, std::string_view data, const MeshLoadOptions& opts,
                             MeshSourceInfo* info, int depth) {
    PTVK_TRY(VtkXmlFile f, VtkXmlFile::parse(name, data, {"vtkMultiBlockDataSet"}));
    const XmlNode* top = f.child(f.root(), "vtkMultiBlockDataSet");
    if (!top) return f.err(f.root(), "<VTKFile> has no <vtkMultiBlockDataSet>");
    const std::vector<Leaf> leaves = collect_leaves(f.doc(), *top);
    if (leaves.empty()) return f.err(*top, "<vtkMultiBlockDataSet> holds no <DataSet>");
    PTVK_TRY(std::vector<bool> pick, select_leaves(f, leaves, depth == 0 ? opts.blocks
                                                                         : std::vector<MeshLoadOptions::BlockSelector>{}));
    const MeshLoadOptions member = member_options(opts);
    MeshSourceInfo local;
    std::set<std::filesystem::path> seen;
    std::vector<TetMesh> parts;
    for (std::size_t i = 0; i < leaves.size(); ++i) {
        if (!pick[i]) continue;
        const XmlNode& n = *leaves[i].node;
        const std::string label = "dataset " + std::to_string(i) + (leaves[i].names.empty() ? "" : " '" + leaves[i].names[0] + "'");
        if (!xml_attr(n, "file")) {
            ++local.blocks_skipped;
            local.skipped.push_back(label + ": empty (no file)");
            continue;
        }
        PTVK_TRY(std::filesystem::path path, resolve_member(name, n, "file", seen));
        auto m = load_collection_member(path, member, depth);
        if (!m) return f.err(n, label + ": " + m.error().message);
        if (!m->volume) {
            ++local.blocks_skipped;
            local.skipped.push_back(label + " (" + path.string() + "): " + m->why_not);
            continue;
        }
        local.pieces += m->info.pieces;
        local.blocks_read += std::max<std::size_t>(1, m->info.blocks_read);
        local.blocks_skipped += m->info.blocks_skipped;
        for (auto& s : m->info.skipped) local.skipped.push_back(std::move(s));
        parts.push_back(std::move(m->mesh));
    }
    if (parts.empty()) {
        std::string why;
        for (std::size_t i = 0; i < local.skipped.size() && i < 5; ++i) why += "\n  " + local.skipped[i];
        return Error::in_file(name, "none of the " + std::to_string(local.blocks_skipped) +
                                        " selected datasets holds a volume:" + why);
    }
    PTVK_TRY(TetMesh mesh, merge_parts(name, std::move(parts)));
    PTVK_CHECK_OK(finish_loaded_mesh(mesh, name, opts));
    if (info) {
        info->pieces += local.pieces;
        info->blocks_read += local.blocks_read;
        info->blocks_skipped += local.blocks_skipped;
        for (auto& s : local.skipped) info->skipped.push_back(std::move(s));
    }
    return mesh;
}

Result<TetMesh> parse_vtm(const std::string& name, std::string_view data, const MeshLoadOptions& opts,
                          MeshSourceInfo* info) {
    return parse_vtm_at(name, data, opts, info, 0);
}

}  // namespace ptvk
