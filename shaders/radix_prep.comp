#version 460
// Radix prep: float sort keys (the classification's R32F key image, copied
// row by row into a buffer) -> uint images whose ASCENDING order is the
// back-to-front (DESCENDING float) order, with values = tet ids. This is
// RadixSorter::descending_bits (engine/pt/Sorter.cpp) bit for bit: -0.0 is
// first made +0.0 so the two tie, as in every exact CPU sorter. NaN keys
// (discarded tets) and the padding up to whole tiles become
// RADIX_DISCARD_KEY, larger than any finite image, so a stable sort leaves
// them at the end and the visible tets are exactly the first state[0].
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_GOOGLE_include_directive : require
#include "radix_common.glsl"
layout(local_size_x = RADIX_WG) in;

void main() {
    const uint i = gl_GlobalInvocationID.x;
    uint key = RADIX_DISCARD_KEY;
    bool visible = false;
    if (i < pc.n) {
        uint u = keys_in[i];
        // NaN from the bits: a float comparison could be folded away.
        visible = (u & 0x7FFFFFFFu) <= 0x7F800000u;
        if (visible) {
            if (u == 0x80000000u) u = 0u;
            u = (u & 0x80000000u) != 0u ? ~u : (u | 0x80000000u);
            key = ~u;
        }
    }
    if (i < pc.n_pad) {
        keys_out[i] = key;
        vals_out[i] = i;
    }
    // One atomic per subgroup, not per key.
    const uint count = subgroupAdd(visible ? 1u : 0u);
    if (subgroupElect() && count > 0u) atomicAdd(state[0], count);
}
