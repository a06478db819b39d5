"""No leaks on repeated create/render/destroy; the stubs match the module."""
from __future__ import annotations

import ast
import json
import pathlib
import resource
import subprocess
import sys

from conftest import ROOT, ptvk, ptvk_binary, small_scene


def rss_mib() -> float:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * resource.getpagesize() / 2**20


def cli_peak_rss_mib(*args: str) -> float:
    """Peak RSS of one `ptvk` run. Measured from a small helper process: a
    child's ru_maxrss counts the memory of the process it was forked from
    (before exec), and this test process is large."""
    exe = ptvk_binary()
    assert exe is not None and exe.exists(), f"no ptvk binary ({exe})"
    helper = ("import resource, subprocess, sys; subprocess.run(sys.argv[1:], check=True, stdout=subprocess.DEVNULL); "
              "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)")
    out = subprocess.run([sys.executable, "-c", helper, str(exe), *args], check=True, capture_output=True, text=True)
    return int(out.stdout) / 1024


def test_creating_and_closing_renderers_keeps_rss_flat():
    scene = small_scene(cells=(2, 2, 2), width=256, height=256)
    rss = []
    for i in range(40):
        ptvk.Renderer(scene).close()
        if i in (9, 39):
            rss.append(rss_mib())
    # A device, renderer or framebuffer kept per cycle would add megabytes each.
    assert rss[1] - rss[0] < 8, rss


def test_fifty_create_render_destroy_cycles_grow_no_more_than_the_cli_rendering_fifty_frames(
        monkeypatch, tmp_path, cli):  # noqa: ARG001 (cli: skips without the binary)
    # lavapipe itself keeps about 1 MiB per rendered frame (heaptrack: inside
    # libvulkan_lvp.so; `ptvk render --frames N` grows the same way), so the
    # bound is the CLI's own growth over as many frames, plus slack: what the
    # module adds per cycle (a device, a renderer, an image) shows up
    # as the excess. Validation off on both sides (the layer has caches of its own).
    monkeypatch.delenv("PTVK_VALIDATION", raising=False)
    # 512x512: each image returned is 4 MiB, so even one kept per cycle
    # (200 MiB) stands far above the slack.
    scene = small_scene(cells=(2, 2, 2), width=512, height=512)
    path = tmp_path / "s.json"
    path.write_text(json.dumps(scene))
    one = cli_peak_rss_mib("render", str(path), "-q", "-o", str(tmp_path / "a.exr"), "--frames", "1")
    driver = cli_peak_rss_mib("render", str(path), "-q", "-o", str(tmp_path / "b.exr"), "--frames", "51") - one
    rss = []
    for i in range(51):
        r = ptvk.Renderer(scene)
        assert r.render().rgba.any()
        r.close()
        del r
        if i in (0, 50):
            rss.append(rss_mib())
    grown = rss[1] - rss[0]
    print(f"module grew {grown:.1f} MiB over 50 cycles; the CLI {driver:.1f} MiB over 50 frames")
    assert grown < 2 * driver + 32, (grown, driver)


def test_the_core_stub_names_what_the_module_has():
    stub = ast.parse((pathlib.Path(ptvk.__file__).parent / "_core.pyi").read_text())
    names = {n.name for n in stub.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    public = {n for n in dir(ptvk._core) if not n.startswith("_")}
    assert names == public
    for cls in (n for n in stub.body if isinstance(n, ast.ClassDef)):
        members = {m.name for m in cls.body if isinstance(m, ast.FunctionDef)}
        actual = {n for n in dir(getattr(ptvk._core, cls.name)) if not n.startswith("_")}
        assert members == actual, cls.name


def test_the_package_ships_its_stubs_and_marker():
    pkg = pathlib.Path(ptvk.__file__).parent
    assert (pkg / "_core.pyi").exists() and (pkg / "py.typed").exists()
    assert ROOT.exists()
