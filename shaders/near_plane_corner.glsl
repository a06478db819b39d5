// The near-plane path's vertices, shared by the fan draws' vertex stages
// (fan_vertex_outputs.glsl, fan_silhouette_vertex.glsl), which declare the
// output v_near_tet before including this file and write their other
// outputs themselves.
// Class 5 (a vertex in front of the near plane): slot 0..3 is a corner of
// the screen rectangle bounding the tet's part beyond the near plane, placed
// ON the near plane; the fragment stage intersects each pixel's ray with the
// tet. Projecting such a tet's vertices directly would flip them through
// the eye, which is why VTK drops these tets; here they are drawn exactly.
void near_plane_corner(uint tet, uint slot) {
    const uvec4 ids = mesh_tet(tet);
    const float zn = -frame.clip_planes.x;
    vec3 E[4];
    for (int i = 0; i < 4; ++i) E[i] = (frame.view * vec4(vertex_position(ids[i]), 1.0)).xyz;
    vec2 lo = vec2(1.0), hi = vec2(-1.0);
    bool any = false;
    for (int i = 0; i < 4; ++i) {
        if (E[i].z <= zn) {
            const vec4 c = frame.proj * vec4(E[i], 1.0);
            lo = min(lo, c.xy / c.w);
            hi = max(hi, c.xy / c.w);
            any = true;
        }
        for (int j = i + 1; j < 4; ++j) {
            if ((E[i].z - zn) * (E[j].z - zn) < 0.0) {
                const vec3 x = mix(E[i], E[j], (zn - E[i].z) / (E[j].z - E[i].z));
                const vec4 c = frame.proj * vec4(x, 1.0);
                lo = min(lo, c.xy / c.w);
                hi = max(hi, c.xy / c.w);
                any = true;
            }
        }
    }
    lo = clamp(lo, vec2(-1.0), vec2(1.0));
    hi = clamp(hi, vec2(-1.0), vec2(1.0));
    if (!any || hi.x <= lo.x || hi.y <= lo.y) lo = hi = vec2(2.0);  // nothing beyond the near plane
    const vec2 corner = vec2(slot == 1u || slot == 2u ? hi.x : lo.x, slot >= 2u ? hi.y : lo.y);
    // The fragment stage rebuilds each pixel's ray from gl_FragCoord.
    gl_Position = vec4(corner, 0.0, 1.0);
    v_near_tet = tet;
}

