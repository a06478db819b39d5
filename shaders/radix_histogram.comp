#version 460
// Radix pass, step 1 (reduce): the digit histogram of one tile of
// RADIX_TILE keys, stored digit-major (hist[digit * tiles + tile]) so that one
// exclusive scan over the whole array gives every (digit, tile) its first
// output position.
#extension GL_GOOGLE_include_directive : require
#include "radix_common.glsl"
layout(local_size_x = RADIX_WG) in;

shared uint local_hist[RADIX_BINS];

void main() {
    const uint t = gl_LocalInvocationIndex;
    for (uint d = t; d < RADIX_BINS; d += RADIX_WG) local_hist[d] = 0u;
    barrier();
    const uint base = gl_WorkGroupID.x * RADIX_TILE;
    for (uint it = 0u; it < RADIX_ITEMS; ++it) atomicAdd(local_hist[radix_digit(keys_in[base + it * RADIX_WG + t])], 1u);
    barrier();
    for (uint d = t; d < RADIX_BINS; d += RADIX_WG) hist[d * pc.tiles + gl_WorkGroupID.x] = local_hist[d];
}
