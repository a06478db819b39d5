// DrawRecordPass: the silhouette draw's per-tet vertex inputs, gathered in
// draw order (render.draw = "silhouette"; shaders/draw_records.frag).
//
// The silhouette draw's vertex stage reads, for each drawn tet, its outline's
// vertex ids and its thick vertex. Read by tet id in the sort's order, those
// are scattered over the tet records and the classification's images, tens
// of MiB, a cache miss each in llvmpipe's vertex stage, which runs on the
// submitting thread alone (W1: about 110 ms of a 820 ms draw, measured with
// the mesh's tets renumbered in one frame's order). This pass, after the
// sort and before the draw, writes them per draw position, one fragment per
// position over the classification grid, so that the vertex stage reads
// them one after the other; the index stream names draw positions
// (pt/FanIndexStream.hpp).
//
// The thick vertex is made here, from geom's parameters, with the indexed
// draw's own functions (shaders/thick_vertex.glsl): the classification
// writes none for this draw, so the records cost 48 - 32 = 16 bytes a tet
// more than the indexed draw's thick vertex, plus the 4-byte order.
//
// Reads: order (the CPU sort's, as texels), geom (parameters and case
// word), mesh, frame. Writes: draw_records, 48 bytes per tet (3 RGBA32
// images).
#pragma once

#include "core/Result.hpp"
#include "render/PassContext.hpp"
#include "vk/Image.hpp"
#include "vk/Pipeline.hpp"

#include <vector>

namespace ptvk {

class DrawRecordPass {
public:
    static PassDecl declare();
    static Result<DrawRecordPass> create(const PassContext& ctx);
    void add_bindings(std::vector<vk::Binding>& out) const;
    void write_descriptors(vk::DescriptorSet& set) const;
    Result<void> create_pipeline(const PassContext& ctx, VkPipelineLayout layout);
    // Gathers draw positions 0 .. visible-1, then makes the records ready
    // for the fan draw's vertex stage (after the previous frame's reads).
    void record(VkCommandBuffer cmd, const SharedSet& set, std::uint32_t visible) const;

private:
    std::uint32_t grid_w_ = 1, grid_h_ = 1;
    vk::Image ids_, clip_, ray_;
    vk::Pipeline pipeline_;
};

}  // namespace ptvk
