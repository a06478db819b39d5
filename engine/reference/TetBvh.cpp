#include "reference/TetBvh.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace ptvk {

namespace {

constexpr std::uint32_t kBins = 16;      // binned SAH (Wald 2007): 16 bins are within a few % of a full sweep
constexpr std::uint32_t kLeafMin = 2;    // always a leaf at or below this many tets
constexpr std::uint32_t kLeafMax = 8;    // SAH may stop splitting up to this many
constexpr double kTraversalCost = 1.0;   // relative to one ray/tet test

struct Box {
    glm::dvec3 lo{std::numeric_limits<double>::infinity()};
    glm::dvec3 hi{-std::numeric_limits<double>::infinity()};
    void grow(const glm::dvec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    void grow(const Box& b) {
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
    bool empty() const { return !(lo.x <= hi.x); }
    double half_area() const {
        if (empty()) return 0.0;
        const glm::dvec3 e = hi - lo;
        return e.x * e.y + e.y * e.z + e.z * e.x;
    }
};

struct Prim {
    Box box;
    glm::dvec3 centroid{0.0};
    std::uint32_t tet = 0;
};

struct Task {
    std::uint32_t node;
    std::uint32_t begin, end;
    std::uint32_t depth;
};

}  // namespace

double TetInterval::lambda(int k, const glm::dvec3& p) const {
    return glm::dot(normal[k], p - anchor[k]) / side[k];
}

bool ray_tet_interval(const std::vector<glm::dvec3>& positions, const Tet& tet, const glm::dvec3& o,
                      const glm::dvec3& d, TetInterval& out) {
    double t_enter = -std::numeric_limits<double>::infinity();
    double t_exit = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 4; ++k) {
        // Face k is opposite vertex k. Sorting its indices makes the plane
        // (n, its anchor) a function of the face alone, identical for both
        // tets that share it: the shared parameter -w/dn is then the same
        // double for the exit of one and the entry of the other.
        std::array<std::uint32_t, 3> f{};
        int m = 0;
        for (int j = 0; j < 4; ++j)
            if (j != k) f[m++] = tet[j];
        std::sort(f.begin(), f.end());
        const glm::dvec3& a = positions[f[0]];
        const glm::dvec3 n = glm::cross(positions[f[1]] - a, positions[f[2]] - a);
        const double side = glm::dot(n, positions[tet[k]] - a);  // the interior's side of the plane
        if (!(side != 0.0)) return false;                          // flat (or NaN): no interior
        out.normal[k] = n;
        out.anchor[k] = a;
        out.side[k] = side;
        const double w = glm::dot(n, o - a);
        const double dn = glm::dot(n, d);
        // Inside this face's half-space: sigma * (w + t dn) >= 0.
        const bool positive = side > 0.0;
        if (dn == 0.0) {
            // Parallel to the plane. A ray exactly in the plane belongs to the
            // positive side only, so it is counted once, not by both tets.
            if (w == 0.0) {
                if (!positive) return false;
            } else if ((w > 0.0) != positive) {
                return false;
            }
            continue;
        }
        const double t = -w / dn;
        if ((dn > 0.0) == positive)
            t_enter = std::max(t_enter, t);
        else
            t_exit = std::min(t_exit, t);
    }
    if (!(t_enter <= t_exit)) return false;
    out.t_enter = t_enter;
    out.t_exit = t_exit;
    return true;
}

namespace {

// The non-degenerate tets' boxes and centroids, counting the skipped ones,
// and the largest coordinate magnitude of any box.
std::vector<Prim> make_prims(const std::vector<glm::dvec3>& positions, const std::vector<Tet>& tets,
                             std::size_t& skipped, double& scale) {
    std::vector<Prim> prims;
    prims.reserve(tets.size());
    scale = 0.0;
    for (std::size_t i = 0; i < tets.size(); ++i) {
        const Tet& t = tets[i];
        if (tet_degeneracy(positions, t) != Degeneracy::None) {  // the mesh's own test (TetMesh.hpp)
            ++skipped;
            continue;
        }
        Prim p;
        for (std::uint32_t v : t) {
            p.box.grow(positions[v]);
            p.centroid += 0.25 * positions[v];
        }
        p.tet = static_cast<std::uint32_t>(i);
        scale = std::max({scale, std::abs(p.box.lo.x), std::abs(p.box.lo.y), std::abs(p.box.lo.z),
                          std::abs(p.box.hi.x), std::abs(p.box.hi.y), std::abs(p.box.hi.z)});
        prims.push_back(p);
    }
    return prims;
}

// Where a node over prims[begin, end) (bounds `box`, centroid bounds
// `cbox`) splits: the partition point, or `end` for a leaf. Binned SAH on
// the centroids' longest axis; the median by index where no spatial split
// helps (coincident centroids, or all in one bin) and the node is too big
// for a leaf.
std::uint32_t split_point(std::vector<Prim>& prims, std::uint32_t begin, std::uint32_t end, const Box& box,
                          const Box& cbox) {
    const std::uint32_t count = end - begin;
    if (count <= kLeafMin) return end;
    const glm::dvec3 ext = cbox.hi - cbox.lo;
    const int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
    if (!(ext[axis] > 0.0)) return count <= kLeafMax ? end : begin + count / 2;  // every centroid coincides
    const double lo = cbox.lo[axis], inv = double(kBins) / ext[axis];
    auto bin_of = [&](const Prim& p) {
        // Clamped in double before the cast (a cast of an out-of-range
        // double is undefined); NaN cannot occur for validated meshes and
        // would land in bin 0.
        const double b = std::min(double(kBins - 1), std::max(0.0, (p.centroid[axis] - lo) * inv));
        return static_cast<std::uint32_t>(b);
    };
    std::array<Box, kBins> bins{};
    std::array<std::uint32_t, kBins> counts{};
    for (std::uint32_t i = begin; i < end; ++i) {
        const std::uint32_t b = bin_of(prims[i]);
        bins[b].grow(prims[i].box);
        ++counts[b];
    }
    // Right-to-left sweep, then left-to-right: cost of each split plane.
    std::array<double, kBins> right_cost{};
    Box acc;
    std::uint32_t n = 0;
    for (std::uint32_t b = kBins - 1; b > 0; --b) {
        acc.grow(bins[b]);
        n += counts[b];
        right_cost[b] = acc.half_area() * n;
    }
    double best = std::numeric_limits<double>::infinity();
    std::uint32_t best_bin = 0;
    acc = Box{};
    n = 0;
    for (std::uint32_t b = 0; b + 1 < kBins; ++b) {
        acc.grow(bins[b]);
        n += counts[b];
        if (n == 0 || n == count) continue;
        const double c = acc.half_area() * n + right_cost[b + 1];
        if (c < best) {
            best = c;
            best_bin = b;
        }
    }
    const double leaf_cost = box.half_area() * count;
    const double split_cost = kTraversalCost * box.half_area() + best;
    if (count <= kLeafMax && !(split_cost < leaf_cost)) return end;
    if (std::isinf(best)) return begin + count / 2;  // all in one bin (clustered): median by index
    auto it = std::partition(prims.begin() + begin, prims.begin() + end,
                             [&](const Prim& p) { return bin_of(p) <= best_bin; });
    return static_cast<std::uint32_t>(it - prims.begin());
}

}  // namespace

TetBvh TetBvh::build(const std::vector<glm::dvec3>& positions, const std::vector<Tet>& tets) {
    TetBvh bvh;
    double scale = 0.0;
    std::vector<Prim> prims = make_prims(positions, tets, bvh.skipped_, scale);
    if (prims.empty()) return bvh;
    // Boxes are padded so the conservative box test can never reject a tet
    // that the exact plane test would accept because of rounding.
    const double pad = 1e-10 * scale + std::numeric_limits<double>::min();

    bvh.nodes_.reserve(2 * prims.size());
    bvh.nodes_.emplace_back();
    std::vector<Task> stack{{0, 0, static_cast<std::uint32_t>(prims.size()), 1}};
    while (!stack.empty()) {
        const Task task = stack.back();
        stack.pop_back();
        bvh.depth_ = std::max(bvh.depth_, task.depth);
        Box box, cbox;
        for (std::uint32_t i = task.begin; i < task.end; ++i) {
            box.grow(prims[i].box);
            cbox.grow(prims[i].centroid);
        }
        TetBvhNode& node = bvh.nodes_[task.node];
        node.lo = box.lo - glm::dvec3(pad);
        node.hi = box.hi + glm::dvec3(pad);
        const std::uint32_t mid = split_point(prims, task.begin, task.end, box, cbox);
        if (mid == task.end) {
            node.first = task.begin;
            node.count = task.end - task.begin;
            continue;
        }
        const auto left = static_cast<std::uint32_t>(bvh.nodes_.size());
        node.first = left;
        node.count = 0;
        bvh.nodes_.emplace_back();  // `node` is not used past here: the vector may move
        bvh.nodes_.emplace_back();
        stack.push_back({left + 1, mid, task.end, task.depth + 1});
        stack.push_back({left, task.begin, mid, task.depth + 1});
    }
    bvh.order_.resize(prims.size());
    for (std::size_t i = 0; i < prims.size(); ++i) bvh.order_[i] = prims[i].tet;
    return bvh;
}

void TetBvh::candidates(const glm::dvec3& o, const glm::dvec3& d, double t_min, double t_max,
                        std::vector<std::uint32_t>& stack, std::vector<std::uint32_t>& out) const {
    if (nodes_.empty()) return;
    glm::dvec3 inv;
    for (int k = 0; k < 3; ++k) inv[k] = d[k] != 0.0 ? 1.0 / d[k] : 0.0;
    auto hits = [&](const TetBvhNode& n) {
        double t0 = t_min, t1 = t_max;
        for (int k = 0; k < 3; ++k) {
            if (d[k] == 0.0) {
                if (o[k] < n.lo[k] || o[k] > n.hi[k]) return false;
                continue;
            }
            double a = (n.lo[k] - o[k]) * inv[k], b = (n.hi[k] - o[k]) * inv[k];
            if (a > b) std::swap(a, b);
            t0 = std::max(t0, a);
            t1 = std::min(t1, b);
        }
        return t0 <= t1;
    };
    stack.clear();
    stack.push_back(0);
    while (!stack.empty()) {
        const TetBvhNode& n = nodes_[stack.back()];
        stack.pop_back();
        if (!hits(n)) continue;
        if (n.count > 0) {
            for (std::uint32_t i = 0; i < n.count; ++i) out.push_back(order_[n.first + i]);
        } else {
            stack.push_back(n.first + 1);
            stack.push_back(n.first);
        }
    }
}

}  // namespace ptvk
