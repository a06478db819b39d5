#version 460
// Radix pass, step 2 (scan): exclusive prefix sum of hist[] in place, by
// one workgroup. Each invocation owns one contiguous run of entries: sum,
// scan the RADIX_SCAN_WG partial sums in shared memory, write. The array is
// 256 * n / RADIX_TILE entries (1/8 of the keys), so one workgroup is not
// the bottleneck of the sort.
#extension GL_GOOGLE_include_directive : require
#include "radix_common.glsl"
layout(local_size_x = RADIX_SCAN_WG) in;

shared uint partial[RADIX_SCAN_WG];

void main() {
    const uint t = gl_LocalInvocationIndex;
    const uint total = RADIX_BINS * pc.tiles;
    const uint per = (total + RADIX_SCAN_WG - 1u) / RADIX_SCAN_WG;
    const uint first = min(t * per, total), last = min(first + per, total);
    uint sum = 0u;
    for (uint i = first; i < last; ++i) sum += hist[i];
    partial[t] = sum;
    barrier();
    // Hillis-Steele inclusive scan of the partial sums.
    for (uint off = 1u; off < RADIX_SCAN_WG; off <<= 1u) {
        const uint add = t >= off ? partial[t - off] : 0u;
        barrier();
        partial[t] += add;
        barrier();
    }
    uint running = partial[t] - sum;
    for (uint i = first; i < last; ++i) {
        const uint c = hist[i];
        hist[i] = running;
        running += c;
    }
}
