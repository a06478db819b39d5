// ClassifyPass: pass 1 of Marroquim et al. 2006 (Section 3.1). One fragment
// per tet over a grid_w x grid_h grid classifies the tet's projection into
// one of the paper's four classes (or discards it: degenerate, outside the
// near plane's rule, or transparent under the TF) and writes the thick
// vertex and the centroid sort key into colour attachments, the paper's
// render targets.
//
// Reads: mesh, cases, frame, tf_opaque. Writes: geom, key, counters, for
// the indexed draw the thick vertex (clip position, interpolants), and for
// the indexed and silhouette draws the case word of each tet.
#pragma once

#include "core/Result.hpp"
#include "render/PassContext.hpp"
#include "vk/Buffer.hpp"
#include "vk/Image.hpp"
#include "vk/Pipeline.hpp"

#include <array>
#include <vector>

namespace ptvk {

class ClassifyPass {
public:
    static PassDecl declare(DrawPath draw);
    static Result<ClassifyPass> create(const PassContext& ctx);
    void add_bindings(std::vector<vk::Binding>& out) const;
    void write_descriptors(vk::DescriptorSet& set) const;
    // The variant for a TF with (tf_cull) or without a texel of tau = 0: the
    // transparency test is compiled out of the second ("classify_opaque_tf").
    // Variants are built on first use.
    Result<void> create_pipeline(const PassContext& ctx, VkPipelineLayout layout, bool tf_cull);
    Result<void> prepare(const PassContext& ctx, bool tf_cull);

    // A frame's classification, in three parts so that GPU timestamps can
    // bracket the draw alone: clear the counters after the previous frame's
    // readers; draw the grid; make the attachments and counters ready for
    // copies, host reads and the fan draw's vertex stage.
    void record_setup(VkCommandBuffer cmd) const;
    // Classifies device tets 0 .. count-1 (the TF's candidates).
    void record(VkCommandBuffer cmd, const SharedSet& set, std::uint32_t count, bool tf_cull) const;
    void record_done(VkCommandBuffer cmd) const;
    VkImage key_image() const { return key_.handle(); }
    VkImage case_image() const { return case_image_.handle(); }
    // The key and case-word images, host-mapped with PassContext::
    // mapped_readback (the CPU sort reads them in place).
    const vk::Image& key_host() const { return key_; }
    const vk::Image& case_host() const { return case_image_; }
    const vk::Buffer& counters() const { return counters_; }
    std::uint32_t grid_w() const { return grid_w_; }
    std::uint32_t grid_h() const { return grid_h_; }
    // The grid rows that hold device tets 0 .. count-1.
    std::uint32_t rows_for(std::uint32_t count) const { return (count + grid_w_ - 1) / grid_w_; }

    // For tests: geom (4 floats per tet) and the keys of the last frame,
    // per device tet id.
    Result<void> read_back(const PassContext& ctx, std::vector<float>& geom, std::vector<float>& keys) const;

private:
    std::vector<VkImage> images() const;
    std::vector<VkImageView> views() const;
    std::uint32_t grid_w_ = 1, grid_h_ = 1;
    bool thick_ = false, case_words_ = false;
    vk::Image geom_, key_, thick_clip_, thick_ray_, case_image_;
    vk::Buffer counters_;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    std::array<vk::Pipeline, 2> pipelines_;  // [tf_cull]
};

}  // namespace ptvk
