#version 460
// Opaque context geometry (a glTF's triangle meshes): drawn before the fans
// into colour and depth; vertices pulled from a buffer, recentred like the
// tet mesh so both share PtFrame's matrices.
#extension GL_GOOGLE_include_directive : require
#include "ptvk_shared.h"

layout(std430, set = 0, binding = BIND_OPAQUE_VERTICES) readonly buffer Vertices { vec4 vertex_data[]; };
#define PT_FRAME_BINDING BIND_FRAME
#include "pt_frame.glsl"

layout(location = 0) out vec3 v_position;
layout(location = 1) out vec3 v_normal;

void main() {
    const vec3 p = vertex_data[2 * gl_VertexIndex].xyz;
    v_position = p;
    v_normal = vertex_data[2 * gl_VertexIndex + 1].xyz;
    gl_Position = frame.view_proj * vec4(p, 1.0);
}
