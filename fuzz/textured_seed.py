#!/usr/bin/env python3
"""Writes a fuzzing seed with what the image path reads: a GLB whose quad has TEXCOORD_0 (normalized
bytes), COLOR_0, TANGENT and a blended material whose five textures (normal included) read a PNG
in a buffer view, with a sampler, KHR_texture_transform and KHR_materials_emissive_strength, and
the same vertices drawn as a line loop and as points, unlit. Usage: textured_seed.py OUT.glb"""
import json
import struct
import sys
import zlib


def png(width, height):
    rows = b"".join(b"\x00" + bytes((x * 40 + y * 90) % 256 for x in range(width) for _ in range(4)) for y in range(height))
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b"")


def main(out):
    parts, views = [], []
    def view(data):
        offset = sum(len(p) for p in parts)
        parts.append(data + b"\x00" * (-len(data) % 4))
        views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(data)})
        return len(views) - 1
    positions = struct.pack("<12f", 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0)
    normals = struct.pack("<12f", *([0, 0, 1] * 4))
    uv = bytes([0, 0, 255, 0, 255, 255, 0, 255])
    colours = struct.pack("<16f", 1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 1, 1)
    tangents = struct.pack("<16f", *([1, 0, 0, 1] * 3 + [1, 0, 0, -1]))
    indices = struct.pack("<6H", 0, 1, 2, 0, 2, 3)
    accessors = [
        {"bufferView": view(positions), "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
        {"bufferView": view(normals), "componentType": 5126, "count": 4, "type": "VEC3"},
        {"bufferView": view(uv), "componentType": 5121, "normalized": True, "count": 4, "type": "VEC2"},
        {"bufferView": view(colours), "componentType": 5126, "count": 4, "type": "VEC4"},
        {"bufferView": view(indices), "componentType": 5123, "count": 6, "type": "SCALAR"},
        {"bufferView": view(tangents), "componentType": 5126, "count": 4, "type": "VEC4"},
    ]
    image = view(png(8, 6))
    doc = {
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2, "COLOR_0": 3,
                                                   "TANGENT": 5}, "indices": 4, "material": 0},
                                   {"attributes": {"POSITION": 0, "COLOR_0": 3}, "mode": 2},
                                   {"attributes": {"POSITION": 0, "TEXCOORD_0": 2}, "indices": 4, "mode": 0, "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {
            "index": 0, "extensions": {"KHR_texture_transform": {"offset": [0.25, 0], "scale": [2, 2]}}},
                                                "metallicRoughnessTexture": {"index": 0}},
                       "occlusionTexture": {"index": 0, "strength": 0.5},
                       "emissiveTexture": {"index": 0}, "emissiveFactor": [1, 0.5, 0],
                       "normalTexture": {"index": 0, "scale": 0.8},
                       "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 2}},
                       "alphaMode": "BLEND"}],
        "textures": [{"source": 0, "sampler": 0}],
        "samplers": [{"wrapS": 33648, "wrapT": 33071, "magFilter": 9728, "minFilter": 9986}],
        "images": [{"bufferView": image, "mimeType": "image/png"}],
        "accessors": accessors, "bufferViews": views,
        "buffers": [{"byteLength": sum(len(p) for p in parts)}],
    }
    js = json.dumps(doc).encode()
    js += b" " * (-len(js) % 4)
    binary = b"".join(parts)
    body = struct.pack("<I4s", len(js), b"JSON") + js + struct.pack("<I4s", len(binary), b"BIN\x00") + binary
    with open(out, "wb") as f:
        f.write(struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body)


if __name__ == "__main__":
    main(sys.argv[1])
