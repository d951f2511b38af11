#!/usr/bin/python3
"""Generates TextureFilterSymbols/ (no dependencies beyond the standard library; run it from anywhere).

Like the Khronos models whose labels are text: three 256x256 base colour textures (sRGB) with a word in a
blocky 5x7 font, symbols (a cross, a tick, a ring), one-texel lines and a 2-texel border, all with sharp
edges, each on its own sampler: magFilter LINEAR, minFilter NEAREST_MIPMAP_LINEAR, wrap CLAMP_TO_EDGE,
REPEAT and MIRRORED_REPEAT, uv -0.25..1.25 so that the wrap shows. Dielectric, roughness 1. Top row:
1 m quads tilted 60 degrees back (the footprint grows and stretches along them: anisotropic filtering
shows); bottom row: 0.6 m quads facing the camera (lambda about 2). The reference camera (eye 0,0,4.03,
target 0,0,0, yfov 45, 512x512) keeps every horizontal edge and the facing quads' vertical edges at least
0.3 pixel from a pixel centre, so that rasterization tie rules do not differ between renderers.

python3 make_models.py --references also remakes references/ with the Khronos Sample Viewer
(../shared/tools/khronos-reference/render.sh, which installs what it needs on first use): tone mapping none
and Khronos PBR Neutral, background off, venice_sunset_1k.hdr, the camera above; the paths in each .json are
then made relative to the repository root.
"""
import json
import math
import os
import struct
import subprocess
import sys
import tempfile
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))

NEAREST, LINEAR = 9728, 9729
NEAREST_MIPMAP_NEAREST, LINEAR_MIPMAP_NEAREST = 9984, 9985
NEAREST_MIPMAP_LINEAR, LINEAR_MIPMAP_LINEAR = 9986, 9987
CLAMP, MIRROR, REPEAT = 33071, 33648, 10497


def write_png(path, width, height, pixels):
    """pixels: list of rows, each a list of (r, g, b) bytes."""
    raw = b"".join(b"\x00" + bytes(channel for texel in row for channel in texel) for row in pixels)

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    with open(path, "wb") as out:
        out.write(b"\x89PNG\r\n\x1a\n")
        out.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)))
        out.write(chunk(b"IDAT", zlib.compress(raw, 9)))
        out.write(chunk(b"IEND", b""))


GLYPHS = {
    "A": [".###.", "#...#", "#...#", "#####", "#...#", "#...#", "#...#"],
    "C": [".###.", "#...#", "#....", "#....", "#....", "#...#", ".###."],
    "E": ["#####", "#....", "#....", "####.", "#....", "#....", "#####"],
    "I": [".###.", "..#..", "..#..", "..#..", "..#..", "..#..", ".###."],
    "L": ["#....", "#....", "#....", "#....", "#....", "#....", "#####"],
    "M": ["#...#", "##.##", "#.#.#", "#.#.#", "#...#", "#...#", "#...#"],
    "O": [".###.", "#...#", "#...#", "#...#", "#...#", "#...#", ".###."],
    "P": ["####.", "#...#", "#...#", "####.", "#....", "#....", "#...."],
    "R": ["####.", "#...#", "#...#", "####.", "#.#..", "#..#.", "#...#"],
    "T": ["#####", "..#..", "..#..", "..#..", "..#..", "..#..", "..#.."],
}


class Canvas:
    def __init__(self, size, background):
        self.size = size
        self.rows = [[background] * size for _ in range(size)]

    def set(self, x, y, color):
        if 0 <= x < self.size and 0 <= y < self.size:
            self.rows[y][x] = color

    def rectangle(self, x0, y0, x1, y1, color):
        for y in range(y0, y1):
            for x in range(x0, x1):
                self.set(x, y, color)

    def text(self, word, x0, y0, scale, color):
        for index, letter in enumerate(word):
            for row, bits in enumerate(GLYPHS[letter]):
                for column, bit in enumerate(bits):
                    if bit == "#":
                        left = x0 + (index * 6 + column) * scale
                        top = y0 + row * scale
                        self.rectangle(left, top, left + scale, top + scale, color)

    def thick_line(self, ax, ay, bx, by, half_width, color):
        """Every texel whose centre is within half_width of the segment a-b."""
        for y in range(self.size):
            for x in range(self.size):
                px, py = x + 0.5, y + 0.5
                dx, dy = bx - ax, by - ay
                t = max(0.0, min(1.0, ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy)))
                if math.hypot(px - (ax + t * dx), py - (ay + t * dy)) <= half_width:
                    self.set(x, y, color)

    def ring(self, cx, cy, inner, outer, color):
        for y in range(self.size):
            for x in range(self.size):
                if inner <= math.hypot(x + 0.5 - cx, y + 0.5 - cy) <= outer:
                    self.set(x, y, color)


def symbols_texture(word, background):
    canvas = Canvas(256, background)
    black = (16, 16, 16)
    canvas.text(word, 128 - (len(word) * 6 - 1) * 6 // 2, 24, 6, black)  # 6x scale: 30x42 letters
    canvas.thick_line(24, 100, 96, 172, 6.0, (200, 24, 24))  # a cross
    canvas.thick_line(96, 100, 24, 172, 6.0, (200, 24, 24))
    canvas.thick_line(110, 140, 135, 168, 5.0, (24, 150, 40))  # a tick
    canvas.thick_line(135, 168, 176, 104, 5.0, (24, 150, 40))
    canvas.ring(212, 136, 22, 32, (30, 60, 200))
    for offset in range(0, 48, 4):  # one-texel lines, 3 texels apart
        canvas.rectangle(16 + offset, 196, 17 + offset, 240, black)
        canvas.rectangle(136, 196 + offset, 240, 197 + offset, black)
    canvas.rectangle(0, 0, 256, 2, black)  # a 2-texel border: the wrap seams
    canvas.rectangle(0, 254, 256, 256, black)
    canvas.rectangle(0, 0, 2, 256, black)
    canvas.rectangle(254, 0, 256, 256, black)
    return canvas


class GltfBuilder:
    def __init__(self):
        self.binary = bytearray()
        self.gltf = {"asset": {"version": "2.0", "generator": "salamander tests/fidelity/texture_filters/make_models.py"},
                     "scene": 0, "scenes": [{"nodes": []}], "nodes": [], "meshes": [], "materials": [],
                     "textures": [], "images": [], "samplers": [], "accessors": [], "bufferViews": [],
                     "buffers": []}

    def view(self, data, target):
        while len(self.binary) % 4:
            self.binary.append(0)
        self.gltf["bufferViews"].append({"buffer": 0, "byteOffset": len(self.binary), "byteLength": len(data),
                                         "target": target})
        self.binary += data
        return len(self.gltf["bufferViews"]) - 1

    def accessor(self, values, kind, component=5126, target=34962):
        count = len(values)
        flat = [c for v in values for c in (v if isinstance(v, (list, tuple)) else [v])]
        data = struct.pack(("<%d" % len(flat)) + ("f" if component == 5126 else "H"), *flat)
        entry = {"bufferView": self.view(data, target), "componentType": component, "count": count, "type": kind}
        if kind == "VEC3":
            entry["min"] = [min(v[i] for v in values) for i in range(3)]
            entry["max"] = [max(v[i] for v in values) for i in range(3)]
        self.gltf["accessors"].append(entry)
        return len(self.gltf["accessors"]) - 1

    def quad(self, half_width, half_height, uv_min, uv_max):
        """A quad in the XY plane facing +Z; uv_min at the top-left corner (glTF: v grows downwards)."""
        positions = [(-half_width, half_height, 0.0), (half_width, half_height, 0.0), (half_width, -half_height, 0.0),
                     (-half_width, -half_height, 0.0)]
        uvs = [(uv_min[0], uv_min[1]), (uv_max[0], uv_min[1]), (uv_max[0], uv_max[1]), (uv_min[0], uv_max[1])]
        normals = [(0.0, 0.0, 1.0)] * 4
        return {"POSITION": self.accessor(positions, "VEC3"), "NORMAL": self.accessor(normals, "VEC3"),
                "TEXCOORD_0": self.accessor(uvs, "VEC2")}

    def indices(self):
        return self.accessor([0, 3, 2, 0, 2, 1], "SCALAR", component=5123, target=34963)

    def image(self, name, canvas):
        write_png(os.path.join(self.folder, name), canvas.size, canvas.size, canvas.rows)
        self.gltf["images"].append({"uri": name})
        return len(self.gltf["images"]) - 1

    def sampler(self, mag, minification, wrap_s=REPEAT, wrap_t=REPEAT, name=None):
        entry = {"wrapS": wrap_s, "wrapT": wrap_t}
        if mag is not None:
            entry["magFilter"] = mag
        if minification is not None:
            entry["minFilter"] = minification
        if name:
            entry["name"] = name
        self.gltf["samplers"].append(entry)
        return len(self.gltf["samplers"]) - 1

    def textured_material(self, name, image, sampler):
        texture = {"source": image}
        if sampler is not None:
            texture["sampler"] = sampler
        self.gltf["textures"].append(texture)
        self.gltf["materials"].append({"name": name, "pbrMetallicRoughness": {
            "baseColorTexture": {"index": len(self.gltf["textures"]) - 1}, "metallicFactor": 0.0,
            "roughnessFactor": 1.0}})
        return len(self.gltf["materials"]) - 1

    def node(self, name, attributes, indices, material, translation, rotation=None, scale=None):
        self.gltf["meshes"].append({"name": name, "primitives": [
            {"attributes": attributes, "indices": indices, "material": material}]})
        node = {"name": name, "mesh": len(self.gltf["meshes"]) - 1, "translation": list(translation)}
        if rotation:
            node["rotation"] = list(rotation)
        if scale:
            node["scale"] = list(scale)
        self.gltf["nodes"].append(node)
        self.gltf["scenes"][0]["nodes"].append(len(self.gltf["nodes"]) - 1)

    def write(self, folder, name):
        self.gltf["buffers"].append({"uri": name + ".bin", "byteLength": len(self.binary)})
        with open(os.path.join(folder, name + ".bin"), "wb") as out:
            out.write(self.binary)
        with open(os.path.join(folder, name + ".gltf"), "w") as out:
            json.dump({k: v for k, v in self.gltf.items() if v != []}, out, indent=1)
            out.write("\n")


def make_symbols():
    folder = os.path.join(HERE, "TextureFilterSymbols")
    os.makedirs(folder, exist_ok=True)
    builder = GltfBuilder()
    builder.folder = folder
    quad = builder.quad(0.5, 0.5, (-0.25, -0.25), (1.25, 1.25))
    indices = builder.indices()
    modes = [("CLAMP", CLAMP, (250, 236, 170)), ("REPEAT", REPEAT, (190, 225, 250)), ("MIRROR", MIRROR, (215, 245, 200))]
    tilt = -math.radians(60.0) / 2.0  # about +X: the top edge leans away from the camera
    for column, (word, wrap, background) in enumerate(modes):
        image = builder.image(word.lower() + ".png", symbols_texture(word, background))
        sampler = builder.sampler(LINEAR, NEAREST_MIPMAP_LINEAR, wrap, wrap, name=word.lower())
        material = builder.textured_material(word.lower(), image, sampler)
        x = (column - 1) * 1.07
        builder.node(word.lower() + " tilted", quad, indices, material, (x, 0.35, 0.0),
                     rotation=(math.sin(tilt), 0.0, 0.0, math.cos(tilt)))
        builder.node(word.lower() + " facing", quad, indices, material, (x, -0.62, 0.0), scale=(0.6, 0.6, 0.6))
    builder.write(folder, "TextureFilterSymbols")


def make_references():
    root = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
    shared = os.path.abspath(os.path.join(root, "..", "shared"))
    folder = os.path.join(HERE, "references")
    os.makedirs(folder, exist_ok=True)
    model = os.path.join(HERE, "TextureFilterSymbols", "TextureFilterSymbols.gltf")
    jobs = [{"model": model, "out": os.path.join(folder, "TextureFilterSymbols" + suffix + ".png"), "eye": [0, 0, 4.03],
             "target": [0, 0, 0], "background": 0, "tonemap": tonemap}
            for suffix, tonemap in (("_venice_none_nobg", "none"), ("_venice_khr_pbr_neutral_nobg", "khr_pbr_neutral"))]
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as batch:
        json.dump(jobs, batch)
    subprocess.run([os.path.join(shared, "tools", "khronos-reference", "render.sh"), "--batch", batch.name, "--hdr",
                    os.path.join(shared, "assets", "hdri", "venice_sunset_1k.hdr"), "--size", "512x512"], check=True)
    os.unlink(batch.name)
    for job in jobs:
        path = job["out"][:-4] + ".json"
        with open(path) as source:
            text = source.read()
        text = text.replace(root + "/", "").replace(os.path.dirname(shared) + "/", "")
        with open(path, "w") as out:
            out.write(text)


if __name__ == "__main__":
    make_symbols()
    if "--references" in sys.argv[1:]:
        make_references()
