#!/usr/bin/python3
"""check_render_report.py REPORT.json TETS WIDTH HEIGHT FRAMES: checks the
report `ptvk render` writes beside its image (README, `ptvk render`): the
device and driver, the mesh, the size, and for the last frame and every
frame the tets per class, the time per stage, tets per second, and the
device bytes (per purpose, per tet). Asserts no timing values: times must
only be finite and non-negative."""
import json
import math
import sys

report = json.load(open(sys.argv[1]))
tets, width, height, frames = (int(v) for v in sys.argv[2:6])

CLASSES = ("discarded", "class1", "class2", "class3", "class4", "near_plane", "transparent")
STAGES = ("classify_gpu", "classify_submit", "readback", "sort", "upload", "draw_submit", "draw_gpu", "total")


def check_frame(f, where):
    c = f["classes"]
    assert set(c) == set(CLASSES), f"{where}: classes {sorted(c)}, expected {sorted(CLASSES)}"
    assert all(isinstance(c[k], int) and c[k] >= 0 for k in CLASSES), f"{where}: {c}"
    # Every tet is counted exactly once: drawn in one of the classes 1-4 or
    # by the near-plane path, or left out (degenerate or transparent).
    assert sum(c.values()) == tets, f"{where}: the classes count {sum(c.values())} tets of {tets}"
    drawn = sum(c[k] for k in ("class1", "class2", "class3", "class4", "near_plane"))
    assert f["visible"] == drawn, f"{where}: visible {f['visible']}, classes 1-4 and near plane {drawn}"
    assert f["tets"] == tets, f"{where}: tets {f['tets']}"
    # The classification covers every tet but those the TF's partition left
    # out, which are counted as transparent.
    assert drawn <= f["classified"] <= tets and f["classified"] >= tets - c["transparent"], \
        f"{where}: classified {f['classified']} of {tets} ({c['transparent']} transparent, {drawn} drawn)"
    assert f["sorter"] and f["draw_path"] in ("indexed", "silhouette", "pull"), f"{where}: sorter {f['sorter']!r}, draw {f['draw_path']!r}"
    ms = f["ms"]
    assert set(STAGES) <= set(ms), f"{where}: stages {sorted(ms)} lack {sorted(set(STAGES) - set(ms))}"
    for k in STAGES:
        assert isinstance(ms[k], (int, float)) and math.isfinite(ms[k]) and ms[k] >= 0, f"{where}: ms.{k} = {ms[k]}"
    assert ms["total"] > 0, f"{where}: a frame takes some time"
    want = tets / (ms["total"] * 1e-3)
    assert math.isclose(f["tets_per_second"], want, rel_tol=1e-9), f"{where}: tets/s {f['tets_per_second']}, {want} from total"


d = report["device"]
for k in ("name", "type", "driver", "driver_info", "api_version"):
    assert d.get(k), f"device.{k} is missing or empty: {d}"
assert report["mesh"]["tets"] == tets, f"mesh.tets {report['mesh']['tets']}, expected {tets}"
assert report["mesh"]["vertices"] > 0
assert report["size"] == [width, height], f"size {report['size']}"
assert report["validation_messages"] == 0, "the validation layer reported messages"
assert len(report["frames"]) == frames, f"{len(report['frames'])} frames, expected {frames}"
for i, f in enumerate(report["frames"]):
    check_frame(f, f"frames[{i}]")
    assert len(f["camera"]["eye"]) == 3 and len(f["camera"]["target"]) == 3, f"frames[{i}].camera"
check_frame(report["last_frame"], "last_frame")
assert report["last_frame"]["classes"] == report["frames"][-1]["classes"], "last_frame is not the last frame"
m = report["memory"]
assert m["by_purpose"] and all(v > 0 for v in m["by_purpose"].values()), f"memory.by_purpose: {m['by_purpose']}"
assert m["device_bytes"] == sum(m["by_purpose"].values()), "memory.device_bytes is not the sum over purposes"
assert math.isclose(m["bytes_per_tet"], m["device_bytes"] / tets, rel_tol=1e-12), f"bytes_per_tet {m['bytes_per_tet']}"
assert m["peak_bytes"] >= m["device_bytes"] > 0 and m["allocations"] > 0, f"memory: {m}"
assert [p["name"] for p in report["passes"]], "no passes"
print(f"report: {tets} tets, classes {report['last_frame']['classes']}, "
      f"{m['bytes_per_tet']:.1f} B/tet on {d['name']}: every promised key is there and consistent")
