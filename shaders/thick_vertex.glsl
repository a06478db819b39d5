// The thick vertex of a classified tet (Section 3.1): its thick segment as
// weights on the case's permuted vertices (A, B, C, D), and the fan draw's
// thick vertex made from it. Shared by the indexed draw's classification
// (classify_common.glsl, from the weights it has just computed) and the
// silhouette draw's record gather (draw_records.frag, from the weights it
// reads back out of PT_GEOM's parameters): one definition for both.
// Includers include pt_common.glsl first.

// The thick segment's two ends as weights on (A, B, C, D):
//   class 1: D to (la, lb, lc, 0); class 2: (1 - tab, tab, 0, 0) to (0, 0,
//   1 - tcd, tcd); class 3: D to (1 - tab, tab, 0, 0); class 4: A to B.
// `wabc`: class 1 (la, lb, lc), classes 2 and 3 (1 - tab, tab, 0); `tcd`:
// class 2.
void thick_weights(uint cls, vec3 wabc, float tcd, out vec4 w0, out vec4 w1) {
    const bool c1 = cls == 1u, c2 = cls == 2u, c3 = cls == 3u;
    const vec4 w_ab = vec4(wabc.x, wabc.y, 0.0, 0.0);
    w0 = c2 ? w_ab : (c1 || c3 ? vec4(0.0, 0.0, 0.0, 1.0) : vec4(1.0, 0.0, 0.0, 0.0));
    w1 = c1 ? vec4(wabc, 0.0) : c2 ? vec4(0.0, 0.0, 1.0 - tcd, tcd) : c3 ? w_ab : vec4(0.0, 1.0, 0.0, 0.0);
}

// X0, and dX = X1 - X0 from vertex differences, sum (w1_k - w0_k) (V_k -
// D) (the weight differences sum to 0), so that it carries eps * (tet
// size) rather than eps * (distance from the origin); the scalars s0, s1 at
// both ends. `from_positions`: the stress suite's mutant, dX as the
// difference of the two absolute end points.
void thick_segment(vec4 w0, vec4 w1, vec3 A, vec3 B, vec3 C, vec3 D, vec4 S, bool from_positions, out vec3 X0,
                   out vec3 dX, out float s0, out float s1) {
    X0 = w0.x * A + w0.y * B + w0.z * C + w0.w * D;
    const vec4 dw = w1 - w0;
    dX = from_positions ? (w1.x * A + w1.y * B + w1.z * C + w1.w * D) - X0
                        : dw.x * (A - D) + dw.y * (B - D) + dw.z * (C - D);
    s0 = dot(w0, S);
    s1 = dot(w1, S);
}

// The thick vertex exactly as fan_vertex.glsl makes it for slot 0: the
// front end's clip position and (sf, sb * r, A, r).
void thick_vertex(vec3 X0, vec3 dX, float s0, float s1, out vec4 thick_clip, out vec4 thick_ray) {
    const float dz = -(frame.view[0][2] * dX.x + frame.view[1][2] * dX.y + frame.view[2][2] * dX.z);
    const bool first_is_front = dz >= 0.0;
    const vec3 front = first_is_front ? X0 : X0 + dX, back = first_is_front ? X0 + dX : X0;
    thick_clip = frame.view_proj * vec4(front, 1.0);
    const float inv_wb = 1.0 / clip_w(back);
    const float r = thick_clip.w * inv_wb;
    const float sf = first_is_front ? s0 : s1, sb = first_is_front ? s1 : s0;
    thick_ray = vec4(sf, sb * r, abs(dz) * inv_wb, r);
}
