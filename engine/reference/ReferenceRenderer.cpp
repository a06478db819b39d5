#include "reference/ReferenceRenderer.hpp"

#include "pt/OpticalModel.hpp"

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <limits>
#include <mutex>
#include <thread>

namespace ptvk {

namespace {

constexpr std::uint32_t kTile = 16;
constexpr std::uint32_t kMaxSupersample = 64;

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool finite(const glm::dmat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

}  // namespace

// ------------------------------------------------------------------ tracer

Result<ReferenceTracer> ReferenceTracer::create(const TetMesh& mesh, const TransferFunction& tf,
                                                const glm::dvec3& origin) {
    if (auto v = mesh.validate("reference mesh"); !v) return Error{v.error().message};
    if (tf.normalized) return Error{"reference: the transfer function must be resolved to data units first"};
    if (tf.points.empty()) return Error{"reference: the transfer function has no control points"};
    if (!std::isfinite(tf.opacity_scale) || tf.opacity_scale < 0.0)
        return Error{"reference: opacity scale must be finite and >= 0"};
    for (std::size_t i = 0; i < tf.points.size(); ++i) {
        const TfPoint& p = tf.points[i];
        if (!std::isfinite(p.s) || !finite(p.color) || !std::isfinite(p.tau) || p.tau < 0.0)
            return Error{"reference: transfer function point " + std::to_string(i) +
                         " must have finite s, colour and tau >= 0"};
        if (i > 0 && p.s < tf.points[i - 1].s)
            return Error{"reference: transfer function points must be sorted by s (point " + std::to_string(i) + ")"};
    }
    if (!finite(origin)) return Error{"reference: recentring origin is not finite"};

    ReferenceTracer r;
    r.positions_.resize(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) r.positions_[i] = mesh.positions[i] - origin;
    r.tets_ = mesh.tets;
    r.scalar_ = mesh.scalar();
    if (r.scalar_.size() != mesh.positions.size()) r.scalar_.assign(mesh.positions.size(), 0.0);
    r.bvh_ = TetBvh::build(r.positions_, r.tets_);
    r.points_ = tf.points;
    for (auto& p : r.points_) p.tau *= tf.opacity_scale;
    for (const auto& p : r.points_)
        if (r.breaks_.empty() || p.s > r.breaks_.back()) r.breaks_.push_back(p.s);
    return r;
}

// Colour and tau at `s`, on the linear piece of the TF that holds `s_mid`
// (the midpoint of the sub-segment being integrated). Choosing the piece by
// the midpoint gives each end of a sub-segment that stops at a step the
// limit from its own side: exactly what the integral over that sub-segment
// needs. Below the first and above the last point the TF is constant.
void ReferenceTracer::eval(double s_mid, double s, glm::dvec3& c, double& tau) const {
    if (points_.size() == 1 || s_mid < points_.front().s) {
        c = points_.front().color;
        tau = points_.front().tau;
        return;
    }
    if (s_mid >= points_.back().s) {
        c = points_.back().color;
        tau = points_.back().tau;
        return;
    }
    // First point with p.s > s_mid; the one before it has p.s <= s_mid, so
    // the pair is a non-empty interval a.s < b.s.
    const auto it = std::upper_bound(points_.begin(), points_.end(), s_mid,
                                     [](double v, const TfPoint& p) { return v < p.s; });
    const TfPoint& b = *it;
    const TfPoint& a = *(it - 1);
    const double w = std::clamp((s - a.s) / (b.s - a.s), 0.0, 1.0);
    c = a.color * (1.0 - w) + b.color * w;
    tau = a.tau * (1.0 - w) + b.tau * w;
}

glm::dvec4 ReferenceTracer::integrate_segment(double s0, double s1, double l) const {
    glm::dvec4 out(0.0);
    if (!(l > 0.0)) return out;
    double s_a = s0, u_a = 0.0;
    // One piece from (s_a, u_a) to (s_b, u_b): C and tau linear, so the
    // closed form is exact (Williams & Max 1992; Moreland & Angel 2004).
    auto piece = [&](double s_b, double u_b) {
        const double lp = (u_b - u_a) * l;
        if (lp > 0.0) {
            const double s_mid = 0.5 * (s_a + s_b);
            glm::dvec3 ca, cb;
            double ta = 0.0, tb = 0.0;
            eval(s_mid, s_a, ca, ta);
            eval(s_mid, s_b, cb, tb);
            const glm::dvec4 e = integrate_segment_linear(ca, ta, cb, tb, lp);
            const double t_front = std::exp(-out.w);  // transmittance in front of this piece
            out.x += t_front * e.x;
            out.y += t_front * e.y;
            out.z += t_front * e.z;
            out.w += 0.5 * (ta + tb) * lp;
        }
        s_a = s_b;
        u_a = u_b;
    };
    if (s1 > s0) {
        // Breakpoints strictly inside (s0, s1), ascending along the ray.
        auto lo = std::upper_bound(breaks_.begin(), breaks_.end(), s0);
        auto hi = std::lower_bound(breaks_.begin(), breaks_.end(), s1);
        for (auto it = lo; it < hi; ++it) piece(*it, (*it - s0) / (s1 - s0));
    } else if (s1 < s0) {
        // Strictly inside (s1, s0), descending along the ray.
        auto lo = std::upper_bound(breaks_.begin(), breaks_.end(), s1);
        auto hi = std::lower_bound(breaks_.begin(), breaks_.end(), s0);
        for (auto it = hi; it > lo; --it) piece(*(it - 1), (*(it - 1) - s0) / (s1 - s0));
    }
    piece(s1, 1.0);
    return out;
}

glm::dvec4 ReferenceTracer::trace(const glm::dvec3& o, const glm::dvec3& d, double t_min, ReferenceScratch& scratch,
                                  double t_max) const {
    scratch.candidates.clear();
    scratch.segments.clear();
    bvh_.candidates(o, d, t_min, t_max, scratch.stack, scratch.candidates);
    TetInterval iv;
    for (std::uint32_t t : scratch.candidates) {
        const Tet& tet = tets_[t];
        if (!ray_tet_interval(positions_, tet, o, d, iv)) continue;
        const double t0 = std::max(iv.t_enter, t_min), t1 = std::min(iv.t_exit, t_max);
        if (!(t1 > t0)) continue;  // missed, behind the start, or a zero-length graze
        const double sv[4] = {scalar_[tet[0]], scalar_[tet[1]], scalar_[tet[2]], scalar_[tet[3]]};
        const double s_min = std::min({sv[0], sv[1], sv[2], sv[3]}), s_max = std::max({sv[0], sv[1], sv[2], sv[3]});
        // s = s_v0 + sum_k lambda_k (s_k - s_v0): linear interpolation that is
        // exact for a constant field (no sum-of-lambdas rounding), clamped to
        // the vertex range it must lie in.
        auto scalar_at = [&](double tp) {
            const glm::dvec3 p = o + tp * d;
            double s = sv[0];
            for (int k = 1; k < 4; ++k) s += iv.lambda(k, p) * (sv[k] - sv[0]);
            return std::clamp(s, s_min, s_max);
        };
        scratch.segments.push_back({t0, t1, scalar_at(t0), scalar_at(t1), t});
    }
    // Exact visibility order along this ray: by entry parameter (ties by exit
    // and tet index, a total order, so the result is deterministic).
    std::sort(scratch.segments.begin(), scratch.segments.end(),
              [](const ReferenceSegment& a, const ReferenceSegment& b) {
                  if (a.t0 != b.t0) return a.t0 < b.t0;
                  if (a.t1 != b.t1) return a.t1 < b.t1;
                  return a.tet < b.tet;
              });
    glm::dvec3 rgb(0.0);
    double depth = 0.0;  // optical depth in front of the next segment
    for (const ReferenceSegment& s : scratch.segments) {
        const double transmittance = std::exp(-depth);
        if (transmittance == 0.0) break;  // nothing behind can change a double
        const glm::dvec4 e = integrate_segment(s.s0, s.s1, s.t1 - s.t0);
        rgb += transmittance * glm::dvec3(e);
        depth += e.w;
    }
    return glm::dvec4(rgb, -std::expm1(-depth));
}

// ------------------------------------------------------------------ camera rays

ReferenceRay reference_camera_ray(const CameraState& cam, const glm::dmat4& inv_view_proj, double nx, double ny,
                                  bool start_at_near_plane) {
    glm::dvec4 a = inv_view_proj * glm::dvec4(nx, ny, 0.0, 1.0);
    glm::dvec4 b = inv_view_proj * glm::dvec4(nx, ny, 1.0, 1.0);
    a /= a.w;
    b /= b.w;
    ReferenceRay r;
    r.dir = glm::normalize(glm::dvec3(b) - glm::dvec3(a));
    if (cam.ortho || start_at_near_plane)
        r.origin = glm::dvec3(a);  // on the near plane
    else
        r.origin = glm::dvec3(glm::inverse(cam.view)[3]);  // the eye: every perspective ray passes through it
    return r;
}

// ------------------------------------------------------------------ images

namespace {

// The opaque triangles in the recentred frame.
struct OpaqueTriangles {
    std::vector<std::array<glm::dvec3, 3>> p, n;
    std::vector<glm::dvec3> colour;
};

OpaqueTriangles opaque_triangles(const GltfScene& g, const glm::dvec3& origin) {
    OpaqueTriangles t;
    for (const GltfMesh& m : g.meshes)
        for (std::size_t i = 0; i + 2 < m.indices.size(); i += 3) {
            std::array<glm::dvec3, 3> p, n;
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t v = m.indices[i + std::size_t(k)];
                p[std::size_t(k)] = m.positions[v] - origin;
                n[std::size_t(k)] = v < m.normals.size() ? m.normals[v] : glm::dvec3(0, 0, 1);
            }
            t.p.push_back(p);
            t.n.push_back(n);
            t.colour.push_back(glm::dvec3(m.base_colour));
        }
    return t;
}

// Nearest hit t > t_min (Moller-Trumbore in double); returns false on a miss.
bool nearest_opaque_hit(const OpaqueTriangles& tri, const glm::dvec3& o, const glm::dvec3& d, double t_min, double& t_hit,
                        std::size_t& which, glm::dvec2& bary) {
    bool hit = false;
    t_hit = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < tri.p.size(); ++i) {
        const auto& p = tri.p[i];
        const glm::dvec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
        const glm::dvec3 q = glm::cross(d, e2);
        const double det = glm::dot(e1, q);
        if (det == 0.0) continue;
        const glm::dvec3 s = o - p[0];
        const double u = glm::dot(s, q) / det;
        if (u < 0.0 || u > 1.0) continue;
        const glm::dvec3 r = glm::cross(s, e1);
        const double v = glm::dot(d, r) / det;
        if (v < 0.0 || u + v > 1.0) continue;
        const double t = glm::dot(e2, r) / det;
        if (t > t_min && t < t_hit) {
            t_hit = t;
            which = i;
            bary = {u, v};
            hit = true;
        }
    }
    return hit;
}

template <class Store>
Result<void> render_tiles(const TetMesh& mesh, const TransferFunction& tf, const CameraState& cam,
                          const glm::dvec3& origin, const ReferenceOptions& opt, Store&& store) {
    if (opt.width == 0 || opt.height == 0) return Error{"reference: image size must be at least 1x1"};
    if (opt.supersample < 1 || opt.supersample > kMaxSupersample)
        return Error{"reference: supersample must be 1.." + std::to_string(kMaxSupersample)};
    const glm::dmat4 inv = glm::inverse(cam.proj * cam.view);
    if (!finite(cam.view) || !finite(cam.proj) || !finite(inv) || !finite(glm::inverse(cam.view)))
        return Error{"reference: camera matrices are not invertible"};
    PTVK_TRY(const ReferenceTracer tracer, ReferenceTracer::create(mesh, tf, origin));
    const OpaqueTriangles opaque = opt.opaque ? opaque_triangles(*opt.opaque, origin) : OpaqueTriangles{};
    if (double(opaque.p.size()) * opt.width * opt.height * opt.supersample * opt.supersample > 4e10)
        return Error{"reference: " + std::to_string(opaque.p.size()) +
                     " context triangles are too many for its brute-force opaque test at this size"};
    // Orthographic: every ray looks along -z of the eye; towards the eye is
    // the view matrix's third row.
    const glm::dvec3 ortho_to_eye = glm::dvec3(glm::transpose(glm::dmat3(cam.view))[2]);

    const std::uint32_t W = opt.width, H = opt.height, S = opt.supersample;
    const std::uint32_t tiles_x = (W + kTile - 1) / kTile, tiles_y = (H + kTile - 1) / kTile;
    const std::uint64_t tiles = std::uint64_t(tiles_x) * tiles_y;
    unsigned n = opt.threads ? opt.threads : std::thread::hardware_concurrency();
    n = static_cast<unsigned>(std::clamp<std::uint64_t>(n ? n : 1, 1, tiles));

    std::atomic<std::uint64_t> next{0}, done{0};
    std::mutex m;
    std::condition_variable cv;
    unsigned running = n;
    const double inv_samples = 1.0 / (double(S) * double(S));
    auto worker = [&] {
        ReferenceScratch scratch;
        for (std::uint64_t tile; (tile = next.fetch_add(1)) < tiles;) {
            const std::uint32_t x0 = static_cast<std::uint32_t>(tile % tiles_x) * kTile;
            const std::uint32_t y0 = static_cast<std::uint32_t>(tile / tiles_x) * kTile;
            for (std::uint32_t y = y0; y < std::min(H, y0 + kTile); ++y)
                for (std::uint32_t x = x0; x < std::min(W, x0 + kTile); ++x) {
                    glm::dvec4 acc(0.0);
                    // Fixed sample order: the sum's rounding is the same on every run.
                    for (std::uint32_t j = 0; j < S; ++j)
                        for (std::uint32_t i = 0; i < S; ++i) {
                            const double nx = (x + (i + 0.5) / S) / W * 2.0 - 1.0;
                            const double ny = (y + (j + 0.5) / S) / H * 2.0 - 1.0;
                            const ReferenceRay ray = reference_camera_ray(cam, inv, nx, ny, opt.start_at_near_plane);
                            double t_hit = std::numeric_limits<double>::infinity();
                            std::size_t which = 0;
                            glm::dvec2 bary(0.0);
                            const bool hit = !opaque.p.empty() &&
                                             nearest_opaque_hit(opaque, ray.origin, ray.dir, 0.0, t_hit, which, bary);
                            // The far plane (view depth far_plane): depth(t) = d0 + t dd.
                            const double d0 = -(cam.view * glm::dvec4(ray.origin, 1.0)).z;
                            const double dd = -(cam.view * glm::dvec4(ray.dir, 0.0)).z;
                            const double t_far = dd > 0.0 && cam.far_plane > 0.0
                                                     ? (cam.far_plane - d0) / dd
                                                     : std::numeric_limits<double>::infinity();
                            glm::dvec4 c = tracer.trace(ray.origin, ray.dir, 0.0, scratch, std::min(t_hit, t_far));
                            if (hit && t_hit <= t_far) {
                                // The surface behind the volume in front of it.
                                const auto& vn = opaque.n[which];
                                const glm::dvec3 nrm =
                                    glm::normalize((1.0 - bary.x - bary.y) * vn[0] + bary.x * vn[1] + bary.y * vn[2]);
                                const glm::dvec3 p = ray.origin + t_hit * ray.dir;
                                const glm::dvec3 to_eye = cam.ortho ? ortho_to_eye : cam.eye - p;
                                const double ndl = std::abs(glm::dot(nrm, glm::normalize(to_eye)));
                                c += (1.0 - c.w) * glm::dvec4(opaque.colour[which] * (0.25 + 0.75 * ndl), 1.0);
                            }
                            acc += c;
                        }
                    store(x, y, S == 1 ? acc : acc * inv_samples);
                }
            done.fetch_add(1);
        }
        std::lock_guard<std::mutex> lock(m);
        if (--running == 0) cv.notify_all();
    };
    std::vector<std::thread> pool;
    pool.reserve(n);
    for (unsigned i = 0; i < n; ++i) pool.emplace_back(worker);

    // Progress on stderr, only for a terminal and only once the run has
    // lasted a second (short renders and logs stay quiet).
    const bool show = opt.progress && isatty(2);
    const auto start = std::chrono::steady_clock::now();
    bool printed = false;
    auto print = [&] {
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double f = double(done.load()) / double(tiles);
        char bar[41];
        const int filled = static_cast<int>(f * 40.0);
        for (int i = 0; i < 40; ++i) bar[i] = i < filled ? '#' : '.';
        bar[40] = '\0';
        std::fprintf(stderr, "\rreference [%s] %3d%% %.1f s", bar, static_cast<int>(f * 100.0), secs);
        std::fflush(stderr);
        printed = true;
    };
    {
        std::unique_lock<std::mutex> lock(m);
        while (!cv.wait_for(lock, std::chrono::milliseconds(200), [&] { return running == 0; }))
            if (show && std::chrono::steady_clock::now() - start > std::chrono::seconds(1)) print();
    }
    for (auto& t : pool) t.join();
    if (printed) {
        print();
        std::fputc('\n', stderr);
    }
    return success();
}

}  // namespace

Result<ReferenceImage> render_reference_double(const TetMesh& mesh, const TransferFunction& tf,
                                               const CameraState& cam, const glm::dvec3& origin,
                                               const ReferenceOptions& opt) {
    ReferenceImage img;
    img.width = opt.width;
    img.height = opt.height;
    img.pixels.assign(std::size_t(opt.width) * opt.height, glm::dvec4(0.0));
    auto r = render_tiles(mesh, tf, cam, origin, opt, [&](std::uint32_t x, std::uint32_t y, glm::dvec4 v) {
        img.pixels[std::size_t(y) * img.width + x] = v;
    });
    if (!r) return std::move(r).error();
    return img;
}

Result<RgbaImage> render_reference(const TetMesh& mesh, const TransferFunction& tf, const CameraState& cam,
                                   const glm::dvec3& origin, const ReferenceOptions& opt) {
    RgbaImage img;
    img.width = opt.width;
    img.height = opt.height;
    img.pixels.assign(std::size_t(opt.width) * opt.height * 4, 0.0f);
    auto r = render_tiles(mesh, tf, cam, origin, opt, [&](std::uint32_t x, std::uint32_t y, glm::dvec4 v) {
        float* p = &img.pixels[4 * (std::size_t(y) * img.width + x)];
        for (int c = 0; c < 4; ++c) p[c] = static_cast<float>(v[c]);
    });
    if (!r) return std::move(r).error();
    return img;
}

// ------------------------------------------------------------------ cache key

namespace {

// FNV-1a, 64 bit, over exact bytes (doubles as their IEEE bits).
struct Fnv1a {
    std::uint64_t h = 0xcbf29ce484222325ull;
    void bytes(const void* data, std::size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < n; ++i) {
            h ^= p[i];
            h *= 0x100000001b3ull;
        }
    }
    template <class T>
    void value(const T& v) {
        bytes(&v, sizeof(T));
    }
};

}  // namespace

std::string reference_cache_key(const TetMesh& mesh, const TransferFunction& tf, const CameraState& cam,
                                const ReferenceOptions& opt) {
    Fnv1a f;
    const char version[] = "ptvk-reference-v1";  // bump when the algorithm changes the bits
    f.bytes(version, sizeof(version) - 1);
    f.value(std::uint64_t(mesh.positions.size()));
    for (const auto& p : mesh.positions) {
        f.value(p.x);
        f.value(p.y);
        f.value(p.z);
    }
    f.value(std::uint64_t(mesh.tets.size()));
    for (const auto& t : mesh.tets)
        for (std::uint32_t v : t) f.value(v);
    const auto& s = mesh.scalar();
    f.value(std::uint64_t(s.size()));
    for (double v : s) f.value(v);
    f.value(std::uint64_t(tf.points.size()));
    for (const auto& p : tf.points) {
        f.value(p.s);
        f.value(p.color.x);
        f.value(p.color.y);
        f.value(p.color.z);
        f.value(p.tau);
    }
    f.value(tf.opacity_scale);
    f.value(std::uint8_t(tf.normalized));
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            f.value(cam.view[c][r]);
            f.value(cam.proj[c][r]);
        }
    f.value(std::uint8_t(cam.ortho));
    f.value(opt.width);
    f.value(opt.height);
    f.value(opt.supersample);
    if (opt.start_at_near_plane) f.value(std::uint8_t(1));  // absent = eye start: older keys stay valid
    if (opt.opaque)  // absent = no context geometry: older keys stay valid
        for (const GltfMesh& m : opt.opaque->meshes) {
            f.value(std::uint64_t(m.indices.size()));
            for (std::uint32_t i : m.indices) f.value(i);
            for (const auto& v : m.positions) f.value(v.x), f.value(v.y), f.value(v.z);
            for (const auto& v : m.normals) f.value(v.x), f.value(v.y), f.value(v.z);
            for (int k = 0; k < 4; ++k) f.value(m.base_colour[k]);
        }
    char hex[17];
    std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(f.h));
    return hex;
}

}  // namespace ptvk
