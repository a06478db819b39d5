// OFF tetrahedral meshes, the variant used by the HAVS / Projected
// Tetrahedra test data sets (Callahan et al.; Marroquim et al. 2006):
//
//   [OFF]                      optional keyword (any case); '#' lines are comments
//   numVerts numTets [n]       an optional third count (surface-OFF's edge count) is ignored
//   x y z s                    numVerts lines; s, the point scalar "scalar", is optional
//                              but must be present on all lines or on none
//   i j k l                    numTets lines of 0-based vertex indices; a line of 5
//                              integers is read as "4 i j k l" (a surface-OFF style
//                              count, which must then be 4)
//
// Parsing is line-strict (extra values on a line are an error) so that a
// file with an unexpected layout fails with its line number instead of being
// silently misread.
#include "core/TextReader.hpp"
#include "mesh/LoaderSupport.hpp"
#include "mesh/MeshLoader.hpp"

#include <limits>

namespace ptvk {
namespace {

struct OffCounts {
    std::uint64_t vertices = 0, tets = 0;
};

// "[OFF] numVerts numTets [n]", checked against the bytes that follow.
Result<OffCounts> read_counts(TextReader& r) {
    skip_comment_lines(r);
    if (iequals(r.peek_token(), "OFF")) {
        (void)r.next_token();
        skip_comment_lines(r);
    }
    const auto first = r.peek_token();
    if (!first.empty() && !parse_int(first))
        return r.error("expected the keyword 'OFF' or the vertex count, got " + quote_token(first));
    OffCounts n;
    PTVK_TRY(n.vertices, r.next_uint("the vertex count"));
    PTVK_TRY(n.tets, r.next_uint("the tet count"));
    if (r.more_on_line()) {
        PTVK_TRY(const std::uint64_t edges, r.next_uint("the edge count (or nothing) after the tet count"));
        (void)edges;
    }
    if (r.more_on_line()) return r.error("unexpected extra value " + quote_token(r.peek_token()) + " after the counts");
    // "x y z\n" takes at least 6 bytes and "i j k l\n" at least 8, so larger
    // counts cannot be honest; refuse them before allocating.
    const std::uint64_t left = r.remaining_bytes();
    if (n.vertices > left / 6 || n.tets > left / 8 || n.vertices * 6 + n.tets * 8 > left)
        return r.error("the header declares " + std::to_string(n.vertices) + " vertices and " +
                       std::to_string(n.tets) + " tets, more than the remaining " + std::to_string(left) +
                       " bytes can hold");
    if (n.vertices > std::numeric_limits<std::uint32_t>::max())
        return r.error("too many vertices (" + std::to_string(n.vertices) + ") for 32-bit indices");
    return n;
}

// The vertex lines "x y z [s]"; the scalar (empty if vertex 0 has none)
// must be on all lines or on none.
Result<std::vector<double>> read_vertices(TextReader& r, std::uint64_t nv, TetMesh& mesh) {
    mesh.positions.resize(static_cast<std::size_t>(nv));
    std::vector<double> scalar;
    bool has_scalar = false;
    for (std::uint64_t i = 0; i < nv; ++i) {
        skip_comment_lines(r);
        auto& p = mesh.positions[static_cast<std::size_t>(i)];
        PTVK_TRY(p.x, read_real(r, {"vertex", i, "x"}));
        PTVK_TRY(p.y, read_real(r, {"vertex", i, "y"}));
        PTVK_TRY(p.z, read_real(r, {"vertex", i, "z"}));
        const bool more = r.more_on_line();
        if (i == 0) {
            has_scalar = more;
            if (has_scalar) scalar.resize(static_cast<std::size_t>(nv));
        } else if (more != has_scalar) {
            return r.error(std::string("vertex ") + std::to_string(i) +
                           (has_scalar ? " has no scalar, but vertex 0 has one" : " has a scalar, but vertex 0 has none"));
        }
        if (has_scalar) {
            PTVK_TRY(scalar[static_cast<std::size_t>(i)], read_real(r, {"vertex", i, "scalar"}));
        }
        PTVK_CHECK_OK(expect_end_of_line(r, {"vertex", i}));
    }
    return scalar;
}

// The tet lines "i j k l" (or "4 i j k l"), indices below nv.
Result<void> read_tets(TextReader& r, std::uint64_t nt, std::uint64_t nv, TetMesh& mesh) {
    mesh.tets.resize(static_cast<std::size_t>(nt));
    for (std::uint64_t t = 0; t < nt; ++t) {
        skip_comment_lines(r);
        std::int64_t v[5];
        int n = 0;
        for (; n < 4; ++n) {
            PTVK_TRY(v[n], read_int(r, {"tet", t, "vertex", n}));
        }
        if (r.more_on_line()) {
            // "4 i j k l": the first integer was a per-cell vertex count.
            PTVK_TRY(v[4], read_int(r, {"tet", t, "vertex", 3}));
            if (v[0] != 4)
                return r.error("tet " + std::to_string(t) + " starts with vertex count " + std::to_string(v[0]) +
                               "; only tetrahedra (4) are supported");
            for (int k = 0; k < 4; ++k) v[k] = v[k + 1];
        }
        PTVK_CHECK_OK(expect_end_of_line(r, {"tet", t}));
        for (int k = 0; k < 4; ++k) {
            if (v[k] < 0 || static_cast<std::uint64_t>(v[k]) >= nv)
                return r.error("tet " + std::to_string(t) + " vertex " + std::to_string(k) + " is " +
                               std::to_string(v[k]) + ", outside [0, " + std::to_string(nv) + ")");
            mesh.tets[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(v[k]);
        }
    }
    return success();
}

}  // namespace

Result<TetMesh> parse_off(const std::string& name, std::string_view data, const MeshLoadOptions& opts) {
    TextReader r(name, data);
    PTVK_TRY(const OffCounts n, read_counts(r));
    TetMesh mesh;
    PTVK_TRY(std::vector<double> scalar, read_vertices(r, n.vertices, mesh));
    PTVK_CHECK_OK(read_tets(r, n.tets, n.vertices, mesh));
    skip_comment_lines(r);
    if (!r.at_end())
        return r.error("unexpected data " + quote_token(r.peek_token()) + " after the last tet (the header declares " +
                       std::to_string(n.tets) + ")");
    if (!scalar.empty()) mesh.add_scalar("scalar", std::move(scalar));
    PTVK_CHECK_OK(finish_loaded_mesh(mesh, name, opts));
    return mesh;
}

}  // namespace ptvk
