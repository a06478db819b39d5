#version 460
// Radix pass, step 3 (stable scatter). A tile of RADIX_TILE keys is split
// into one contiguous run per subgroup, read RADIX_ITEMS subgroup-widths at
// a time. Inside a subgroup, the lanes holding the same digit find each
// other with 8 ballots (one per digit bit: "warp-level multi-split", as in
// Onesweep, Adinets & Merrill 2022); a key's rank among them is the count
// of matching lower lanes, and the lowest matching lane bumps the
// subgroup's running count for that digit. After the tile, the per-
// subgroup counts are scanned per digit in subgroup order and offset by the
// tile's global base from radix_scan. Order inside a tile is therefore
// (subgroup, iteration, lane) = input order: the pass is stable.
//
// The subgroup size is whatever the device runs (gl_SubgroupSize: 8 on
// lavapipe, 32 or 64 on GPUs); the host sizes the shared table with
// MAX_SUBGROUPS = RADIX_WG / the device's minimum subgroup size and creates
// the pipeline with full subgroups required where the device allows it.
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_KHR_shader_subgroup_shuffle : require
#extension GL_GOOGLE_include_directive : require
#include "radix_common.glsl"
layout(local_size_x = RADIX_WG) in;
layout(constant_id = 0) const uint MAX_SUBGROUPS = 16u;

shared uint sg_count[MAX_SUBGROUPS * RADIX_BINS];

void main() {
    const uint t = gl_LocalInvocationIndex;
    const uint tile = gl_WorkGroupID.x;
    const uint sg = gl_SubgroupID, lane = gl_SubgroupInvocationID, width = gl_SubgroupSize;
    const uint subgroups = gl_NumSubgroups;
    for (uint i = t; i < subgroups * RADIX_BINS; i += RADIX_WG) sg_count[i] = 0u;
    barrier();

    uint k[RADIX_ITEMS], v[RADIX_ITEMS], rank[RADIX_ITEMS];
    const uint run = tile * RADIX_TILE + sg * RADIX_ITEMS * width;
    for (uint it = 0u; it < RADIX_ITEMS; ++it) {
        const uint idx = run + it * width + lane;
        k[it] = keys_in[idx];
        v[it] = vals_in[idx];
        const uint d = radix_digit(k[it]);
        uvec4 match = subgroupBallot(true);
        for (uint b = 0u; b < RADIX_BITS; ++b) {
            const bool bit = ((d >> b) & 1u) != 0u;
            const uvec4 ballot = subgroupBallot(bit);
            match &= bit ? ballot : ~ballot;
        }
        const uint leader = subgroupBallotFindLSB(match);
        uint before = 0u;
        if (lane == leader) {
            before = sg_count[sg * RADIX_BINS + d];
            sg_count[sg * RADIX_BINS + d] = before + subgroupBallotBitCount(match);
        }
        rank[it] = subgroupShuffle(before, leader) + subgroupBallotExclusiveBitCount(match);
        // The next iteration's leader may be another lane of this subgroup.
        subgroupMemoryBarrierShared();
        subgroupBarrier();
    }
    barrier();
    // Per digit: subgroup s starts after the same digit's keys of subgroups
    // 0..s-1 of this tile, and of all earlier tiles (hist, scanned).
    for (uint d = t; d < RADIX_BINS; d += RADIX_WG) {
        uint running = hist[d * pc.tiles + tile];
        for (uint s = 0u; s < subgroups; ++s) {
            const uint c = sg_count[s * RADIX_BINS + d];
            sg_count[s * RADIX_BINS + d] = running;
            running += c;
        }
    }
    barrier();
    for (uint it = 0u; it < RADIX_ITEMS; ++it) {
        const uint dst = sg_count[sg * RADIX_BINS + radix_digit(k[it])] + rank[it];
        keys_out[dst] = k[it];
        vals_out[dst] = v[it];
    }
}
