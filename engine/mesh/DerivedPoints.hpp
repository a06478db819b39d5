// DerivedPoints: vertices a loader adds to the file's own, each a weighted
// sum of file vertices: the face and body nodes a 20-node hexahedron lacks
// (serendipity interpolation, see HigherOrder.hpp) and the centroids of
// polyhedra (PolyhedronSplit.hpp). Their positions and every point scalar
// are interpolated with the same weights once all file vertices are known.
//
// While cells are being split, a derived vertex is named by a tagged id
// (kTag + k), so multi-piece files can keep appending file vertices; every
// tagged id is larger than every file id, so the smallest-global-id face
// cuts of CellSplit.hpp give the same diagonals before and after finish()
// renumbers them to follow the file's vertices.
#pragma once

#include "mesh/TetMesh.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

namespace ptvk {

class DerivedPoints {
public:
    static constexpr std::uint32_t kTag = 0x80000000u;
    using Weight = std::pair<std::uint32_t, double>;

    static bool is_tagged(std::uint32_t id) { return id >= kTag; }

    // A new vertex: sum of w * vertex. Weights may name earlier derived
    // vertices (tagged ids); they are expanded to file vertices. Returns
    // its tagged id.
    std::uint32_t add(std::span<const Weight> weights);
    // The same, but shared: a second call with the same key (e.g. the
    // sorted corner ids of a face) returns the first call's vertex, so two
    // cells that derive the node of a shared face use one vertex.
    std::uint32_t add_shared(const std::array<std::uint32_t, 4>& key, std::span<const Weight> weights);

    std::size_t size() const { return offsets_.size() - 1; }

    // Appends the derived vertices to mesh.positions (which must hold every
    // file vertex) and renumbers the tagged ids in mesh.tets to
    // file_count + k.
    void finish(TetMesh& mesh);
    // Extends one point array (one value per file vertex) with the derived
    // vertices' interpolated values.
    void extend(std::vector<double>& values) const;

private:
    struct KeyHash {
        std::size_t operator()(const std::array<std::uint32_t, 4>& k) const {
            std::uint64_t h = 1469598103934665603ull;
            for (auto v : k) h = (h ^ v) * 1099511628211ull;
            return static_cast<std::size_t>(h);
        }
    };
    std::vector<std::size_t> offsets_{0};
    std::vector<Weight> weights_;  // file ids only
    std::unordered_map<std::array<std::uint32_t, 4>, std::uint32_t, KeyHash> shared_;
    std::size_t file_count_ = 0;   // set by finish()
};

}  // namespace ptvk
