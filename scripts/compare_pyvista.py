#!/usr/bin/env python3
"""pyvista's add_volume (VTK's CPU ray caster for unstructured grids) against
ptvk on the same mesh, transfer function and camera: time per frame and
each image's error against ptvk's exact reference.

    .venv/bin/python scripts/compare_pyvista.py SCENE.json [--frames 5] [--data DIR] [--mapper ugrid]

The scene gives mesh, TF, camera and size (any scene file; with no argument
a tiny generated grid, for a check that the script runs). pyvista renders
off-screen with the same eye, target, up and vertical field of view, the TF
given to VTK point by point (colour in the same linear RGB; opacity per unit
distance 1, o = 1 - exp(-tau), so both integrate the same extinction), no
shading, the scene background. VTK writes 8-bit values straight from its
blending, which treats colours linearly: they are read back as linear RGB,
alpha 1. ptvk's images and the exact reference are composited over the same
background, so all three are compared as opaque images (ptvk.diff: linear
and sRGB). Times: median over --frames renders after a warm-up; ptvk's is
the Python call (render and read-back). Prints figures only.
"""
from __future__ import annotations

import argparse
import json
import pathlib
import statistics
import sys
import time

import numpy as np

TINY = {
    "version": 1,
    "mesh": {"generator": {"type": "grid", "cells": [6, 6, 6], "field": "blobs"}},
    "transfer_function": {"points": [{"s": 0.0, "color": [0.1, 0.3, 1.0], "tau": 1.0},
                                     {"s": 1.0, "color": [1.0, 0.4, 0.1], "tau": 6.0}]},
    "camera": {"direction": [0.5, 0.4, 1.0], "distance": 1.6, "fov_y_deg": 40},
    "image": {"width": 96, "height": 96, "background": [1, 1, 1]},
    "render": {"colouring": "preintegrated", "sort": "exact"},
}


def opaque(rgba: np.ndarray, bg) -> np.ndarray:
    """Premultiplied RGBA over the background, as an opaque linear image."""
    out = np.empty_like(rgba)
    out[..., :3] = rgba[..., :3] + (1.0 - rgba[..., 3:4]) * np.asarray(bg, dtype=np.float32)
    out[..., 3] = 1.0
    return out


def vtk_tf(tf_points, lo, hi, opacity_scale):
    import vtk  # noqa: PLC0415

    ctf, otf = vtk.vtkColorTransferFunction(), vtk.vtkPiecewiseFunction()
    for p in tf_points:
        s = lo + p["s"] * (hi - lo)
        ctf.AddRGBPoint(s, *p["color"])
        otf.AddPoint(s, 1.0 - np.exp(-p["tau"] * opacity_scale))
    return ctf, otf


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scene", nargs="?", type=pathlib.Path, help="a scene file (default: a tiny generated grid)")
    ap.add_argument("--frames", type=int, default=5)
    ap.add_argument("--data", action="append", default=[])
    ap.add_argument("--mapper", default="ugrid", help="pyvista add_volume mapper (default ugrid: VTK's ray caster)")
    ap.add_argument("--supersample", type=int, default=1, help="of the exact reference")
    ap.add_argument("--save", metavar="PREFIX", help="also write PREFIX_{ptvk,pyvista,reference}.png")
    args = ap.parse_args()
    try:
        import pyvista as pv  # noqa: PLC0415
    except ImportError:
        print("compare_pyvista: pyvista is not installed (pip install pyvista)", file=sys.stderr)
        return 1
    import ptvk  # noqa: PLC0415

    scene = json.loads(args.scene.read_text()) if args.scene else TINY
    r = ptvk.Renderer(args.scene if args.scene else TINY, data=args.data)
    w, h, bg = r.width, r.height, r.background
    # The mesh ptvk renders (loaded or generated), as a pyvista grid of tets.
    mesh = r.mesh
    tets = mesh.tets.astype(np.int64)
    grid = pv.UnstructuredGrid(np.hstack([np.full((len(tets), 1), 4), tets]).ravel(),
                               np.full(len(tets), pv.CellType.TETRA, np.uint8), mesh.points)
    grid.point_data["s"] = mesh.scalar()
    lo, hi = mesh.scalar_range
    if hi <= lo:
        hi = lo + 1.0

    # ptvk: timed renders, the camera of frame 0, the exact reference.
    img = r.render()
    times = []
    for _ in range(args.frames):
        t0 = time.perf_counter()
        img = r.render()
        times.append(1e3 * (time.perf_counter() - t0))
    cam = img.stats["camera"]
    ref = r.reference(supersample=args.supersample)

    # pyvista: the same camera and TF.
    p = pv.Plotter(off_screen=True, window_size=(w, h))
    p.background_color = tuple(bg)
    vol = p.add_volume(grid, scalars="s", mapper=args.mapper, show_scalar_bar=False)
    tf = scene["transfer_function"]
    if tf.get("domain", "normalized") != "normalized":
        lo, hi = 0.0, 1.0  # points already in data units
    ctf, otf = vtk_tf(tf["points"], lo, hi, tf.get("opacity_scale", 1.0))
    prop = vol.GetProperty()
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    prop.SetScalarOpacityUnitDistance(1.0)
    prop.ShadeOff()
    prop.SetInterpolationTypeToLinear()
    up = scene.get("camera", {}).get("up", [0, 1, 0])
    p.camera.position, p.camera.focal_point, p.camera.up = cam["eye"], cam["target"], up
    p.camera.view_angle = scene.get("camera", {}).get("fov_y_deg", 40.0)
    p.renderer.ResetCameraClippingRange()
    p.render()
    pv_times = []
    shot = None
    for _ in range(args.frames):
        p.renderer.Modified()
        t0 = time.perf_counter()
        p.render()
        shot = p.screenshot(return_img=True)
        pv_times.append(1e3 * (time.perf_counter() - t0))
    pv_rgba = np.ones((h, w, 4), np.float32)
    pv_rgba[..., :3] = np.asarray(shot)[..., :3] / 255.0

    ref_o = opaque(ref.rgba, bg)
    if args.save:
        for name, im in (("ptvk", img.rgba), ("pyvista", pv_rgba), ("reference", ref.rgba)):
            ptvk.Image(im, bg).save(f"{args.save}_{name}.png")
    rows = [("ptvk (PT, " + r.info["colouring"] + ")", statistics.median(times), ptvk.diff(opaque(img.rgba, bg), ref_o, bg)),
            (f"pyvista add_volume ({args.mapper})", statistics.median(pv_times), ptvk.diff(pv_rgba, ref_o, bg))]
    print(f"mesh {mesh.tet_count} tets, {w}x{h}, device {r.info['device']['name']}; median of {args.frames} frames")
    print("| renderer | ms/frame | M tets/s | RMSE (linear) | max abs | sRGB RMSE | sRGB >1/255 |")
    print("|---|---|---|---|---|---|---|")
    for name, ms, m in rows:
        print(f"| {name} | {ms:.1f} | {mesh.tet_count / (ms * 1e-3) / 1e6:.3f} | {m['linear']['rmse']:.4g} | "
              f"{m['linear']['max_abs']:.4g} | {m['srgb']['rmse']:.4g} | {100 * m['srgb']['frac_above_1_255']:.1f}% |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
