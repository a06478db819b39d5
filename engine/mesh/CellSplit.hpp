// Conforming decomposition of linear cells into tetrahedra.
//
// Structured grids use the alternating-parity 5-tet split or the 6-tet
// (Freudenthal) split: a fixed 5-tet pattern that does not alternate with
// cell parity makes neighbouring cells disagree on face diagonals: the
// 5-tet split cuts every face along the diagonal that joins its corners of
// one local parity, and one cell over the same pattern, merely translated,
// cuts the shared face along the other diagonal, so the tets would not
// meet face to face. Unstructured hexahedra, wedges and pyramids choose
// every quadrilateral face diagonal through the face's smallest global
// vertex id, so two cells sharing a face always pick the same diagonal
// (Dompierre et al. 1999).
#pragma once

#include "mesh/TetMesh.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace ptvk {

enum class HexSplit { Five, Six };

// Splits every cell of an ni x nj x nk point grid (point (i,j,k) has index
// i + ni*(j + nj*k)) into tets appended to `out`. If `keep` is non-null it
// holds one flag per point; a cell with any point flagged 0 is skipped.
void split_structured(std::array<std::uint32_t, 3> dims, HexSplit split, const std::vector<std::uint8_t>* keep,
                      std::vector<Tet>& out);

// Number of tets split_structured produces with no blanking.
std::uint64_t structured_tet_count(std::array<std::uint32_t, 3> dims, HexSplit split);

// Unstructured linear cells, VTK vertex ordering. Each appends its tets.
void split_hex(std::span<const std::uint32_t, 8> v, std::vector<Tet>& out);
void split_wedge(std::span<const std::uint32_t, 6> v, std::vector<Tet>& out);
void split_pyramid(std::span<const std::uint32_t, 5> v, std::vector<Tet>& out);

// Moves per-tet values to the vertices with a volume-weighted average
// (vertices touching only zero-volume tets get the plain average).
std::vector<double> cell_to_point(const TetMesh& mesh, const std::vector<double>& per_tet);

}  // namespace ptvk
