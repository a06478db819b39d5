// Legacy VTK dataset sections (POINTS, CELLS, CELL_TYPES, DIMENSIONS,
// X/Y/Z_COORDINATES) and the mesh each DATASET becomes: unstructured cells
// through VtkCells.hpp, grids split like every structured volume.
#include "mesh/VtkLegacyParser.hpp"

#include <bit>
#include <cmath>
#include <limits>

namespace ptvk::legacy_vtk {

Result<void> LegacyParser::read_dimensions() {
    if (dims_) return s_.error("a second DIMENSIONS");
    std::array<std::uint32_t, 3> d{};
    for (auto& v : d) {
        PTVK_TRY(std::uint64_t x, read_count("a DIMENSIONS value", std::numeric_limits<std::uint32_t>::max()));
        if (x == 0) return s_.error("DIMENSIONS must be at least 1");
        v = static_cast<std::uint32_t>(x);
    }
    if (std::uint64_t(d[0]) * d[1] * d[2] > std::numeric_limits<std::uint32_t>::max() - 1)
        return s_.error("DIMENSIONS " + std::to_string(d[0]) + " " + std::to_string(d[1]) + " " +
                        std::to_string(d[2]) + " give more points than 32-bit indices can address");
    if (points_ && points_->size() != std::uint64_t(d[0]) * d[1] * d[2])
        return s_.error("DIMENSIONS give " + std::to_string(std::uint64_t(d[0]) * d[1] * d[2]) +
                        " points, but POINTS declares " + std::to_string(points_->size()));
    dims_ = d;
    return success();
}

// RECTILINEAR_GRID: "X_COORDINATES n type" and n values, one axis each.
Result<void> LegacyParser::read_coordinates(int axis) {
    const std::string what = std::string(1, static_cast<char>('X' + axis)) + "_COORDINATES";
    if (coords_[static_cast<std::size_t>(axis)]) return s_.error("a second " + what);
    coords_mark_[static_cast<std::size_t>(axis)] = s_.mark();
    PTVK_TRY(std::uint64_t n, read_count("the " + what + " count", std::numeric_limits<std::uint32_t>::max()));
    if (dims_ && n != (*dims_)[static_cast<std::size_t>(axis)])
        return s_.error(what + " declares " + std::to_string(n) + " values, but DIMENSIONS give " +
                        std::to_string((*dims_)[static_cast<std::size_t>(axis)]));
    PTVK_TRY(LegacyType t, read_type());
    PTVK_TRY(coords_[static_cast<std::size_t>(axis)], read_doubles(n, t, what, true));
    return success();
}

Result<void> LegacyParser::read_points() {
    if (points_) return s_.error("a second POINTS section");
    points_mark_ = s_.mark();
    // Point ids must fit the engine's uint32 indices (one id is kept spare).
    PTVK_TRY(std::uint64_t n, read_count("the POINTS count", std::numeric_limits<std::uint32_t>::max() - 1));
    PTVK_TRY(LegacyType t, read_type());
    if (dims_ && n != std::uint64_t((*dims_)[0]) * (*dims_)[1] * (*dims_)[2])
        return s_.error_at(points_mark_, "POINTS declares " + std::to_string(n) + " points, but DIMENSIONS give " +
                                             std::to_string(std::uint64_t((*dims_)[0]) * (*dims_)[1] * (*dims_)[2]));
    PTVK_TRY(std::vector<double> xyz, read_doubles(n * 3, t, "POINTS coordinate", true));
    std::vector<glm::dvec3> p(n);
    for (std::size_t i = 0; i < n; ++i) p[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
    points_ = std::move(p);
    return success();
}

Result<void> LegacyParser::read_cells() {
    if (have_cells_) return s_.error("a second CELLS section");
    cells_mark_ = s_.mark();
    PTVK_TRY(std::uint64_t a, read_count("the CELLS count", std::numeric_limits<std::int64_t>::max()));
    PTVK_TRY(std::uint64_t b, read_count("the CELLS size", std::numeric_limits<std::int64_t>::max()));
    // VTK 5.1 layout: "CELLS nOffsets nConnectivity" then "OFFSETS type"
    // and "CONNECTIVITY type" arrays. Detect it by the keyword after the line.
    bool v51 = false;
    if (binary_) {
        // In binary the old layout's data starts right after the newline;
        // do not skip whitespace, which may be data.
        std::string_view rest = s_.data().substr(s_.pos());
        const std::size_t nl = rest.find('\n');
        if (nl != std::string_view::npos) {
            std::string_view next = rest.substr(nl + 1);
            v51 = next.size() >= 8 && iequals(next.substr(0, 7), "OFFSETS") && is_space(next[7]);
        }
    } else {
        s_.skip_space();
        std::string_view rest = s_.data().substr(s_.pos());
        v51 = rest.size() >= 8 && iequals(rest.substr(0, 7), "OFFSETS") && is_space(rest[7]);
    }
    PTVK_CHECK_OK(v51 ? read_cells_v51(a, b) : read_cells_legacy(a, b));
    have_cells_ = true;
    return success();
}

// "OFFSETS type" with `noffsets` values, then "CONNECTIVITY type" with `nconn`.
Result<void> LegacyParser::read_cells_v51(std::uint64_t noffsets, std::uint64_t nconn) {
    if (binary_) s_.skip_line();
    (void)s_.token();  // OFFSETS
    if (noffsets == 0) return s_.error("CELLS declares 0 offsets; the 5.1 layout needs at least one (0)");
    PTVK_TRY(LegacyType ot, read_type());
    PTVK_TRY(std::vector<std::int64_t> off, read_ints(noffsets, ot, "OFFSETS"));
    auto kw = s_.token();
    if (!iequals(kw, "CONNECTIVITY")) return s_.error("expected 'CONNECTIVITY', got " + quote_token(kw));
    PTVK_TRY(LegacyType ct, read_type());
    PTVK_TRY(std::vector<std::int64_t> conn, read_ints(nconn, ct, "CONNECTIVITY"));
    cells_.offsets.resize(noffsets);
    for (std::size_t i = 0; i < noffsets; ++i) {
        if (off[i] < 0 || (i > 0 && off[i] < off[i - 1]) || static_cast<std::uint64_t>(off[i]) > nconn)
            return s_.error_at(cells_mark_, "OFFSETS value " + std::to_string(i) + " (" + std::to_string(off[i]) +
                                                ") is negative, decreasing or past the " + std::to_string(nconn) +
                                                " connectivity ids");
        cells_.offsets[i] = static_cast<std::uint64_t>(off[i]);
    }
    if (cells_.offsets[0] != 0) return s_.error_at(cells_mark_, "the first OFFSETS value must be 0");
    if (cells_.offsets.back() != nconn)
        return s_.error_at(cells_mark_, "the last OFFSETS value is " + std::to_string(cells_.offsets.back()) +
                                            ", but CONNECTIVITY has " + std::to_string(nconn) + " ids");
    cells_.connectivity = std::move(conn);
    cells_n_ = noffsets - 1;
    return success();
}

// Legacy layout: per cell "npts id0 id1 ...", `size` integers in all.
Result<void> LegacyParser::read_cells_legacy(std::uint64_t ncells, std::uint64_t size) {
    if (ncells > size)
        return s_.error_at(cells_mark_, "CELLS declares " + std::to_string(ncells) + " cells in only " +
                                            std::to_string(size) + " integers");
    PTVK_TRY(std::vector<std::int64_t> raw, read_ints(size, LegacyType{ValueType::Int32}, "CELLS"));
    cells_.offsets.clear();
    cells_.offsets.reserve(ncells + 1);
    cells_.offsets.push_back(0);
    cells_.connectivity.clear();
    cells_.connectivity.reserve(size - ncells);
    std::size_t p = 0;
    for (std::size_t c = 0; c < ncells; ++c) {
        if (p >= raw.size())
            return s_.error_at(cells_mark_, "CELLS size " + std::to_string(size) + " ends before cell " +
                                                std::to_string(c) + " of " + std::to_string(ncells));
        const std::int64_t npts = raw[p++];
        if (npts < 0 || static_cast<std::uint64_t>(npts) > raw.size() - p)
            return s_.error_at(cells_mark_, "cell " + std::to_string(c) + " declares " + std::to_string(npts) +
                                                " points, but only " + std::to_string(raw.size() - p) +
                                                " integers of the CELLS size remain");
        cells_.connectivity.insert(cells_.connectivity.end(), raw.begin() + static_cast<std::ptrdiff_t>(p),
                                   raw.begin() + static_cast<std::ptrdiff_t>(p + static_cast<std::size_t>(npts)));
        p += static_cast<std::size_t>(npts);
        cells_.offsets.push_back(cells_.connectivity.size());
    }
    if (p != raw.size())
        return s_.error_at(cells_mark_, "CELLS size is " + std::to_string(size) + ", but its " +
                                            std::to_string(ncells) + " cells use " + std::to_string(p) + " integers");
    cells_n_ = ncells;
    return success();
}

Result<void> LegacyParser::read_cell_types() {
    if (have_types_) return s_.error("a second CELL_TYPES section");
    types_mark_ = s_.mark();
    PTVK_TRY(std::uint64_t n, read_count("the CELL_TYPES count", std::numeric_limits<std::int64_t>::max()));
    PTVK_TRY(std::vector<std::int64_t> types, read_ints(n, LegacyType{ValueType::Int32}, "CELL_TYPES"));
    for (std::size_t c = 0; c < types.size(); ++c)
        if (auto r = vtk::check_cell_type(types[c], c); !r) return s_.error_at(types_mark_, r.error().message);
    cells_.types = std::move(types);
    have_types_ = true;
    return success();
}

Result<TetMesh> LegacyParser::build_unstructured() {
    if (!points_) return Error::in_file(s_.name(), "UNSTRUCTURED_GRID has no POINTS section");
    if (!have_cells_) return Error::in_file(s_.name(), "UNSTRUCTURED_GRID has no CELLS section");
    if (!have_types_) return Error::in_file(s_.name(), "UNSTRUCTURED_GRID has no CELL_TYPES section");
    if (cells_.types.size() != cells_n_)
        return s_.error_at(types_mark_, "CELL_TYPES declares " + std::to_string(cells_.types.size()) +
                                            " cells, but CELLS declares " + std::to_string(cells_n_));
    if (have_point_data_ && point_data_n_ != points_->size())
        return s_.error_at(point_data_mark_, "POINT_DATA declares " + std::to_string(point_data_n_) +
                                                 " values, but there are " + std::to_string(points_->size()) +
                                                 " points");
    if (have_cell_data_ && cell_data_n_ != cells_n_)
        return s_.error_at(cell_data_mark_, "CELL_DATA declares " + std::to_string(cell_data_n_) +
                                                " values, but there are " + std::to_string(cells_n_) + " cells");
    TetMesh mesh;
    vtk::TetConversion conv;
    if (auto r = vtk::cells_to_tets(cells_, *points_, points_->size(), 0, opts_.higher_order, mesh.tets, conv); !r)
        return s_.error_at(cells_mark_, r.error().message);
    if (mesh.tets.empty())
        return Error::in_file(s_.name(), "no 3D cells (" + std::to_string(conv.skipped_cells) +
                                             " cells of lower dimension were skipped), so there are zero tetrahedra");
    cells_ = {};
    mesh.positions = std::move(*points_);
    conv.derived.finish(mesh);  // face, body and centroid vertices the splits added
    PTVK_CHECK_OK(attach_fields(mesh, conv.cell_first_tet, &conv.derived));
    return mesh;
}

namespace {

// The cells of a grid with d points along each axis (an axis of one point
// adds no layer of cells).
std::uint64_t grid_cell_count(const std::array<std::uint32_t, 3>& d) {
    std::uint64_t ncells = 1;
    for (auto v : d) ncells *= v > 1 ? v - 1 : 1;
    return ncells;
}

}  // namespace

// POINT_DATA and CELL_DATA against the grid DIMENSIONS give (POINTS, where
// the dataset has them, was checked against DIMENSIONS when read), and the
// grid having 3D cells at all.
Result<void> LegacyParser::check_grid_counts() {
    const auto d = *dims_;
    const std::uint64_t npoints = std::uint64_t(d[0]) * d[1] * d[2];
    const std::uint64_t ncells = grid_cell_count(d);
    if (have_point_data_ && point_data_n_ != npoints)
        return s_.error_at(point_data_mark_, "POINT_DATA declares " + std::to_string(point_data_n_) +
                                                 " values, but DIMENSIONS give " + std::to_string(npoints) + " points");
    if (have_cell_data_ && cell_data_n_ != ncells)
        return s_.error_at(cell_data_mark_, "CELL_DATA declares " + std::to_string(cell_data_n_) +
                                                " values, but DIMENSIONS give " + std::to_string(ncells) + " cells");
    if (d[0] < 2 || d[1] < 2 || d[2] < 2)
        return s_.error_at(dims_mark_, "DIMENSIONS " + std::to_string(d[0]) + " " + std::to_string(d[1]) + " " +
                                           std::to_string(d[2]) + " have no 3D cells, so there are zero tetrahedra");
    return success();
}

// The point and cell arrays on a split grid: split_structured emits the
// same number of tets for each cell, in VTK's cell order (x fastest).
Result<void> LegacyParser::attach_grid_fields(TetMesh& mesh) {
    const std::uint64_t per = opts_.split == HexSplit::Five ? 5 : 6;
    std::vector<std::uint64_t> first(have_cell_data_ ? grid_cell_count(*dims_) : 0);
    for (std::size_t c = 0; c < first.size(); ++c) first[c] = c * per;
    return attach_fields(mesh, first);
}

// A grid's points (i fastest) split like every structured volume.
Result<TetMesh> LegacyParser::grid_mesh(std::vector<glm::dvec3> positions) {
    TetMesh mesh;
    mesh.positions = std::move(positions);
    split_structured(*dims_, opts_.split, nullptr, mesh.tets);
    PTVK_CHECK_OK(attach_grid_fields(mesh));
    return mesh;
}

Result<TetMesh> LegacyParser::build_structured_grid() {
    if (!dims_) return Error::in_file(s_.name(), "STRUCTURED_GRID has no DIMENSIONS");
    if (!points_) return Error::in_file(s_.name(), "STRUCTURED_GRID has no POINTS section");
    PTVK_CHECK_OK(check_grid_counts());
    return grid_mesh(std::move(*points_));
}

Result<TetMesh> LegacyParser::build_rectilinear_grid() {
    if (!dims_) return Error::in_file(s_.name(), "RECTILINEAR_GRID has no DIMENSIONS");
    for (int a = 0; a < 3; ++a)
        if (!coords_[static_cast<std::size_t>(a)])
            return Error::in_file(s_.name(), "RECTILINEAR_GRID has no " + std::string(1, static_cast<char>('X' + a)) +
                                                 "_COORDINATES");
    PTVK_CHECK_OK(check_grid_counts());
    // Each axis is backed by file bytes, but their product is not: without
    // an array of the grid's size in the file, the grid would be as large as
    // three short axes claim.
    if (!grid_backed_) return Error::in_file(s_.name(), "RECTILINEAR_GRID has no point or cell data to render");
    const auto d = *dims_;
    const auto &x = *coords_[0], &y = *coords_[1], &z = *coords_[2];
    std::vector<glm::dvec3> p;
    p.reserve(std::size_t(d[0]) * d[1] * d[2]);
    for (std::uint32_t k = 0; k < d[2]; ++k)
        for (std::uint32_t j = 0; j < d[1]; ++j)
            for (std::uint32_t i = 0; i < d[0]; ++i) p.emplace_back(x[i], y[j], z[k]);
    return grid_mesh(std::move(p));
}

Result<TetMesh> LegacyParser::build_structured_points() {
    if (!dims_) return Error::in_file(s_.name(), "STRUCTURED_POINTS has no DIMENSIONS");
    PTVK_CHECK_OK(check_grid_counts());
    // The grid itself is only a header; without an array of its size in the
    // file, its size would be whatever the header claims.
    if (!grid_backed_) return Error::in_file(s_.name(), "STRUCTURED_POINTS has no point or cell data to render");
    TetMesh mesh = volume_to_tets(*dims_, spacing_, {}, opts_.split, "");
    mesh.scalars.clear();
    for (auto& p : mesh.positions) p += glm::dvec3(origin_[0], origin_[1], origin_[2]);
    PTVK_CHECK_OK(attach_grid_fields(mesh));
    return mesh;
}

}  // namespace ptvk::legacy_vtk
