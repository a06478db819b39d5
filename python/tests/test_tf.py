"""Transfer functions from matplotlib colour maps and ParaView presets."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest

from conftest import have, missing, ptvk

PRESETS = [
    {"Name": "A", "ColorSpace": "RGB", "RGBPoints": [0.0, 0, 0, 0, 1.0, 1, 1, 1]},
    {"Name": "Warm", "ColorSpace": "RGB",
     "RGBPoints": [-2.0, 0.0, 0.0, 1.0, 0.0, 0.5, 0.5, 0.5, 2.0, 1.0, 0.0, 0.0],
     "Points": [-2.0, 0.0, 0.5, 0.0, 2.0, 0.5, 0.5, 0.0]},
]


def test_srgb_decoding_matches_the_standard_curve():
    np.testing.assert_allclose(ptvk.srgb_to_linear([0.0, 0.04045, 0.5, 1.0]),
                               [0.0, 0.04045 / 12.92, ((0.5 + 0.055) / 1.055) ** 2.4, 1.0])


def test_paraview_preset_file_rgb_and_opacity_points(tmp_path):
    path = tmp_path / "presets.json"
    path.write_text(json.dumps(PRESETS))
    tf = ptvk.TransferFunction.from_paraview(path, name="Warm", unit_distance=0.5, subdivide=2)
    d = tf.to_dict()
    assert d["domain"] == "normalized"
    s = [p["s"] for p in d["points"]]
    # x in [-2, 2] rescaled to [0, 1], two pieces per colour interval.
    np.testing.assert_allclose(s, [0.0, 0.25, 0.5, 0.75, 1.0])
    mid = d["points"][2]
    np.testing.assert_allclose(mid["color"], [ptvk.srgb_to_linear(0.5)] * 3)
    np.testing.assert_allclose(d["points"][1]["color"], ptvk.srgb_to_linear([0.25, 0.25, 0.75]))
    # Opacity o per 0.5 world units: tau = -ln(1 - o) / 0.5, linear between the points.
    np.testing.assert_allclose([p["tau"] for p in d["points"]],
                               [-math.log(1 - o) / 0.5 for o in (0.0, 0.125, 0.25, 0.375, 0.5)])
    first = ptvk.TransferFunction.from_paraview(path, tau=3.0, rescale=False)
    assert first.domain == "data" and [p["tau"] for p in first.points] == [3.0] * len(first.points)
    with pytest.raises(ValueError, match=r"no preset named 'B' \(available: A, Warm\)"):
        ptvk.TransferFunction.from_paraview(path, name="B")


def test_paraview_preset_errors(tmp_path):
    with pytest.raises(ValueError, match="RGBPoints must hold"):
        ptvk.TransferFunction.from_paraview({"Name": "x", "RGBPoints": [0, 1, 1]})
    with pytest.raises(ValueError, match=r"Points\[1\] has midpoint 0.3"):
        ptvk.TransferFunction.from_paraview({"Name": "x", "RGBPoints": [0, 0, 0, 0, 1, 1, 1, 1],
                                             "Points": [0, 0, 0.5, 0, 1, 1, 0.3, 0]})
    bad = tmp_path / "bad.json"
    bad.write_text("[{\n  \"Name\": }")
    with pytest.raises(ValueError, match=r"bad\.json:2: invalid JSON"):
        ptvk.TransferFunction.from_paraview(bad)
    with pytest.raises(OSError):
        ptvk.TransferFunction.from_paraview(tmp_path / "missing.json")


def test_a_paraview_preset_renders(scene_dict):
    base = ptvk.Renderer(scene_dict).render().rgba
    tf = ptvk.TransferFunction.from_paraview(PRESETS[1], unit_distance=0.2)
    img = ptvk.Renderer(scene_dict, tf=tf).render().rgba
    assert img.any() and not np.array_equal(img, base)


@pytest.mark.skipif(not have("matplotlib"), reason=missing("matplotlib"))
def test_matplotlib_colormap_with_an_extinction_curve(scene_dict):
    import matplotlib

    tf = ptvk.TransferFunction.from_colormap("viridis", tau=[(0.0, 0.0), (0.3, 2.0), (1.0, 8.0)], samples=5)
    s = [p["s"] for p in tf.points]
    np.testing.assert_allclose(s, [0.0, 0.25, 0.3, 0.5, 0.75, 1.0])
    cmap = matplotlib.colormaps["viridis"]
    for p in tf.points:
        np.testing.assert_allclose(p["color"], ptvk.srgb_to_linear(cmap(p["s"])[:3]), rtol=1e-12)
    np.testing.assert_allclose([p["tau"] for p in tf.points], np.interp(s, [0, 0.3, 1], [0, 2, 8]))
    const = ptvk.TransferFunction.from_colormap("magma", 2.5, samples=3)
    assert [p["tau"] for p in const.points] == [2.5] * 3
    with pytest.raises(ValueError, match="'nonesuch' is not a matplotlib colour map"):
        ptvk.TransferFunction.from_colormap("nonesuch")
    assert ptvk.Renderer(scene_dict, tf=tf).render().rgba.any()
