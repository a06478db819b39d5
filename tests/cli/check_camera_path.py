#!/usr/bin/env python3
"""Checks the per-frame cameras in a ptvk render report against expected
eye positions: check_camera_path.py REPORT.json x,y,z [x,y,z ...]."""
import json, sys

frames = json.load(open(sys.argv[1]))["frames"]
want = [tuple(float(v) for v in a.split(",")) for a in sys.argv[2:]]
if len(frames) != len(want):
    sys.exit(f"{len(frames)} frames in the report, expected {len(want)}")
for i, (f, w) in enumerate(zip(frames, want)):
    eye = f["camera"]["eye"]
    if max(abs(a - b) for a, b in zip(eye, w)) > 1e-6:
        sys.exit(f"frame {i}: eye {eye}, expected {w}")
print(f"{len(frames)} frames, cameras as expected")
