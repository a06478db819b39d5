// GridDraw: the full-grid draws of the passes that run one fragment per
// texel of the classification grid (ClassifyPass: one per tet;
// DrawRecordPass: one per draw position): a full-screen triangle
// (shaders/classify.vert) over the first `rows` rows, writing colour
// attachments in GENERAL layout whose every read texel it writes.
#pragma once

#include "render/PassContext.hpp"

#include <cstdint>
#include <span>

namespace ptvk {

void record_grid_draw(VkCommandBuffer cmd, std::span<const VkImageView> attachments, std::uint32_t width,
                      std::uint32_t rows, VkPipeline pipeline, const SharedSet& set);

}  // namespace ptvk
