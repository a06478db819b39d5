#!/usr/bin/env python3
"""A mesh built from numpy arrays: a cube of 5 tets per cell with a radial
field, rendered to a PNG with a matplotlib colour map, then compared with the
exact reference.

    .venv/bin/python python/examples/numpy_mesh.py [-o cube.png] [--cells 8]
"""
from __future__ import annotations

import argparse
import sys

import numpy as np

import ptvk


def cube(n: int):
    """Points of an (n+1)^3 lattice on [-1, 1]^3 and 6 tets per cell (the
    Freudenthal split along the main diagonal: conforming between cells)."""
    g = np.linspace(-1.0, 1.0, n + 1)
    x, y, z = np.meshgrid(g, g, g, indexing="ij")
    points = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)
    idx = np.arange((n + 1) ** 3).reshape(n + 1, n + 1, n + 1)
    c = [idx[i:n + i, j:n + j, k:n + k].ravel() for k in (0, 1) for j in (0, 1) for i in (0, 1)]
    # Corners c[b] with b = i + 2j + 4k; each tet walks 0 -> 7 along one axis order.
    paths = [(1, 2, 4), (1, 4, 2), (2, 1, 4), (2, 4, 1), (4, 1, 2), (4, 2, 1)]
    tets = []
    for a, b, _ in paths:
        tets.append(np.stack([c[0], c[a], c[a + b], c[7]], axis=1))
    return points, np.concatenate(tets)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("-o", "--output", default="cube.png")
    ap.add_argument("--cells", type=int, default=8)
    args = ap.parse_args()
    points, tets = cube(args.cells)
    radius = np.linalg.norm(points, axis=1)
    mesh = ptvk.Mesh.from_arrays(points, tets, {"radius": radius, "wave": np.sin(3 * points[:, 0]) * radius})
    print(mesh)
    tf = ptvk.TransferFunction.from_colormap("plasma", tau=[(0.0, 4.0), (0.6, 0.5), (1.0, 0.0)])
    scene = {"version": 1, "camera": {"direction": [0.6, 0.4, 1.0], "distance": 1.5},
             "image": {"width": 256, "height": 256, "background": [0.05, 0.05, 0.08]},
             "render": {"colouring": "preintegrated", "sort": "exact"}}
    r = ptvk.Renderer(scene, mesh=mesh, tf=tf)
    img = r.render()
    img.save(args.output)
    m = ptvk.diff(img, r.reference())
    print(f"{img.stats['ms']['total']:.1f} ms, {img.stats['tets_per_second'] / 1e6:.3g} M tets/s, "
          f"RMSE vs exact {m['linear']['rmse']:.3g}; wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
