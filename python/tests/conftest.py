"""Shared fixtures: tiny scenes and meshes written per test, the ptvk binary.

The device is lavapipe with the validation layer on (PTVK_VALIDATION=1, as
ctest runs), so any validation message fails the call that caused it.
"""
from __future__ import annotations

import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
os.environ.setdefault("VK_DRIVER_FILES", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json")
os.environ.setdefault("PTVK_VALIDATION", "1")
os.environ.setdefault("XDG_RUNTIME_DIR", "/tmp")

import ptvk  # noqa: E402  (after the environment above)


def small_scene(cells=(3, 3, 2), width=40, height=32, **render) -> dict:
    """A generated grid (6 tets per cell), a two-point TF, a framed camera."""
    return {
        "version": 1,
        "mesh": {"generator": {"type": "grid", "cells": list(cells), "field": "blobs"}},
        "transfer_function": {"points": [{"s": 0.0, "color": [0.1, 0.3, 1.0], "tau": 1.0},
                                         {"s": 1.0, "color": [1.0, 0.4, 0.1], "tau": 6.0}]},
        "camera": {"direction": [0.5, 0.4, 1.0], "distance": 1.6, "fov_y_deg": 40},
        "image": {"width": width, "height": height, "background": [1, 1, 1]},
        "render": {"colouring": "preintegrated", "psi_size": 64, "sort": "exact", **render},
    }


@pytest.fixture
def scene_dict() -> dict:
    return small_scene()


@pytest.fixture
def scene_file(tmp_path: pathlib.Path, scene_dict: dict) -> pathlib.Path:
    p = tmp_path / "scene.json"
    p.write_text(json.dumps(scene_dict))
    return p


def ptvk_binary() -> pathlib.Path | None:
    """$PTVK_BIN (scripts/test.sh sets it: there a missing binary fails), else build/ptvk."""
    env = os.environ.get("PTVK_BIN")
    if env:
        return pathlib.Path(env)
    p = ROOT / "build" / "ptvk"
    return p if p.exists() else None


@pytest.fixture
def cli():
    exe = ptvk_binary()
    if exe is None:
        pytest.skip(f"no ptvk binary: {ROOT / 'build' / 'ptvk'} is missing and PTVK_BIN is unset")
    assert exe.exists(), f"PTVK_BIN={exe} does not exist"

    def run(*args: str, check: bool = True) -> subprocess.CompletedProcess:
        r = subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True)
        if check and r.returncode != 0:
            raise AssertionError(f"ptvk {' '.join(map(str, args))} failed ({r.returncode}): {r.stderr}")
        return r

    return run


# Two tets sharing a face, with a point scalar: as arrays and as a legacy VTK file.
TWO_TET_POINTS = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]], dtype=np.float64)
TWO_TETS = np.array([[0, 1, 2, 3], [1, 2, 3, 4]], dtype=np.int64)
TWO_TET_SCALAR = np.array([0.0, 0.25, 0.5, 0.75, 1.0])


def write_two_tets_vtk(path: pathlib.Path) -> pathlib.Path:
    lines = ["# vtk DataFile Version 3.0", "two tets", "ASCII", "DATASET UNSTRUCTURED_GRID",
             f"POINTS {len(TWO_TET_POINTS)} double"]
    lines += [" ".join(repr(float(c)) for c in p) for p in TWO_TET_POINTS]
    lines += [f"CELLS {len(TWO_TETS)} {5 * len(TWO_TETS)}"] + ["4 " + " ".join(map(str, t)) for t in TWO_TETS]
    lines += [f"CELL_TYPES {len(TWO_TETS)}"] + ["10"] * len(TWO_TETS)
    lines += [f"POINT_DATA {len(TWO_TET_POINTS)}", "SCALARS temperature double 1", "LOOKUP_TABLE default"]
    lines += [" ".join(repr(float(v)) for v in TWO_TET_SCALAR)]
    path.write_text("\n".join(lines) + "\n")
    return path


def have(module: str) -> bool:
    try:
        __import__(module)
        return True
    except ImportError as e:
        _IMPORT_ERRORS[module] = str(e)
        return False


_IMPORT_ERRORS: dict[str, str] = {}


def missing(module: str) -> str:
    """The skip reason for an optional package: not installed, or why it failed to import."""
    why = _IMPORT_ERRORS.get(module, "not installed")
    return f"{module} is unavailable ({why}); pip install {module}"


__all__ = ["ROOT", "small_scene", "ptvk", "write_two_tets_vtk", "have", "missing"]
