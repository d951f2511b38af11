#!/usr/bin/env python3
"""Mean and largest absolute difference per channel of two 8-bit PNGs of the same size (no dependencies
beyond the standard library, so it runs on the GPU machine too): png_difference.py A.png B.png"""
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        sys.exit(f"{path}: not a PNG")
    position, compressed, width, height, channels = 8, b"", 0, 0, 0
    while position < len(data):
        (length,) = struct.unpack(">I", data[position:position + 4])
        kind, body = data[position + 4:position + 8], data[position + 8:position + 8 + length]
        position += 12 + length
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour not in (2, 6):
                sys.exit(f"{path}: only 8-bit RGB/RGBA PNGs are supported")
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            compressed += body
    raw, stride = zlib.decompress(compressed), width * channels
    pixels, previous, offset = bytearray(), bytearray(stride), 0
    for _ in range(height):
        kind, line = raw[offset], bytearray(raw[offset + 1:offset + 1 + stride])
        offset += 1 + stride
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up, corner = previous[i], previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                estimate = left + up - corner
                a, b, c = abs(estimate - left), abs(estimate - up), abs(estimate - corner)
                line[i] = (line[i] + (left if a <= b and a <= c else up if b <= c else corner)) & 255
        pixels += line
        previous = line
    return width, height, channels, pixels


def main():
    first, second = read_png(sys.argv[1]), read_png(sys.argv[2])
    if first[:2] != second[:2]:
        sys.exit("the images differ in size")
    width, height = first[:2]
    totals, largest = [0, 0, 0], 0
    for pixel in range(width * height):
        for channel in range(3):
            delta = abs(first[3][pixel * first[2] + channel] - second[3][pixel * second[2] + channel])
            totals[channel] += delta
            largest = max(largest, delta)
    means = " ".join(f"{total / (width * height):.4f}" for total in totals)
    print(f"mean |A - B| per channel (1/255): {means}, largest {largest}")


if __name__ == "__main__":
    main()
