// The per-frame uniform block (PtFrame in ptvk_shared.h, checked in
// engine/pt/SharedLayout.hpp) at binding PT_FRAME_BINDING of set 0.
layout(std140, set = 0, binding = PT_FRAME_BINDING) uniform Frame {
    mat4 view;
    mat4 proj;
    vec4 eye_ortho;
    vec4 tf_range;
    uint tet_count;
    uint grid_width;
    uint visible_count;
    uint psi_size;
    vec4 clip_planes;
    mat4 view_proj;
    vec4 pixel_ray;
    vec4 ray_offset;
    vec4 tf_texcoord;
    vec4 tf_cull;
    uint vertex_count;
    uint classified_count;
    uint grid_shift;
    uint subpixel_steps;
    vec4 tf_constant;
    vec4 region_scale;
    vec4 region_last;
} frame;
