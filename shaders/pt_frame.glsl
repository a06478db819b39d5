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

// Whether the frame's projection is orthographic. Choose with it by a
// select between two values already computed, never by a branch (an `if`,
// or a ?: whose sides are not plain variables, which glslang compiles as
// one): lavapipe (Mesa 22.3) inlines the uniforms that a branch condition
// depends on alone, and compiles the shader again each time its
// descriptors are bound, every frame, keeping each copy (the
// classification's branch: 1.1 MB and 2.5 ms a frame on Spx at 64², 93 ms
// with Mesa's disk cache off, 5-6 ms of W1's classify stage). llvmpipe
// runs both sides of a branch anyway. A branch that
// survives Mesa's own if-to-select pass grows the heap a frame, which
// tests/unit/test_frame_heap.cpp checks in each pass configuration.
bool frame_is_ortho() { return frame.eye_ortho.w > 0.5; }
