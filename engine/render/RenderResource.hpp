// RenderResource: the typed names of everything a frame's passes read and
// write, and the pass graph a scene declares over them.
//
// A pass declares its reads and writes as RenderResource ids; the union of
// a scene's declarations (PassGraph::uses) is the only thing the passes
// create or bind. A resource no selected pass declares is never allocated,
// has no descriptor and no pipeline reads it (the mission's "leave out what
// a scene does not need"). Names are what reports and tests print.
#pragma once

#include <bitset>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ptvk {

enum class RenderResource : std::uint8_t {
    Mesh,          // vertices (recentred positions, normalised scalar) and tets
    Cases,         // the 81-entry case table (uniform)
    Frame,         // the per-frame constants (shared::PtFrame)
    Tf,            // the transfer function's 1D texture
    TfOpaque,      // prefix counts of its texels with tau > 0 (transparent tets)
    Psi,           // the partial pre-integration table (preintegrated colouring)
    Geom,          // classification: thick vertex screen position and class
    Key,           // classification: centroid sort keys
    Counters,      // classification: per-class counts
    Thick,         // classification: thick vertex clip position and ray (indexed draw)
    CaseWords,     // classification: case words read back (indexed draw)
    KeyReadback,   // the keys in host memory (CPU sorters)
    RadixBuffers,  // the device sort's key/value/histogram buffers
    Order,         // the visible tets back to front (pulled and silhouette draws)
    DrawCommand,   // indirect fan commands (pulled draw)
    IndexStream,   // the frame's fan triangles in draw order (indexed draw)
    DrawRecords,   // the drawn tets' vertex inputs in draw order (silhouette draw)
    ContextMesh,   // opaque glTF geometry
    OpaqueDepth,   // its depth image, which cuts the fans
    Color,         // the colour target
    Capture,       // the raster-only baseline's captured fan vertices
    Count_
};

std::string_view resource_name(RenderResource r);

struct PassDecl {
    std::string name;
    std::vector<RenderResource> reads;
    std::vector<RenderResource> writes;
};

class PassGraph {
public:
    // Adds a pass with its whole declaration (declarations are not edited
    // afterwards, so uses() cannot drift from them).
    void add(PassDecl pass);
    const std::vector<PassDecl>& passes() const { return passes_; }
    // Whether any declared pass reads or writes `r`.
    bool uses(RenderResource r) const { return used_.test(static_cast<std::size_t>(r)); }
    // The names of the used resources, sorted.
    std::vector<std::string> used_names() const;

private:
    std::vector<PassDecl> passes_;
    std::bitset<static_cast<std::size_t>(RenderResource::Count_)> used_;
};

}  // namespace ptvk
