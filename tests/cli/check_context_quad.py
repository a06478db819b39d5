#!/usr/bin/python3
"""check_context_quad.py IMAGE.png SCENE.json: checks the PNG that `ptvk
render` wrote for tests/data/scenes/context_quad.json against colours
derived from the scene and its glTF alone.

The scene: a homogeneous slab (constant colour C, extinction tau) between
z0 and z1, seen orthographically along d = normalize(target - eye), every
ray with the same path length per unit of z, 1/|d.z|; an opaque quad at
z = zq covers x <= 0 of it. Per ray (premultiplied, over a black
background):
  covered: the slab in front of the quad, then the quad itself, shaded
           base * (0.25 + 0.75 |n.l|) with the headlight l = d, n = z:
           a = 1 - exp(-tau (z1 - zq) / |d.z|), colour C a + (1 - a) S;
  open:    the whole slab, a = 1 - exp(-tau (z1 - z0) / |d.z|), colour C a.
Both are sRGB encoded and rounded to 8 bits as ImageIo does. The image must
show both, each over at least a third of the pixels; in every row the
covered pixels lie left of the open ones (the quad is on the x <= 0 side,
and the image x axis follows world +x here); only the quad's edge, at most
two pixels a row, may be neither."""
import json
import math
import os
import sys

import numpy as np
from PIL import Image

png, scene_path = sys.argv[1], sys.argv[2]
scene = json.load(open(scene_path))
gltf = json.load(open(os.path.join(os.path.dirname(scene_path), scene["context"]["gltf"])))

points = scene["transfer_function"]["points"]
assert all(p["color"] == points[0]["color"] and p["tau"] == points[0]["tau"] for p in points), "the TF must be constant"
colour, tau = np.array(points[0]["color"]), points[0]["tau"]
z0, z1 = scene["mesh"]["generator"]["min"][2], scene["mesh"]["generator"]["max"][2]
position = gltf["accessors"][gltf["meshes"][0]["primitives"][0]["attributes"]["POSITION"]]
assert position["min"][2] == position["max"][2], "the quad must be flat in z"
zq = position["min"][2]
assert position["max"][0] == 0.0 and z0 < zq < z1, "the quad must end at x = 0 inside the slab"
base = np.array(gltf["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"][:3])
d = np.array(scene["camera"]["target"], float) - np.array(scene["camera"]["eye"], float)
cos_z = abs(d[2]) / np.linalg.norm(d)


def srgb8(linear):
    v = np.clip(linear, 0.0, 1.0)
    s = np.where(v <= 0.0031308, 12.92 * v, 1.055 * v ** (1 / 2.4) - 0.055)
    return np.array([int(math.floor(x * 255.0 + 0.5)) for x in s])


a_front = 1.0 - math.exp(-tau * (z1 - zq) / cos_z)
covered = srgb8(colour * a_front + (1.0 - a_front) * base * (0.25 + 0.75 * cos_z))
open_ = srgb8(colour * (1.0 - math.exp(-tau * (z1 - z0) / cos_z)))
assert np.abs(covered - open_).max() > 8, "the two regions must be told apart"

img = np.asarray(Image.open(png).convert("RGB")).astype(int)
h, w, _ = img.shape
is_covered = np.abs(img - covered).max(axis=2) <= 1
is_open = np.abs(img - open_).max(axis=2) <= 1
print(f"{w}x{h}: covered {covered} on {is_covered.sum()} pixels, open {open_} on {is_open.sum()}")
assert is_covered.sum() >= w * h / 3, f"only {is_covered.sum()} pixels show the quad behind the slab as {covered}"
assert is_open.sum() >= w * h / 3, f"only {is_open.sum()} pixels show the open slab as {open_}"
for y in range(h):
    other = np.flatnonzero(~(is_covered[y] | is_open[y]))
    assert len(other) <= 2, f"row {y}: columns {other.tolist()} are neither, e.g. {img[y, other[0]].tolist()}"
    cov, opn = np.flatnonzero(is_covered[y]), np.flatnonzero(is_open[y])
    if len(cov) and len(opn):
        assert cov.max() < opn.min(), f"row {y}: a covered pixel at column {cov.max()} right of an open one at {opn.min()}"
print("the quad and the open slab show the colours the scene implies")
