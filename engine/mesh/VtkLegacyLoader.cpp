// Legacy VTK (.vtk) reader: "File Formats for VTK Version 4.2" (Kitware),
// plus the VTK 5.1 cell layout (CELLS followed by OFFSETS and CONNECTIVITY
// arrays) that VTK 9 writes. DATASET UNSTRUCTURED_GRID, STRUCTURED_POINTS,
// STRUCTURED_GRID and RECTILINEAR_GRID, ASCII or BINARY. In BINARY files
// every array is raw big-endian data that starts right after the newline ending its keyword
// line (vtkDataReader reads the rest of that line, then the bytes).
//
// Keyword lines are text in both modes, so errors name the line; once
// binary data has been read, line numbers no longer mean anything (binary
// bytes may contain newlines) and errors name the byte offset instead.
#include "mesh/VtkLegacyParser.hpp"

#include <bit>
#include <cctype>
#include <cmath>
#include <limits>

namespace ptvk::legacy_vtk {

Result<void> LegacyParser::parse_header() {
    // Line 1: "# vtk DataFile Version x.y" (vtkDataReader::ReadHeader).
    static constexpr std::string_view magic = "# vtk DataFile Version";
    auto first = s_.line_rest();
    if (!first || first->size() < magic.size() || !iequals(first->substr(0, magic.size()), magic))
        return Error::at_line(s_.name(), 1,
                              "not a legacy VTK file: the first line must start with '# vtk DataFile Version', got " +
                                  quote_token(first ? *first : std::string_view{}));
    // Line 2: a free-form title (may be empty).
    if (!s_.line_rest()) return Error::at_line(s_.name(), 2, "unexpected end of file, expected the title line");
    auto fmt = s_.token();
    if (iequals(fmt, "ASCII"))
        binary_ = false;
    else if (iequals(fmt, "BINARY"))
        binary_ = true;
    else
        return s_.error("expected 'ASCII' or 'BINARY', got " + quote_token(fmt));
    auto kw = s_.token();
    if (!iequals(kw, "DATASET")) return s_.error("expected 'DATASET', got " + quote_token(kw));
    auto type = s_.token();
    if (iequals(type, "UNSTRUCTURED_GRID"))
        dataset_ = Dataset::Unstructured;
    else if (iequals(type, "STRUCTURED_POINTS"))
        dataset_ = Dataset::StructuredPoints;
    else if (iequals(type, "STRUCTURED_GRID"))
        dataset_ = Dataset::StructuredGrid;
    else if (iequals(type, "RECTILINEAR_GRID"))
        dataset_ = Dataset::Rectilinear;
    else
        return s_.error("DATASET " + quote_token(type) +
                        " is not supported (supported: UNSTRUCTURED_GRID, STRUCTURED_POINTS, STRUCTURED_GRID, "
                        "RECTILINEAR_GRID; POLYDATA holds surfaces, not volumes)");
    return success();
}

Result<TetMesh> LegacyParser::parse() {
    PTVK_CHECK_OK(parse_header());
    for (;;) {
        auto kw = s_.token();
        if (kw.empty()) break;
        const Mark m = s_.mark();
        if (iequals(kw, "FIELD")) {
            PTVK_CHECK_OK(read_field(section_));
        } else if (iequals(kw, "METADATA")) {
            skip_metadata();
        } else if (iequals(kw, "POINT_DATA") || iequals(kw, "CELL_DATA")) {
            const bool point = iequals(kw, "POINT_DATA");
            if (point ? have_point_data_ : have_cell_data_) return s_.error("a second " + std::string(kw) + " section");
            PTVK_TRY(std::uint64_t n, read_count(point ? "the POINT_DATA count" : "the CELL_DATA count",
                                                 std::numeric_limits<std::int64_t>::max() / 16));
            if (point) {
                have_point_data_ = true;
                point_data_n_ = n;
                point_data_mark_ = m;
                section_ = Section::Point;
            } else {
                have_cell_data_ = true;
                cell_data_n_ = n;
                cell_data_mark_ = m;
                section_ = Section::Cell;
            }
        } else if (iequals(kw, "SCALARS") || iequals(kw, "VECTORS") || iequals(kw, "NORMALS") ||
                   iequals(kw, "TEXTURE_COORDINATES") || iequals(kw, "TENSORS") || iequals(kw, "TENSORS6") ||
                   iequals(kw, "COLOR_SCALARS") || iequals(kw, "LOOKUP_TABLE") || iequals(kw, "GLOBAL_IDS") ||
                   iequals(kw, "PEDIGREE_IDS") || iequals(kw, "EDGE_FLAGS")) {
            PTVK_CHECK_OK(read_attribute(kw));
        } else if ((dataset_ == Dataset::Unstructured || dataset_ == Dataset::StructuredGrid) &&
                   iequals(kw, "POINTS")) {
            PTVK_CHECK_OK(read_points());
        } else if (dataset_ == Dataset::Unstructured && iequals(kw, "CELLS")) {
            PTVK_CHECK_OK(read_cells());
        } else if (dataset_ == Dataset::Unstructured && iequals(kw, "CELL_TYPES")) {
            PTVK_CHECK_OK(read_cell_types());
        } else if (dataset_ != Dataset::Unstructured && iequals(kw, "DIMENSIONS")) {
            dims_mark_ = m;
            PTVK_CHECK_OK(read_dimensions());
        } else if (dataset_ == Dataset::Rectilinear &&
                   (iequals(kw, "X_COORDINATES") || iequals(kw, "Y_COORDINATES") || iequals(kw, "Z_COORDINATES"))) {
            PTVK_CHECK_OK(read_coordinates(std::toupper(static_cast<unsigned char>(kw[0])) - 'X'));
        } else if (dataset_ == Dataset::StructuredPoints && iequals(kw, "ORIGIN")) {
            PTVK_TRY(origin_, read_triple("an ORIGIN value"));
        } else if (dataset_ == Dataset::StructuredPoints && (iequals(kw, "SPACING") || iequals(kw, "ASPECT_RATIO"))) {
            PTVK_TRY(spacing_, read_triple("a SPACING value"));
        } else {
            return s_.error("unknown or misplaced keyword " + quote_token(kw));
        }
    }
    switch (dataset_) {
        case Dataset::Unstructured: return build_unstructured();
        case Dataset::StructuredPoints: return build_structured_points();
        case Dataset::StructuredGrid: return build_structured_grid();
        case Dataset::Rectilinear: return build_rectilinear_grid();
    }
    return Error::in_file(s_.name(), "unknown dataset");
}

}  // namespace ptvk::legacy_vtk

namespace ptvk {

Result<TetMesh> parse_vtk_legacy(const std::string& name, std::string_view data, const MeshLoadOptions& opts) {
    legacy_vtk::LegacyParser p(name, data, opts);
    return p.parse();
}

}  // namespace ptvk
