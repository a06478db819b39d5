// Draw pass, fragment stage, shared by both colourings. Defines
// PT_PREINTEGRATED (0 or 1) before including this file.
#extension GL_GOOGLE_include_directive : require
#include "pt_common.glsl"

layout(set = 0, binding = BIND_TF) uniform sampler1D tf_texture;  // rgb colour, a = tau per world unit
#if PT_PREINTEGRATED
layout(set = 0, binding = BIND_PSI) uniform sampler2D psi_texture;  // x = back, y = front
#endif

layout(location = 0) in vec3 v_front;
layout(location = 1) in float v_sf;
layout(location = 2) in vec4 v_back_r;
layout(location = 3) in float v_sb_r;
layout(location = 4) flat in uint v_near_tet;
#ifndef PT_CONTEXT_DEPTH
#define PT_CONTEXT_DEPTH 0
#endif
#if PT_CONTEXT_DEPTH
// Depth of the opaque context geometry (drawn first, same camera).
layout(set = 0, binding = BIND_OPAQUE_DEPTH) uniform sampler2D opaque_depth;
#endif
// The near-plane path (class 5) is compiled in only when the frame has such
// tets: llvmpipe pays for its loops in every fragment otherwise.
layout(constant_id = 0) const bool NEAR_PATH = false;
layout(location = 0) out vec4 out_color;

// Texel centres: texel i holds the TF at u = i / (N - 1).
vec4 tf_lookup(float s) {
    const float n = frame.tf_range.w;
    const float u = clamp((s - frame.tf_range.x) * frame.tf_range.y, 0.0, 1.0);
    vec4 t = texture(tf_texture, (u * (n - 1.0) + 0.5) / n);
    t.a *= frame.tf_range.z;  // opacity scale
    return t;
}

// Exact ray / tet intersection for class-5 (near-plane) tets: the ray
// starts on the near plane at `origin` and goes along `dir` (unit length);
// returns false if it misses.
bool near_segment(uint tet, vec3 origin, vec3 dir, out vec3 xf, out vec3 xb, out float sf, out float sb) {
    const uvec4 ids = tets[tet];
    vec3 P[4];
    float S[4];
    for (int i = 0; i < 4; ++i) {
        P[i] = vertices[ids[i]].xyz;
        S[i] = vertices[ids[i]].w;
    }
    float t0 = 0.0, t1 = 3.0e38;
    for (int f = 0; f < 4; ++f) {
        // Face opposite vertex f, normal pointing away from it.
        const vec3 a = P[(f + 1) & 3], b = P[(f + 2) & 3], c = P[(f + 3) & 3];
        vec3 n = cross(b - a, c - a);
        if (dot(n, P[f] - a) > 0.0) n = -n;
        const float dn = dot(n, dir), dist = dot(n, a - origin);
        if (abs(dn) < 1e-30) {
            if (dist < 0.0) return false;
            continue;
        }
        const float t = dist / dn;
        if (dn > 0.0) t1 = min(t1, t);
        else t0 = max(t0, t);
    }
    if (!(t1 > t0)) return false;
    // Scalars by barycentric coordinates of the two end points.
    const float vol = dot(P[1] - P[0], cross(P[2] - P[0], P[3] - P[0]));
    if (abs(vol) < 1e-30) return false;
    float s_end[2];
    for (int k = 0; k < 2; ++k) {
        const vec3 x = origin + (k == 0 ? t0 : t1) * dir;
        const float w1 = dot(x - P[0], cross(P[2] - P[0], P[3] - P[0])) / vol;
        const float w2 = dot(P[1] - P[0], cross(x - P[0], P[3] - P[0])) / vol;
        const float w3 = dot(P[1] - P[0], cross(P[2] - P[0], x - P[0])) / vol;
        s_end[k] = (1.0 - w1 - w2 - w3) * S[0] + w1 * S[1] + w2 * S[2] + w3 * S[3];
    }
    sf = s_end[0];
    sb = s_end[1];
    xf = origin + t0 * dir;
    xb = origin + t1 * dir;
    return true;
}

#if PT_CONTEXT_DEPTH
// Eye-space depth (distance along the view axis) of a depth-buffer value,
// from the projection's third row: perspective z_ndc = (P22 z + P32) / -z,
// orthographic z_ndc = P22 z + P32 (glm's zero-to-one matrices).
float depth_from_ndc(float z_ndc) {
    const mat4 P = frame.proj;
    return frame.eye_ortho.w > 0.5 ? (P[3][2] - z_ndc) / P[2][2] : P[3][2] / (z_ndc + P[2][2]);
}
#endif

void main() {
    vec3 front = v_front;
    vec3 back = v_back_r.xyz / v_back_r.w;  // see fan.vert
    float sb = v_sb_r / v_back_r.w;
    float sf = v_sf;
    // Near-plane tets: v_back_r carries the ray direction (fan_vertex.glsl).
    if (NEAR_PATH && v_near_tet != PT_NO_NEAR_TET &&
        !near_segment(v_near_tet, v_front, normalize(v_back_r.xyz), front, back, sf, sb))
        discard;
#if PT_CONTEXT_DEPTH
    // An opaque surface on this pixel's ray cuts the segment where it lies
    // (issue 8: per fragment, never whole tets): nothing behind it counts.
    // front, back and the surface point are on one ray from the eye, so
    // their eye-space depths order them and interpolate linearly along it.
    const float z = texelFetch(opaque_depth, ivec2(gl_FragCoord.xy), 0).r;
    if (z < 1.0) {
        const float d_surface = depth_from_ndc(z);
        const float d_front = -(frame.view * vec4(front, 1.0)).z, d_back = -(frame.view * vec4(back, 1.0)).z;
        if (d_surface <= d_front) discard;
        if (d_surface < d_back) {
            const float u = (d_surface - d_front) / (d_back - d_front);
            back = mix(front, back, u);
            sb = mix(sf, sb, u);
        }
    }
#endif
    const float l = distance(back, front);  // world units: the view is rigid
#if PT_PREINTEGRATED
    // Partial pre-integration (Moreland & Angel 2004): colour and tau linear
    // along the segment, Psi(a, b) from the table indexed by gamma = x/(1+x).
    const vec4 tf = tf_lookup(sf);
    const vec4 tb = tf_lookup(sb);
    const float a = tf.a * l, b = tb.a * l;
    const float zeta = exp(-0.5 * (a + b));
    const float n = float(frame.psi_size);
    const vec2 gamma = vec2(b / (1.0 + b), a / (1.0 + a));  // x = back (column), y = front (row)
    const float psi = texture(psi_texture, (gamma * n + 0.5) / n).r;
    const vec3 c = tf.rgb * (1.0 - psi) + tb.rgb * (psi - zeta);
    out_color = vec4(max(c, vec3(0.0)), 1.0 - zeta);
#else
    // The paper's average colouring: TF at the mean scalar, alpha from the
    // thickness (Section 3.3).
    const vec4 t = tf_lookup(0.5 * (sf + sb));
    const float alpha = 1.0 - exp(-t.a * l);
    out_color = vec4(t.rgb * alpha, alpha);
#endif
}
