#!/usr/bin/env python3
"""Writes the small hand-made seed inputs committed under fuzz/corpus/<target>/: glTF/GLB files
and OBJ files that between them use every feature the loaders read (the shapes of the files the
geometry and integration tests build in code), and tiny images of every format the texturing
library's readers recognise, made with oiiotool and maketx (openimageio-tools). Run from
anywhere; rewrites the files in place."""
import base64
import json
import os
import struct
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))


def write(target, name, data):
    folder = os.path.join(HERE, "corpus", target)
    os.makedirs(folder, exist_ok=True)
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(os.path.join(folder, name), mode) as f:
        f.write(data)


class Buffer:
    """Binary buffer with 4-byte aligned views and their accessors."""

    def __init__(self):
        self.data = b""
        self.views = []
        self.accessors = []

    def add(self, fmt, values, component, kind, count, normalized=False, target=None):
        while len(self.data) % 4:
            self.data += b"\0"
        raw = struct.pack("<" + fmt * len(values), *values)
        view = {"buffer": 0, "byteOffset": len(self.data), "byteLength": len(raw)}
        if target:
            view["target"] = target
        self.views.append(view)
        self.data += raw
        acc = {"bufferView": len(self.views) - 1, "componentType": component, "count": count,
               "type": kind}
        if normalized:
            acc["normalized"] = True
        if kind == "VEC3" and component == 5126:
            acc["min"] = [min(values[i::3]) for i in range(3)]
            acc["max"] = [max(values[i::3]) for i in range(3)]
        self.accessors.append(acc)
        return len(self.accessors) - 1


def quad_model(extras):
    b = Buffer()
    pos = b.add("f", [-1, 1, 0, 1, 1, 0, 1, -1, 0, -1, -1, 0], 5126, "VEC3", 4)
    nor = b.add("f", [0, 0, 1] * 4, 5126, "VEC3", 4)
    uv0 = b.add("f", [0, 0, 1, 0, 1, 1, 0, 1], 5126, "VEC2", 4)
    uv1 = b.add("H", [0, 0, 65535, 0, 65535, 65535, 0, 65535], 5123, "VEC2", 4, True)
    col = b.add("B", [255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 9, 9, 9, 255], 5121,
                "VEC4", 4, True)
    tan = b.add("f", [1, 0, 0, 1] * 4, 5126, "VEC4", 4)
    idx = b.add("H", [0, 3, 2, 0, 2, 1], 5123, "SCALAR", 6, target=34963)
    attrs = {"POSITION": pos, "NORMAL": nor, "TEXCOORD_0": uv0, "TEXCOORD_1": uv1,
             "COLOR_0": col, "TANGENT": tan}
    model = {"asset": {"version": "2.0"}, "accessors": b.accessors, "bufferViews": b.views,
             "meshes": [{"primitives": [{"attributes": attrs, "indices": idx, "material": 0}]}],
             "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0}
    model.update(extras)
    return model, b.data


def with_data_uri(model, data):
    model["buffers"] = [{"byteLength": len(data), "uri": "data:application/octet-stream;base64,"
                         + base64.b64encode(data).decode()}]
    return json.dumps(model, indent=1)


def glb(model, data):
    model["buffers"] = [{"byteLength": len(data)}]
    text = json.dumps(model).encode()
    text += b" " * (-len(text) % 4)
    data += b"\0" * (-len(data) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text
    body += struct.pack("<II", len(data), 0x004E4942) + data
    return struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body


PNG_1x1 = base64.b64decode(
    "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8DwHwAFBQIAX8jx0gAAAABJRU5ErkJggg==")

MATERIALS = {
    "materials": [{
        "name": "full",
        "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.5, 0.2, 0.5],
                                 "baseColorTexture": {"index": 0, "texCoord": 0,
                                                      "extensions": {"KHR_texture_transform": {
                                                          "offset": [0.5, 0], "rotation": 0.3,
                                                          "scale": [2, 2], "texCoord": 1}}},
                                 "metallicFactor": 0.3, "roughnessFactor": 0.6,
                                 "metallicRoughnessTexture": {"index": 0}},
        "normalTexture": {"index": 0, "scale": 0.5},
        "occlusionTexture": {"index": 0},
        "emissiveTexture": {"index": 0},
        "emissiveFactor": [1, 0.5, 0],
        "alphaMode": "MASK", "alphaCutoff": 0.4, "doubleSided": True,
        "extensions": {
            "KHR_materials_emissive_strength": {"emissiveStrength": 4},
            "KHR_materials_transmission": {"transmissionFactor": 0.5,
                                           "transmissionTexture": {"index": 0}},
            "KHR_materials_ior": {"ior": 1.4},
            "KHR_materials_volume": {"thicknessFactor": 0.1, "attenuationDistance": 2,
                                     "attenuationColor": [1, 0.9, 0.8]},
            "KHR_materials_specular": {"specularFactor": 0.5, "specularColorFactor": [1, 1, 1]},
            "KHR_materials_clearcoat": {"clearcoatFactor": 1, "clearcoatRoughnessFactor": 0.1},
        }}],
    "textures": [{"source": 0, "sampler": 0}],
    "samplers": [{"wrapS": 33071, "wrapT": 33648, "magFilter": 9729, "minFilter": 9987}],
    "images": [{"uri": "data:image/png;base64," + base64.b64encode(PNG_1x1).decode()}],
    "extensionsUsed": ["KHR_texture_transform", "KHR_materials_emissive_strength",
                       "KHR_materials_transmission", "KHR_materials_ior", "KHR_materials_volume",
                       "KHR_materials_specular", "KHR_materials_clearcoat", "EXT_unknown"],
}

SCENE = {
    "nodes": [
        {"children": [1, 2, 3, 4], "translation": [0, 1, 0], "rotation": [0, 0.383, 0, 0.924],
         "scale": [2, 2, 2]},
        {"mesh": 0, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 3, 0, 0, 1]},
        {"mesh": 0, "translation": [-3, 0, 0]},
        {"camera": 0, "translation": [0, 0, 5]},
        {"camera": 1, "children": [5]},
        {"extensions": {"KHR_lights_punctual": {"light": 0}}},
        {"extensions": {"KHR_lights_punctual": {"light": 1}}, "translation": [0, 4, 0]},
        {"extensions": {"KHR_lights_punctual": {"light": 2}}},
    ],
    "scenes": [{"nodes": [0, 6, 7]}, {"nodes": [1]}],
    "scene": 0,
    "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "aspectRatio": 1.5,
                                                       "znear": 0.1, "zfar": 100}},
                {"type": "orthographic", "orthographic": {"xmag": 1, "ymag": 1, "znear": 0.1,
                                                          "zfar": 10}}],
    "extensions": {"KHR_lights_punctual": {"lights": [
        {"type": "point", "color": [1, 1, 1], "intensity": 10, "range": 5},
        {"type": "spot", "intensity": 20, "spot": {"innerConeAngle": 0.2,
                                                    "outerConeAngle": 0.6}},
        {"type": "directional", "intensity": 3, "color": [1, 0.9, 0.8]}]}},
}


def gltf_seeds():
    model, data = quad_model({})
    del model["meshes"][0]["primitives"][0]["material"]
    write("gltf", "quad.gltf", with_data_uri(model, data))
    model, data = quad_model({})
    del model["meshes"][0]["primitives"][0]["material"]
    write("gltf", "quad.glb", glb(model, data))
    model, data = quad_model(dict(MATERIALS))
    write("gltf", "materials.gltf", with_data_uri(model, data))
    extras = dict(MATERIALS)
    extras.update(SCENE)
    extras["extensionsUsed"] = MATERIALS["extensionsUsed"] + ["KHR_lights_punctual"]
    model, data = quad_model(extras)
    write("gltf", "scene.gltf", with_data_uri(model, data))
    model, data = quad_model(extras)
    write("gltf", "scene.glb", glb(model, data))
    # Non-indexed triangle strip and fan, sparse positions, a points primitive.
    b = Buffer()
    pos = b.add("f", [0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0], 5126, "VEC3", 4)
    sparse_idx = b.add("B", [1], 5121, "SCALAR", 1)
    sparse_val = b.add("f", [2, 0, 0], 5126, "VEC3", 1)
    accessors = b.accessors[:1] + [{
        "bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
        "sparse": {"count": 1, "indices": {"bufferView": 1, "componentType": 5121},
                   "values": {"bufferView": 2}}}]
    model = {"asset": {"version": "2.0"}, "accessors": accessors, "bufferViews": b.views,
             "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": 5},
                                        {"attributes": {"POSITION": 1}, "mode": 6},
                                        {"attributes": {"POSITION": 0}, "mode": 0}]}],
             "nodes": [{"mesh": 0}]}
    write("gltf", "strip-fan-sparse.gltf", with_data_uri(model, b.data))
    model = {"asset": {"version": "2.0"}, "extensionsRequired": ["KHR_draco_mesh_compression"],
             "extensionsUsed": ["KHR_draco_mesh_compression"], "meshes": [], "nodes": []}
    write("gltf", "draco-required.gltf", json.dumps(model))


def obj_seeds():
    write("obj", "cube.obj", """# cube with uvs, normals, quads
mtllib input.mtl
o cube
v -1 -1 -1
v 1 -1 -1
v 1 1 -1
v -1 1 -1
v -1 -1 1
v 1 -1 1
v 1 1 1
v -1 1 1
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 -1
vn 0 0 1
vn 0 -1 0
vn 0 1 0
vn -1 0 0
vn 1 0 0
usemtl red
f 1/1/1 4/4/1 3/3/1 2/2/1
f 5/1/2 6/2/2 7/3/2 8/4/2
g bottom
f 1/1/3 2/2/3 6/3/3 5/4/3
usemtl missing
f 4//4 8//4 7//4 3//4
s 1
f -8/-4/-2 -4/-1/-2 -1/-2/-2 -5/-3/-2
f 2 3 7 6
l 1 2
p 3
""")
    write("obj", "colors-polygon.obj", """v 0 0 0 1 0 0
v 1 0 0 0 1 0
v 1.5 1 0 0 0 1
v 0.5 1.8 0 1 1 0
v -0.5 1 0 0 1 1
vp 0.5 0.5
f 1 2 3 4 5
""")
    write("obj", "subdivision-tags.obj", """v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 2 0 0
v 2 1 0
f 1 2 3 4
f 2 5 6 3
t crease 2/1 0 1 2.5
t corner 1/1 4 3
t hole 1/0 1
""")
    write("obj", "bad-number.obj", "v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")


IMAGES = [  # (file, oiiotool arguments before -o)
    ("rgb8.png", ["--pattern", "checker:width=2:height=2", "4x4", "3", "-d", "uint8"]),
    ("gray16.png", ["--pattern", "checker", "4x4", "1", "-d", "uint16"]),
    ("graya.png", ["--pattern", "constant:color=0.5,0.2", "3x2", "2", "-d", "uint8"]),
    ("rgba.png", ["--pattern", "fill:top=0,0,0,1:bottom=1,1,1,0", "4x4", "4", "-d", "uint8"]),
    ("q.jpg", ["--pattern", "checker", "8x8", "3", "-d", "uint8"]),
    ("half.exr", ["--pattern", "checker", "4x4", "3", "-d", "half"]),
    ("float.exr", ["--pattern", "checker", "4x4", "4", "-d", "float"]),
] + [("a." + ext, ["--pattern", "checker", "4x4", "3", "-d", "uint8"])
     for ext in ["bmp", "hdr", "tga", "tif", "ppm", "gif", "webp"]]


def image_seeds():
    folder = os.path.join(HERE, "corpus", "image")
    os.makedirs(folder, exist_ok=True)
    for name, args in IMAGES:
        subprocess.run(["oiiotool"] + args + ["-o", os.path.join(folder, name)], check=True)
    # Tiled files with stored MIP levels (the .tx path of the loader).
    subprocess.run(["maketx", "--tile", "4", "4", "-d", "half", "-o",
                    os.path.join(folder, "mip.exr"), os.path.join(folder, "half.exr")],
                   check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["maketx", "-o", os.path.join(folder, "mip.tx"),
                    os.path.join(folder, "rgb8.png")], check=True, stdout=subprocess.DEVNULL)


if __name__ == "__main__":
    image_seeds()
    gltf_seeds()
    obj_seeds()
