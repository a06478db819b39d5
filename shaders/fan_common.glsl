// Draw pass, fragment stage, shared by both colourings. Defines
// PT_PREINTEGRATED (0 or 1) before including this file.
#extension GL_GOOGLE_include_directive : require
#include "pt_common.glsl"

layout(set = 0, binding = BIND_TF) uniform sampler1D tf_texture;  // rgb colour, a = tau per world unit
#if PT_PREINTEGRATED
layout(set = 0, binding = BIND_PSI) uniform sampler2D psi_texture;  // x = back, y = front
#endif

layout(location = 0) in vec4 v_ray;  // (sf, sb * r, A, r): fan_vertex.glsl
layout(location = 1) flat in uint v_near_tet;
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

// Texel centres: texel i holds the TF at u = i / (N - 1). The coordinate's
// scale and bias come precomputed (PtFrame.tf_texcoord): llvmpipe pays a
// full vector division for each one left here. textureLod: one level, so
// no derivatives are needed for a level of detail.
vec4 tf_lookup(float s) {
    vec4 t = textureLod(tf_texture, tf_u(s) * frame.tf_texcoord.x + frame.tf_texcoord.y, 0.0);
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

// Eye-space depth (distance along the view axis) of a depth-buffer value,
// from the projection's third row: perspective z_ndc = (P22 z + P32) / -z,
// orthographic z_ndc = P22 z + P32 (glm's zero-to-one matrices).
float depth_from_ndc(float z_ndc) {
    const mat4 P = frame.proj;
    return frame.eye_ortho.w > 0.5 ? (P[3][2] - z_ndc) / P[2][2] : P[3][2] / (z_ndc + P[2][2]);
}

void main() {
    // This pixel's ray in eye space, per unit of view depth (PtFrame.pixel_ray).
    const vec2 ndc = gl_FragCoord.xy * frame.pixel_ray.xy - 1.0;
    const vec3 ray = vec3((ndc + frame.ray_offset.xy) * frame.ray_offset.zw, -1.0);
    // One division for both ratios below (1 / (r * gl_FragCoord.w)).
    const float inv_rw = 1.0 / (v_ray.w * gl_FragCoord.w);
    float sf = v_ray.x;
    float sb = v_ray.y * inv_rw * gl_FragCoord.w;  // (sb * r) / r, see fan_vertex.glsl
    // The front surface's view depth, and the segment's extent in view
    // depth: z_b - z_f = A / (r * gl_FragCoord.w), gl_FragCoord.w = 1 / w.
    // A is >= 0 at every vertex, but a pixel the rasteriser covers (after
    // its 1/256-pixel vertex snap) may lie a hair outside the triangle's
    // float plane, where A extrapolates below 0 across a silhouette edge.
    // There the segment belongs to the cell beyond that edge, whose
    // thickness also starts at 0 on it: the mirror image, |A|, is the
    // first-order estimate, where a clamp at 0 would lose that cell's share
    // and a negative length would make alpha negative (the stress suite's
    // "preint tau" cases).
    float z_front = frame.eye_ortho.w > 0.5 ? depth_from_ndc(gl_FragCoord.z) : 1.0 / gl_FragCoord.w;
    float dz = abs(v_ray.z) * inv_rw;
    float l = dz * length(ray);  // world units: the view is rigid
    if (NEAR_PATH && v_near_tet != PT_NO_NEAR_TET) {
        // Near-plane tets: the ray from this pixel's point on the near
        // plane. Its direction is rotated from eye space, never taken as
        // the near-plane point minus the eye, which cancels catastrophically
        // when the near plane is close (the stress suite's "inside, near
        // plane 1e-7"); the view is rigid, so its inverse rotation is the
        // transpose.
        const mat3 to_world = transpose(mat3(frame.view));
        const float zn = frame.clip_planes.x;
        vec3 origin, dir;
        if (frame.eye_ortho.w > 0.5) {
            const mat4 P = frame.proj;
            const vec3 e = vec3((ndc.x - P[3][0]) / P[0][0], (ndc.y - P[3][1]) / P[1][1], -zn);
            origin = to_world * (e - frame.view[3].xyz);
            dir = to_world * vec3(0.0, 0.0, -1.0);
        } else {
            dir = to_world * ray;
            origin = frame.eye_ortho.xyz + zn * dir;
            dir = normalize(dir);
        }
        vec3 xf, xb;
        if (!near_segment(v_near_tet, origin, dir, xf, xb, sf, sb)) discard;
        l = distance(xb, xf);
        z_front = view_depth(xf);
        dz = view_depth(xb) - z_front;
    }
#if PT_CONTEXT_DEPTH
    // An opaque surface on this pixel's ray cuts the segment where it lies
    // (issue 8: per fragment, never whole tets): nothing behind it counts.
    // Front, back and the surface are on one ray, so their view depths
    // order them and the length and scalar are linear in view depth.
    const float z = texelFetch(opaque_depth, ivec2(gl_FragCoord.xy), 0).r;
    if (z < 1.0) {
        const float d_surface = depth_from_ndc(z);
        if (d_surface <= z_front) discard;
        if (d_surface < z_front + dz) {
            const float u = (d_surface - z_front) / dz;
            l *= u;
            sb = mix(sf, sb, u);
        }
    }
#endif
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
