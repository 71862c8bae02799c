# Binary glTF 2.0 (.glb) writer for triangle meshes given as numpy arrays: one mesh, shared
# vertex attributes, one primitive (index list) per material slot, one node per placement.
# No bpy here: the exporter extracts the arrays (mesh_data.py) and this module only packs bytes.

import json
import struct

import numpy as np

_FLOAT = 5126
_UINT32 = 5125
_ARRAY_BUFFER = 34962
_ELEMENT_ARRAY_BUFFER = 34963
_TYPES = {1: "SCALAR", 2: "VEC2", 3: "VEC3", 4: "VEC4"}


class _Packer:
    """Accumulates buffer views and accessors over one binary chunk."""

    def __init__(self):
        self.chunks = []
        self.offset = 0
        self.views = []
        self.accessors = []

    def add(self, array, target, minmax=False):
        array = np.ascontiguousarray(array)
        data = array.tobytes()
        self.views.append({"buffer": 0, "byteOffset": self.offset,
                           "byteLength": len(data), "target": target})
        self.chunks.append(data)
        self.offset += len(data)
        pad = (-self.offset) % 4
        if pad:
            self.chunks.append(b"\0" * pad)
            self.offset += pad
        components = 1 if array.ndim == 1 else array.shape[1]
        accessor = {
            "bufferView": len(self.views) - 1,
            "componentType": _UINT32 if array.dtype == np.uint32 else _FLOAT,
            "count": int(array.shape[0]),
            "type": _TYPES[components],
        }
        if minmax:
            accessor["min"] = [float(v) for v in array.min(axis=0)]
            accessor["max"] = [float(v) for v in array.max(axis=0)]
        self.accessors.append(accessor)
        return len(self.accessors) - 1


def write_glb(path, attributes, primitives, material_names, node_matrices):
    """Write a .glb file.

    attributes: dict of glTF attribute name (POSITION, NORMAL, TEXCOORD_0, ...) -> float32
        array (n, k), all with the same n.
    primitives: list of (material_index, uint32 index array (3 m,)).
    material_names: names of the file's materials (the scene maps them to its own).
    node_matrices: list of 4x4 numpy matrices (row-major, object -> world), one node each.
    """
    packer = _Packer()
    attribute_accessors = {}
    for name, array in attributes.items():
        attribute_accessors[name] = packer.add(
            np.asarray(array, dtype=np.float32), _ARRAY_BUFFER, minmax=(name == "POSITION"))
    gltf_primitives = []
    for material_index, indices in primitives:
        index_accessor = packer.add(np.asarray(indices, dtype=np.uint32),
                                    _ELEMENT_ARRAY_BUFFER)
        gltf_primitives.append({"attributes": dict(attribute_accessors),
                                "indices": index_accessor,
                                "material": int(material_index), "mode": 4})
    nodes = []
    for matrix in node_matrices:
        # glTF matrices are column-major.
        column_major = np.asarray(matrix, dtype=np.float64).T.reshape(-1)
        nodes.append({"mesh": 0, "matrix": [float(v) for v in column_major]})
    document = {
        "asset": {"version": "2.0", "generator": "Tessera Blender add-on"},
        "scene": 0,
        "scenes": [{"nodes": list(range(len(nodes)))}],
        "nodes": nodes,
        "meshes": [{"primitives": gltf_primitives}],
        "materials": [{"name": name} for name in material_names],
        "accessors": packer.accessors,
        "bufferViews": packer.views,
        "buffers": [{"byteLength": packer.offset}],
    }
    json_bytes = json.dumps(document, separators=(",", ":")).encode("utf-8")
    json_bytes += b" " * ((-len(json_bytes)) % 4)
    total = 12 + 8 + len(json_bytes) + 8 + packer.offset
    with open(path, "wb") as file:
        file.write(struct.pack("<III", 0x46546C67, 2, total))
        file.write(struct.pack("<II", len(json_bytes), 0x4E4F534A))
        file.write(json_bytes)
        file.write(struct.pack("<II", packer.offset, 0x004E4942))
        for chunk in packer.chunks:
            file.write(chunk)
