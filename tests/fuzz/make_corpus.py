#!/usr/bin/env python3
"""Writes the committed seed corpus of the fuzz targets (tests/fuzz/corpus/{gltf,image,hdr}).

The seeds are small valid files that reach deep into each loader: libFuzzer mutates from them. They are
generated here (not copied from anywhere) so that they are reproducible: run this script and commit the
result. scripts/fuzz.sh adds the small real files of ../shared/assets on top when that folder is present.
"""
import base64
import json
import math
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))


def write(kind, name, data):
    directory = os.path.join(HERE, "corpus", kind)
    os.makedirs(directory, exist_ok=True)
    with open(os.path.join(directory, name), "wb") as stream:
        stream.write(data if isinstance(data, bytes) else data.encode())


# --- PNG: chunks with real CRCs, so that mutations start from files libspng accepts.
def png_chunk(kind, payload):
    return struct.pack(">I", len(payload)) + kind + payload + struct.pack(">I", zlib.crc32(kind + payload))


def png(width, height, colour_type, rows, bit_depth=8, palette=None):
    header = struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, 0)
    raw = b"".join(b"\x00" + row for row in rows)  # filter type 0 (none) on every row
    data = b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", header)
    if palette is not None:
        data += png_chunk(b"PLTE", palette)
    return data + png_chunk(b"IDAT", zlib.compress(raw)) + png_chunk(b"IEND", b"")


rgba_rows = [bytes([255, 0, 0, 255, 0, 255, 0, 128]), bytes([0, 0, 255, 255, 255, 255, 255, 0])]
write("image", "rgba_2x2.png", png(2, 2, 6, rgba_rows))
write("image", "gray_3x1.png", png(3, 1, 0, [bytes([0, 128, 255])]))
write("image", "palette_2x1.png", png(2, 1, 3, [bytes([0, 1])], palette=bytes([255, 0, 0, 0, 0, 255])))
write("image", "rgb16_1x1.png", png(1, 1, 2, [bytes([1, 2, 3, 4, 5, 6])], bit_depth=16))


# --- JPEG: baseline and progressive files built marker by marker, every block flat (DC difference 0, then
# end of block) with Huffman tables of one code each: valid for libjpeg-turbo, a few hundred bytes, and
# through its marker, table, frame and scan parsing, which the mutations then explore.
def jpeg_segment(marker, payload):
    return bytes([0xFF, marker]) + struct.pack(">H", len(payload) + 2) + payload


def jpeg(width, height, components, progressive=False):
    """components: (id, horizontal, vertical sampling) each; all use quantisation table 0, Huffman tables 0."""
    def blocks(horizontal, vertical, interleaved):
        h_max = max(c[1] for c in components)
        v_max = max(c[2] for c in components)
        if interleaved and len(components) > 1:
            mcus = -(-width // (8 * h_max)) * -(-height // (8 * v_max))
            return mcus * sum(c[1] * c[2] for c in components)
        return -(-(-(-width * horizontal // h_max)) // 8) * -(-(-(-height * vertical // v_max)) // 8)

    def scan(selected, start, end, bits):
        header = bytes([len(selected)]) + b"".join(bytes([c[0], 0x00]) for c in selected) + bytes([start, end, 0])
        entropy = bytes(bits // 8) + (bytes([0xFF >> (bits % 8)]) if bits % 8 else b"")  # zero bits, then 1-padding
        return jpeg_segment(0xDA, header) + entropy

    one_code = bytes([1] + [0] * 15)
    data = b"\xff\xd8" + jpeg_segment(0xDB, b"\x00" + bytes([1] * 64))
    frame = struct.pack(">BHHB", 8, height, width, len(components))
    frame += b"".join(bytes([c[0], (c[1] << 4) | c[2], 0]) for c in components)
    data += jpeg_segment(0xC2 if progressive else 0xC0, frame)
    data += jpeg_segment(0xC4, b"\x00" + one_code + b"\x00" + b"\x10" + one_code + b"\x00")  # DC: category 0; AC: EOB
    if progressive:
        data += scan(components, 0, 0, blocks(1, 1, True))  # DC first scan: one bit a block
        for component in components:  # AC scans are one component each: one EOB bit a block
            data += scan([component], 1, 63, blocks(component[1], component[2], False))
    else:
        data += scan(components, 0, 63, 2 * blocks(1, 1, True))  # DC difference and EOB: two bits a block
    return data + b"\xff\xd9"


write("image", "grey_8x8.jpg", jpeg(8, 8, [(1, 1, 1)]))
write("image", "ycbcr420_24x16.jpg", jpeg(24, 16, [(1, 2, 2), (2, 1, 1), (3, 1, 1)]))
write("image", "progressive_16x16.jpg", jpeg(16, 16, [(1, 2, 2), (2, 1, 1), (3, 1, 1)], progressive=True))


# --- WebP: a lossless (VP8L) 3x2 image of one colour, written bit by bit: five "simple" prefix codes of one
# symbol each, so the pixels take no bits at all.
def webp_lossless(width, height, argb):
    bits = []

    def put(value, count):
        bits.extend((value >> index) & 1 for index in range(count))

    put(width - 1, 14)
    put(height - 1, 14)
    put(1, 1)  # alpha is used
    put(0, 3)  # version 0
    put(0, 1)  # no transform
    put(0, 1)  # no colour cache
    put(0, 1)  # no meta prefix codes
    alpha, red, green, blue = argb
    for symbol in (green, red, blue, alpha, 0):  # green (+ lengths), red, blue, alpha, distance
        put(1, 1)  # simple code
        put(0, 1)  # one symbol
        put(1, 1)  # of 8 bits
        put(symbol, 8)
    bits += [0] * (-len(bits) % 8)
    stream = b"\x2f" + bytes(sum(bit << index for index, bit in enumerate(bits[start:start + 8]))
                              for start in range(0, len(bits), 8))
    chunk = b"VP8L" + struct.pack("<I", len(stream)) + stream + b"\x00" * (len(stream) % 2)
    return b"RIFF" + struct.pack("<I", 4 + len(chunk)) + b"WEBP" + chunk


write("image", "lossless_3x2.webp", webp_lossless(3, 2, (200, 10, 120, 230)))

# --- glTF: one triangle, as .gltf with a data URI and as .glb; a textured variant; one with lights/cameras.
positions = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
uvs = struct.pack("<6f", 0, 0, 1, 0, 0, 1)
indices = struct.pack("<4H", 0, 1, 2, 0)
binary = positions + uvs + indices


def triangle(buffer_uri=None):
    document = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2}]}],
        "buffers": [{"byteLength": len(binary)}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 36},
            {"buffer": 0, "byteOffset": 36, "byteLength": 24},
            {"buffer": 0, "byteOffset": 60, "byteLength": 6},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"},
            {"bufferView": 2, "componentType": 5123, "count": 3, "type": "SCALAR"},
        ],
    }
    if buffer_uri is not None:
        document["buffers"][0]["uri"] = buffer_uri
    return document


def data_uri(mime, data):
    return "data:%s;base64,%s" % (mime, base64.b64encode(data).decode())


def glb(document, chunk):
    text = json.dumps(document, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    chunk += b"\x00" * (-len(chunk) % 4)
    total = 12 + 8 + len(text) + 8 + len(chunk)
    return (b"glTF" + struct.pack("<II", 2, total) + struct.pack("<I", len(text)) + b"JSON" + text +
            struct.pack("<I", len(chunk)) + b"BIN\x00" + chunk)


write("gltf", "triangle.gltf", json.dumps(triangle(data_uri("application/octet-stream", binary)), indent=1))
write("gltf", "triangle.glb", glb(triangle(), binary))

textured = triangle(data_uri("application/octet-stream", binary))
textured["meshes"][0]["primitives"][0]["material"] = 0
textured["materials"] = [{
    "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}, "metallicFactor": 0.5},
    "normalTexture": {"index": 0, "scale": 0.5},
    "alphaMode": "MASK", "doubleSided": True,
}]
textured["samplers"] = [{"magFilter": 9728, "minFilter": 9987, "wrapS": 33071}]
textured["textures"] = [{"source": 0, "sampler": 0}]
textured["images"] = [{"uri": data_uri("image/png", png(2, 2, 6, rgba_rows))}]
write("gltf", "textured.gltf", json.dumps(textured, indent=1))

# The same texture through a bufferView of the .glb's BIN chunk.
texture_bytes = png(2, 2, 6, rgba_rows)
binary_textured = triangle()
binary_textured["meshes"][0]["primitives"][0]["material"] = 0
binary_textured["materials"] = [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
binary_textured["textures"] = [{"source": 0}]
binary_textured["bufferViews"].append({"buffer": 0, "byteOffset": 68, "byteLength": len(texture_bytes)})
binary_textured["images"] = [{"bufferView": 3, "mimeType": "image/png"}]
binary_textured["buffers"][0]["byteLength"] = 68 + len(texture_bytes)
write("gltf", "textured.glb", glb(binary_textured, binary + texture_bytes))

scene = triangle(data_uri("application/octet-stream", binary))
scene["extensionsUsed"] = ["KHR_lights_punctual", "KHR_texture_transform"]
scene["extensions"] = {"KHR_lights_punctual": {"lights": [
    {"type": "directional", "intensity": 3, "color": [1, 0.9, 0.8]},
    {"type": "spot", "intensity": 20, "range": 5, "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.6}},
]}}
scene["cameras"] = [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1, "zfar": 100}}]
scene["nodes"] = [
    {"mesh": 0, "children": [1, 2], "scale": [-1, 1, 1]},
    {"translation": [0, 2, 3], "rotation": [0, 0.7071068, 0, 0.7071068], "extensions": {"KHR_lights_punctual": {"light": 0}}},
    {"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 1, 5, 1], "camera": 0,
     "extensions": {"KHR_lights_punctual": {"light": 1}}},
]
# A sparse accessor replacing vertex 2's position.
scene["accessors"][0]["sparse"] = {"count": 1, "indices": {"bufferView": 2, "componentType": 5123},
                                   "values": {"bufferView": 0}}
write("gltf", "lights_cameras_sparse.gltf", json.dumps(scene, indent=1))



# --- EXT_meshopt_compression: the triangle with its bufferViews compressed, so that the fuzzer reaches the
# meshopt decoders and filters (tests/unit/gltf_meshopt_test.cpp uses meshoptimizer's own encoder). The
# simplest valid bitstreams of the extension's specification, written here.
def zigzag8(delta):
    return ((~(delta << 1)) & 0xFF) if delta & 0x80 else (delta << 1) & 0xFF


def meshopt_attributes(data, stride):
    """Mode 0 (ATTRIBUTES): every group of 16 byte deltas stored as raw bytes (header bits 3)."""
    count = len(data) // stride
    block_limit = min((8192 // stride) & ~15, 256)
    out = bytearray([0xA0])
    previous = bytes(stride)  # the baseline element, stored as the tail below
    for start in range(0, count, block_limit):
        block = min(block_limit, count - start)
        groups = (block + 15) // 16
        for byte in range(stride):
            header = bytearray((groups + 3) // 4)
            for group in range(groups):
                header[group // 4] |= 3 << (group % 4 * 2)
            out += header
            last = previous[byte]
            for element in range(groups * 16):
                delta = 0
                if element < block:
                    value = data[(start + element) * stride + byte]
                    delta = (value - last) & 0xFF
                    last = value
                out.append(zigzag8(delta))
        previous = data[(start + block - 1) * stride:(start + block) * stride]
    return bytes(out) + bytes(max(32, stride) - stride) + bytes(stride)


def varint(value):
    out = bytearray()
    while True:
        out.append((value & 0x7F) | (0x80 if value > 0x7F else 0))
        value >>= 7
        if value == 0:
            return bytes(out)


def meshopt_triangles(indices):
    """Mode 1 (TRIANGLES): every triangle coded 0xff 0xff, its three indices explicit zigzag deltas."""
    codes, data, last = bytearray(), bytearray(), 0
    for triangle in range(len(indices) // 3):
        codes.append(0xFF)
        data.append(0xFF)
        for index in indices[triangle * 3:triangle * 3 + 3]:
            delta = index - last
            data += varint(((delta << 1) ^ (delta >> 31)) & 0xFFFFFFFF)
            last = index
    return bytes([0xE1]) + bytes(codes) + bytes(data) + bytes(16)


normals = bytes([0, 0, 127, 0]) * 3  # +Z for the OCTAHEDRAL filter: x, y, the encoding of 1.0, w
streams = [
    (meshopt_attributes(positions, 12), 12, 3, "ATTRIBUTES", None, positions),
    (meshopt_attributes(normals, 4), 4, 3, "ATTRIBUTES", "OCTAHEDRAL", normals),
    (meshopt_triangles([0, 1, 2]), 2, 3, "TRIANGLES", None, indices[:6]),
]
compressed, views, fallback_length = b"", [], 0
for stream, stride, count, mode, filter_name, plain in streams:
    extension = {"buffer": 0, "byteOffset": len(compressed), "byteLength": len(stream), "byteStride": stride,
                 "count": count, "mode": mode}
    if filter_name:
        extension["filter"] = filter_name
    view = {"buffer": 1, "byteOffset": fallback_length, "byteLength": len(plain),
            "extensions": {"EXT_meshopt_compression": extension}}
    if mode == "ATTRIBUTES":
        view["byteStride"] = stride
    views.append(view)
    compressed += stream + b"\x00" * (-len(stream) % 4)
    fallback_length += len(plain) + (-len(plain) % 4)
meshopt = {
    "asset": {"version": "2.0"},
    "extensionsUsed": ["EXT_meshopt_compression", "KHR_mesh_quantization"],
    "extensionsRequired": ["EXT_meshopt_compression", "KHR_mesh_quantization"],
    "scene": 0,
    "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2}]}],
    "buffers": [{"byteLength": len(compressed)},
                {"byteLength": fallback_length, "extensions": {"EXT_meshopt_compression": {"fallback": True}}}],
    "bufferViews": views,
    "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
        {"bufferView": 1, "componentType": 5120, "normalized": True, "count": 3, "type": "VEC3"},
        {"bufferView": 2, "componentType": 5123, "count": 3, "type": "SCALAR"},
    ],
}
write("gltf", "meshopt_triangle.glb", glb(meshopt, compressed))


# --- Animated glTF (issue 14): one file per interpolation mode, each animating translation, rotation and
# scale of a node whose child holds the triangle; the CUBICSPLINE one as .glb, with a weights channel on a
# morphed mesh and a channel on a matrix node (both parsed; the latter ignored with a warning).
def animated(interpolation, keys):
    times = [0.25 * key for key in range(keys)]
    per_key = 3 if interpolation == "CUBICSPLINE" else 1

    def values(width, value_of):
        out = []
        for key in range(keys):
            value = value_of(key)
            if per_key == 3:
                out += [0.5] * width + value + [-0.5] * width  # in-tangent, value, out-tangent
            else:
                out += value
        return out

    translation = values(3, lambda key: [0.5 * key, 0.25 * key * key, 0.0])
    half_angles = [0.3 * key for key in range(keys)]
    rotation = values(4, lambda key: [0.0, math.sin(half_angles[key]), 0.0, math.cos(half_angles[key])])
    scale = values(3, lambda key: [1.0 + 0.5 * key, 1.0, 1.0 - 0.25 * key])
    extra = (struct.pack("<%df" % len(times), *times) + struct.pack("<%df" % len(translation), *translation) +
             struct.pack("<%df" % len(rotation), *rotation) + struct.pack("<%df" % len(scale), *scale))
    document = triangle()
    base = len(binary)
    offsets = [base, base + 4 * len(times), base + 4 * (len(times) + len(translation)),
               base + 4 * (len(times) + len(translation) + len(rotation))]
    lengths = [4 * len(times), 4 * len(translation), 4 * len(rotation), 4 * len(scale)]
    for offset, length in zip(offsets, lengths):
        document["bufferViews"].append({"buffer": 0, "byteOffset": offset, "byteLength": length})
    document["accessors"] += [
        {"bufferView": 3, "componentType": 5126, "count": keys, "type": "SCALAR", "min": [times[0]], "max": [times[-1]]},
        {"bufferView": 4, "componentType": 5126, "count": keys * per_key, "type": "VEC3"},
        {"bufferView": 5, "componentType": 5126, "count": keys * per_key, "type": "VEC4"},
        {"bufferView": 6, "componentType": 5126, "count": keys * per_key, "type": "VEC3"},
    ]
    document["buffers"][0]["byteLength"] = len(binary) + len(extra)
    document["nodes"] = [{"name": "mover", "children": [1], "translation": [0, 0, -1]}, {"mesh": 0, "scale": [1, 1, 1]}]
    document["animations"] = [{"name": interpolation.lower(), "samplers": [
        {"input": 3, "output": 4, "interpolation": interpolation},
        {"input": 3, "output": 5, "interpolation": interpolation},
        {"input": 3, "output": 6, "interpolation": interpolation},
    ], "channels": [
        {"sampler": 0, "target": {"node": 0, "path": "translation"}},
        {"sampler": 1, "target": {"node": 0, "path": "rotation"}},
        {"sampler": 2, "target": {"node": 1, "path": "scale"}},
    ]}]
    return document, binary + extra


step, step_binary = animated("STEP", 4)
step["buffers"][0]["uri"] = data_uri("application/octet-stream", step_binary)
write("gltf", "animated_step.gltf", json.dumps(step, indent=1))
linear, linear_binary = animated("LINEAR", 3)
linear["buffers"][0]["uri"] = data_uri("application/octet-stream", linear_binary)
write("gltf", "animated_linear.gltf", json.dumps(linear, indent=1))
cubic, cubic_binary = animated("CUBICSPLINE", 3)
# Two morph targets (displacing the positions) animated by a weights channel over the same keys:
# 3 keys x 3 (CUBICSPLINE) x 2 targets = 18 scalars.
weights = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0] * 3
weights_offset = len(cubic_binary)
cubic_binary += struct.pack("<18f", *weights)
cubic["bufferViews"].append({"buffer": 0, "byteOffset": weights_offset, "byteLength": 72})
cubic["accessors"].append({"bufferView": 7, "componentType": 5126, "count": 18, "type": "SCALAR"})
cubic["meshes"][0]["primitives"][0]["targets"] = [{"POSITION": 0}, {"POSITION": 0}]
cubic["meshes"][0]["weights"] = [0.0, 0.0]
cubic["nodes"].append({"name": "fixed", "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 2, 0, 0, 1]})
cubic["scenes"][0]["nodes"].append(2)
cubic["animations"][0]["samplers"].append({"input": 3, "output": 7, "interpolation": "CUBICSPLINE"})
cubic["animations"][0]["channels"] += [{"sampler": 3, "target": {"node": 1, "path": "weights"}},
                                       {"sampler": 0, "target": {"node": 2, "path": "translation"}}]
cubic["buffers"][0]["byteLength"] = len(cubic_binary)
write("gltf", "animated_cubicspline_morph.glb", glb(cubic, cubic_binary))

# KHR_materials_*: every shading extension's factors and textures on one material, one of them out of range.
layered = json.loads(json.dumps(textured))
layered["extensionsUsed"] = ["KHR_materials_ior", "KHR_materials_specular", "KHR_materials_clearcoat",
                             "KHR_materials_sheen", "KHR_materials_unlit", "KHR_texture_transform"]
layered["materials"].append({"extensions": {"KHR_materials_unlit": {}}})
layered["materials"][0]["extensions"] = {
    "KHR_materials_ior": {"ior": 0.5},
    "KHR_materials_specular": {"specularFactor": 0.5, "specularColorFactor": [1, 0.5, 2],
                               "specularTexture": {"index": 0}, "specularColorTexture": {"index": 0, "texCoord": 1}},
    "KHR_materials_clearcoat": {"clearcoatFactor": 1.5, "clearcoatRoughnessFactor": 0.25,
                                "clearcoatTexture": {"index": 0},
                                "clearcoatNormalTexture": {"index": 0, "scale": 0.5, "extensions": {
                                    "KHR_texture_transform": {"offset": [0.5, 0], "rotation": 1.5}}}},
    "KHR_materials_sheen": {"sheenColorFactor": [1, 0.5, 0], "sheenRoughnessFactor": 0.5,
                            "sheenRoughnessTexture": {"index": 0}},
}
write("gltf", "material_extensions.gltf", json.dumps(layered, indent=1))

# KHR_materials_transmission + _volume: factors and textures, the volume's values out of range (a negative
# thickness, an attenuation colour above 1, a negative attenuation distance).
glass = json.loads(json.dumps(textured))
glass["extensionsUsed"] = ["KHR_materials_transmission", "KHR_materials_volume", "KHR_materials_ior"]
glass["materials"][0]["extensions"] = {
    "KHR_materials_ior": {"ior": 1.45},
    "KHR_materials_transmission": {"transmissionFactor": 0.9, "transmissionTexture": {"index": 0}},
    "KHR_materials_volume": {"thicknessFactor": -0.5, "thicknessTexture": {"index": 0, "texCoord": 1},
                             "attenuationColor": [1.5, 0.6, 0.3], "attenuationDistance": -1},
}
write("gltf", "transmission_volume.gltf", json.dumps(glass, indent=1))


# A skinned triangle (JOINTS_0 unsigned byte, WEIGHTS_0 float, two joints with inverse bind matrices, the
# second rotated by a LINEAR channel) and the same mesh drawn three times by EXT_mesh_gpu_instancing.
def skinned_instanced():
    document = triangle()
    extra = b""
    base = len(binary)

    def add(data, accessor):
        nonlocal extra
        document["bufferViews"].append({"buffer": 0, "byteOffset": base + len(extra), "byteLength": len(data)})
        extra += data
        while len(extra) % 4:
            extra += b"\0"
        accessor["bufferView"] = len(document["bufferViews"]) - 1
        document["accessors"].append(accessor)
        return len(document["accessors"]) - 1

    joints = add(struct.pack("<12B", 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0),
                 {"componentType": 5121, "count": 3, "type": "VEC4"})
    weights = add(struct.pack("<12f", 1, 0, 0, 0, 1, 0, 0, 0, 0.5, 0.5, 0, 0),
                  {"componentType": 5126, "count": 3, "type": "VEC4"})
    identity = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
    inverse_bind = add(struct.pack("<32f", *(identity + identity[:12] + [-1, 0, 0, 1])),
                       {"componentType": 5126, "count": 2, "type": "MAT4"})
    times = add(struct.pack("<2f", 0, 1), {"componentType": 5126, "count": 2, "type": "SCALAR", "min": [0], "max": [1]})
    turns = add(struct.pack("<8f", 0, 0, 0, 1, 0, 0, 0.7071068, 0.7071068),
                {"componentType": 5126, "count": 2, "type": "VEC4"})
    offsets = add(struct.pack("<9f", 0, 0, 0, 2, 0, 0, 4, 0, 0), {"componentType": 5126, "count": 3, "type": "VEC3"})
    document["meshes"][0]["primitives"][0]["attributes"].update({"JOINTS_0": joints, "WEIGHTS_0": weights})
    document["nodes"] = [{"mesh": 0, "skin": 0}, {"name": "root joint", "children": [2]},
                         {"name": "tip joint", "translation": [1, 0, 0]},
                         {"mesh": 0, "translation": [0, 2, 0],
                          "extensions": {"EXT_mesh_gpu_instancing": {"attributes": {"TRANSLATION": offsets}}}}]
    document["scenes"][0]["nodes"] = [0, 1, 3]
    document["skins"] = [{"joints": [1, 2], "inverseBindMatrices": inverse_bind, "skeleton": 1}]
    document["animations"] = [{"samplers": [{"input": times, "output": turns}],
                               "channels": [{"sampler": 0, "target": {"node": 2, "path": "rotation"}}]}]
    document["extensionsUsed"] = ["EXT_mesh_gpu_instancing"]
    document["buffers"][0]["byteLength"] = len(binary) + len(extra)
    return document, binary + extra


skinned, skinned_binary = skinned_instanced()
write("gltf", "skinned_instanced.glb", glb(skinned, skinned_binary))


# --- Radiance .hdr: flat (width < 8) and new-style run-length scanlines.
def rle_scanline(pixels):
    """New-style RLE of one scanline: each of the 4 channels as runs (> 128) and dumps (<= 128)."""
    width = len(pixels)
    out = bytes([2, 2, width >> 8, width & 255])
    for channel in range(4):
        values = [pixel[channel] for pixel in pixels]
        position = 0
        while position < width:
            run = 1
            while position + run < width and run < 127 and values[position + run] == values[position]:
                run += 1
            if run >= 3:
                out += bytes([128 + run, values[position]])
                position += run
            else:
                start = position
                while position < width and position - start < 128 and not (
                        position + 2 < width and values[position] == values[position + 1] == values[position + 2]):
                    position += 1
                out += bytes([position - start]) + bytes(values[start:position])
    return out


header = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\nEXPOSURE=1.0\n\n"
write("hdr", "flat_2x1.hdr", header + b"-Y 1 +X 2\n" + bytes([128, 0, 0, 129, 0, 64, 0, 129]))
row = [(128, 64, 32, 130)] * 6 + [(10 * x, 255 - x, x, 120 + x) for x in range(10)]
write("hdr", "rle_16x2.hdr", header + b"-Y 2 +X 16\n" + rle_scanline(row) + rle_scanline(list(reversed(row))))
write("hdr", "bottom_up_8x1.hdr", b"#?RGBE\r\n\r\n+Y 1 -X 8\r\n" + rle_scanline([(1, 2, 3, 128)] * 8))
