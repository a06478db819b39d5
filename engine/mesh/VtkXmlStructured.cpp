// The shared structured-grid reading of VtkXmlStructured.hpp.
#include "mesh/VtkXmlStructured.hpp"

#include "core/TextReader.hpp"
#include "mesh/CellSplit.hpp"
#include "mesh/VtkCells.hpp"

#include <cmath>
#include <limits>

namespace ptvk {

namespace {

std::vector<std::string_view> split_words(std::string_view s) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && is_xml_space(s[i])) ++i;
        const std::size_t b = i;
        while (i < s.size() && !is_xml_space(s[i])) ++i;
        if (i > b) out.push_back(s.substr(b, i - b));
        if (out.size() > 64) break;  // more than any list attribute holds; the caller reports the count
    }
    return out;
}

}  // namespace

std::array<std::uint32_t, 3> Extent::dims() const {
    return {static_cast<std::uint32_t>(hi[0] - lo[0] + 1), static_cast<std::uint32_t>(hi[1] - lo[1] + 1),
            static_cast<std::uint32_t>(hi[2] - lo[2] + 1)};
}

std::uint64_t Extent::points() const {
    const auto d = dims();
    return std::uint64_t(d[0]) * d[1] * d[2];
}

std::uint64_t Extent::cells() const {
    std::uint64_t n = 1;
    for (auto d : dims()) n *= d > 1 ? d - 1 : 1;
    return n;
}

std::string Extent::text() const {
    std::string s;
    for (int a = 0; a < 3; ++a) s += (a ? " " : "") + std::to_string(lo[a]) + " " + std::to_string(hi[a]);
    return s;
}

Result<Extent> read_extent(const VtkXmlFile& f, const XmlNode& n, std::string_view key) {
    auto v = xml_attr(n, key);
    if (!v) return f.err(n, "<" + std::string(n.name) + "> has no " + std::string(key) + " attribute");
    const auto words = split_words(*v);
    if (words.size() != 6)
        return f.err(n, std::string(key) + " must be six integers (x0 x1 y0 y1 z0 z1), got " + quote_token(*v));
    Extent e;
    constexpr std::int64_t kLimit = std::int64_t(1) << 40;
    for (int a = 0; a < 3; ++a) {
        auto lo = parse_int(words[2 * a]), hi = parse_int(words[2 * a + 1]);
        if (!lo || !hi || std::abs(*lo) > kLimit || std::abs(*hi) > kLimit)
            return f.err(n, std::string(key) + " must be six integers (x0 x1 y0 y1 z0 z1), got " + quote_token(*v));
        if (*hi < *lo)
            return f.err(n, std::string(key) + " " + quote_token(*v) + ": axis " + std::to_string(a) + " ends (" +
                                std::to_string(*hi) + ") before it starts (" + std::to_string(*lo) + ")");
        if (*hi - *lo >= (std::int64_t(1) << 31))
            return f.err(n, std::string(key) + " " + quote_token(*v) + ": axis " + std::to_string(a) +
                                " has more than 2^31 points");
        e.lo[a] = *lo;
        e.hi[a] = *hi;
    }
    // Each axis is below 2^31 points, so the product of two cannot overflow.
    const auto d = e.dims();
    if (std::uint64_t(d[0]) * d[1] > (std::uint64_t(1) << 40) / d[2])
        return f.err(n, std::string(key) + " " + quote_token(*v) + " has more than 2^40 points");
    return e;
}

Result<std::vector<double>> read_real_list(const VtkXmlFile& f, const XmlNode& node, std::string_view key,
                                           std::size_t n, std::vector<double> fallback) {
    auto v = xml_attr(node, key);
    if (!v) {
        if (!fallback.empty()) return fallback;
        return f.err(node, "<" + std::string(node.name) + "> has no " + std::string(key) + " attribute");
    }
    const auto words = split_words(*v);
    if (words.size() != n)
        return f.err(node, std::string(key) + " must be " + std::to_string(n) + " numbers, got " + quote_token(*v));
    std::vector<double> out;
    for (auto w : words) {
        auto d = parse_double(w);
        if (!d || !std::isfinite(*d))
            return f.err(node, std::string(key) + " must be " + std::to_string(n) + " finite numbers, got " +
                                   quote_token(*v));
        out.push_back(*d);
    }
    return out;
}

namespace {

// Splits the piece's cells into tets appended to `out` (indices from
// `base`). The 5-tet split alternates with the parity of i+j+k; a piece
// whose extent starts at an odd i+j+k would restart the pattern, so it is
// split as the cells i >= 1 of a grid one point wider in x with the first
// column blanked, whose parity is shifted by one: every piece then takes
// its cells' diagonals from the WHOLE extent's pattern and two pieces agree
// on the face they share.
void split_piece(const Extent& ext, HexSplit split, std::uint32_t base, std::vector<Tet>& out) {
    const auto d = ext.dims();
    const std::size_t first = out.size();
    const bool shifted = split == HexSplit::Five && ((ext.lo[0] + ext.lo[1] + ext.lo[2]) & 1) != 0;
    if (!shifted) {
        split_structured(d, split, nullptr, out);
        for (std::size_t t = first; t < out.size(); ++t)
            for (auto& v : out[t]) v += base;
        return;
    }
    const std::array<std::uint32_t, 3> wide{d[0] + 1, d[1], d[2]};
    std::vector<std::uint8_t> keep(std::size_t(wide[0]) * wide[1] * wide[2], 1);
    for (std::size_t r = 0; r < keep.size(); r += wide[0]) keep[r] = 0;
    split_structured(wide, split, &keep, out);
    for (std::size_t t = first; t < out.size(); ++t)
        for (auto& v : out[t]) {
            const std::uint32_t i = v % wide[0], row = v / wide[0];  // row = j + d1 k
            v = base + (i - 1) + d[0] * row;
        }
}

class StructuredReader {
public:
    StructuredReader(VtkXmlFile& f, const MeshLoadOptions& opts, const StructuredGeometry& g)
        : f_(f), opts_(opts), geometry_(g) {}
    Result<VtkXmlDataset> read(std::string_view grid_tag);

private:
    Result<void> read_piece(const XmlNode& grid, const XmlNode& piece, const Extent& whole, std::size_t index);

    VtkXmlFile& f_;
    const MeshLoadOptions& opts_;
    const StructuredGeometry& geometry_;
    VtkXmlDataset ds_;
    VtkXmlFieldSet fields_;
    std::vector<std::uint64_t> cell_first_tet_;
    std::string flat_;  // the extent of a piece with no volume, for the message
};

Result<void> StructuredReader::read_piece(const XmlNode& grid, const XmlNode& piece, const Extent& whole,
                                          std::size_t index) {
    PTVK_TRY(Extent ext, read_extent(f_, piece, "Extent"));
    for (int a = 0; a < 3; ++a)
        if (ext.lo[a] < whole.lo[a] || ext.hi[a] > whole.hi[a])
            return f_.err(piece, "piece " + std::to_string(index) + " Extent '" + ext.text() +
                                     "' lies outside the WholeExtent '" + whole.text() + "'");
    const std::uint64_t np = ext.points(), nc = ext.cells();
    const std::uint64_t base = ds_.mesh.positions.size();
    if (np > std::numeric_limits<std::uint32_t>::max() - 1 - base)
        return f_.err(piece, "Extent '" + ext.text() + "' has " + std::to_string(np) +
                                 " points, more than 32-bit indices can address");
    // The arrays first: their reads check the counts against the data in
    // the file, so the geometry built from the extent is bounded by it.
    const XmlNode* pd = f_.child(piece, "PointData");
    const XmlNode* cd = f_.child(piece, "CellData");
    if (pd) PTVK_CHECK_OK(fields_.read(f_, *pd, false, np, index));
    if (cd) PTVK_CHECK_OK(fields_.read(f_, *cd, true, nc, index));
    PTVK_CHECK_OK(geometry_(f_, grid, piece, ext, ds_.mesh.positions));
    if (ds_.mesh.positions.size() != base + np)
        return f_.err(piece, "internal: the geometry of Extent '" + ext.text() + "' has the wrong point count");
    const std::size_t first = ds_.mesh.tets.size();
    split_piece(ext, opts_.split, static_cast<std::uint32_t>(base), ds_.mesh.tets);
    const std::uint64_t per_cell = ds_.mesh.tets.size() > first ? (ds_.mesh.tets.size() - first) / nc : 0;
    if (per_cell == 0 && flat_.empty()) flat_ = ext.text();
    for (std::uint64_t c = 0; c < nc; ++c) cell_first_tet_.push_back(first + c * per_cell);
    return success();
}

Result<VtkXmlDataset> StructuredReader::read(std::string_view grid_tag) {
    const XmlNode* grid = f_.child(f_.root(), grid_tag);
    if (!grid) return f_.err(f_.root(), "<VTKFile> has no <" + std::string(grid_tag) + ">");
    PTVK_TRY(Extent whole, read_extent(f_, *grid, "WholeExtent"));
    std::size_t npieces = 0;
    for (const XmlNode* piece : f_.doc().children(*grid, "Piece")) PTVK_CHECK_OK(read_piece(*grid, *piece, whole, npieces++));
    if (npieces == 0) return f_.err(*grid, "<" + std::string(grid_tag) + "> has no <Piece>");
    if (ds_.mesh.tets.empty()) {
        ds_.no_volume = "the " + std::string(grid_tag) + " is not 3D (Extent '" + flat_ +
                        "' has an axis of one point), so there are zero tetrahedra";
        return std::move(ds_);
    }
    fields_.finish(npieces, [&](const std::vector<double>& per_cell) {
        return vtk::cell_values_to_tets(per_cell, cell_first_tet_, ds_.mesh.tets.size());
    }, ds_);
    return std::move(ds_);
}

}  // namespace

Result<VtkXmlDataset> read_structured(const std::string& name, std::string_view data, std::string_view grid_tag,
                                      const MeshLoadOptions& opts, const StructuredGeometry& geometry) {
    PTVK_TRY(VtkXmlFile f, VtkXmlFile::parse(name, data, {grid_tag}));
    StructuredReader r(f, opts, geometry);
    return r.read(grid_tag);
}

}  // namespace ptvk
