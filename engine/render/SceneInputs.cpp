#include "render/SceneInputs.hpp"

#include "pt/CaseTable.hpp"
#include "pt/PsiTable.hpp"
#include "pt/ScreenRegions.hpp"
#include "scene/TfTexels.hpp"
#include "vk/Upload.hpp"

#include <algorithm>
#include <bit>

namespace ptvk {

namespace sh = shared;

static constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
// The mesh's vertex and tet records, which the shaders read as uniform
// texel buffers (vk::BufferView says why).
static constexpr VkBufferUsageFlags kMeshRecords = VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT;

// Vertices as vec4: the position recentred in double then rounded to float,
// and the scalar normalised to the TF domain in double, u = (s - lo) / (hi -
// lo), then rounded once. A raw float scalar of 1e6 + x moves in steps of
// 1/16, so a range of 1 at that offset would reach the TF in 16 steps (the
// stress suite's "scalar offset 1e6, range 1"); PtFrame.tf_range maps u to
// the texture as the identity then.
static std::vector<float> device_vertices(const TetMesh& mesh, const glm::dvec3& origin, double lo, double hi,
                                          bool raw_scalars) {
    const std::vector<float> pos = to_device_positions(mesh, origin);
    const auto& sv = mesh.scalar();
    std::vector<float> v(mesh.vertex_count() * 4, 0.0f);
    const double inv_range = 1.0 / (hi - lo);
    for (std::size_t i = 0; i < mesh.vertex_count(); ++i) {
        for (int k = 0; k < 3; ++k) v[4 * i + k] = pos[3 * i + k];
        const double si = i < sv.size() ? sv[i] : 0.0;
        v[4 * i + 3] = static_cast<float>(raw_scalars ? si : (si - lo) * inv_range);
    }
    return v;
}

// Degenerate tets (a repeated vertex, or zero volume by the double-precision
// test the reference uses) are uploaded with all four ids equal: their
// projection is a point, so the classification discards them exactly.
// Classified in float, a flat tet seen from the side would get a thickness
// of rounding noise instead of zero (the stress suite's "only repeated-vertex
// tets" case).
static std::vector<Tet> device_tets(const TetMesh& mesh) {
    std::vector<Tet> out = mesh.tets;
    for (Tet& t : out)
        if (tet_degeneracy(mesh.positions, t) != Degeneracy::None) t = {t[0], t[0], t[0], t[0]};
    return out;
}

Result<SceneInputs> SceneInputs::create(const PassContext& ctx, const TetMesh& mesh, bool keep_tets) {
    SceneInputs in;
    const auto domain = tf_domain(mesh.scalar_range());
    in.scalar_lo_ = domain[0];
    in.scalar_hi_ = domain[1];
    in.local_bounds_ = {mesh.bounds().min - ctx.origin, mesh.bounds().max - ctx.origin};
    // The silhouette's screen regions depend on the image size alone.
    const ScreenRegions regions(ctx.scene->image.width, ctx.scene->image.height);
    in.region_scale_ = regions.frame_scale();
    in.region_last_ = regions.frame_last();
    vk::Device& dev = ctx.dev();
    std::vector<float> v = device_vertices(mesh, ctx.origin, in.scalar_lo_, in.scalar_hi_, ctx.mutant.raw_scalars);
    if (v.empty()) v.resize(4);  // a texel view holds one record at least
    PTVK_TRY(in.vertices_, vk::upload_buffer(dev, *ctx.pool, v.data(), v.size() * sizeof(float), kMeshRecords, "mesh"));
    PTVK_TRY(in.vertex_view_, vk::create_texel_view(dev, in.vertices_, VK_FORMAT_R32G32B32A32_SFLOAT, v.size() / 4,
                                                    "the mesh's vertices"));
    in.device_tets_ = device_tets(mesh);
    in.tet_diameter_ = tet_diameters(mesh.positions, in.device_tets_);
    in.keep_tets_ = keep_tets;
    if (keep_tets) in.tets_host_.resize(in.device_tets_.size());  // filled in place by upload_tets
    in.u_.resize(mesh.vertex_count());
    const auto& sv = mesh.scalar();
    for (std::size_t i = 0; i < in.u_.size(); ++i)
        in.u_[i] = i < sv.size() ? (sv[i] - in.scalar_lo_) / (in.scalar_hi_ - in.scalar_lo_) : 0.0;
    // The tets themselves are uploaded with the TF (write_descriptors), in
    // the order its transparency partition gives.
    const auto table = build_case_table();
    std::uint32_t words[84] = {};  // uvec4[21]
    std::copy(table.begin(), table.end(), words);
    PTVK_TRY(in.cases_, vk::upload_buffer(dev, *ctx.pool, words, sizeof(words), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                          "cases"));
    PTVK_TRY(in.frame_, vk::Buffer::create(dev, sizeof(sh::PtFrame), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                           vk::MemoryUse::Upload, "frame"));
    // Linear filtering of R32F (psi) and RGBA32F (TF) is optional in Vulkan:
    // without it the samplers would silently read garbage or nearest texels.
    for (auto [fmt, what] : {std::pair{VK_FORMAT_R32G32B32A32_SFLOAT, "RGBA32F (transfer function texture)"},
                             std::pair{VK_FORMAT_R32_SFLOAT, "R32F (psi table)"}}) {
        if (fmt == VK_FORMAT_R32_SFLOAT && !ctx.uses(RenderResource::Psi)) continue;
        VkFormatProperties fp{};
        vkGetPhysicalDeviceFormatProperties(dev.physical(), fmt, &fp);
        if (!(fp.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT))
            return Error{"'" + dev.info().name + "' cannot filter " + what +
                         " images linearly (VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT, optional in Vulkan); "
                         "PT needs it"};
    }
    PTVK_TRY(in.sampler_, vk::create_linear_clamp_sampler(dev));
    return in;
}

void SceneInputs::add_bindings(const PassContext& ctx, std::vector<vk::Binding>& out) {
    out.push_back({sh::BIND_VERTICES, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, kAllStages});
    out.push_back({sh::BIND_TETS, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, kAllStages});
    out.push_back({sh::BIND_CASES, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kAllStages});
    out.push_back({sh::BIND_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kAllStages});
    out.push_back({sh::BIND_TF, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kAllStages});
    out.push_back({sh::BIND_TF_OPAQUE, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kAllStages});
    if (ctx.uses(RenderResource::Psi)) out.push_back({sh::BIND_PSI, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kAllStages});
}

Result<void> SceneInputs::write_descriptors(const PassContext& ctx, vk::DescriptorSet& set) {
    PTVK_CHECK_OK(set_transfer_function(ctx, &set, ctx.scene->tf));
    if (ctx.uses(RenderResource::Psi)) {
        // A one-texel stand-in until a frame reads the table (need_psi_table):
        // a TF of one tau, or of small, close optical depths, never does.
        const float one = 1.0f;
        PTVK_TRY(psi_texture_, vk::Image::create(ctx.dev(),
                                                 {VK_IMAGE_TYPE_2D, VK_FORMAT_R32_SFLOAT, 1, 1,
                                                  VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT},
                                                 "psi_table"));
        PTVK_CHECK_OK(vk::upload_image(ctx.dev(), *ctx.pool, psi_texture_, &one, sizeof(one),
                                       VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL));
        set.write_sampled_image(sh::BIND_PSI, psi_texture_.view(), sampler_);
    }
    const VkDescriptorType ub = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    set.write_texel_buffer(sh::BIND_VERTICES, vertex_view_);
    set.write_buffer(sh::BIND_CASES, ub, cases_);
    set.write_buffer(sh::BIND_FRAME, ub, frame_);
    return success();
}

Result<void> SceneInputs::need_psi_table(const PassContext& ctx, vk::DescriptorSet& set) {
    if (psi_table_ready_) return success();
    PTVK_CHECK_OK(upload_psi(ctx));
    set.write_sampled_image(sh::BIND_PSI, psi_texture_.view(), sampler_);
    psi_table_ready_ = true;
    return success();
}

Result<void> SceneInputs::upload_psi(const PassContext& ctx) {
    const PsiTable psi(ctx.scene->render.psi_size);
    const std::uint32_t n = psi.size();
    PTVK_TRY(psi_texture_, vk::Image::create(ctx.dev(),
                                             {VK_IMAGE_TYPE_2D, VK_FORMAT_R32_SFLOAT, n, n,
                                              VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT},
                                             "psi_table"));
    // Row-major [front][back]: image row y = front, column x = back, exactly
    // as fan_common.glsl samples it (PTINT transposes this, which the stress
    // suite's psi_transposed mutant reproduces).
    std::vector<float> texels = psi.data();
    if (ctx.mutant.psi_transposed)
        for (std::uint32_t i = 0; i < n; ++i)
            for (std::uint32_t j = 0; j < n; ++j) texels[std::size_t(i) * n + j] = psi.at(j, i);
    return vk::upload_image(ctx.dev(), *ctx.pool, psi_texture_, texels.data(), texels.size() * sizeof(float),
                            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
}

Result<void> SceneInputs::set_transfer_function(const PassContext& ctx, vk::DescriptorSet* set,
                                                const TransferFunction& tf) {
    vk::Device& dev = ctx.dev();
    const TfTexels t = sample_tf_texels(tf, scalar_lo_, scalar_hi_);
    const std::uint32_t n = t.count();
    if (!tf_texture_.handle() || tf_texture_.width() != n) {
        PTVK_TRY(tf_texture_, vk::Image::create(dev,
                                                {VK_IMAGE_TYPE_1D, VK_FORMAT_R32G32B32A32_SFLOAT, n, 1,
                                                 VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT},
                                                "transfer_function"));
        if (set) set->write_sampled_image(sh::BIND_TF, tf_texture_.view(), sampler_);
    }
    // The zero-opacity runs of exactly these texels, for the classification.
    const VkDeviceSize runs_bytes = t.opaque_prefix.size() * 4;
    if (!tf_opaque_.handle() || tf_opaque_.size() != runs_bytes) {
        // The previous frame's classification may still read the old buffer.
        if (tf_opaque_.handle()) dev.wait_idle();
        PTVK_TRY(tf_opaque_, vk::Buffer::create(dev, runs_bytes, kStorage, vk::MemoryUse::Upload, "transfer_function"));
        if (set) set->write_buffer(sh::BIND_TF_OPAQUE, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, tf_opaque_);
    }
    tf_opaque_.write(t.opaque_prefix.data(), runs_bytes);
    tf_cull_ = ctx.scene->render.cull_transparent && t.opaque_prefix.back() < n;
    TetPartition partition;
    if (ctx.scene->render.cull_transparent) {
        partition = partition_transparent_tets(device_tets_, u_, t);
    } else {
        partition.order.resize(device_tets_.size());
        for (std::uint32_t i = 0; i < partition.order.size(); ++i) partition.order[i] = i;
        partition.candidates = static_cast<std::uint32_t>(device_tets_.size());
    }
    if (!tets_.handle() || partition.order != partition_.order) PTVK_CHECK_OK(upload_tets(ctx, set, std::move(partition)));
    else partition_ = std::move(partition);
    tf_constant_tau_ = tf_constant_ = true;
    for (std::uint32_t i = 0; i < n; ++i) {
        tf_constant_tau_ = tf_constant_tau_ && t.rgba[4 * i + 3] == t.rgba[3];
        for (int c = 0; c < 3; ++c) tf_constant_ = tf_constant_ && t.rgba[4 * i + c] == t.rgba[c];
    }
    tf_constant_ = tf_constant_ && tf_constant_tau_;
    segment_bounds_ = segment_depth_bounds(device_tets_, std::span(partition_.order).first(partition_.candidates), u_,
                                           tet_diameter_, t, tf.opacity_scale);
    std::copy_n(t.rgba.begin(), 4, tf_first_texel_.begin());
    tf_ = tf;
    return vk::upload_image(dev, *ctx.pool, tf_texture_, t.rgba.data(), t.rgba.size() * sizeof(float),
                            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
}

Result<void> SceneInputs::upload_tets(const PassContext& ctx, vk::DescriptorSet* set, TetPartition partition) {
    std::vector<Tet> tets(device_tets_.size());
    for (std::size_t i = 0; i < tets.size(); ++i) tets[i] = device_tets_[partition.order[i]];
    // The previous frame may still read the old buffer (the explorer's TF edits).
    if (tets_.handle()) ctx.dev().wait_idle();
    const std::size_t records = std::max<std::size_t>(tets.size(), 1);  // a texel view holds one at least
    if (tets.empty()) tets.push_back({0, 0, 0, 0});                       // never classified: count 0
    PTVK_TRY(vk::Buffer buffer,
             vk::upload_buffer(ctx.dev(), *ctx.pool, tets.data(), records * sizeof(Tet), kMeshRecords, "mesh"));
    PTVK_TRY(vk::BufferView view,
             vk::create_texel_view(ctx.dev(), buffer, VK_FORMAT_R32G32B32A32_UINT, records, "the mesh's tets"));
    // Only now, both made: the old view goes before its buffer.
    tet_view_ = std::move(view);
    tets_ = std::move(buffer);
    tets.resize(device_tets_.size());
    if (set) set->write_texel_buffer(sh::BIND_TETS, tet_view_);
    // The indexed draw's CPU half reads these in place: same size, same storage.
    if (keep_tets_) {
        tets_host_.resize(tets.size());
        std::copy(tets.begin(), tets.end(), tets_host_.begin());
    }
    partition_ = std::move(partition);
    return success();
}

static void put_matrix(sh::mat4& dst, const glm::dmat4& src) {
    for (int c = 0; c < 4; ++c) dst.c[c] = {float(src[c][0]), float(src[c][1]), float(src[c][2]), float(src[c][3])};
}

sh::PtFrame SceneInputs::frame_constants(const PassContext& ctx, const CameraState& cam) const {
    const Scene& scene = *ctx.scene;
    sh::PtFrame f{};
    put_matrix(f.view, cam.view);
    put_matrix(f.proj, cam.proj);
    put_matrix(f.view_proj, cam.proj * cam.view);
    f.eye_ortho = {float(cam.eye.x), float(cam.eye.y), float(cam.eye.z), cam.ortho ? 1.0f : 0.0f};
    // Scalars arrive normalised to [0, 1] of the TF domain (device_vertices);
    // the raw_scalars mutant uploads them raw and normalises here, in float.
    f.tf_range = ctx.mutant.raw_scalars
                     ? sh::vec4{float(scalar_lo_), float(1.0 / (scalar_hi_ - scalar_lo_)), float(tf_.opacity_scale), 0.0f}
                     : sh::vec4{0.0f, 1.0f, float(tf_.opacity_scale), 0.0f};
    f.tf_texcoord = {float(double(tf_.resolution - 1) / tf_.resolution), float(0.5 / tf_.resolution), 0.0f, 0.0f};
    f.tf_constant = {tf_first_texel_[0], tf_first_texel_[1], tf_first_texel_[2], tf_first_texel_[3]};
    // Transparent tets: a margin of one texel (classify_common.glsl).
    f.tf_cull = {float(tf_.resolution - 1), 0.0f, 1.0f, 0.0f};
    f.vertex_count = ctx.vertex_count;
    f.tet_count = ctx.tet_count;
    f.classified_count = classified_count();
    f.grid_width = ctx.grid_w;
    f.grid_shift = static_cast<std::uint32_t>(std::countr_zero(ctx.grid_w));
    f.visible_count = 0;
    f.psi_size = scene.render.psi_size;
    f.clip_planes = {float(cam.near_plane), float(cam.far_plane), 0.0f, 0.0f};
    f.pixel_ray = {float(2.0 / scene.image.width), float(2.0 / scene.image.height), 0.0f, 0.0f};
    f.subpixel_steps = 1u << std::min(ctx.dev().limits().subPixelPrecisionBits, 16u);
    f.region_scale = region_scale_;
    f.region_last = region_last_;
    if (!cam.ortho)
        f.ray_offset = {float(cam.proj[2][0]), float(cam.proj[2][1]), float(1.0 / cam.proj[0][0]),
                        float(1.0 / cam.proj[1][1])};
    return f;
}

}  // namespace ptvk
