#!/usr/bin/env python3
"""Writes tests/data/DispersionTest.glb: three glass spheres (ior 1.5, roughness 0, KHR_materials_volume
thickness 0.3 on radius 0.5) with KHR_materials_dispersion 0, 8 and 20, in front of an unlit backdrop whose
vertex colours ramp between white and orange every 0.15 m (a triangle wave, so that the refracted view has
no hard edges), for the Sample Viewer reference of KHR_materials_dispersion (tests/fidelity/
material_references.h). Deterministic: running it again writes the same bytes.
Why ramps and not hard-edged stripes: seen through a volume, a stripe's edge lands between the copy's
texels, and the viewer's 1024x1024 copy (point-sampled, 4x finer than a 256x256 frame) puts it elsewhere
than Salamander's bilinear copy at the frame's size: with 0.2 m stripes the model scored 26.7 dB (none),
most of it at the stripe edges of the sphere without dispersion too (docs/FIDELITY.md)."""
import json
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def sphere(rings=24, segments=48, radius=0.5):
    positions, normals, indices = [], [], []
    for ring in range(rings + 1):
        theta = math.pi * ring / rings
        for segment in range(segments + 1):
            phi = 2.0 * math.pi * segment / segments
            n = (math.sin(theta) * math.cos(phi), math.cos(theta), math.sin(theta) * math.sin(phi))
            normals.append(n)
            positions.append(tuple(radius * c for c in n))
    for ring in range(rings):
        for segment in range(segments):
            a = ring * (segments + 1) + segment
            b = a + segments + 1
            indices += [a, a + 1, b, a + 1, b + 1, b]
    return positions, normals, indices


def backdrop(columns=25, width=3.6, height=2.4):
    """A quad strip in the z = 0 plane, x in [-width/2, width/2]: colours alternate per column of vertices."""
    positions, normals, colors, indices = [], [], [], []
    white, orange = (0.8, 0.8, 0.8), (0.8, 0.35, 0.05)
    for column in range(columns):
        x = -width / 2 + width * column / (columns - 1)
        for y in (-height / 2, height / 2):
            positions.append((x, y, 0.0))
            normals.append((0.0, 0.0, 1.0))
            colors.append(white if column % 2 == 0 else orange)
    for column in range(columns - 1):
        a = 2 * column
        indices += [a, a + 2, a + 3, a, a + 3, a + 1]
    return positions, normals, indices, colors


binary = bytearray()
views, accessors, meshes = [], [], []


def add_view(data, target):
    while len(binary) % 4:
        binary.append(0)
    views.append({"buffer": 0, "byteOffset": len(binary), "byteLength": len(data), "target": target})
    binary.extend(data)
    return len(views) - 1


def add_mesh(geometry, material):
    positions, normals, indices = geometry[:3]
    p = add_view(b"".join(struct.pack("<3f", *v) for v in positions), 34962)
    n = add_view(b"".join(struct.pack("<3f", *v) for v in normals), 34962)
    i = add_view(b"".join(struct.pack("<H", v) for v in indices), 34963)
    lo = [min(v[k] for v in positions) for k in range(3)]
    hi = [max(v[k] for v in positions) for k in range(3)]
    accessors.append({"bufferView": p, "componentType": 5126, "count": len(positions), "type": "VEC3", "min": lo, "max": hi})
    accessors.append({"bufferView": n, "componentType": 5126, "count": len(normals), "type": "VEC3"})
    accessors.append({"bufferView": i, "componentType": 5123, "count": len(indices), "type": "SCALAR"})
    base = len(accessors) - 3
    attributes = {"POSITION": base, "NORMAL": base + 1}
    if len(geometry) > 3:  # COLOR_0
        c = add_view(b"".join(struct.pack("<3f", *v) for v in geometry[3]), 34962)
        accessors.append({"bufferView": c, "componentType": 5126, "count": len(geometry[3]), "type": "VEC3"})
        attributes["COLOR_0"] = len(accessors) - 1
    meshes.append({"primitives": [{"attributes": attributes, "indices": base + 2, "material": material}]})
    return len(meshes) - 1


materials = [
    {"name": "backdrop", "pbrMetallicRoughness": {"baseColorFactor": [1.0, 1.0, 1.0, 1.0]},
     "extensions": {"KHR_materials_unlit": {}}},
]
for dispersion in (0.0, 8.0, 20.0):
    extensions = {"KHR_materials_transmission": {"transmissionFactor": 1.0},
                  "KHR_materials_volume": {"thicknessFactor": 0.3},
                  "KHR_materials_ior": {"ior": 1.5}}
    if dispersion > 0.0:
        extensions["KHR_materials_dispersion"] = {"dispersion": dispersion}
    materials.append({"name": f"glass dispersion {dispersion:g}",
                      "pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 1], "metallicFactor": 0.0,
                                               "roughnessFactor": 0.0},
                      "extensions": extensions})

backdrop_mesh = add_mesh(backdrop(), 0)
sphere_meshes = [add_mesh(sphere(), 1 + index) for index in range(3)]
nodes = [{"mesh": backdrop_mesh, "translation": [0.0, 0.0, -1.5]}]  # 1.5 behind the spheres
for index in range(3):
    nodes.append({"mesh": sphere_meshes[index], "translation": [-1.2 + 1.2 * index, 0.0, 0.0]})

document = {
    "asset": {"version": "2.0", "generator": "tests/data/make_dispersion_test.py"},
    "extensionsUsed": ["KHR_materials_unlit", "KHR_materials_transmission", "KHR_materials_volume",
                       "KHR_materials_ior", "KHR_materials_dispersion"],
    "scene": 0,
    "scenes": [{"nodes": list(range(len(nodes)))}],
    "nodes": nodes,
    "meshes": meshes,
    "materials": materials,
    "accessors": accessors,
    "bufferViews": views,
    "buffers": [{"byteLength": len(binary)}],
}
while len(binary) % 4:
    binary.append(0)
text = json.dumps(document, separators=(",", ":")).encode()
while len(text) % 4:
    text += b" "
glb = struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(text) + 8 + len(binary))
glb += struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", len(binary), b"BIN\0") + bytes(binary)
with open(os.path.join(HERE, "DispersionTest.glb"), "wb") as stream:
    stream.write(glb)
