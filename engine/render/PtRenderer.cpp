#include "render/PtRenderer.hpp"

#include "core/Timing.hpp"
#include "pt/SharedLayout.hpp"
#include "pt/Sorter.hpp"
#include "render/ClassifyPass.hpp"
#include "render/ColorTarget.hpp"
#include "render/DrawRecordPass.hpp"
#include "render/FanPass.hpp"
#include "render/OpaquePass.hpp"
#include "render/PassContext.hpp"
#include "render/SceneInputs.hpp"
#include "render/SortStage.hpp"
#include "scene/GltfScene.hpp"
#include "scene/SceneNames.hpp"
#include "vk/Check.hpp"
#include "vk/Commands.hpp"
#include "vk/Descriptors.hpp"
#include "vk/Pipeline.hpp"
#include "vk/Queries.hpp"
#include "vk/Sync.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <optional>

namespace ptvk {

namespace sh = shared;
using R = RenderResource;

// The renderer wires the passes of one scene: it declares the pass graph,
// creates each pass (which creates only the resources the graph uses),
// gathers their bindings into the one shared descriptor set, and records a
// frame as three submissions: classify (+ key copies), the device sort when
// there is one, and the draw (the silhouette's draw records, the opaque
// context, then the fans).
struct PtRenderer::Impl {
    Scene scene;
    PassContext ctx;
    std::unique_ptr<vk::CommandPool> pool;
    vk::Fence fence, fence_gather;
    VkCommandBuffer cmd_classify = VK_NULL_HANDLE, cmd_gather = VK_NULL_HANDLE, cmd_draw = VK_NULL_HANDLE;
    std::unique_ptr<vk::TimestampQueries> queries;

    std::optional<SceneInputs> inputs;
    std::optional<ClassifyPass> classify;
    std::unique_ptr<SortStage> sort;
    std::optional<DrawRecordPass> records;
    std::optional<OpaquePass> opaque;
    std::optional<FanPass> fans;
    std::optional<ColorTarget> target;

    vk::DescriptorSetLayout set_layout;
    std::unique_ptr<vk::DescriptorSet> set;
    vk::PipelineLayout layout;
    SharedSet shared_set;

    FanDrawList last_list;
    bool color_valid = false;
    std::vector<PassInfo> pass_infos;

    Result<void> check_limits(const TetMesh& mesh);
    void declare(bool opaque_context);
    Result<void> create_passes(const TetMesh& mesh, const GltfScene* context);
    Result<void> create_descriptors();
    Result<void> create_pipelines();
    Result<void> build(const TetMesh& mesh, const GltfScene* context);
    Result<VkPipeline> fan_pipeline_for(const CameraState& cam, FrameStats& st);
    void submit_gather(std::uint32_t visible);
    Result<void> draw(VkPipeline fan_pipeline, FrameStats& st);
    void record_draw(VkCommandBuffer cmd, VkPipeline fan_pipeline);
};

// The classification grid, the texel-buffer and storage-buffer sizes and
// the index-stream draws' vertex ids bound the mesh a device can render.
Result<void> PtRenderer::Impl::check_limits(const TetMesh& mesh) {
    vk::Device& dev = ctx.dev();
    const std::uint32_t tet_count = ctx.tet_count;
    const std::uint32_t max_dim = dev.limits().maxImageDimension2D;
    // A power of two wide (the shaders find a tet's texel by a shift and a
    // mask), at least sqrt(tets) and at most the widest power of two the
    // device allows.
    const std::uint32_t widest = std::bit_floor(max_dim);
    ctx.grid_w = std::min(widest, std::bit_ceil(static_cast<std::uint32_t>(std::ceil(std::sqrt(double(tet_count))))));
    ctx.grid_w = std::max(ctx.grid_w, 1u);
    ctx.grid_h = (tet_count + ctx.grid_w - 1) / ctx.grid_w;
    if (ctx.grid_h > max_dim)
        return Error{"the mesh has " + std::to_string(tet_count) + " tets, more than the " +
                     std::to_string(std::uint64_t(widest) * max_dim) + " a " + std::to_string(widest) + " x " +
                     std::to_string(max_dim) + " classification image holds"};
    const std::string sizes =
        "the mesh (" + std::to_string(tet_count) + " tets, " + std::to_string(mesh.vertex_count()) + " vertices) ";
    // The tet and vertex records are uniform texel buffers, one texel each.
    const VkDeviceSize max_texels = dev.limits().maxTexelBufferElements;
    if (tet_count > max_texels || mesh.vertex_count() > max_texels)
        return Error{sizes + "has more records than the " + std::to_string(max_texels) + " texels '" +
                     dev.info().name + "' holds in one texel buffer (maxTexelBufferElements)"};
    // The silhouette's draw records keep the class in the top bits of a
    // vertex id (draw_records.frag).
    if (ctx.draw == DrawPath::Silhouette && mesh.vertex_count() >= (std::uint64_t(1) << sh::PT_RECORD_CLASS_SHIFT))
        return Error{sizes + "has " + std::to_string(mesh.vertex_count()) +
                     " vertices, more than the silhouette draw's records hold (2^30); use render.draw = \"indexed\""};
    // The per-tet storage buffers (the pulled draw's order, the device
    // sort's keys) are 4 bytes a tet; the raster baseline's capture 16 a
    // vertex id.
    const VkDeviceSize max_range = dev.limits().maxStorageBufferRange;
    const std::uint64_t ids = FanPass::vertex_ids(ctx.draw, ctx.vertex_count, tet_count);
    if (VkDeviceSize(tet_count) * 4 > max_range || (scene.render.raster_baseline && ids * 16 > max_range))
        return Error{sizes + "needs storage buffers larger than the " + std::to_string(max_range) +
                     "-byte maxStorageBufferRange of '" + dev.info().name + "'"};
    if (ctx.indexed() && ids > dev.limits().maxDrawIndexedIndexValue)
        return Error{sizes + "needs " + std::to_string(ids) + " vertex ids in the " + draw_path_name(ctx.draw) +
                     " fan draw, more than the " + std::to_string(dev.limits().maxDrawIndexedIndexValue) + " '" +
                     dev.info().name + "' allows; use render.draw = \"" +
                     (ctx.draw == DrawPath::Silhouette ? "indexed\" or \"pull\"" : "pull\"")};
    return success();
}

// The pass graph of this scene: what the passes declare is all that exists.
void PtRenderer::Impl::declare(bool opaque_context) {
    const bool gpu_sort = scene.render.sort == kGpuRadixSpec;
    ctx.mapped_readback = !gpu_sort && scene.render.mapped_readback &&
                          vk::linear_attachments_mappable(ctx.dev(), VK_FORMAT_R32_SFLOAT, ctx.grid_w, ctx.grid_h) &&
                          vk::linear_attachments_mappable(ctx.dev(), VK_FORMAT_R32_UINT, ctx.grid_w, ctx.grid_h);
    ctx.graph.add(ClassifyPass::declare(ctx.draw));
    SortStage::declare(ctx.graph, gpu_sort, ctx.draw, ctx.mapped_readback);
    if (ctx.draw == DrawPath::Silhouette) ctx.graph.add(DrawRecordPass::declare());
    // Opaque context geometry first: the fans blend over it and are cut by
    // its depth per fragment.
    if (opaque_context) ctx.graph.add(OpaquePass::declare());
    FanPass::declare(ctx.graph, scene, ctx.draw, opaque_context);
    for (const PassDecl& p : ctx.graph.passes()) {
        PassInfo info{p.name, {}, {}};
        for (R r : p.reads) info.reads.emplace_back(resource_name(r));
        for (R r : p.writes) info.writes.emplace_back(resource_name(r));
        pass_infos.push_back(std::move(info));
    }
}

Result<void> PtRenderer::Impl::create_passes(const TetMesh& mesh, const GltfScene* context) {
    PTVK_TRY(inputs, SceneInputs::create(ctx, mesh, ctx.indexed()));
    PTVK_TRY(classify, ClassifyPass::create(ctx));
    PTVK_TRY(sort, SortStage::create(ctx, inputs->host_tets()));
    if (ctx.uses(R::DrawRecords)) {
        PTVK_TRY(records, DrawRecordPass::create(ctx));
    }
    if (ctx.uses(R::OpaqueDepth)) {
        PTVK_TRY(opaque, OpaquePass::create(ctx, *context));
    }
    PTVK_TRY(fans, FanPass::create(ctx));
    PTVK_TRY(target, ColorTarget::create(ctx));
    return success();
}

// One descriptor set holds the bindings of the created passes only.
Result<void> PtRenderer::Impl::create_descriptors() {
    std::vector<vk::Binding> bindings;
    SceneInputs::add_bindings(ctx, bindings);
    classify->add_bindings(bindings);
    sort->add_bindings(ctx, bindings);
    if (records) records->add_bindings(bindings);
    if (opaque) OpaquePass::add_bindings(bindings);
    fans->add_bindings(ctx, bindings);
    PTVK_TRY(set_layout, vk::create_set_layout(ctx.dev(), bindings));
    PTVK_TRY(auto ds, vk::DescriptorSet::create(ctx.dev(), set_layout, bindings));
    set = std::make_unique<vk::DescriptorSet>(std::move(ds));
    PTVK_CHECK_OK(inputs->write_descriptors(ctx, *set));
    classify->write_descriptors(*set);
    sort->write_descriptors(ctx, *set);
    if (records) records->write_descriptors(*set);
    if (opaque) opaque->write_descriptors(*set);
    fans->write_descriptors(ctx, *set);
    return success();
}

Result<void> PtRenderer::Impl::create_pipelines() {
    VkDescriptorSetLayout layouts[] = {set_layout};
    // The opaque pass pushes each mesh's base colour.
    PTVK_TRY(layout, vk::create_pipeline_layout(ctx.dev(), layouts, opaque ? OpaquePass::kPushBytes : 0u));
    shared_set = {set->handle(), layout};
    PTVK_CHECK_OK(classify->create_pipeline(ctx, layout, inputs->tf_cull()));
    if (records) PTVK_CHECK_OK(records->create_pipeline(ctx, layout));
    PTVK_CHECK_OK(fans->create_pipelines(ctx, layout, target->format(), *inputs));
    if (opaque) PTVK_CHECK_OK(opaque->create_pipeline(ctx, layout, target->format()));
    return success();
}

Result<void> PtRenderer::Impl::build(const TetMesh& mesh, const GltfScene* context) {
    ctx.tet_count = static_cast<std::uint32_t>(mesh.tet_count());
    ctx.vertex_count = static_cast<std::uint32_t>(mesh.vertex_count());
    // The device sort builds its draw commands on the device: it pulls.
    ctx.draw = scene.render.sort == kGpuRadixSpec ? DrawPath::Pull : scene.render.draw;
    ctx.origin = ctx.mutant.no_recentre ? glm::dvec3(0.0) : mesh.bounds().center();
    PTVK_CHECK_OK(check_limits(mesh));
    declare(context && !context->meshes.empty());
    PTVK_TRY(auto p, vk::CommandPool::create(ctx.dev()));
    pool = std::make_unique<vk::CommandPool>(std::move(p));
    ctx.pool = pool.get();
    PTVK_TRY(fence, vk::create_fence(ctx.dev()));
    PTVK_TRY(fence_gather, vk::create_fence(ctx.dev()));
    PTVK_CHECK_OK(create_passes(mesh, context));
    PTVK_CHECK_OK(create_descriptors());
    PTVK_CHECK_OK(create_pipelines());
    // The scene's own TF: a psi table it reads is built here, with the rest
    // of the set-up, not inside the first frame's time (a later TF that
    // needs it gets it on its first frame).
    if (fans->reads_psi_table(fans->tf_variant_bits(*inputs))) PTVK_CHECK_OK(inputs->need_psi_table(ctx, *set));
    PTVK_TRY(cmd_classify, pool->allocate());
    PTVK_TRY(cmd_gather, pool->allocate());
    PTVK_TRY(cmd_draw, pool->allocate());
    PTVK_TRY(auto q, vk::TimestampQueries::create(ctx.dev(), 6));
    queries = std::make_unique<vk::TimestampQueries>(std::move(q));
    return success();
}

// ------------------------------------------------------------------ frame

// The silhouette's draw records, gathered in the order the sort wrote, in a
// submission of their own: the CPU writes the index stream meanwhile
// (SortStage::draw_list). Its fence is waited on after the draw's.
void PtRenderer::Impl::submit_gather(std::uint32_t visible) {
    VkCommandBuffer cmd = cmd_gather;
    PTVK_VK_CHECK(vkResetCommandBuffer(cmd, 0));
    vk::begin_commands(cmd);
    queries->reset(cmd, 4, 2);
    queries->write(cmd, 4, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT);
    records->record(cmd, shared_set, visible);
    queries->write(cmd, 5, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT);
    vk::end_commands(cmd);
    vk::submit(ctx.dev(), cmd, fence_gather);
}

// The fan pipeline of the frame's classes and camera. Before the gather's
// submission: the psi table, where a new TF first needs it, changes the
// set, and no command that uses it may be pending (the last frame's are
// done, submit_and_wait).
Result<VkPipeline> PtRenderer::Impl::fan_pipeline_for(const CameraState& cam, FrameStats& st) {
    const std::uint32_t variant = fans->frame_variant(cam, st.per_class[5], *inputs);
    PTVK_TRY(VkPipeline fan_pipeline, fans->pipeline_for(ctx, variant));
    if (fans->reads_psi_table(variant)) PTVK_CHECK_OK(inputs->need_psi_table(ctx, *set));
    st.draw_variant = fans->variant_name(variant);
    return fan_pipeline;
}

// The frame's draw list, then its draw submission.
Result<void> PtRenderer::Impl::draw(VkPipeline fan_pipeline, FrameStats& st) {
    PTVK_TRY(last_list, sort->draw_list(ctx, st));
    VkCommandBuffer cmd = cmd_draw;
    PTVK_VK_CHECK(vkResetCommandBuffer(cmd, 0));
    vk::begin_commands(cmd);
    queries->reset(cmd, 2, 2);
    record_draw(cmd, fan_pipeline);
    vk::end_commands(cmd);
    st.draw_submit_ms = vk::submit_and_wait(ctx.dev(), cmd, fence);
    PTVK_TRY(st.draw_ms, queries->elapsed_ms(2, 3));
    return success();
}

void PtRenderer::Impl::record_draw(VkCommandBuffer cmd, VkPipeline fan_pipeline) {
    vk::image_barrier(cmd, target->image().handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                      VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, 0,
                      VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                      VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
    queries->write(cmd, 2, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT);
    if (opaque) opaque->record(cmd, *target, shared_set);
    fans->record(cmd, *target, shared_set, fan_pipeline, last_list);
    queries->write(cmd, 3, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT);
}

Result<FrameStats> PtRenderer::render(const CameraState& cam) {
    Impl& m = *impl_;
    FrameStats st;
    const auto t_frame = Clock::now();
    sh::PtFrame f = m.inputs->frame_constants(m.ctx, cam);
    m.inputs->write_frame(f);
    const bool tf_cull = m.inputs->tf_cull();
    PTVK_CHECK_OK(m.classify->prepare(m.ctx, tf_cull));

    // ---- submit 1: classify, then copy the keys out.
    VkCommandBuffer cmd = m.cmd_classify;
    PTVK_VK_CHECK(vkResetCommandBuffer(cmd, 0));
    vk::begin_commands(cmd);
    m.queries->reset(cmd, 0, 2);
    m.classify->record_setup(cmd);
    m.queries->write(cmd, 0, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT);
    const std::uint32_t classified = m.inputs->classified_count();
    st.classified = classified;
    m.classify->record(cmd, m.shared_set, classified, tf_cull);
    m.queries->write(cmd, 1, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT);
    m.classify->record_done(cmd);
    m.sort->record_copies(cmd, *m.classify, classified);
    vk::end_commands(cmd);
    st.classify_submit_ms = vk::submit_and_wait(m.ctx.dev(), cmd, m.fence);
    PTVK_TRY(st.classify_ms, m.queries->elapsed_ms(0, 1));

    // ---- the sort (a submission of its own on the device, or the CPU).
    // A frame that fails here leaves no list behind whose buffers the sort
    // may have replaced (the raster baseline redraws the last list).
    m.last_list = {};
    PTVK_CHECK_OK(m.sort->sort(m.ctx, *m.classify, classified, st, f));
    m.inputs->write_frame(f);
    PTVK_TRY(VkPipeline fan_pipeline, m.fan_pipeline_for(cam, st));

    // ---- submit 2 (the silhouette draw): the draw records' gather, while
    // the CPU writes the draw list; last: the opaque context, then the fans.
    if (m.records) m.submit_gather(st.visible);
    const Result<void> drawn = m.draw(fan_pipeline, st);
    if (m.records) vk::wait_fence(m.ctx.dev(), m.fence_gather);
    PTVK_CHECK_OK(drawn);
    if (m.records) {
        PTVK_TRY(st.gather_ms, m.queries->elapsed_ms(4, 5));
    }
    st.total_ms = ms_since(t_frame);
    st.draw_path = to_name(m.ctx.draw);
    m.color_valid = true;
    return st;
}

Result<double> PtRenderer::render_raster_baseline() {
    Impl& m = *impl_;
    if (!m.ctx.uses(R::Capture)) return Error{"the raster baseline needs render.raster_baseline = true in the scene"};
    if (!m.color_valid) return Error{"render_raster_baseline: call render() first"};
    if (m.fans->preintegrated()) PTVK_CHECK_OK(m.inputs->need_psi_table(m.ctx, *m.set));
    return m.fans->run_raster_baseline(m.ctx, *m.target, m.shared_set, m.last_list);
}

Result<std::vector<float>> PtRenderer::read_image() {
    Impl& m = *impl_;
    if (!m.color_valid) return Error{"read_image: nothing rendered yet"};
    m.color_valid = false;  // the image is now in TRANSFER_SRC; the next frame re-clears it
    return m.target->read(m.ctx);
}

Result<PtRenderer::Classification> PtRenderer::read_classification() {
    const Impl& m = *impl_;
    std::vector<float> geom, keys;
    PTVK_CHECK_OK(m.classify->read_back(m.ctx, geom, keys));
    // Back to mesh tet ids. A tet left out before the classification reads
    // as the classification writes a transparent tet: zero geometry, NaN key.
    Classification c;
    c.geom.assign(geom.size(), 0.0f);
    c.keys.assign(keys.size(), std::numeric_limits<float>::quiet_NaN());
    for (std::uint32_t i = 0; i < m.inputs->classified_count(); ++i) {
        const std::uint32_t t = m.inputs->mesh_tet(i);
        std::copy_n(geom.begin() + 4 * std::size_t(i), 4, c.geom.begin() + 4 * std::size_t(t));
        c.keys[t] = keys[i];
    }
    return c;
}

Result<void> PtRenderer::set_transfer_function(const TransferFunction& tf) {
    return impl_->inputs->set_transfer_function(impl_->ctx, impl_->set.get(), tf);
}
Sorter& PtRenderer::sorter() { return impl_->sort->sorter(); }
void PtRenderer::set_moving(bool moving) { impl_->sort->sorter().set_moving(moving); }
const std::vector<PassInfo>& PtRenderer::passes() const { return impl_->pass_infos; }
std::vector<std::string> PtRenderer::resource_names() const { return impl_->ctx.graph.used_names(); }
glm::dvec3 PtRenderer::origin() const { return impl_->ctx.origin; }
std::uint32_t PtRenderer::width() const { return impl_->scene.image.width; }
std::uint32_t PtRenderer::height() const { return impl_->scene.image.height; }

PtRenderer::PtRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
PtRenderer::~PtRenderer() {
    if (impl_ && impl_->ctx.device) impl_->ctx.device->wait_idle();
}

Result<std::unique_ptr<PtRenderer>> PtRenderer::create(vk::Device& device, const TetMesh& mesh, const Scene& scene,
                                                      const GltfScene* context, const PtMutant& mutant) {
    if (mesh.tet_count() == 0) return Error{"the mesh has no tets"};
    if (mesh.tet_count() > 0xffffffffull / 2) return Error{"too many tets for 32-bit indices"};
    auto impl = std::make_unique<Impl>();
    impl->scene = scene;
    impl->ctx.device = &device;
    impl->ctx.scene = &impl->scene;
    impl->ctx.mutant = mutant;
    PTVK_CHECK_OK(impl->build(mesh, context));
    return std::unique_ptr<PtRenderer>(new PtRenderer(std::move(impl)));
}

}  // namespace ptvk
