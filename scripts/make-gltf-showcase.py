#!/usr/bin/env python3
"""Writes scenes/gltf/showcase.glb, the glTF showcase example (scenes/gltf-showcase.json).

A few primitives on a floor, each showing one glTF feature Tessera reads (docs/gltf.md):
a clear-coated red sphere (KHR_materials_clearcoat), a solid glass sphere
(KHR_materials_transmission + ior + volume), a brushed metal sphere (metallicRoughnessTexture),
a perforated alpha-MASK screen casting a cut-out shadow, a UV-grid textured cube
(KHR_texture_transform), an emissive-textured panel (emissiveTexture +
KHR_materials_emissive_strength), a row of pebbles that is one mesh placed by several nodes
(instancing), a perspective camera and KHR_lights_punctual lights (a sun and a spot).
The PNG textures are generated here and embedded in the GLB's binary buffer.

Standard library only; run from anywhere: python3 scripts/make-gltf-showcase.py [OUT.glb]
"""

import json
import math
import os
import struct
import sys
import zlib

FLOAT = 5126
UNSIGNED_SHORT = 5123
ARRAY_BUFFER = 34962
ELEMENT_ARRAY_BUFFER = 34963
REPEAT = 10497
CLAMP_TO_EDGE = 33071
LUMINOUS_EFFICACY = 683.0  # lm/W: Tessera divides candela and lux by it (docs/gltf.md)


# ---------------------------------------------------------------- PNG textures


def png_bytes(width, height, channels, pixel):
    """An 8-bit RGB (3) or RGBA (4) PNG; pixel(x, y) returns a tuple of 0..1 floats."""
    rows = bytearray()
    for y in range(height):
        rows.append(0)  # filter type None
        for x in range(width):
            for c in pixel(x, y):
                rows.append(max(0, min(255, int(round(c * 255.0)))))

    def chunk(kind, data):
        body = kind + data
        return (struct.pack(">I", len(data)) + body
                + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF))

    colour_type = 6 if channels == 4 else 2
    header = struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header)
            + chunk(b"IDAT", zlib.compress(bytes(rows), 9)) + chunk(b"IEND", b""))


def hsv(h, s, v):
    """HSV (all in 0..1) to RGB."""
    i = int(h * 6.0) % 6
    f = h * 6.0 - math.floor(h * 6.0)
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    return [(v, t, p), (q, v, p), (p, v, t), (p, q, v), (t, p, v), (v, p, q)][i]


def hash01(n):
    """A deterministic pseudo-random number in [0, 1) from an integer."""
    n = (n * 2654435761) & 0xFFFFFFFF
    n ^= n >> 15
    n = (n * 2246822519) & 0xFFFFFFFF
    n ^= n >> 13
    return (n & 0xFFFFFF) / float(1 << 24)


def uv_grid_texture(size=128, cells=4):
    """A UV test grid: red grows with u, green with v, alternate cells darker, dark lines."""
    def pixel(x, y):
        cx, cy = x * cells // size, y * cells // size
        fx, fy = (x * cells) % size, (y * cells) % size
        if fx < 3 or fy < 3:
            return (0.06, 0.06, 0.08)
        value = 1.0 if (cx + cy) % 2 == 0 else 0.55
        u, v = (cx + 0.5) / cells, (cy + 0.5) / cells
        return (value * (0.25 + 0.7 * u), value * (0.25 + 0.7 * v), value * 0.75)
    return png_bytes(size, size, 3, pixel)


def brushed_metal_texture(size=128):
    """metallicRoughness: B = 1 (metal); G = roughness in bands along v, brushed along u."""
    bands = [0.42, 0.85, 0.42, 0.85, 0.42, 0.85, 0.42, 0.85]

    def pixel(x, y):
        band = bands[y * len(bands) // size]
        streak = 0.1 * (hash01(y * 7919 + x // 16) - 0.5)
        return (0.0, max(0.03, band + streak), 1.0)
    return png_bytes(size, size, 3, pixel)


def screen_texture(size=128, holes=6):
    """Base colour + alpha of a perforated screen: round holes (alpha 0) in a grid."""
    pitch = size / float(holes)

    def pixel(x, y):
        dx = (x + 0.5) % pitch - pitch / 2
        dy = (y + 0.5) % pitch - pitch / 2
        inside = dx * dx + dy * dy < (0.36 * pitch) ** 2
        shade = 0.75 + 0.25 * (y / float(size))
        return (0.2 * shade, 0.55 * shade, 0.28 * shade, 0.0 if inside else 1.0)
    return png_bytes(size, size, 4, pixel)


def emissive_texture(width=128, height=64):
    """A glowing sign: three coloured bars (cyan, magenta, amber) in a dark frame."""
    colours = [(0.1, 0.85, 1.0), (1.0, 0.2, 0.75), (1.0, 0.6, 0.1)]

    def pixel(x, y):
        row = (y - 6) * 3 // (height - 12)
        inside_row = (y - 6) * 3 % (height - 12) < (height - 12) - 9
        if x < 6 or x >= width - 6 or y < 6 or y >= height - 6 or not inside_row:
            return (0.0, 0.0, 0.0)
        return colours[row]
    return png_bytes(width, height, 3, pixel)


# ---------------------------------------------------------------- meshes


def uv_sphere(segments=48, rings=24):
    """Unit sphere: positions, normals, UVs (u around +Y, v = 0 at the top) and indices."""
    pos, uv, idx = [], [], []
    for r in range(rings + 1):
        theta = math.pi * r / rings
        for s in range(segments + 1):
            phi = 2.0 * math.pi * s / segments
            pos.append((math.sin(theta) * math.sin(phi), math.cos(theta),
                        math.sin(theta) * math.cos(phi)))
            uv.append((s / float(segments), r / float(rings)))
    for r in range(rings):
        for s in range(segments):
            a = r * (segments + 1) + s
            b = a + segments + 1
            idx += [a, b, a + 1, a + 1, b, b + 1]
    return pos, list(pos), uv, idx


def cube():
    """Unit cube centred at the origin, 4 vertices per face, UVs 0..1 on each face."""
    pos, nrm, uv, idx = [], [], [], []
    faces = [((1, 0, 0), (0, 0, -1), (0, 1, 0)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
             ((0, 1, 0), (1, 0, 0), (0, 0, -1)), ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
             ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (-1, 0, 0), (0, 1, 0))]
    for n, u, v in faces:
        base = len(pos)
        for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            pos.append(tuple(0.5 * (n[i] + su * u[i] + sv * v[i]) for i in range(3)))
            nrm.append(n)
            uv.append(((su + 1) / 2.0, (1 - sv) / 2.0))
        idx += [base, base + 1, base + 2, base, base + 2, base + 3]
    return pos, nrm, uv, idx


def cyclorama(width=11.0, front=4.0, corner=-1.0, radius=1.6, top=3.6, steps=12):
    """A studio backdrop: a floor (y = 0) from z = front back to z = corner, bending up along a
    quarter circle of the given radius into a wall up to y = top; extruded along X."""
    profile = [(front, 0.0, 0.0, 1.0), (corner, 0.0, 0.0, 1.0)]
    for i in range(1, steps + 1):
        t = 0.5 * math.pi * i / steps
        profile.append((corner - radius * math.sin(t), radius - radius * math.cos(t),
                        math.sin(t), math.cos(t)))
    profile.append((corner - radius, top, 1.0, 0.0))
    pos, nrm, uv, idx = [], [], [], []
    length = 0.0
    for k, (z, y, nz, ny) in enumerate(profile):
        if k:
            length += math.hypot(z - profile[k - 1][0], y - profile[k - 1][1])
        for side in (-0.5, 0.5):
            pos.append((side * width, y, z))
            nrm.append((0.0, ny, nz))
            uv.append((side + 0.5, length / width))
    for k in range(len(profile) - 1):
        a = 2 * k
        idx += [a, a + 1, a + 3, a, a + 3, a + 2]
    return pos, nrm, uv, idx


def quad():
    """Unit square in XY facing +Z (counter-clockwise seen from +Z), v = 0 at the top."""
    pos = [(-0.5, -0.5, 0.0), (0.5, -0.5, 0.0), (0.5, 0.5, 0.0), (-0.5, 0.5, 0.0)]
    nrm = [(0.0, 0.0, 1.0)] * 4
    uv = [(0.0, 1.0), (1.0, 1.0), (1.0, 0.0), (0.0, 0.0)]
    return pos, nrm, uv, [0, 1, 2, 0, 2, 3]


# ---------------------------------------------------------------- transforms


def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def normalize(a):
    n = math.sqrt(sum(c * c for c in a))
    return [c / n for c in a]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0]]


def look_at_matrix(eye, target, up=(0.0, 1.0, 0.0)):
    """Column-major node matrix whose -Z points from eye to target (cameras, lights)."""
    back = normalize(sub(eye, target))
    right = normalize(cross(up, back))
    true_up = cross(back, right)
    return right + [0.0] + true_up + [0.0] + back + [0.0] + list(eye) + [1.0]


def yaw_quaternion(degrees):
    """Rotation about +Y as a glTF [x, y, z, w] quaternion."""
    half = math.radians(degrees) / 2.0
    return [0.0, math.sin(half), 0.0, math.cos(half)]


# ---------------------------------------------------------------- GLB assembly


class GlbBuilder:
    """Collects buffer views, accessors, images and the JSON of one GLB file."""

    def __init__(self):
        self.blob = bytearray()
        self.gltf = {"asset": {"version": "2.0", "generator": "make-gltf-showcase.py"},
                     "bufferViews": [], "accessors": [], "images": [], "textures": [],
                     "samplers": [{"wrapS": REPEAT, "wrapT": REPEAT},
                                   {"wrapS": CLAMP_TO_EDGE, "wrapT": CLAMP_TO_EDGE}],
                     "materials": [], "meshes": [], "nodes": []}

    def view(self, data, target=None):
        while len(self.blob) % 4:
            self.blob.append(0)
        entry = {"buffer": 0, "byteOffset": len(self.blob), "byteLength": len(data)}
        if target is not None:
            entry["target"] = target
        self.blob += data
        self.gltf["bufferViews"].append(entry)
        return len(self.gltf["bufferViews"]) - 1

    def accessor(self, rows, kind, component=FLOAT, target=ARRAY_BUFFER):
        flat = [c for row in rows for c in row] if kind != "SCALAR" else list(rows)
        fmt = "<%d%s" % (len(flat), "f" if component == FLOAT else "H")
        entry = {"bufferView": self.view(struct.pack(fmt, *flat), target),
                 "componentType": component, "count": len(rows), "type": kind}
        if kind == "VEC3" and component == FLOAT:
            entry["min"] = [min(r[i] for r in rows) for i in range(3)]
            entry["max"] = [max(r[i] for r in rows) for i in range(3)]
        self.gltf["accessors"].append(entry)
        return len(self.gltf["accessors"]) - 1

    def geometry(self, mesh):
        """Accessors of (positions, normals, uvs, indices): shared by every mesh using them."""
        pos, nrm, uv, idx = mesh
        return {"attributes": {"POSITION": self.accessor(pos, "VEC3"),
                               "NORMAL": self.accessor(nrm, "VEC3"),
                               "TEXCOORD_0": self.accessor(uv, "VEC2")},
                "indices": self.accessor(idx, "SCALAR", UNSIGNED_SHORT,
                                         ELEMENT_ARRAY_BUFFER)}

    def texture(self, png, name, sampler=0):
        self.gltf["images"].append({"name": name, "mimeType": "image/png",
                                    "bufferView": self.view(png)})
        self.gltf["textures"].append({"sampler": sampler,
                                      "source": len(self.gltf["images"]) - 1})
        return len(self.gltf["textures"]) - 1

    def add(self, key, entry):
        self.gltf.setdefault(key, []).append(entry)
        return len(self.gltf[key]) - 1

    def mesh(self, name, geometry, material):
        return self.add("meshes", {"name": name,
                                   "primitives": [dict(geometry, material=material)]})

    def node(self, name, **fields):
        return self.add("nodes", dict(name=name, **fields))

    def write(self, path):
        while len(self.blob) % 4:
            self.blob.append(0)
        self.gltf["buffers"] = [{"byteLength": len(self.blob)}]
        text = json.dumps(self.gltf, separators=(",", ":")).encode()
        text += b" " * (-len(text) % 4)
        total = 12 + 8 + len(text) + 8 + len(self.blob)
        with open(path, "wb") as f:
            f.write(struct.pack("<III", 0x46546C67, 2, total))
            f.write(struct.pack("<I4s", len(text), b"JSON") + text)
            f.write(struct.pack("<I4s", len(self.blob), b"BIN\x00") + bytes(self.blob))
        return total


# ---------------------------------------------------------------- the scene


def add_materials(g):
    """The showcase's materials; returns their indices by name."""
    grid = g.texture(uv_grid_texture(), "uv-grid")
    brushed = g.texture(brushed_metal_texture(), "brushed-metal-mr")
    screen = g.texture(screen_texture(), "perforated-screen")
    sign = g.texture(emissive_texture(), "glowing-sign", sampler=1)
    specs = [
        {"name": "backdrop", "pbrMetallicRoughness": {
            "baseColorFactor": [0.6, 0.6, 0.58, 1], "metallicFactor": 0,
            "roughnessFactor": 0.7}},
        {"name": "red-clearcoat", "pbrMetallicRoughness": {
            "baseColorFactor": [0.7, 0.04, 0.03, 1], "metallicFactor": 0,
            "roughnessFactor": 0.55},
         "extensions": {"KHR_materials_clearcoat": {
             "clearcoatFactor": 1.0, "clearcoatRoughnessFactor": 0.15}}},
        {"name": "glass", "pbrMetallicRoughness": {
            "baseColorFactor": [0.92, 0.97, 1.0, 1], "metallicFactor": 0,
            "roughnessFactor": 0},
         "extensions": {"KHR_materials_transmission": {"transmissionFactor": 1.0},
                        "KHR_materials_ior": {"ior": 1.5},
                        "KHR_materials_volume": {"thicknessFactor": 0.9}}},
        {"name": "brushed-metal", "pbrMetallicRoughness": {
            "baseColorFactor": [0.92, 0.92, 0.94, 1], "metallicFactor": 1,
            "roughnessFactor": 1, "metallicRoughnessTexture": {"index": brushed}}},
        {"name": "uv-grid", "pbrMetallicRoughness": {
            "baseColorTexture": {"index": grid, "extensions": {"KHR_texture_transform": {
                "offset": [0.25, 0.0], "rotation": 0.4, "scale": [2.0, 2.0]}}},
            "metallicFactor": 0, "roughnessFactor": 0.45}},
        {"name": "perforated-screen", "alphaMode": "MASK", "alphaCutoff": 0.5,
         "doubleSided": True, "pbrMetallicRoughness": {
             "baseColorTexture": {"index": screen}, "metallicFactor": 0,
             "roughnessFactor": 0.6}},
        {"name": "glowing-sign", "emissiveFactor": [1, 1, 1],
         "emissiveTexture": {"index": sign},
         "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 3.0}},
         "pbrMetallicRoughness": {"baseColorFactor": [0.02, 0.02, 0.02, 1],
                                  "metallicFactor": 0, "roughnessFactor": 0.4}},
        {"name": "gold-pebble", "pbrMetallicRoughness": {
            "baseColorFactor": [1.0, 0.76, 0.33, 1], "metallicFactor": 1,
            "roughnessFactor": 0.45}},
    ]
    return {spec["name"]: g.add("materials", spec) for spec in specs}


def add_lights(g, roots):
    """A sun from the left (its cut-out shadow of the screen falls on the floor) and a warm spot
    from the front right; intensities in lux and candela, 683 lm/W from Tessera's W/m², W/sr."""
    sun_lux = 1.5 * LUMINOUS_EFFICACY
    spot_cd = 12.0 * LUMINOUS_EFFICACY
    g.gltf["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"name": "sun", "type": "directional", "color": [1.0, 0.95, 0.86],
         "intensity": sun_lux},
        {"name": "spot", "type": "spot", "color": [1.0, 0.85, 0.7], "intensity": spot_cd,
         "spot": {"innerConeAngle": 0.35, "outerConeAngle": 0.75}}]}}
    roots.append(g.node("sun", matrix=look_at_matrix([-5.0, 3.8, 1.6], [0, 0, 0]),
                        extensions={"KHR_lights_punctual": {"light": 0}}))
    roots.append(g.node("spot", matrix=look_at_matrix([3.2, 3.2, 2.8], [0.8, 0.4, 0.0]),
                        extensions={"KHR_lights_punctual": {"light": 1}}))


def build():
    """The showcase's nodes: one mesh per material, sharing the sphere's accessors; the pebbles
    are one mesh placed by seven nodes (instanced)."""
    g = GlbBuilder()
    mat = add_materials(g)
    sphere, box, square = g.geometry(uv_sphere()), g.geometry(cube()), g.geometry(quad())
    pebble = g.geometry(uv_sphere(16, 8))
    roots = []

    def place(name, geometry, material, **fields):
        roots.append(g.node(name, mesh=g.mesh(name, geometry, mat[material]), **fields))

    place("backdrop", g.geometry(cyclorama()), "backdrop")
    place("glass-sphere", sphere, "glass", translation=[-1.9, 0.6, 0.5], scale=[0.6] * 3)
    place("clearcoat-sphere", sphere, "red-clearcoat", translation=[-0.5, 0.6, -0.1],
          scale=[0.6] * 3)
    place("brushed-sphere", sphere, "brushed-metal", translation=[0.8, 0.6, 0.0],
          scale=[0.6] * 3)
    place("uv-grid-cube", box, "uv-grid", translation=[2.3, 0.5, 0.4],
          rotation=yaw_quaternion(30), scale=[1.0] * 3)
    place("perforated-screen", square, "perforated-screen", translation=[-3.0, 0.95, -0.7],
          rotation=yaw_quaternion(-30), scale=[1.5, 1.9, 1])
    place("glowing-sign", square, "glowing-sign", translation=[1.7, 0.95, -1.0],
          rotation=yaw_quaternion(-12), scale=[1.8, 0.9, 1])
    pebbles = g.mesh("pebble", pebble, mat["gold-pebble"])
    for i in range(7):
        x = -2.4 + 0.8 * i
        roots.append(g.node("pebble%d" % i, mesh=pebbles,
                            translation=[x, 0.16, 1.35 + 0.12 * math.cos(i)],
                            scale=[0.16 + 0.03 * (i % 3)] * 3))
    g.add("cameras", {"name": "showcase", "type": "perspective", "perspective": {
        "yfov": math.radians(37), "aspectRatio": 16.0 / 9.0, "znear": 0.05}})
    roots.append(g.node("camera", camera=0,
                        matrix=look_at_matrix([0.0, 1.9, 6.6], [0.0, 0.7, -0.3])))
    add_lights(g, roots)
    g.gltf["scenes"] = [{"name": "showcase", "nodes": roots}]
    g.gltf["scene"] = 0
    g.gltf["extensionsUsed"] = sorted([
        "KHR_materials_clearcoat", "KHR_materials_transmission", "KHR_materials_ior",
        "KHR_materials_volume", "KHR_materials_emissive_strength", "KHR_texture_transform",
        "KHR_lights_punctual"])
    return g


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "scenes", "gltf",
                                                             "showcase.glb")
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    size = build().write(out)
    print("wrote %s (%d bytes)" % (out, size))


if __name__ == "__main__":
    main()
