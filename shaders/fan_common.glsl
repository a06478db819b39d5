// Draw pass, fragment stage, shared by both colourings. Defines
// PT_PREINTEGRATED (0 or 1) before including this file.
#extension GL_GOOGLE_include_directive : require
#include "pt_common.glsl"

layout(set = 0, binding = BIND_TF) uniform sampler1D tf_texture;  // rgb colour, a = tau per world unit
#if PT_PREINTEGRATED
layout(set = 0, binding = BIND_PSI) uniform sampler2D psi_texture;  // x = back, y = front
#endif

#ifndef PT_SILHOUETTE
#define PT_SILHOUETTE 0
#endif
#if PT_SILHOUETTE
#define PT_SILHOUETTE_IO flat in
#include "fan_silhouette_interface.glsl"
#else
layout(location = 0) in vec4 v_ray;  // (sf, sb * r, A, r): fan_vertex.glsl
layout(location = 1) flat in uint v_near_tet;
#endif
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
// Deliberate defects for the stress suite's mutants only (PtMutant in
// engine/render/PtMutant.hpp); 0 in every normal render. Bits: 1 = the psi
// table without its tail (clamped at its edge), 2 = 1 - exp(-x), 1 - psi
// and psi - zeta in plain float, 4 = class-5 (near-plane) tets dropped,
// 8 = segments not cut at the far plane, 16 = Psi's slope series with the
// slope's sign flipped.
layout(constant_id = 1) const uint MUTANT = 0u;
// Compiled in only for the frames that need them (PtRenderer's draw
// variants): the cut at a far plane that cuts the mesh, and the psi tail,
// for a TF and mesh whose optical depth a + b can pass PSI_TAIL_DEPTH.
layout(constant_id = 2) const bool FAR_CUT = true;
layout(constant_id = 3) const bool PSI_TAIL = true;
// A TF whose texels all have the same tau (the scene's opacity is one
// constant): both ends of every segment have the same optical depth, a = b
// = q, and Psi(q, q) = int_0^1 e^(-q t) dt = (1 - e^-q) / q in closed form,
// so the table is not read (FanPass's kConstantTau variant).
layout(constant_id = 4) const bool CONSTANT_TAU = false;
// A TF whose texels are all equal (one colour, one tau: a homogeneous
// medium): every lookup returns that texel, so the texture is not read
// (FanPass's kConstantTf variant). On llvmpipe the two lookups of a
// pre-integrated fragment are a quarter of its draw: each is a gather per
// lane.
layout(constant_id = 5) const bool CONSTANT_TF = false;
// Every segment of the frame has q = (a + b) / 2 <= 1 and |b - a| / 2 <=
// 0.15 (SegmentDepthBounds.hpp, checked on the CPU per TF): Psi from its
// series in the slope (psi_series), the table not read (FanPass's
// kPsiSeries variant).
layout(constant_id = 6) const bool PSI_SERIES = false;
layout(location = 0) out vec4 out_color;

// 1 - exp(-x) for x >= 0 without cancellation: in float, 1 - exp(-x) is 0
// below x ~ 3e-8 and moves in steps of 6e-8 (50% error at x = 1e-7). Below
// x = 1e-2 the series x - x^2/2 + x^3/6 is used: its first dropped term,
// x^4/24, is below 4.2e-8 of x there.
float one_minus_exp(float x) {
    if ((MUTANT & 2u) == 0u && x < 1e-2) return x * (1.0 - x * (0.5 - x * (1.0 / 6.0)));
    return 1.0 - exp(-x);
}

// Texel centres: texel i holds the TF at u = i / (N - 1). The coordinate's
// scale and bias come precomputed (PtFrame.tf_texcoord): llvmpipe pays a
// full vector division for each one left here. textureLod: one level, so
// no derivatives are needed for a level of detail.
vec4 tf_lookup(float s) {
    vec4 t = CONSTANT_TF ? frame.tf_constant
                         : textureLod(tf_texture, tf_u(s) * frame.tf_texcoord.x + frame.tf_texcoord.y, 0.0);
    t.a *= frame.tf_range.z;  // opacity scale
    return t;
}

#if PT_PREINTEGRATED
// Psi(a, b) (front a, back b) from the table; past a + b = PSI_TAIL_DEPTH
// the exact rescaling t = k u of the integral (PsiTable::lookup, which
// derives it): Psi(a, b) = k Psi(k a, k a + k^2 (b - a)) + O(e^-20), so the
// table is read where it is accurate instead of clamping at its last texel
// (optical depth psi_size - 1).
const float PSI_TAIL_DEPTH = 40.0;
float psi_lookup(float a, float b) {
    float k = 1.0;
    if (PSI_TAIL && (MUTANT & 1u) == 0u && a + b > PSI_TAIL_DEPTH) {
        k = PSI_TAIL_DEPTH / (a + sqrt(a * a + PSI_TAIL_DEPTH * (b - a)));
        const float ka = k * a;
        b = ka + k * k * (b - a);
        a = ka;
    }
    const float n = float(frame.psi_size);
    const vec2 gamma = vec2(b / (1.0 + b), a / (1.0 + a));  // x = back (column), y = front (row)
    return k * textureLod(psi_texture, (gamma * n + 0.5) / n, 0.0).r;
}

// The segment's front and back colour weights (OpticalModel.hpp): 1 - psi
// and psi - zeta, alpha = 1 - zeta their sum. For a half depth q = (a+b)/2
// below 1e-2 all three come from series (float 1 - psi and 1 - zeta lose
// every digit below q ~ 1e-7): with E(t) = a t + d t^2/2, d = b - a,
// 1 - psi = int_0^1 (1 - e^-E) = I1 - I2/2 + I3/6 - ..., I_m = int E^m:
//   I1 = a/2 + d/6, I2 = a^2/3 + a d/4 + d^2/20,
//   I3 = a^3/4 + 3 a^2 d/10 + a d^2/8 + d^3/56;
// since E <= max(a, b) <= 2q, the first dropped term I4/24 <= (2q)^4/24
// is below 2 q^3 = 2e-6 of 1 - psi >= q/3 (and alpha's series error is
// below 4.2e-8 relative, one_minus_exp).
// The weights when a = b = q (a TF of one tau): Psi(q, q) = (1 - e^-q) / q,
// so alpha = 1 - e^-q = q T2 and 1 - Psi = (q / 2) T3 with the nested
// series T_k = 1 - (q / k) T_(k+1) (T_13 = 1: the first dropped term is
// below q^12 / 12! < 2.1e-9 for q < 1). Below q = 1 this keeps every digit
// that 1 - e^-q and 1 - Psi lose in float; above, 1 - Psi >= 1 - 1/q*0.64
// and e^-q <= 0.37 lose none. The plain-float mutant takes the closed form
// at every q.
vec2 constant_tau_weights(float q, float zeta) {
    if ((MUTANT & 2u) == 0u && q < 1.0) {
        float t = 1.0;
        for (int k = 12; k >= 3; --k) t = 1.0 - q / float(k) * t;
        const float front = 0.5 * q * t;
        const float alpha = q * (1.0 - front);
        return vec2(front, alpha - front);
    }
    const float psi = (1.0 - zeta) / q;
    return vec2(1.0 - psi, psi - zeta);
}

// J_m(q) = int_0^1 (t (1 - t))^m e^(-q t) dt for m = 1, 2, 3 and q <= 1.
// Term by term, int t^k (t (1 - t))^m dt = (k + m)! m! / (k + 2m + 1)!, so
// J_m = sum_k c_k q^k with c_0 = m!^2 / (2m + 1)! and c_(k+1) / c_k =
// -(k + m + 1) / ((k + 1) (k + 2m + 2)), nested below. The terms alternate
// and shrink for q <= 1, so the first one dropped bounds the error: k = 9
// for J1 (2.1e-8), 7 for J2 (3.0e-7), 5 for J3 (4.2e-6).
float series_j(int m, int terms, float q) {
    float t = 1.0;
    for (int k = terms - 2; k >= 0; --k) t = 1.0 - q * (float(k + m + 1) / float((k + 1) * (k + 2 * m + 2))) * t;
    return (m == 1 ? 1.0 / 6.0 : m == 2 ? 1.0 / 30.0 : 1.0 / 140.0) * t;
}

// Psi(a, b) - Psi(q, q) for segments with q <= 1 and |g| <= 0.15, g = (b -
// a) / 2. The optical depth at t is E(t) = a t + (b - a) t^2 / 2 = q t - g
// t (1 - t), so Psi = int e^(-q t) e^(g u) dt with u = t (1 - t) <= 1/4,
// and e^(g u) = 1 + g u + (g u)^2 / 2 + (g u)^3 / 6 + R with |R| <= (g /
// 4)^4 / 24 e^(g / 4) <= 8.6e-8: Psi = Psi(q, q) + g J1 + g^2 / 2 J2 + g^3 /
// 6 J3 + R. With the series' truncations (each times its power of g) the
// whole stays below 1e-7, under float's own rounding of the table path.
float psi_series(float q, float g) {
    return g * (series_j(1, 9, q) + g * (0.5 * series_j(2, 7, q) + g * (1.0 / 6.0) * series_j(3, 5, q)));
}

vec2 segment_weights(float a, float b) {
    const float q = 0.5 * (a + b);
    // One exp for both paths: llvmpipe runs both sides of the branch.
    const float zeta = exp(-q);
    if ((MUTANT & 2u) == 0u && q < 1e-2) {
        const float d = b - a;
        const float i1 = a * 0.5 + d * (1.0 / 6.0);
        const float i2 = a * a * (1.0 / 3.0) + a * d * 0.25 + d * d * 0.05;
        const float i3 = a * a * a * 0.25 + a * a * d * 0.3 + a * d * d * 0.125 + d * d * d * (1.0 / 56.0);
        const float front = i1 - 0.5 * i2 + i3 * (1.0 / 6.0);
        const float alpha = q * (1.0 - q * (0.5 - q * (1.0 / 6.0)));  // one_minus_exp's series
        return vec2(front, max(alpha - front, 0.0));
    }
    if (CONSTANT_TAU) return constant_tau_weights(q, zeta);
    if (PSI_SERIES) {
        // 1 - Psi and Psi - zeta: Psi(q, q)'s weights, the slope's share
        // moved from the front to the back (|g J1| <= q / 6 < 1 - Psi(q, q)
        // ~ q / 2: no cancellation).
        const vec2 w = constant_tau_weights(q, zeta);
        const float dpsi = psi_series(q, (MUTANT & 16u) != 0u ? 0.5 * (a - b) : 0.5 * (b - a));
        return vec2(w.x - dpsi, w.y + dpsi);
    }
    const float psi = psi_lookup(a, b);
    return vec2(1.0 - psi, psi - zeta);
}
#endif

// Exact ray / tet intersection for class-5 (near-plane) tets: the ray
// starts on the near plane at `origin` and goes along `dir` (unit length);
// returns false if it misses.
bool near_segment(uint tet, vec3 origin, vec3 dir, out vec3 xf, out vec3 xb, out float sf, out float sb) {
    const uvec4 ids = mesh_tet(tet);
    vec3 P[4];
    float S[4];
    for (int i = 0; i < 4; ++i) {
        const vec4 v = mesh_vertex(ids[i]);
        P[i] = v.xyz;
        S[i] = v.w;
    }
    float t0 = 0.0, t1 = 3.0e38;
    for (int f = 0; f < 4; ++f) {
        // Face opposite vertex f, normal pointing away from it.
        const vec3 a = P[(f + 1) & 3], b = P[(f + 2) & 3], c = P[(f + 3) & 3];
        vec3 n = cross(b - a, c - a);
        if (dot(n, P[f] - a) > 0.0) n = -n;
        const float dn = dot(n, dir), dist = dot(n, a - origin);
        // Parallel to the face within rounding: |dn| below a few ulps of
        // |n| (dir has unit length), a threshold that scales with the mesh.
        if (abs(dn) <= 4.0 * PT_FLOAT_EPS * length(n)) {
            if (dist < 0.0) return false;
            continue;
        }
        const float t = dist / dn;
        if (dn > 0.0) t1 = min(t1, t);
        else t0 = max(t0, t);
    }
    if (!(t1 > t0)) return false;
    // Scalars by barycentric coordinates of the two end points.
    const vec3 e1 = P[1] - P[0], e2 = P[2] - P[0], e3 = P[3] - P[0];
    const float vol = dot(e1, cross(e2, e3));
    // Flat within rounding of the triple product (a few ulps of the edge
    // lengths' product): scale invariant, unlike an absolute 1e-30.
    if (abs(vol) <= 8.0 * PT_FLOAT_EPS * length(e1) * length(e2) * length(e3)) return false;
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
    const float z_ortho = (P[3][2] - z_ndc) / P[2][2], z_persp = P[3][2] / (z_ndc + P[2][2]);
    return frame_is_ortho() ? z_ortho : z_persp;  // a select (pt_frame.glsl)
}

#if PT_SILHOUETTE
// The fan's interpolants at this pixel, from the tet's fan in screen space
// (fan_silhouette_vertex.glsl): the piece (T, corner i, corner i + 1) that
// holds the pixel, its screen-space barycentrics, and the rasteriser's
// perspective-correct interpolation done here. With p the pixel minus T and
// e_k = [corner k x p], the barycentrics of p in piece i are
//   l_(i+1) = e_i / [corner i x corner i+1],  l_i = -e_(i+1) / [...],
// l_T = 1 - l_i - l_(i+1). The piece is the one where min(l_i, l_(i+1)) is
// largest: inside the outline the piece whose wedge holds p (both >= 0;
// the wedges do not overlap), and for a pixel the rasteriser covers a hair
// outside the outline (its vertex snap) the piece whose wedge holds it,
// continued, as the fan's own triangle there would be. The interpolants
// are continuous across the fan's spokes, so a pixel on a spoke gets the
// same value from either piece.
// Perspective: an attribute is sum(l_k h_k X_k) / sum(l_k h_k), h = 1 / w,
// and gl_FragCoord.w is sum(l_k h_k); orthographic: sum(l_k X_k) (h_k is
// then z_ndc, interpolated for the front depth as gl_FragCoord.z is).
void fan_segment(vec2 ndc, out float sf, out float sb, out float z_front, out float dz) {
    const vec2 p = ndc - v_thick.xy;
    vec4 e;
    for (int k = 0; k < 4; ++k) e[k] = v_corner[k].x * p.y - v_corner[k].y * p.x;
    float best = -3.0e38, li = 0.0, lj = 0.0;
    vec2 ci = vec2(0.0), cj = vec2(0.0);  // (h, s) of the piece's two corners
    for (int i = 0; i < 4; ++i) {
        const int j = (i + 1) & 3;
        const float wi = -e[j] * v_inv_area[i], wj = e[i] * v_inv_area[i];
        const float score = min(wi, wj);
        if (v_inv_area[i] != 0.0 && score > best) {
            best = score;
            li = wi;
            lj = wj;
            ci = v_corner[i].zw;
            cj = v_corner[j].zw;
        }
    }
    const float lt = 1.0 - li - lj;
    // The weights' h factors, 1 under orthographic projection (a select of
    // two computed values, pt_frame.glsl; x 1.0 is exact).
    const bool ortho = frame_is_ortho();
    const vec3 h_persp = vec3(v_thick.z, ci.x, cj.x);
    const vec3 h = ortho ? vec3(1.0) : h_persp;
    const float ot = lt * h.x, oi = li * h.y, oj = lj * h.z;
    // W = gl_FragCoord.w and N = r * W of the fan's fan_segment below (thin
    // corners have r = 1, sb = sf = s and A = 0).
    const float W = ot + oi + oj, N = ot * v_thick_ray.z + oi + oj;
    sf = (ot * v_thick.w + oi * ci.y + oj * cj.y) / W;
    sb = (ot * v_thick_ray.x + oi * ci.y + oj * cj.y) / N;
    dz = abs(ot * v_thick_ray.y) / (W * N);
    const float z_ortho = depth_from_ndc(lt * v_thick.z + li * ci.x + lj * cj.x), z_persp = 1.0 / W;
    z_front = ortho ? z_ortho : z_persp;
}
#else
// The fan's interpolants at this pixel, as the rasteriser interpolated them
// over the fan triangle (fan_vertex.glsl): the scalars, the front surface's
// view depth and the segment's extent in view depth, z_b - z_f = A / (r *
// gl_FragCoord.w), gl_FragCoord.w = 1 / w.
// A is >= 0 at every vertex, but a pixel the rasteriser covers (after
// its 1/256-pixel vertex snap) may lie a hair outside the triangle's
// float plane, where A extrapolates below 0 across a silhouette edge.
// There the segment belongs to the cell beyond that edge, whose
// thickness also starts at 0 on it: the mirror image, |A|, is the
// first-order estimate, where a clamp at 0 would lose that cell's share
// and a negative length would make alpha negative (the stress suite's
// "preint tau" cases).
void fan_segment(vec2 ndc, out float sf, out float sb, out float z_front, out float dz) {
    // One division for both ratios below (1 / (r * gl_FragCoord.w)).
    const float inv_rw = 1.0 / (v_ray.w * gl_FragCoord.w);
    sf = v_ray.x;
    sb = v_ray.y * inv_rw * gl_FragCoord.w;  // (sb * r) / r, see fan_vertex.glsl
    const float z_ortho = depth_from_ndc(gl_FragCoord.z), z_persp = 1.0 / gl_FragCoord.w;
    z_front = frame_is_ortho() ? z_ortho : z_persp;  // a select (pt_frame.glsl)
    dz = abs(v_ray.z) * inv_rw;
}
#endif

void main() {
    // This pixel's ray in eye space, per unit of view depth (PtFrame.pixel_ray).
    const vec2 ndc = gl_FragCoord.xy * frame.pixel_ray.xy - 1.0;
    const vec3 ray = vec3((ndc + frame.ray_offset.xy) * frame.ray_offset.zw, -1.0);
    float sf, sb, z_front, dz;
    fan_segment(ndc, sf, sb, z_front, dz);
    float l = dz * length(ray);  // world units: the view is rigid
    if (NEAR_PATH && v_near_tet != PT_NO_NEAR_TET) {
        if ((MUTANT & 4u) != 0u) discard;
        // Near-plane tets: the ray from this pixel's point on the near
        // plane. Its direction is rotated from eye space, never taken as
        // the near-plane point minus the eye, which cancels catastrophically
        // when the near plane is close (the stress suite's "inside, near
        // plane 1e-7"); the view is rigid, so its inverse rotation is the
        // transpose.
        const mat3 to_world = transpose(mat3(frame.view));
        const float zn = frame.clip_planes.x;
        // Both projections' rays, then a select (pt_frame.glsl).
        const mat4 P = frame.proj;
        const vec3 e = vec3((ndc.x - P[3][0]) / P[0][0], (ndc.y - P[3][1]) / P[1][1], -zn);
        const vec3 origin_ortho = to_world * (e - frame.view[3].xyz), dir_ortho = to_world * vec3(0.0, 0.0, -1.0);
        const vec3 dir_eye = to_world * ray;
        const vec3 origin_persp = frame.eye_ortho.xyz + zn * dir_eye, dir_persp = normalize(dir_eye);
        const bool ortho = frame_is_ortho();
        const vec3 origin = ortho ? origin_ortho : origin_persp, dir = ortho ? dir_ortho : dir_persp;
        vec3 xf, xb;
        if (!near_segment(v_near_tet, origin, dir, xf, xb, sf, sb)) discard;
        l = distance(xb, xf);
        z_front = view_depth(xf);
        dz = view_depth(xb) - z_front;
    }
    // The far plane cuts the segment as the reference's rays stop there
    // (the rasteriser already drops front surfaces beyond it); front, back
    // and plane are on one ray, so length and scalar are linear in depth.
    if (FAR_CUT && (MUTANT & 8u) == 0u && z_front + dz > frame.clip_planes.y) {
        if (z_front >= frame.clip_planes.y) discard;
        const float u = (frame.clip_planes.y - z_front) / dz;
        l *= u;
        sb = mix(sf, sb, u);
    }
#if PT_CONTEXT_DEPTH
    // An opaque surface on this pixel's ray cuts the segment where it lies
    // (per fragment, never whole tets, so a surface through a tet cuts it
    // there): nothing behind it counts.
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
    if (CONSTANT_TF) {
        // A homogeneous medium: colour C and tau constant along the
        // segment, so the integral is exactly C (1 - e^(-tau l)) with alpha
        // 1 - e^(-tau l) (the front and back weights split one colour). It
        // skips the weights' series and closed form, which llvmpipe runs
        // under a mask in every fragment (W1: 27-75 ms a frame faster over
        // 5 paired rounds). one_minus_exp keeps alpha's digits at small
        // depths; above 1e-2 its float rounding is ~6e-8 absolute.
        const float alpha = one_minus_exp(tf.a * l);
        out_color = vec4(max(tf.rgb, vec3(0.0)) * alpha, alpha);
    } else {
        const vec4 tb = tf_lookup(sb);
        const float a = tf.a * l, b = tb.a * l;
        vec2 w = segment_weights(a, b);  // (front, back) weights; alpha = their sum
        const vec3 c = tf.rgb * w.x + tb.rgb * w.y;
        out_color = vec4(max(c, vec3(0.0)), w.x + w.y);
    }
#else
    // The paper's average colouring: TF at the mean scalar, alpha from the
    // thickness (Section 3.3).
    const vec4 t = tf_lookup(0.5 * (sf + sb));
    const float alpha = one_minus_exp(t.a * l);
    out_color = vec4(t.rgb * alpha, alpha);
#endif
}
