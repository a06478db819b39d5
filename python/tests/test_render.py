"""Rendering from Python: bit for bit `ptvk render`, stats, cameras, TF changes, errors."""
from __future__ import annotations

import json
import threading
import time

import numpy as np
import pytest

from conftest import ROOT, TWO_TET_POINTS, TWO_TET_SCALAR, TWO_TETS, ptvk, small_scene, write_two_tets_vtk


def test_render_equals_ptvk_render_bit_for_bit(scene_file, tmp_path, cli):
    out = tmp_path / "cli.exr"
    cli("render", scene_file, "-o", out, "-q")
    expected = ptvk.read_exr(out).rgba
    img = ptvk.Renderer(scene_file).render()
    assert img.rgba.dtype == np.float32 and img.rgba.shape == (32, 40, 4)
    assert img.rgba.any(), "the image is empty"
    assert np.array_equal(img.rgba, expected)


def test_overrides_and_frames_equal_the_cli_with_set_and_frames(scene_file, tmp_path, cli):
    out = tmp_path / "cli.exr"
    cli("render", scene_file, "-o", out, "-q", "--frames", "3", "--set", "render.colouring=average",
        "--set", "camera.orbit={\"frames\": 3, \"degrees\": 90}")
    r = ptvk.Renderer(scene_file, render__colouring="average", overrides={"camera.orbit": {"frames": 3, "degrees": 90}})
    assert r.info["colouring"] == "average"
    last = r.render(frame=2, frames=3)
    assert np.array_equal(last.rgba, ptvk.read_exr(out).rgba)
    assert not np.array_equal(r.render(frame=0, frames=3).rgba, last.rgba)


def test_png_and_repr_png_are_the_cli_png_bytes(scene_file, tmp_path, cli):
    out = tmp_path / "cli.png"
    cli("render", scene_file, "-o", out, "-q")
    img = ptvk.Renderer(scene_file).render()
    assert img._repr_png_() == out.read_bytes()
    srgb = img.srgb()
    assert srgb.dtype == np.uint8 and srgb.shape == (32, 40, 3)
    # Over white, empty pixels are white; the volume is not.
    assert (srgb[0, 0] == 255).all() and (srgb != 255).any()


def test_dict_scene_equals_the_file_scene(scene_file, scene_dict):
    a = ptvk.Renderer(scene_file).render().rgba
    b = ptvk.Renderer(scene_dict).render().rgba
    assert np.array_equal(a, b)


def test_mesh_from_arrays_renders_as_the_same_mesh_from_its_file(tmp_path):
    scene = small_scene()
    del scene["mesh"]
    from_file = ptvk.Renderer(scene, mesh=write_two_tets_vtk(tmp_path / "two.vtk")).render().rgba
    arrays = ptvk.Mesh.from_arrays(TWO_TET_POINTS, TWO_TETS, {"temperature": TWO_TET_SCALAR})
    r = ptvk.Renderer(scene, mesh=arrays)
    assert r.info["mesh"]["tets"] == 2 and r.info["mesh"]["source"] == "arrays"
    assert from_file.any() and np.array_equal(r.render().rgba, from_file)


def test_stats_dict_has_the_report_figures(scene_dict):
    r = ptvk.Renderer(scene_dict)
    img = r.render()
    s = img.stats
    assert s is r.last_stats
    assert {"classify_submit", "sort", "draw_submit", "total"} <= set(s["ms"])
    assert s["ms"]["total"] > 0 and s["tets_per_second"] > 0
    tets = 3 * 3 * 2 * 6
    assert s["tets"] == r.info["mesh"]["tets"] == tets
    assert set(s["classes"]) == {"discarded", "class1", "class2", "class3", "class4", "near_plane", "transparent"}
    assert 0 < s["visible"] <= tets and s["sorter"] == "exact"
    assert s["bytes_per_tet"] == r.memory()["bytes_per_tet"] > 0
    json.dumps(s)  # plain Python types


def test_cameras_by_dict_angle_and_orbit_frame(scene_dict):
    r = ptvk.Renderer(scene_dict)
    base = r.render().rgba
    # A quarter turn by angle equals view 1 of a 4-view orbit of 360 degrees.
    quarter = r.render(angle=90.0).rgba
    orbit = dict(scene_dict["camera"], orbit={"frames": 4, "degrees": 360})
    assert np.array_equal(quarter, r.render(orbit, frame=1).rgba)
    assert not np.array_equal(quarter, base)
    assert np.array_equal(r.render(angle=0.0).rgba, base)
    look = r.render(ptvk.look_at((0.5, 0.5, 3.0), (0.5, 0.5, 0.5))).rgba
    assert look.any() and not np.array_equal(look, base)
    with pytest.raises(ValueError, match=r"\$\.camera\.fovy: unknown key"):
        r.render({"fovy": 30})
    with pytest.raises(ValueError, match="frame 3 is past the last of 3 frames"):
        r.render(frame=3, frames=3)


def test_set_transfer_function_equals_a_new_renderer_with_that_tf(scene_dict):
    tf = ptvk.TransferFunction([(0.0, (1, 1, 0), 0.5), (0.6, (0, 1, 1), 8.0), (1.0, (1, 0, 1), 2.0)])
    r = ptvk.Renderer(scene_dict)
    before = r.render().rgba
    r.set_transfer_function(tf)
    after = r.render().rgba
    fresh = ptvk.Renderer(scene_dict, tf=tf).render().rgba
    assert not np.array_equal(before, after)
    assert np.array_equal(after, fresh)
    # The reference follows the new TF too.
    assert np.array_equal(r.reference().rgba, ptvk.Renderer(scene_dict, tf=tf).reference().rgba)
    with pytest.raises(ValueError, match=r"transfer_function"):
        r.set_transfer_function({"points": [{"s": 0.0, "color": [1, 1, 1], "tau": -1.0}]})


def test_reference_and_metrics(scene_dict):
    r = ptvk.Renderer(scene_dict)
    img, ref = r.render(), r.reference()
    assert ref.rgba.shape == img.rgba.shape and ref.rgba.dtype == np.float32
    m = ptvk.diff(img, ref)
    assert 0 < m["linear"]["rmse"] < 0.05 and m["linear"]["nonfinite"] == 0
    same = ptvk.diff(ref, ref)
    assert same["linear"]["rmse"] == 0 and same["linear"]["psnr"] == float("inf")
    fc = ptvk.false_colour(img, ref, 10)
    assert fc.rgba.shape == img.rgba.shape and (fc.rgba[..., 3] == 1).all()


def test_the_gil_is_released_while_the_reference_runs():
    r = ptvk.Renderer(small_scene(cells=(6, 6, 6), width=96, height=96))
    t0 = time.perf_counter()
    r.reference(supersample=4, threads=1)
    alone = time.perf_counter() - t0
    assert alone > 0.05, "the call must be long enough for the check to mean something"
    t = threading.Thread(target=lambda: r.reference(supersample=4, threads=1))
    last, gaps = time.perf_counter(), []
    t.start()
    while t.is_alive():
        now = time.perf_counter()
        gaps.append(now - last)
        last = now
    t.join()
    # Holding the GIL for the whole call would stall this loop for about
    # `alone`; released, it runs on (stalls of a switch interval, 5 ms).
    assert max(gaps) < alone / 2, (max(gaps), alone)


def test_scene_errors_are_valueerror_with_the_cli_message(tmp_path, scene_dict, cli):
    bad = dict(scene_dict, camera={"fovy": 30})
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(bad))
    r = cli("render", path, "-q", check=False)
    assert r.returncode == 1
    with pytest.raises(ValueError) as e:
        ptvk.Renderer(path)
    assert r.stderr.strip() == f"ptvk render: {e.value}"
    with pytest.raises(OSError, match=r"nope\.json: cannot open"):
        ptvk.Renderer(tmp_path / "nope.json")
    with pytest.raises(ValueError, match=r"\$\.render\.sort"):
        ptvk.Renderer(scene_dict, render__sort="sideways")


def test_closed_renderer_raises_runtime_error(scene_dict):
    with ptvk.Renderer(scene_dict) as r:
        r.render()
    with pytest.raises(RuntimeError, match="closed"):
        r.render()


def test_bench_rows_match_python_metrics(tmp_path, scene_dict, cli, monkeypatch):
    monkeypatch.setenv("PTVK_CACHE", str(tmp_path / "cache"))
    scene = dict(scene_dict, bench={"colouring": ["preintegrated"], "psi_size": [64], "sort": ["exact"],
                                    "size": [[40, 32]], "views": 1, "warmup": 0, "repeats": 1,
                                    "raster_baseline": False})
    path = tmp_path / "bench.json"
    path.write_text(json.dumps(scene))
    cli("bench", path, "-o", tmp_path / "out", "-q")
    rows = ptvk.load_bench(tmp_path / "out")
    assert len(rows) == 1
    row = rows[0]
    assert row["colouring"] == "preintegrated" and row["ms.total"] > 0
    r = ptvk.Renderer(scene)
    m = ptvk.diff(r.render(), r.reference())
    assert row["linear.rmse"] == pytest.approx(m["linear"]["rmse"], rel=1e-9)
    assert row["srgb.max_abs"] == pytest.approx(m["srgb"]["max_abs"], rel=1e-9)
    nested = ptvk.load_bench(tmp_path / "out" / "results.json", flat=False)
    assert nested[0]["linear"]["rmse"] == row["linear.rmse"]


def test_gltf_camera_animation_frames_equal_the_cli(tmp_path, cli):
    scene = ROOT / "tests" / "data" / "scenes" / "context_anim.json"
    out = tmp_path / "anim.exr"
    cli("render", scene, "-o", out, "-q", "--frames", "5")
    r = ptvk.Renderer(scene)
    assert r.frames == 3  # one per keyframe unless asked
    last = r.render(frame=4, frames=5)
    assert last.stats["camera"]["eye"] == pytest.approx([1, 0.5, 2.5])
    assert np.array_equal(last.rgba, ptvk.read_exr(out).rgba)
    assert np.array_equal(r.render(frame=0).rgba, r.render(frame=0, frames=5).rgba)
