"""pyvista and meshio meshes: the same cells ptvk's own loader reads from the
file that package writes (hexahedra, wedges, pyramids split conformingly,
cell data moved to the points)."""
from __future__ import annotations

import numpy as np
import pytest

from conftest import have, missing, ptvk

# A hex with a pyramid on top, a wedge beside it and a tet below (VTK order).
POINTS = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1],
                   [0.5, 0.5, 2], [2, 0, 0], [2, 0, 1], [0, 0, -1]], dtype=np.float64)
HEX, PYRAMID, WEDGE, TET = [0, 1, 2, 3, 4, 5, 6, 7], [4, 5, 6, 7, 8], [1, 9, 2, 5, 10, 6], [0, 1, 3, 11]
CELL_VALUES = np.array([1.0, 2.0, 3.0, 4.0])


def assert_same_mesh(a, b):
    np.testing.assert_array_equal(a.points, b.points)
    np.testing.assert_array_equal(a.tets, b.tets)
    assert a.scalar_names == b.scalar_names
    for n in a.scalar_names:
        np.testing.assert_allclose(a.scalar(n), b.scalar(n), rtol=1e-12, atol=0)


def total_volume(m):
    p, t = m.points, m.tets.astype(np.int64)
    a, b, c, d = (p[t[:, k]] for k in range(4))
    return np.abs(np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a))).sum() / 6


@pytest.mark.skipif(not have("pyvista"), reason=missing("pyvista"))
def test_pyvista_grid_equals_ptvk_loading_the_vtu_pyvista_writes(tmp_path):
    import pyvista as pv

    cells = np.concatenate([[8], HEX, [5], PYRAMID, [6], WEDGE, [4], TET])
    types = np.array([pv.CellType.HEXAHEDRON, pv.CellType.PYRAMID, pv.CellType.WEDGE, pv.CellType.TETRA], np.uint8)
    grid = pv.UnstructuredGrid(cells, types, POINTS)
    grid.point_data["height"] = POINTS[:, 2]
    grid.cell_data["part"] = CELL_VALUES
    grid.point_data["velocity"] = np.stack([POINTS[:, 0], 2 * POINTS[:, 1], np.zeros(12)], axis=1)
    grid.save(tmp_path / "g.vtu")
    converted = ptvk.Mesh.from_pyvista(grid, scalar="part")
    assert_same_mesh(converted, ptvk.Mesh.load(tmp_path / "g.vtu", scalar="part"))
    assert converted.active_scalar == "part"
    assert "velocity_magnitude" in converted.scalar_names
    # hex 1 + pyramid 1/3 + wedge 1/2 + tet 1/6
    assert total_volume(converted) == pytest.approx(2.0, abs=1e-12)
    # Cell data at the points lies within the range of the cells' values.
    lo, hi = converted.scalar_range
    assert 1.0 <= lo < hi <= 4.0
    assert ptvk.Mesh.of(grid).tet_count == converted.tet_count


@pytest.mark.skipif(not have("meshio"), reason=missing("meshio"))
def test_meshio_mesh_equals_ptvk_loading_the_vtu_meshio_writes(tmp_path):
    import meshio

    # meshio's wedge corner order is gmsh's: VTK's with the triangles reversed.
    mesh = meshio.Mesh(POINTS, [("hexahedron", np.array([HEX])), ("pyramid", np.array([PYRAMID])),
                                ("wedge", np.array([WEDGE])[:, [0, 2, 1, 3, 5, 4]]), ("tetra", np.array([TET])),
                                ("triangle", np.array([[0, 1, 2]]))],
                       point_data={"height": POINTS[:, 2]},
                       cell_data={"part": [CELL_VALUES[:1], CELL_VALUES[1:2], CELL_VALUES[2:3], CELL_VALUES[3:],
                                           np.array([9.0])]})
    meshio.write(tmp_path / "m.vtu", mesh, binary=False)
    converted = ptvk.Mesh.from_meshio(mesh)
    assert_same_mesh(converted, ptvk.Mesh.load(tmp_path / "m.vtu"))
    assert converted.scalar_names == ["height", "part"]
    assert total_volume(converted) == pytest.approx(2.0, abs=1e-12)
    with pytest.raises(ValueError, match=r"cell block 0 has type 'line3'"):
        ptvk.Mesh.from_meshio(meshio.Mesh(POINTS, [("line3", np.array([[0, 1, 2]]))]))


def test_vtk_cells_errors_name_the_cell():
    offsets, conn, types = [0, 8], np.array(HEX), [12]
    conn[5] = 30
    with pytest.raises(ValueError, match=r"VTK cells: .*cell 0"):
        ptvk.Mesh.from_vtk_cells(POINTS, offsets, conn, types)
    with pytest.raises(ValueError, match=r"cell array 'c' has 2 values for 1 cells"):
        ptvk.Mesh.from_vtk_cells(POINTS, offsets, HEX, types, cell_data={"c": [1.0, 2.0]})
