// C++ view of shaders/ptvk_shared.h with layout checks: the GLSL std140
// block "Frame" in pt_common.glsl must match PtFrame byte for byte.
#pragma once

#include "ptvk_shared.h"

#include <cstddef>

namespace ptvk {
using shared::PtFrame;
static_assert(sizeof(shared::mat4) == 64);
static_assert(offsetof(PtFrame, view) == 0);
static_assert(offsetof(PtFrame, proj) == 64);
static_assert(offsetof(PtFrame, eye_ortho) == 128);
static_assert(offsetof(PtFrame, tf_range) == 144);
static_assert(offsetof(PtFrame, tet_count) == 160);
static_assert(offsetof(PtFrame, grid_width) == 164);
static_assert(offsetof(PtFrame, visible_count) == 168);
static_assert(offsetof(PtFrame, psi_size) == 172);
static_assert(offsetof(PtFrame, clip_planes) == 176);
static_assert(offsetof(PtFrame, view_proj) == 192);
static_assert(offsetof(PtFrame, pixel_ray) == 256);
static_assert(offsetof(PtFrame, ray_offset) == 272);
static_assert(offsetof(PtFrame, tf_texcoord) == 288);
static_assert(offsetof(PtFrame, tf_cull) == 304);
static_assert(offsetof(PtFrame, vertex_count) == 320);
static_assert(offsetof(PtFrame, classified_count) == 324);
static_assert(offsetof(PtFrame, grid_shift) == 328);
static_assert(offsetof(PtFrame, subpixel_steps) == 332);
static_assert(offsetof(PtFrame, tf_constant) == 336);
static_assert(offsetof(PtFrame, region_scale) == 352);
static_assert(offsetof(PtFrame, region_last) == 368);
static_assert(sizeof(PtFrame) == 384);
static_assert(shared::PT_REGION_SHIFT >= shared::PT_ORDER_SHIFT + 8 && shared::PT_REGION_SHIFT + 4 * shared::PT_REGION_BITS <= 32,
              "the region range lies above the permutation, in the case word");
static_assert(shared::PT_CASE_COUNT == 81 && shared::PT_CASE_COUNT <= 21 * 4, "case table fits uvec4[21]");
static_assert(shared::PT_ORDER_SHIFT + 8 <= shared::PT_CASE_INDEX_SHIFT, "case word fields must not overlap");
static_assert((shared::PT_SLIVER_FAN & (shared::PT_CLASS_MASK | shared::PT_FAN_MASK << shared::PT_FAN_SHIFT)) == 0 &&
                  shared::PT_SLIVER_FAN < 1u << shared::PT_ORDER_SHIFT,
              "the sliver bit lies between the fan size and the permutation");
static_assert(shared::PT_SLIVER_FAN > shared::PT_COUNTER_SLOTS, "no counter slot the case image carries has the bit");
static_assert(shared::RADIX_TILE == shared::RADIX_WG * shared::RADIX_ITEMS);
static_assert(shared::RADIX_BINS == 1u << shared::RADIX_BITS && 32 % shared::RADIX_BITS == 0);
static_assert(shared::RADIX_BINS % shared::RADIX_WG == 0, "each invocation owns whole digits");
static_assert(sizeof(shared::PtRadixPush) == 32);
}  // namespace ptvk
