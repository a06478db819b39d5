#version 460
// After the sort: one indexed indirect draw per chunk of PT_FAN_CHUNK
// visible tets (the same commands the CPU path writes: SortStage::write_fan_commands).
// Visible tets are the first state[0] entries of the sorted order, so the
// list is compacted by construction; chunks past the end get zero indices
// and cost nothing.
#extension GL_GOOGLE_include_directive : require
#include "radix_common.glsl"
layout(local_size_x = 64) in;
layout(std430, set = 0, binding = RADIX_BIND_COMMANDS) writeonly buffer Commands { uint commands[]; };

void main() {
    const uint c = gl_GlobalInvocationID.x;
    if (c >= pc.chunks) return;
    commands[5u * c + 0u] = fan_chunk_index_count(c, state[0]);  // indexCount
    commands[5u * c + 1u] = 1u;                  // instanceCount
    commands[5u * c + 2u] = 0u;                  // firstIndex
    commands[5u * c + 3u] = fan_chunk_vertex_offset(c);  // vertexOffset
    commands[5u * c + 4u] = 0u;                  // firstInstance
}
