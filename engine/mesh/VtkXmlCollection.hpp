// VtkXmlCollection: what the VTK XML files that name other files share
// (parallel headers, .vtm multiblock, .pvd time series): resolving a named
// file against the header's folder, reading a member dataset (or saying
// why it holds no volume), and merging the parts into one TetMesh.
//
// Merging concatenates the vertices: coincident points of two pieces or
// blocks stay two vertices (PT renders each tet on its own, so the
// duplicated faces cost a little memory and nothing in the image). The
// merged mesh keeps the point scalars that every part has, in the first
// part's order. Private to engine/mesh.
#pragma once

#include "core/Result.hpp"
#include "mesh/MeshLoader.hpp"
#include "mesh/XmlTokenizer.hpp"

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace ptvk {

// .vtm files may nest (a block naming another .vtm): at most this deep,
// which also ends a cycle of files naming each other.
inline constexpr int kMaxCollectionDepth = 8;

struct CollectionMember {
    TetMesh mesh;          // validated, no scalar selected; empty when !volume
    bool volume = false;
    std::string why_not;   // when !volume: what the file holds instead
    MeshSourceInfo info;   // of a nested collection
};

// The file `rel` (as written in attribute `key` of `n`) relative to the
// folder of `header`; an empty name is an error at the element. `seen`
// holds the files already named, and a second mention of one is an error
// (a header naming one piece a thousand times must not cost a thousand
// reads).
Result<std::filesystem::path> resolve_member(const std::string& header, const XmlNode& n, std::string_view key,
                                             std::set<std::filesystem::path>& seen);

// Reads one member by its extension. The VTK polydata and table formats
// (.vtp .pvtp .vtt) and datasets with zero tets are not volumes: returned
// with volume = false. Everything else that fails is an error.
Result<CollectionMember> load_collection_member(const std::filesystem::path& path, const MeshLoadOptions& opts,
                                                int depth);

// Concatenates `parts` (see above). Errors name `name`.
Result<TetMesh> merge_parts(const std::string& name, std::vector<TetMesh> parts);

// The multiblock reader at nesting depth `depth` (parse_vtm is depth 0).
Result<TetMesh> parse_vtm_at(const std::string& name, std::string_view data, const MeshLoadOptions& opts,
                             MeshSourceInfo* info, int depth);

// Options for reading a member: no scalar is selected in it (the merged
// mesh selects), and selections that belong to the header are cleared.
MeshLoadOptions member_options(const MeshLoadOptions& opts);

}  // namespace ptvk
