# Blender mesh -> numpy vertex attributes and per-material index lists, read with
# foreach_get (no per-vertex Python loops), ready for glb.write_glb.
#
# A glTF vertex is a unique combination of (vertex, split normal, UVs, colour): loops that
# agree on all of them are merged, so smooth surfaces keep shared vertices (what per-vertex
# quantities such as Tessera's curvature masks need) and hard edges / UV seams split.

import numpy as np


def _loop_colours(mesh, vertex_index):
    """RGBA per loop of the mesh's render colour attribute (the first one), or None."""
    attributes = getattr(mesh, "color_attributes", None)
    if attributes is None or len(attributes) == 0:
        return None
    index = getattr(attributes, "render_color_index", 0)
    if index < 0 or index >= len(attributes):
        index = 0
    attribute = attributes[index]
    values = np.empty(len(attribute.data) * 4, dtype=np.float32)
    attribute.data.foreach_get("color", values)
    values = values.reshape(-1, 4)
    if attribute.domain == "POINT":
        return values[vertex_index]
    if attribute.domain == "CORNER":
        return values
    return None


def _merge_equal_rows(vertex_index, table):
    """(first loop of each glTF vertex, glTF vertex of each loop) for loops whose rows agree.

    Loops are sorted by (vertex index, a 32-bit hash of the row's bits) and a loop starts a
    new glTF vertex unless its row equals the previous one bit for bit; equal rows always
    share the key, so they end up adjacent unless a hash collision interleaves them, which
    only costs a duplicate vertex. Much faster than np.unique over whole rows.
    """
    bits = table.view(np.uint32)
    digest = np.full(len(bits), 0xCBF29CE484222325, dtype=np.uint64)
    for column in range(1, bits.shape[1]):  # column 0 is the vertex index itself
        digest ^= bits[:, column].astype(np.uint64)
        digest *= np.uint64(0x100000001B3)  # FNV-1a style mixing, wrapping
    digest ^= digest >> np.uint64(32)
    key = (vertex_index.astype(np.uint64) << np.uint64(32)) | \
        (digest & np.uint64(0xFFFFFFFF))
    order = np.argsort(key, kind="stable")
    ordered = bits[order]
    starts = np.ones(len(order), dtype=bool)
    starts[1:] = np.any(ordered[1:] != ordered[:-1], axis=1)
    inverse = np.empty(len(order), dtype=np.int64)
    inverse[order] = np.cumsum(starts) - 1
    return order[starts], inverse


def mesh_arrays(mesh, uv_names, with_colour=True):
    """Vertex attributes and primitives of `mesh` (already triangulated by calc_loop_triangles).

    uv_names: the UV maps to write as TEXCOORD_0 / TEXCOORD_1 (at most two).
    with_colour: write the render colour attribute as COLOR_0 (Tessera multiplies base_color by
    it, so only for meshes whose materials read it).
    Returns (attributes dict, list of (material_index, uint32 indices)), or None if the mesh
    has no triangles.
    """
    mesh.calc_loop_triangles()
    triangle_count = len(mesh.loop_triangles)
    if triangle_count == 0:
        return None
    mesh.calc_normals_split()  # split normals: sharp edges, auto smooth, custom normals
    loop_count = len(mesh.loops)
    triangle_loops = np.empty(triangle_count * 3, dtype=np.int32)
    mesh.loop_triangles.foreach_get("loops", triangle_loops)
    material_index = np.zeros(triangle_count, dtype=np.int32)
    if len(mesh.materials) > 1:
        mesh.loop_triangles.foreach_get("material_index", material_index)
    vertex_index = np.empty(loop_count, dtype=np.int32)
    mesh.loops.foreach_get("vertex_index", vertex_index)
    positions = np.empty(len(mesh.vertices) * 3, dtype=np.float32)
    mesh.vertices.foreach_get("co", positions)
    normals = np.empty(loop_count * 3, dtype=np.float32)
    mesh.loops.foreach_get("normal", normals)

    columns = [vertex_index.view(np.float32)[:, None], normals.reshape(-1, 3)]
    names = [("NORMAL", 1, 4)]
    for set_index, uv_name in enumerate(uv_names[:2]):
        uv = np.empty(loop_count * 2, dtype=np.float32)
        mesh.uv_layers[uv_name].data.foreach_get("uv", uv)
        uv = uv.reshape(-1, 2)
        uv[:, 1] = 1.0 - uv[:, 1]  # glTF: v = 0 is the top of the image
        start = sum(c.shape[1] for c in columns)
        columns.append(uv)
        names.append(("TEXCOORD_%d" % set_index, start, start + 2))
    colours = _loop_colours(mesh, vertex_index) if with_colour else None
    if colours is not None:
        start = sum(c.shape[1] for c in columns)
        columns.append(colours.astype(np.float32))
        names.append(("COLOR_0", start, start + 4))

    table = np.ascontiguousarray(np.hstack(columns))
    first, inverse = _merge_equal_rows(vertex_index, table)
    unique = table[first]
    attributes = {"POSITION": positions.reshape(-1, 3)[vertex_index[first]]}
    for name, begin, end in names:
        attributes[name] = unique[:, begin:end]
    indices = inverse.astype(np.uint32)[triangle_loops].reshape(-1, 3)

    slot_count = max(1, len(mesh.materials))
    material_index = np.clip(material_index, 0, slot_count - 1)
    primitives = []
    for slot in np.unique(material_index):
        primitives.append((int(slot), indices[material_index == slot].reshape(-1)))
    return attributes, primitives
