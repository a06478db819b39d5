#!/usr/bin/env python3
"""Spx on an orbit: error against the exact reference vs time per frame, for
the paper's average colouring and for partial pre-integration.

    .venv/bin/python python/examples/spx_orbit_error_vs_time.py [--data DIR] [--views 8] [-o spx_error_vs_time.png]

Spx (KVS test data) is read from the data root (--data, else $PTVK_DATA,
else ../shared/data beside the repository); without it the script says so
and exits 0.
"""
from __future__ import annotations

import argparse
import os
import pathlib
import sys

import ptvk

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", default=os.environ.get("PTVK_DATA", str(ROOT.parent / "shared" / "data")))
    ap.add_argument("--views", type=int, default=8)
    ap.add_argument("--size", type=int, default=256)
    ap.add_argument("-o", "--output", default="spx_error_vs_time.png")
    args = ap.parse_args()
    spx = pathlib.Path(args.data) / "spx" / "spx.inp"
    if not spx.exists():
        print(f"skipping: {spx} is missing (give --data DIR or set PTVK_DATA)")
        return 0
    import matplotlib  # noqa: PLC0415

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: PLC0415

    mesh = ptvk.Mesh.load(spx, scalar="density")
    tf = ptvk.TransferFunction.from_colormap("viridis", tau=[(0.0, 0.5), (0.5, 1.5), (1.0, 4.0)])
    scene = {"version": 1, "transfer_function": tf.to_dict(),
             "camera": {"direction": [0.3, 0.8, 0.5], "distance": 1.3},
             "image": {"width": args.size, "height": args.size, "background": [1, 1, 1]},
             "render": {"sort": "exact"}}
    fig, ax = plt.subplots(figsize=(6, 4))
    for colouring, marker in (("average", "o"), ("preintegrated", "s")):
        r = ptvk.Renderer(scene, mesh=mesh, render__colouring=colouring)
        ms, rmse = [], []
        for k in range(args.views):
            angle = 360.0 * k / args.views
            r.render(angle=angle)  # warm-up
            img = r.render(angle=angle)
            ref = r.reference(angle=angle)
            ms.append(img.stats["ms"]["total"])
            rmse.append(ptvk.diff(img, ref)["linear"]["rmse"])
            print(f"{colouring:14s} view {k}: {ms[-1]:7.1f} ms  RMSE {rmse[-1]:.3g}")
        ax.scatter(ms, rmse, marker=marker, label=colouring)
        r.close()
    ax.set_xlabel("ms per frame")
    ax.set_ylabel("RMSE vs exact reference (linear RGBA)")
    ax.set_yscale("log")
    ax.set_title(f"Spx, {mesh.tet_count} tets, {args.size}², {args.views} views on the orbit")
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
