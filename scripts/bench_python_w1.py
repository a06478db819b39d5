#!/usr/bin/env python3
"""The module's speed against the CLI's on one workload (the module should stay
within 5% of `ptvk bench`, e.g. on the README's W1 workload).

    .venv/bin/python scripts/bench_python_w1.py scenes/bench/w1.json [--views 4] [--repeats 5]

Runs `ptvk bench` on the scene with its sweep cut to one configuration (the
first value of each axis of the scene's `bench` object, or the scene's own
render settings when it has none), then renders the same views through
`ptvk.Renderer` with the same warm-up and repeats, and prints the median ms
per frame of both: the renderer's own frame clock (the `total` both report)
and, for the module, also the wall time of the Python call, which adds the
read-back into a numpy array. Prints figures only; nothing is asserted.
"""
from __future__ import annotations

import argparse
import json
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]


def first(v, default):
    return v[0] if isinstance(v, list) and v else default


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scene", type=pathlib.Path)
    ap.add_argument("--ptvk", type=pathlib.Path, default=ROOT / "build" / "ptvk", help="the ptvk binary")
    ap.add_argument("--views", type=int, help="views on the orbit (default: the scene's bench views, else 4)")
    ap.add_argument("--warmup", type=int, help="default: the scene's bench warmup, else 1")
    ap.add_argument("--repeats", type=int, help="default: the scene's bench repeats, else 5")
    ap.add_argument("--data", action="append", default=[], help="data root (also $PTVK_DATA)")
    args = ap.parse_args()

    import ptvk  # noqa: PLC0415 (after argparse, so --help works without the module)

    scene = json.loads(args.scene.read_text())
    bench = scene.get("bench", {})
    render = scene.get("render", {})
    colouring = first(bench.get("colouring"), render.get("colouring", "average"))
    config = {
        "colouring": colouring,
        "psi_size": first(bench.get("psi_size"), render.get("psi_size", 512)),
        "sort": first(bench.get("sort"), render.get("sort", "exact")),
        "framebuffer": first(bench.get("framebuffer"), render.get("framebuffer", "rgba32f")),
    }
    size = first(bench.get("size"), [scene.get("image", {}).get("width", 512), scene.get("image", {}).get("height", 512)])
    views = args.views or bench.get("views", 4)
    warmup = args.warmup if args.warmup is not None else bench.get("warmup", 1)
    repeats = args.repeats or bench.get("repeats", 5)
    sweep = {"colouring": [config["colouring"]], "psi_size": [config["psi_size"]], "sort": [config["sort"]],
             "framebuffer": [config["framebuffer"]], "size": [size], "views": views, "warmup": warmup,
             "repeats": repeats, "raster_baseline": False}
    data = [a for d in args.data for a in ("--data", d)]

    with tempfile.TemporaryDirectory() as out:
        cmd = [str(args.ptvk), "bench", str(args.scene), "-o", out, "-q", *data,
               "--set", "bench=" + json.dumps(sweep)]
        print("$", " ".join(cmd), file=sys.stderr)
        subprocess.run(cmd, check=True)
        rows = ptvk.load_bench(out)
    cli_ms = [r["ms.total"] for r in rows]

    overrides = {f"render.{k}": v for k, v in config.items()}
    overrides.update({"image.width": size[0], "image.height": size[1]})
    r = ptvk.Renderer(args.scene, data=args.data, overrides=overrides)
    if r.frames > 1:  # a glTF animation: `ptvk bench` takes one view per keyframe
        cams = [dict(frame=k, frames=r.frames) for k in range(r.frames)]
    else:
        # As `ptvk bench` takes its views: the scene's orbit, a full turn when it has none.
        orbit = dict(scene.get("camera", {}).get("orbit", {}))
        if not orbit.get("frames"):
            orbit["degrees"] = 360
        orbit["frames"] = views
        cam = dict(scene.get("camera", {}), orbit=orbit)
        cams = [dict(camera=cam, frame=k) for k in range(views)]
    py_ms, py_wall = [], []
    for c in cams:
        for _ in range(warmup):
            r.render(**c)
        frame, wall = [], []
        for _ in range(repeats):
            t0 = time.perf_counter()
            img = r.render(**c)
            wall.append(1e3 * (time.perf_counter() - t0))
            frame.append(img.stats["ms"]["total"])
        py_ms.append(statistics.median(frame))
        py_wall.append(statistics.median(wall))

    tets = r.info["mesh"]["tets"]
    print(f"scene {args.scene} ({tets} tets), {config}, {size[0]}x{size[1]}, {len(cams)} views, "
          f"median of {repeats} after {warmup} warm-up; device {r.info['device']['name']}")
    print("| view | ptvk bench ms | module ms (frame clock) | module ms (Python call) | ratio call/bench |")
    print("|---|---|---|---|---|")
    for k, (a, b, c) in enumerate(zip(cli_ms, py_ms, py_wall)):
        print(f"| {k} | {a:.1f} | {b:.1f} | {c:.1f} | {c / a:.3f} |")
    a, b, c = (statistics.mean(x) for x in (cli_ms, py_ms, py_wall))
    print(f"| mean | {a:.1f} | {b:.1f} | {c:.1f} | {c / a:.3f} |")
    print(f"module vs CLI: {100 * (c / a - 1):+.1f}% per frame (Python call), {100 * (b / a - 1):+.1f}% (frame clock); "
          f"{tets / (c * 1e-3) / 1e6:.3f} M tets/s through the module")
    return 0


if __name__ == "__main__":
    sys.exit(main())
