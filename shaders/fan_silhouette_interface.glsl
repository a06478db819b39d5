// What the silhouette draw's vertex stage (fan_silhouette_vertex.glsl)
// hands its fragment stage (fan_common.glsl with PT_SILHOUETTE 1): the
// tet's fan in screen space, flat from the provoking vertex (the first of
// each of its triangles). The includer defines PT_SILHOUETTE_IO as
// "flat out" or "flat in".
//   v_thick      the thick vertex T: NDC x, y; h; its front scalar sf
//   v_thick_ray  T's other interpolants: sb * r, A, r (fan_vertex.glsl);
//                w unused
//   v_corner[k]  outline corner k of the fan: NDC minus T's, h, scalar
//   v_inv_area   1 / [corner k x corner k+1], the inverse doubled signed
//                area of piece k (T, corner k, corner k+1 mod 4); 0 for a
//                piece the class does not have or of zero area
// h is 1 / w under perspective (screen-linear, the perspective-correct
// weight) and z_ndc under orthographic projection (w = 1).
layout(location = 0) PT_SILHOUETTE_IO vec4 v_thick;
layout(location = 1) PT_SILHOUETTE_IO vec4 v_thick_ray;
layout(location = 2) PT_SILHOUETTE_IO vec4 v_corner[4];
layout(location = 6) PT_SILHOUETTE_IO vec4 v_inv_area;
layout(location = 7) PT_SILHOUETTE_IO uint v_near_tet;  // class 5: the tet to ray-cast, else PT_NO_NEAR_TET
