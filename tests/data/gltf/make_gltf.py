#!/usr/bin/env python3
"""Writes the small glTF files the context tests use (run from this folder;
the outputs are committed, this script documents how they were made).

  quad_half.gltf   a quad at z = 0.3 (inside the upper layer of tets) covering x in [-1.5, 0] of the test slab
                   (x, y in [-1, 1], z in [0, 0.5]), facing +z, base colour
                   (0.2, 0.8, 0.4); and a camera "Top" 3 units above the slab
                   looking down -z, yfov 0.6 rad.
  camera_anim.gltf a camera "Mover" (yfov 0.5) whose node is translated by an
                   animation "Dolly" with 3 LINEAR keyframes at t = 0, 1, 3,
                   rotated 20 degrees about y; no meshes.
  lines.gltf       a primitive with mode 1 (lines): must be rejected.
"""
import base64, json, math, struct


def data_uri(b):
    return "data:application/octet-stream;base64," + base64.b64encode(b).decode()


def write(name, doc):
    with open(name, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


# quad_half.gltf
pos = [(-1.5, -1.5, 0.3), (0.0, -1.5, 0.3), (0.0, 1.5, 0.3), (-1.5, 1.5, 0.3)]
nrm = [(0.0, 0.0, 1.0)] * 4
idx = [0, 1, 2, 0, 2, 3]
buf = b"".join(struct.pack("<3f", *p) for p in pos) + b"".join(struct.pack("<3f", *n) for n in nrm) + struct.pack("<6H", *idx)
write("quad_half.gltf", {
    "asset": {"version": "2.0"},
    "scene": 0,
    "scenes": [{"nodes": [0, 1]}],
    "nodes": [{"mesh": 0, "name": "QuadNode"}, {"camera": 0, "name": "TopNode", "translation": [0.0, 0.0, 3.0]}],
    "cameras": [{"name": "Top", "type": "perspective", "perspective": {"yfov": 0.6, "znear": 0.5, "zfar": 10.0}}],
    "meshes": [{"name": "Quad", "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 0}]}],
    "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.8, 0.4, 1.0]}}],
    "buffers": [{"byteLength": len(buf), "uri": data_uri(buf)}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 48},
                    {"buffer": 0, "byteOffset": 96, "byteLength": 12}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-1.5, -1.5, 0.3], "max": [0.0, 1.5, 0.3]},
                  {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
                  {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}],
})

# camera_anim.gltf
times = [0.0, 1.0, 3.0]
trans = [(0.0, 0.0, 4.0), (1.0, 0.5, 4.0), (1.0, 0.5, 2.5)]
b = b"".join(struct.pack("<f", t) for t in times) + b"".join(struct.pack("<3f", *v) for v in trans)
half = math.radians(20.0) / 2
write("camera_anim.gltf", {
    "asset": {"version": "2.0"},
    "scene": 0,
    "scenes": [{"nodes": [0]}],
    "nodes": [{"camera": 0, "name": "MoverNode", "rotation": [0.0, math.sin(half), 0.0, math.cos(half)],
               "translation": list(trans[0])}],
    "cameras": [{"name": "Mover", "type": "perspective", "perspective": {"yfov": 0.5, "znear": 0.1}}],
    "animations": [{"name": "Dolly", "channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}],
                    "samplers": [{"input": 0, "output": 1, "interpolation": "LINEAR"}]}],
    "buffers": [{"byteLength": len(b), "uri": data_uri(b)}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 12}, {"buffer": 0, "byteOffset": 12, "byteLength": 36}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "SCALAR", "min": [0.0], "max": [3.0]},
                  {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"}],
})

# lines.gltf
lb = struct.pack("<6f", 0, 0, 0, 1, 0, 0)
write("lines.gltf", {
    "asset": {"version": "2.0"},
    "scene": 0,
    "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": 1}]}],
    "buffers": [{"byteLength": len(lb), "uri": data_uri(lb)}],
    "bufferViews": [{"buffer": 0, "byteLength": len(lb)}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 2, "type": "VEC3", "min": [0, 0, 0], "max": [1, 0, 0]}],
})
