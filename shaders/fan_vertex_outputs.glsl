// What both fan draws' vertex stages (fan_vertex.glsl, fan_indexed_vertex.glsl)
// hand the fragment stage (fan_common.glsl), their specialisation and the
// raster-only baseline's capture, then the near-plane path's vertices.
layout(location = 0) out vec4 v_ray;             // (sf, sb * r, A, r), see fan_vertex.glsl
layout(location = 1) flat out uint v_near_tet;    // class 5: the tet to ray-cast, else PT_NO_NEAR_TET
layout(constant_id = 0) const bool NEAR_PATH = false;  // see fan_common.glsl
#if PT_CAPTURE
// Raster-only baseline (benchmarks): every vertex id's clip position, so the
// same triangles can be redrawn with trivial shaders.
layout(std430, set = 0, binding = BIND_CAPTURE) writeonly buffer Capture { vec4 captured[]; };
#endif

#include "near_plane_corner.glsl"
