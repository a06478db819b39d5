"""Meshes: any file ptvk reads, numpy arrays, pyvista and meshio objects."""
from __future__ import annotations

import os
from typing import Any, Mapping

import numpy as np

from . import _core

# VTK cell type ids (vtkCellType.h) of the meshio cell blocks ptvk can use;
# lower-dimensional ones are passed on so the engine skips them as the
# loaders do.
_MESHIO_VTK_TYPES = {
    "vertex": 1, "line": 3, "triangle": 5, "polygon": 7, "quad": 9,
    "tetra": 10, "hexahedron": 12, "wedge": 13, "pyramid": 14, "tetra10": 24,
}
# meshio orders a wedge's corners as gmsh does (its (0, 1, 2) face normal
# inwards), VTK the other way; meshio permutes so when it writes VTK files.
_MESHIO_TO_VTK_ORDER = {"wedge": [0, 2, 1, 3, 5, 4]}


def _float_array(value: Any, what: str, ncols: int | None) -> np.ndarray:
    a = np.asarray(value)
    want = f"an (N, {ncols}) float array" if ncols else "an (N,) array of numbers"
    if ncols is not None and (a.ndim != 2 or a.shape[1] != ncols):
        raise ValueError(f"{what}: expected {want}, got shape {a.shape}")
    if ncols is None and a.ndim != 1:
        raise ValueError(f"{what}: expected {want}, got shape {a.shape}")
    kinds = "f" if ncols else "fiu"
    if a.dtype.kind not in kinds:
        raise ValueError(f"{what}: expected {want}, got dtype {a.dtype}")
    return np.ascontiguousarray(a, dtype=np.float64)


def _int_array(value: Any, what: str, ncols: int | None) -> np.ndarray:
    a = np.asarray(value)
    if ncols is not None and (a.ndim != 2 or a.shape[1] != ncols):
        raise ValueError(f"{what}: expected an (M, {ncols}) integer array, got shape {a.shape}")
    if ncols is None and a.ndim != 1:
        raise ValueError(f"{what}: expected a 1-D integer array, got shape {a.shape}")
    if a.dtype.kind not in "iu":
        raise ValueError(f"{what}: expected an integer array, got dtype {a.dtype}")
    if a.dtype == np.uint64 and a.size and int(a.max()) > np.iinfo(np.int64).max:
        raise ValueError(f"{what}: value {int(a.max())} does not fit a vertex index")
    return np.ascontiguousarray(a, dtype=np.int64)


def _tuples(values: Any, what: str) -> np.ndarray:
    """Attribute data as (n, components) float64: scalars become one column."""
    a = np.asarray(values)
    if a.dtype.kind not in "fiub":
        raise ValueError(f"{what}: expected numbers, got dtype {a.dtype}")
    if a.ndim == 1:
        a = a[:, None]
    elif a.ndim != 2:
        a = a.reshape(a.shape[0], -1)
    return np.ascontiguousarray(a, dtype=np.float64)


class Mesh:
    """A tetrahedral mesh with named point scalars (ptvk's TetMesh).

    Positions are float64; tets index the points (uint32 inside). Build one
    with :meth:`load`, :meth:`from_arrays`, :meth:`from_pyvista` or
    :meth:`from_meshio`; every way validates as the file loaders do.
    """

    def __init__(self, core: _core.Mesh, name: str = "mesh") -> None:
        self._core = core
        self.name = name

    # -------------------------------------------------------------- building
    @classmethod
    def load(cls, path: str | os.PathLike[str], scalar: str | None = None, *, split: str = "five",
             higher_order: str = "corners") -> "Mesh":
        """Loads any file ``ptvk`` reads (OFF, .inp, .vtk, .vtu, .msh, PLOT3D, .fld, ...).

        Raises OSError when the file cannot be read and ValueError (the
        loader's message, with the line or byte offset) when it is malformed.
        """
        return cls(_core.Mesh.load(os.fspath(path), scalar or "", split, higher_order), os.fspath(path))

    @classmethod
    def from_arrays(cls, points: Any, tets: Any, scalars: Mapping[str, Any] | None = None, *,
                    scalar: str | None = None, name: str = "arrays") -> "Mesh":
        """A mesh from ``points`` (N, 3) float, ``tets`` (M, 4) integer and
        ``scalars``, a dict of (N,) arrays (the first is active unless
        ``scalar`` names another)."""
        p = _float_array(points, "points", 3)
        t = _int_array(tets, "tets", 4)
        fields = [(str(k), _float_array(v, f"scalars[{k!r}]", None)) for k, v in (scalars or {}).items()]
        return cls(_core.Mesh.from_arrays(p, t, fields, scalar or "", name), name)

    @classmethod
    def from_vtk_cells(cls, points: Any, offsets: Any, connectivity: Any, cell_types: Any, *,
                       point_data: Mapping[str, Any] | None = None, cell_data: Mapping[str, Any] | None = None,
                       scalar: str | None = None, higher_order: str = "corners",
                       name: str = "VTK cells") -> "Mesh":
        """Cells in VTK's layout (offsets with cells + 1 entries, connectivity,
        vtkCellType ids); hexahedra, wedges and pyramids are split by ptvk's
        conforming splitter, cell data moved to the points as the loaders do."""
        arrays = [(str(k), _tuples(v, f"point_data[{k!r}]"), False) for k, v in (point_data or {}).items()]
        arrays += [(str(k), _tuples(v, f"cell_data[{k!r}]"), True) for k, v in (cell_data or {}).items()]
        core = _core.Mesh.from_vtk_cells(_float_array(points, "points", 3), _int_array(offsets, "offsets", None),
                                         _int_array(connectivity, "connectivity", None),
                                         _int_array(cell_types, "cell types", None), arrays, scalar or "",
                                         higher_order, name)
        return cls(core, name)

    @classmethod
    def from_pyvista(cls, grid: Any, scalar: str | None = None, *, higher_order: str = "corners") -> "Mesh":
        """A pyvista ``UnstructuredGrid`` (or anything with ``cast_to_unstructured_grid``)."""
        if not hasattr(grid, "celltypes") and hasattr(grid, "cast_to_unstructured_grid"):
            grid = grid.cast_to_unstructured_grid()
        for attr in ("points", "celltypes", "cell_connectivity"):
            if not hasattr(grid, attr):
                raise ValueError(f"from_pyvista: {type(grid).__name__} has no '{attr}' (expected an UnstructuredGrid)")
        # pyvista >= 0.47 names the offsets cell_offsets (offset is deprecated).
        offsets = grid.cell_offsets if hasattr(type(grid), "cell_offsets") else grid.offset
        return cls.from_vtk_cells(np.asarray(grid.points, dtype=np.float64), offsets, grid.cell_connectivity,
                                  grid.celltypes, point_data={k: grid.point_data[k] for k in grid.point_data.keys()},
                                  cell_data={k: grid.cell_data[k] for k in grid.cell_data.keys()}, scalar=scalar,
                                  higher_order=higher_order, name="pyvista UnstructuredGrid")

    @classmethod
    def from_meshio(cls, mesh: Any, scalar: str | None = None, *, higher_order: str = "corners") -> "Mesh":
        """A ``meshio.Mesh``: its cell blocks in order, point_data and cell_data."""
        offsets, conn, types = [np.zeros(1, dtype=np.int64)], [], []
        end = 0
        for i, block in enumerate(mesh.cells):
            if block.type not in _MESHIO_VTK_TYPES:
                raise ValueError(f"meshio Mesh: cell block {i} has type '{block.type}', which ptvk does not read "
                                 f"(supported: {', '.join(sorted(_MESHIO_VTK_TYPES))})")
            data = np.asarray(block.data, dtype=np.int64)
            if block.type in _MESHIO_TO_VTK_ORDER:
                data = data[:, _MESHIO_TO_VTK_ORDER[block.type]]
            n, k = data.shape
            conn.append(data.reshape(-1))
            offsets.append(end + k * np.arange(1, n + 1, dtype=np.int64))
            types.append(np.full(n, _MESHIO_VTK_TYPES[block.type], dtype=np.int64))
            end += n * k
        cell_data = {}
        for key, blocks in mesh.cell_data.items():
            cell_data[key] = np.concatenate([_tuples(b, f"cell_data[{key!r}]") for b in blocks])
        return cls.from_vtk_cells(mesh.points, np.concatenate(offsets),
                                  np.concatenate(conn) if conn else np.zeros(0, np.int64),
                                  np.concatenate(types) if types else np.zeros(0, np.int64),
                                  point_data=dict(mesh.point_data), cell_data=cell_data, scalar=scalar,
                                  higher_order=higher_order, name="meshio Mesh")

    @classmethod
    def of(cls, obj: Any, scalar: str | None = None) -> "Mesh":
        """A Mesh from a Mesh, a file path, a pyvista dataset or a meshio Mesh."""
        if isinstance(obj, Mesh):
            if scalar:
                obj.select_scalar(scalar)
            return obj
        if isinstance(obj, (str, os.PathLike)):
            return cls.load(obj, scalar)
        module = type(obj).__module__.split(".")[0]
        if module == "pyvista":
            return cls.from_pyvista(obj, scalar)
        if module == "meshio":
            return cls.from_meshio(obj, scalar)
        raise ValueError(f"cannot make a ptvk Mesh from {type(obj).__name__} "
                         "(give a ptvk.Mesh, a path, a pyvista UnstructuredGrid or a meshio Mesh)")

    # ------------------------------------------------------------- contents
    @property
    def points(self) -> np.ndarray:
        """(N, 3) float64 positions (a copy)."""
        return self._core.points

    @property
    def tets(self) -> np.ndarray:
        """(M, 4) uint32 vertex indices (a copy)."""
        return self._core.tets

    @property
    def scalars(self) -> dict[str, np.ndarray]:
        """Every point scalar by name, (N,) float64 each (copies)."""
        return {n: self._core.scalar(n) for n in self._core.scalar_names}

    def scalar(self, name: str | None = None) -> np.ndarray:
        """One point scalar (the active one by default)."""
        return self._core.scalar(name or self.active_scalar)

    @property
    def scalar_names(self) -> list[str]:
        return list(self._core.scalar_names)

    @property
    def active_scalar(self) -> str:
        return self._core.active_scalar

    def select_scalar(self, name: str) -> None:
        self._core.select_scalar(name)

    @property
    def vertex_count(self) -> int:
        return self._core.vertex_count

    @property
    def tet_count(self) -> int:
        return self._core.tet_count

    @property
    def bounds(self) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
        lo, hi = self._core.bounds
        return tuple(lo), tuple(hi)  # type: ignore[return-value]

    @property
    def scalar_range(self) -> tuple[float, float]:
        return tuple(self._core.scalar_range)  # type: ignore[return-value]

    @property
    def degenerate_tets(self) -> int:
        return self._core.degenerate_tets

    def __repr__(self) -> str:
        return (f"ptvk.Mesh({self.name!r}: {self.vertex_count} points, {self.tet_count} tets, "
                f"scalars {self.scalar_names}, active {self.active_scalar!r})")
