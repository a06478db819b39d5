// Declarations shared by the PT shaders. Binding numbers and the record
// encoding come from ptvk_shared.h (also compiled as C++).
#extension GL_GOOGLE_include_directive : require
#include "ptvk_shared.h"

// The mesh as uniform texel buffers: a texelFetch is one load per lane on
// llvmpipe, where a storage-buffer read at a per-lane index is a loop over
// the lanes with a branch per lane and component (vk::BufferView).
layout(set = 0, binding = BIND_VERTICES) uniform samplerBuffer vertex_records;  // (x, y, z, s) per vertex
layout(set = 0, binding = BIND_TETS) uniform usamplerBuffer tet_records;       // 4 vertex ids per tet
vec4 mesh_vertex(uint v) { return texelFetch(vertex_records, int(v)); }
uvec4 mesh_tet(uint t) { return texelFetch(tet_records, int(t)); }
#define PT_FRAME_BINDING BIND_FRAME
#include "pt_frame.glsl"

// View depth of a point: its distance in front of the eye along the view axis.
float view_depth(vec3 x) { return -(frame.view * vec4(x, 1.0)).z; }

// Clip w of a point: the last row of view_proj.
float clip_w(vec3 x) {
    const mat4 m = frame.view_proj;
    return m[0][3] * x.x + m[1][3] * x.y + m[2][3] * x.z + m[3][3];
}

vec3 vertex_position(uint v) { return mesh_vertex(v).xyz; }

// A scalar as the TF's normalised coordinate u in [0, 1]; the TF texture
// is read at texel coordinate u * (N - 1) (engine/scene/TfTexels.hpp).
float tf_u(float s) { return clamp((s - frame.tf_range.x) * frame.tf_range.y, 0.0, 1.0); }

// A tet's texel in the classification grid, grid_width = 2^grid_shift wide:
// a mask and a shift (an integer division by a uniform is a scalar loop per
// lane on llvmpipe, in every fan vertex).
ivec2 tet_texel(uint tet) { return ivec2(int(tet & (frame.grid_width - 1u)), int(tet >> frame.grid_shift)); }

uint case_class(uint word) { return word & PT_CLASS_MASK; }
// Vertex k (0..3 = a, b, c, d) of the case permutation.
uint case_vertex(uint word, uint k) { return (word >> (PT_ORDER_SHIFT + 2u * k)) & 3u; }

// Element k (0..3) of v by selects: a vector or local array indexed by a
// per-lane value is a gather lane by lane on llvmpipe.
uint pick(uvec4 v, uint k) { return k < 2u ? (k == 0u ? v.x : v.y) : (k == 2u ? v.z : v.w); }

// The 2D cross product [u x v] (twice the signed area of the triangle 0 u v).
float cross2(vec2 u, vec2 v) { return u.x * v.y - u.y * v.x; }

// Unit roundoff of float (2^-24): rounding thresholds are multiples of it.
const float PT_FLOAT_EPS = 5.9604645e-8;

// Sentinel of the flat tet-id varying: a regular fan fragment.
const uint PT_NO_NEAR_TET = 0xffffffffu;
