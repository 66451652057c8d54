#!/usr/bin/env python3
"""Writes the small model files of tests/data/models (committed; rerun after changing this file):
bricks.png and house.obj/.mtl (a walled house with a roof: OBJ as Blender writes it, with
quads, a triangle fan, negative indices, o/g/s statements and two materials), and tile.glb (a
glTF 2.0 binary in the shape Blender's exporter writes: a parent node with TRS over a child mesh
node, one textured material whose PNG is embedded in the BIN chunk). Everything is made here, by
Orrery's authors: no third-party asset."""
import json, struct, zlib

def png(width, height, pixel):
    rows = b"".join(b"\0" + b"".join(bytes(pixel(x, y)) for x in range(width)) for y in range(height))
    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b""))

def brick(x, y):
    row = y // 8
    shift = 8 if row % 2 else 0
    mortar = y % 8 == 7 or (x + shift) % 16 == 15
    return (200, 200, 190) if mortar else (170, 60 + (row * 13) % 30, 40)

def checker(x, y):
    return (240, 200, 40) if (x // 8 + y // 8) % 2 == 0 else (40, 90, 200)

open("textures/bricks.png", "wb").write(png(64, 64, brick))

open("house.mtl", "w").write("""# Blender MTL File: 'house.blend'
# Material Count: 2

newmtl Walls
Ns 10.000000
Ka 0.250000 0.250000 0.250000
Kd 0.800000 0.800000 0.800000
Ks 0.100000 0.100000 0.100000
Ke 0.000000 0.000000 0.000000
Ni 1.450000
d 1.000000
illum 2
map_Kd textures/bricks.png

newmtl Roof
Ns 250.000000
Ka 0.300000 0.100000 0.050000
Kd 0.600000 0.150000 0.080000
Ks 0.500000 0.500000 0.500000
Ke 0.000000 0.000000 0.000000
Ni 1.450000
d 1.000000
illum 2
""")

open("house.obj", "w").write("""# Blender 3.4.1
# www.blender.org
mtllib house.mtl
o Walls
v -1.0 0.0 1.0
v 1.0 0.0 1.0
v 1.0 1.5 1.0
v -1.0 1.5 1.0
v -1.0 0.0 -1.0
v 1.0 0.0 -1.0
v 1.0 1.5 -1.0
v -1.0 1.5 -1.0
vt 0.0 0.0
vt 2.0 0.0
vt 2.0 1.5
vt 0.0 1.5
vn 0.0 0.0 1.0
vn 1.0 0.0 0.0
vn 0.0 0.0 -1.0
vn -1.0 0.0 0.0
s 0
usemtl Walls
f 1/1/1 2/2/1 3/3/1 4/4/1
f 2/1/2 6/2/2 7/3/2 3/4/2
f 6/1/3 5/2/3 8/3/3 7/4/3
f 5/1/4 1/2/4 4/3/4 8/4/4
o Roof
g roof
v 0.0 2.5 0.0
v -1.2 1.5 1.2
v 1.2 1.5 1.2
v 1.2 1.5 -1.2
v -1.2 1.5 -1.2
s 1
usemtl Roof
f -4 -3 -5
f -3 -2 -5
f -2 -1 -5
f -1 -4 -5
""")

# tile.glb: a 2 x 2 square in XZ facing +Y (as tests/support's gltf_fixtures.hpp), textured.
positions = [(-1, 0, 1), (1, 0, 1), (1, 0, -1), (-1, 0, -1)]
uvs = [(0, 1), (1, 1), (1, 0), (0, 0)]
bin_ = b"".join(struct.pack("<3f", *p) for p in positions)
bin_ += b"".join(struct.pack("<3f", 0, 1, 0) for _ in positions)
bin_ += b"".join(struct.pack("<2f", *t) for t in uvs)
bin_ += struct.pack("<6H", 0, 1, 2, 0, 2, 3)
image = png(32, 32, checker)
image_offset = len(bin_)
bin_ += image
while len(bin_) % 4:
    bin_ += b"\0"
gltf = {
    "asset": {"generator": "Khronos glTF Blender I/O v3.4.50", "version": "2.0"},
    "scene": 0,
    "scenes": [{"name": "Scene", "nodes": [0]}],
    # The parent stands the tile up (90 degrees about +X: its +Y face looks along +Z) and lifts
    # it; the child scales it.
    "nodes": [{"name": "Stand", "children": [1], "rotation": [0.7071068, 0, 0, 0.7071068],
               "translation": [0, 1, 0]},
              {"name": "Tile", "mesh": 0, "scale": [0.9, 1, 0.9]}],
    "materials": [{"name": "Checker", "doubleSided": False,
                   "pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
                                            "metallicFactor": 0, "roughnessFactor": 0.6}}],
    "meshes": [{"name": "Tile", "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1,
                                                                "TEXCOORD_0": 2},
                                                 "indices": 3, "material": 0}]}],
    "textures": [{"sampler": 0, "source": 0}],
    "samplers": [{"magFilter": 9729, "minFilter": 9987}],
    "images": [{"bufferView": 4, "mimeType": "image/png", "name": "checker"}],
    "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 4, "max": [1, 0, 1], "min": [-1, 0, -1],
         "type": "VEC3"},
        {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
        {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
        {"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"}],
    "bufferViews": [
        {"buffer": 0, "byteLength": 48, "byteOffset": 0, "target": 34962},
        {"buffer": 0, "byteLength": 48, "byteOffset": 48, "target": 34962},
        {"buffer": 0, "byteLength": 32, "byteOffset": 96, "target": 34962},
        {"buffer": 0, "byteLength": 12, "byteOffset": 128, "target": 34963},
        {"buffer": 0, "byteLength": len(image), "byteOffset": image_offset}],
    "buffers": [{"byteLength": len(bin_)}],
}
text = json.dumps(gltf, separators=(",", ":")).encode()
while len(text) % 4:
    text += b" "
glb = b"glTF" + struct.pack("<II", 2, 12 + 8 + len(text) + 8 + len(bin_))
glb += struct.pack("<I", len(text)) + b"JSON" + text + struct.pack("<I", len(bin_)) + b"BIN\0" + bin_
open("tile.glb", "wb").write(glb)
