// The legacy VTK parser's state (VtkLegacyLoader.cpp reads the header and
// dispatches keywords; VtkLegacyValues.cpp reads counts and value arrays in
// ASCII and BINARY; VtkLegacyDatasets.cpp the dataset sections and the
// mesh each dataset becomes; VtkLegacyAttributes.cpp POINT_DATA/CELL_DATA
// arrays). Private to engine/mesh.
#pragma once

#include "mesh/DerivedPoints.hpp"
#include "mesh/MeshLoader.hpp"
#include "mesh/VtkCells.hpp"
#include "mesh/VtkLegacyScanner.hpp"

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace ptvk::legacy_vtk {

enum class Section { None, Point, Cell };

enum class Dataset { Unstructured, StructuredPoints, StructuredGrid, Rectilinear };

struct PendingField {
    std::string name;
    bool per_cell = false;
    std::vector<double> values;  // one per point or per cell
};

class LegacyParser {
public:
    LegacyParser(const std::string& name, std::string_view data, const MeshLoadOptions& opts)
        : s_(name, data), opts_(opts) {}

    Result<TetMesh> parse();

private:
    Result<void> parse_header();
    Result<LegacyType> read_type();
    Result<std::uint64_t> read_count(std::string_view what,
                                     std::uint64_t max = std::numeric_limits<std::uint32_t>::max());
    // `finite`: refuse NaN and Inf (coordinates); attribute data may hold them.
    Result<std::vector<double>> read_doubles(std::uint64_t count, const LegacyType& t, std::string_view what,
                                             bool finite = false);
    Result<std::vector<std::int64_t>> read_ints(std::uint64_t count, const LegacyType& t, std::string_view what);
    Result<void> skip_values(std::uint64_t count, const LegacyType& t, std::string_view what);
    Result<void> begin_binary(std::uint64_t count, std::size_t size, std::string_view what);
    void skip_metadata();

    Result<void> read_points();
    Result<void> read_cells();
    Result<void> read_cells_v51(std::uint64_t noffsets, std::uint64_t nconn);
    Result<void> read_cells_legacy(std::uint64_t ncells, std::uint64_t size);
    Result<void> read_cell_types();
    Result<void> read_field(Section section);
    Result<void> read_attribute(std::string_view keyword);
    Result<std::array<double, 3>> read_triple(std::string_view what);
    Result<void> read_dimensions();
    Result<void> read_coordinates(int axis);

    Result<TetMesh> build_structured_grid();
    Result<TetMesh> build_rectilinear_grid();
    Result<TetMesh> grid_mesh(std::vector<glm::dvec3> positions);
    Result<void> check_grid_counts();
    Result<void> attach_grid_fields(TetMesh& mesh);

    Result<TetMesh> build_unstructured();
    Result<TetMesh> build_structured_points();
    Result<void> attach_fields(TetMesh& mesh, const std::vector<std::uint64_t>& cell_first_tet,
                               const DerivedPoints* derived = nullptr);

    std::uint64_t section_count() const { return section_ == Section::Point ? point_data_n_ : cell_data_n_; }
    void add_field(std::string name, std::vector<double> values, std::size_t ncomp);

    Scanner s_;
    const MeshLoadOptions& opts_;
    bool binary_ = false;
    Dataset dataset_ = Dataset::Unstructured;

    // UNSTRUCTURED_GRID
    std::optional<std::vector<glm::dvec3>> points_;
    Mark points_mark_;
    bool have_cells_ = false;
    vtk::CellArrays cells_;
    std::uint64_t cells_n_ = 0;
    Mark cells_mark_;
    bool have_types_ = false;
    Mark types_mark_;

    // STRUCTURED_POINTS, STRUCTURED_GRID (with points_), RECTILINEAR_GRID
    std::optional<std::array<std::uint32_t, 3>> dims_;
    std::array<std::optional<std::vector<double>>, 3> coords_;  // X_, Y_, Z_COORDINATES
    std::array<Mark, 3> coords_mark_;
    Mark dims_mark_;
    std::array<double, 3> origin_{0, 0, 0};
    std::array<double, 3> spacing_{1, 1, 1};
    // A point or cell array of the grid's size was read: its counts are
    // backed by bytes of the file, not only by the DIMENSIONS header.
    bool grid_backed_ = false;

    // Attribute data
    Section section_ = Section::None;
    std::uint64_t point_data_n_ = 0, cell_data_n_ = 0;
    Mark point_data_mark_, cell_data_mark_;
    bool have_point_data_ = false, have_cell_data_ = false;
    std::vector<PendingField> fields_;
};

}  // namespace ptvk::legacy_vtk
