// SceneInputs: what the passes read and never write. The mesh (uploaded
// once, recentred in double, scalars normalised to the TF domain), the case
// table, the per-frame constants, the transfer function's texture with the
// prefix counts of its zero-opacity texels, and the psi table when a
// frame's draw reads it (pre-integration under a TF with no closed form for
// Psi: FanPass::reads_psi_table).
//
// Transparent tets are left out before the classification sees them: with
// render.cull_transparent, each TF partitions the tets (TfTexels.hpp,
// partition_transparent_tets) and the tet buffer is uploaded in that order,
// candidates first, so the classification grid covers only the candidates
// (classified_count) and every later pass works on device tet ids of that
// order. The partition is stable, so candidates keep their relative order and
// every sort breaks ties exactly as over the whole mesh.
#pragma once

#include "core/Result.hpp"
#include "mesh/TetMesh.hpp"
#include "render/PassContext.hpp"
#include "scene/Camera.hpp"
#include "scene/SegmentDepthBounds.hpp"
#include "scene/TfTexels.hpp"
#include "pt/SharedLayout.hpp"
#include "vk/Buffer.hpp"
#include "vk/Image.hpp"

#include <array>
#include <vector>

namespace ptvk {

class SceneInputs {
public:
    // Uploads the mesh and the case table; with `keep_tets`, also keeps the
    // uploaded tets on the host (the indexed draw's CPU half names their
    // vertices). The TF comes with write_descriptors(), the psi table with
    // the first frame that reads it (need_psi_table).
    static Result<SceneInputs> create(const PassContext& ctx, const TetMesh& mesh, bool keep_tets);
    static void add_bindings(const PassContext& ctx, std::vector<vk::Binding>& out);
    // Uploads the TF and points `set` at every input; the psi table's
    // binding holds a one-texel stand-in until need_psi_table (the renderer
    // calls it at build time when the scene's TF reads the table, else on
    // the first frame that does).
    Result<void> write_descriptors(const PassContext& ctx, vk::DescriptorSet& set);
    // Computes and uploads the psi table the first time a frame's draw
    // reads it, and points `set` at it (the set must not be in use).
    Result<void> need_psi_table(const PassContext& ctx, vk::DescriptorSet& set);

    // Re-uploads the TF's texels and its zero-opacity prefix counts only.
    Result<void> set_transfer_function(const PassContext& ctx, vk::DescriptorSet* set, const TransferFunction& tf);
    const TransferFunction& transfer_function() const { return tf_; }
    // Whether every TF texel has the same tau (one constant opacity).
    bool tf_constant_tau() const { return tf_constant_tau_; }
    // Whether every TF texel is the same, colour and tau (a homogeneous
    // medium); PtFrame.tf_constant then holds that texel.
    bool tf_constant() const { return tf_constant_; }
    // Whether the classification must test for transparent tets: culling is
    // on and some TF texel has tau = 0 (else none is transparent).
    bool tf_cull() const { return tf_cull_; }
    // Bounds on the optical depths of any segment the draw can see under
    // this TF (the classified tets; SegmentDepthBounds.hpp).
    const SegmentDepthBounds& segment_bounds() const { return segment_bounds_; }
    // The frame's constants for `camera` (visible_count left 0).
    shared::PtFrame frame_constants(const PassContext& ctx, const CameraState& camera) const;
    void write_frame(const shared::PtFrame& f) { frame_.write(&f, sizeof(f)); }
    // The tets as uploaded, in device order (kept with `keep_tets` only).
    const std::vector<Tet>& host_tets() const { return tets_host_; }
    // The tets the classification covers this TF: device ids 0 .. n-1.
    std::uint32_t classified_count() const { return partition_.candidates; }
    // The mesh's tet id of device tet `i`.
    std::uint32_t mesh_tet(std::uint32_t i) const { return partition_.order[i]; }
    const Bounds& local_bounds() const { return local_bounds_; }  // the mesh's box, recentred

private:
    Result<void> upload_psi(const PassContext& ctx);
    bool psi_table_ready_ = false;
    Result<void> upload_tets(const PassContext& ctx, vk::DescriptorSet* set, TetPartition partition);
    vk::Buffer vertices_, tets_, cases_, frame_, tf_opaque_;
    vk::BufferView vertex_view_, tet_view_;  // declared after their buffers: destroyed first
    vk::Image tf_texture_, psi_texture_;
    vk::Sampler sampler_;
    std::vector<Tet> device_tets_;  // in mesh order, degenerate tets collapsed
    std::vector<double> u_;         // each vertex's scalar normalised to the TF domain
    TetPartition partition_;
    bool keep_tets_ = false;
    std::vector<Tet> tets_host_;
    TransferFunction tf_;
    bool tf_constant_tau_ = false, tf_constant_ = false, tf_cull_ = false;
    std::array<float, 4> tf_first_texel_{};
    std::vector<float> tet_diameter_;  // device_tets_'s longest edges
    SegmentDepthBounds segment_bounds_;
    double scalar_lo_ = 0.0, scalar_hi_ = 1.0;
    Bounds local_bounds_;
    shared::vec4 region_scale_{}, region_last_{};  // PtFrame's, for the image size (pt/ScreenRegions)
};

}  // namespace ptvk
