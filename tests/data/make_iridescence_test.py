#!/usr/bin/env python3
"""Writes tests/data/IridescenceTest.glb: six spheres (radius 0.5, roughness 0.25) with KHR_materials_iridescence
(factor 1): the top row a dark dielectric with a film of ior 1.3, the bottom row a grey metal with a film of
ior 1.8, each row with films of 250, 450 and 700 nm from left to right, for the Sample Viewer reference of
KHR_materials_iridescence (tests/fidelity/material_references.h). The sphere helpers are
make_dispersion_test.py's. Deterministic: running it again writes the same bytes."""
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


materials = []
for row, (metallic, color, ior) in enumerate(((0.0, [0.05, 0.05, 0.05, 1.0], 1.3), (1.0, [0.9, 0.9, 0.9, 1.0], 1.8))):
    for thickness in (250.0, 450.0, 700.0):
        materials.append({"name": f"film {thickness:g} nm ior {ior:g} metallic {metallic:g}",
                          "pbrMetallicRoughness": {"baseColorFactor": color, "metallicFactor": metallic,
                                                   "roughnessFactor": 0.25},
                          "extensions": {"KHR_materials_iridescence": {
                              "iridescenceFactor": 1.0, "iridescenceIor": ior,
                              "iridescenceThicknessMaximum": thickness}}})

nodes = []
for index in range(6):
    mesh = add_mesh(sphere(), index)
    nodes.append({"mesh": mesh, "translation": [-1.2 + 1.2 * (index % 3), 0.6 - 1.2 * (index // 3), 0.0]})

document = {
    "asset": {"version": "2.0", "generator": "tests/data/make_iridescence_test.py"},
    "extensionsUsed": ["KHR_materials_iridescence"],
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
with open(os.path.join(HERE, "IridescenceTest.glb"), "wb") as stream:
    stream.write(glb)
