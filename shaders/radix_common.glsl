// Declarations shared by the GPU radix-sort kernels (engine/render/
// GpuRadixSorter.hpp). Two descriptor sets of one layout swap the in/out
// buffers between passes (ping-pong), so the kernels never branch on it.
#include "ptvk_shared.h"

layout(std430, set = 0, binding = RADIX_BIND_KEYS_IN) readonly buffer KeysIn { uint keys_in[]; };
layout(std430, set = 0, binding = RADIX_BIND_VALS_IN) readonly buffer ValsIn { uint vals_in[]; };
layout(std430, set = 0, binding = RADIX_BIND_KEYS_OUT) writeonly buffer KeysOut { uint keys_out[]; };
layout(std430, set = 0, binding = RADIX_BIND_VALS_OUT) writeonly buffer ValsOut { uint vals_out[]; };
layout(std430, set = 0, binding = RADIX_BIND_HIST) buffer Hist { uint hist[]; };
layout(std430, set = 0, binding = RADIX_BIND_STATE) buffer State { uint state[]; };
layout(push_constant) uniform Push { PtRadixPush pc; };

uint radix_digit(uint key) { return (key >> pc.shift) & (RADIX_BINS - 1u); }
