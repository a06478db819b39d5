#version 460
// Simple two-sided diffuse shading with a headlight (the light at the eye),
// the material's base colour from a push constant. Opaque: alpha 1, so in
// the premultiplied image the background is hidden where a surface is.
#extension GL_GOOGLE_include_directive : require
#include "ptvk_shared.h"

#define PT_FRAME_BINDING BIND_FRAME
#include "pt_frame.glsl"
layout(push_constant) uniform Material { vec4 base_colour; } material;

layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 0) out vec4 out_color;

void main() {
    const vec3 to_eye_ortho = vec3(frame.view[0][2], frame.view[1][2], frame.view[2][2]);
    const vec3 to_eye_persp = frame.eye_ortho.xyz - v_position;
    const vec3 to_eye = frame_is_ortho() ? to_eye_ortho : to_eye_persp;  // a select (pt_frame.glsl)
    const float n_dot_l = abs(dot(normalize(v_normal), normalize(to_eye)));
    out_color = vec4(material.base_colour.rgb * (0.25 + 0.75 * n_dot_l), 1.0);
}
