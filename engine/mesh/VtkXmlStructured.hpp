// VtkXmlStructured: what the three structured VTK XML readers share (VTK
// File Formats, XML section: StructuredGrid .vts, RectilinearGrid .vtr,
// ImageData .vti). The grid element carries WholeExtent="x0 x1 y0 y1 z0
// z1" (inclusive point index ranges); each <Piece Extent=...> lies inside
// it and holds (x1-x0+1)(y1-y0+1)(z1-z0+1) points, i fastest, and
// prod max(d-1, 1) cells, with <PointData> and <CellData>. Only the
// geometry differs, so each reader supplies a StructuredGeometry that
// appends the piece's points. Cells are split into tets as PLOT3D and raw
// volumes are (split_structured: opts.split five or six per hexahedron,
// the 5-tet parity taken from the whole extent, so pieces agree);
// cell data moves to the points as in the .vtu reader. Private to
// engine/mesh.
#pragma once

#include "mesh/VtkXmlReaders.hpp"

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace ptvk {

struct Extent {
    std::array<std::int64_t, 3> lo{0, 0, 0}, hi{0, 0, 0};
    std::array<std::uint32_t, 3> dims() const;  // points per axis
    std::uint64_t points() const;
    std::uint64_t cells() const;  // VTK's count: prod max(d-1, 1)
    std::string text() const;     // "x0 x1 y0 y1 z0 z1"
};

// The extent in attribute `key` of `n`: six integers, lo <= hi, each axis
// at most 2^31 points.
Result<Extent> read_extent(const VtkXmlFile& f, const XmlNode& n, std::string_view key);

// `n` floating-point values in attribute `key` of `node` (or `fallback`
// when the attribute is absent and the fallback is not empty).
Result<std::vector<double>> read_real_list(const VtkXmlFile& f, const XmlNode& node, std::string_view key,
                                           std::size_t n, std::vector<double> fallback);

// Appends the points of one piece (ext.points() of them, i fastest).
using StructuredGeometry = std::function<Result<void>(VtkXmlFile& f, const XmlNode& grid, const XmlNode& piece,
                                                      const Extent& ext, std::vector<glm::dvec3>& out)>;

// Parses `data` as a VTK XML file of type `grid_tag` (StructuredGrid,
// RectilinearGrid, ImageData) and reads its grid element and every piece.
Result<VtkXmlDataset> read_structured(const std::string& name, std::string_view data, std::string_view grid_tag,
                                      const MeshLoadOptions& opts, const StructuredGeometry& geometry);

}  // namespace ptvk
