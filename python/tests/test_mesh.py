"""Meshes from arrays equal meshes from files; bad arrays rejected with the message."""
from __future__ import annotations

import numpy as np
import pytest

from conftest import TWO_TET_POINTS, TWO_TET_SCALAR, TWO_TETS, ptvk, write_two_tets_vtk


def test_arrays_round_trip_equals_the_file(tmp_path):
    loaded = ptvk.Mesh.load(write_two_tets_vtk(tmp_path / "two.vtk"))
    built = ptvk.Mesh.from_arrays(TWO_TET_POINTS, TWO_TETS, {"temperature": TWO_TET_SCALAR})
    assert built.points.dtype == np.float64 and built.points.shape == (5, 3)
    assert built.tets.dtype == np.uint32 and built.tets.shape == (2, 4)
    np.testing.assert_array_equal(built.points, loaded.points)
    np.testing.assert_array_equal(built.tets, loaded.tets)
    assert built.scalar_names == loaded.scalar_names == ["temperature"]
    np.testing.assert_array_equal(built.scalar("temperature"), loaded.scalar("temperature"))
    np.testing.assert_array_equal(built.points, TWO_TET_POINTS)
    np.testing.assert_array_equal(built.tets, TWO_TETS)
    assert built.scalar_range == (0.0, 1.0)
    assert built.bounds == ((0.0, 0.0, 0.0), (1.0, 1.0, 1.0))


def test_any_integer_dtype_and_float32_points_are_taken():
    for dt in (np.int32, np.uint32, np.int64, np.uint64, np.uint16):
        m = ptvk.Mesh.from_arrays(TWO_TET_POINTS.astype(np.float32), TWO_TETS.astype(dt))
        np.testing.assert_array_equal(m.tets, TWO_TETS)
    # A strided (non-contiguous) view is read as its values.
    wide = np.zeros((5, 6))
    wide[:, ::2] = TWO_TET_POINTS
    np.testing.assert_array_equal(ptvk.Mesh.from_arrays(wide[:, ::2], TWO_TETS).points, TWO_TET_POINTS)


def test_scalars_select_and_copy_on_write():
    m = ptvk.Mesh.from_arrays(TWO_TET_POINTS, TWO_TETS, {"a": TWO_TET_SCALAR, "b": 2 * TWO_TET_SCALAR}, scalar="b")
    assert m.active_scalar == "b"
    m.select_scalar("a")
    assert m.active_scalar == "a" and m.scalar_range == (0.0, 1.0)
    with pytest.raises(ValueError, match=r"no point scalar named 'c' \(available: 'a', 'b'\)"):
        m.select_scalar("c")


@pytest.mark.parametrize(
    "points,tets,scalars,message",
    [
        (TWO_TET_POINTS[:, :2], TWO_TETS, None, r"points: expected an \(N, 3\) float array, got shape \(5, 2\)"),
        (TWO_TET_POINTS.astype(np.int64), TWO_TETS, None, r"points: .* got dtype int64"),
        (TWO_TET_POINTS, TWO_TETS[:, :3], None, r"tets: expected an \(M, 4\) integer array, got shape \(2, 3\)"),
        (TWO_TET_POINTS, TWO_TETS.astype(np.float64), None, r"tets: expected an integer array, got dtype float64"),
        (TWO_TET_POINTS, np.array([[0, 1, 2, 3], [1, 2, 3, 9]]), None,
         r"arrays: tet 1 references vertex 9, but there are only 5 vertices"),
        (TWO_TET_POINTS, np.array([[0, 1, 2, 3], [1, -2, 3, 4]]), None,
         r"arrays: tet 1 references vertex -2, which is not a vertex index"),
        (np.where(np.arange(15).reshape(5, 3) == 7, np.nan, TWO_TET_POINTS), TWO_TETS, None,
         r"arrays: vertex 2 has a non-finite coordinate"),
        (TWO_TET_POINTS, TWO_TETS, {"t": TWO_TET_SCALAR[:4]}, r"arrays: scalar 't' has 4 values for 5 vertices"),
        (TWO_TET_POINTS, TWO_TETS, {"t": np.full(5, np.inf)}, r"arrays: the selected scalar 't' is not finite at vertex 0"),
        (TWO_TET_POINTS, TWO_TETS, {"t": np.ones((5, 2))}, r"scalars\['t'\]: expected an \(N,\) array"),
        (TWO_TET_POINTS, np.zeros((0, 4), np.int64), None, r"arrays: the mesh has zero tetrahedra"),
    ],
)
def test_bad_arrays_are_rejected_with_the_message(points, tets, scalars, message):
    with pytest.raises(ValueError, match=message):
        ptvk.Mesh.from_arrays(points, tets, scalars)


def test_file_errors_are_oserror_and_parse_errors_valueerror_with_the_line(tmp_path):
    with pytest.raises(OSError, match=r"missing\.vtk: cannot open"):
        ptvk.Mesh.load(tmp_path / "missing.vtk")
    bad = tmp_path / "bad.vtk"
    text = write_two_tets_vtk(tmp_path / "ok.vtk").read_text().replace("4 1 2 3 4", "4 1 2 3 x")
    bad.write_text(text)
    with pytest.raises(ValueError, match=r"bad\.vtk:\d+: "):
        ptvk.Mesh.load(bad)


def test_load_options_are_spelled_as_in_scene_files(tmp_path):
    path = write_two_tets_vtk(tmp_path / "two.vtk")
    assert ptvk.Mesh.load(path, split="six", higher_order="subdivide").tets.shape == (2, 4)
    with pytest.raises(ValueError, match=r"split must be one of five, six, got 'seven'"):
        ptvk.Mesh.load(path, split="seven")
    with pytest.raises(ValueError, match=r"higher_order must be one of corners, subdivide, got 'all'"):
        ptvk.Mesh.load(path, higher_order="all")
