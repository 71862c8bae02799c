# Tessera displacement layers on a mesh with a Subdivision Surface modifier -> a Tessera
# subdivided `mesh` shape (control mesh + `subdivision` + `displacement`; docs/displacement.md).
#
# Interface used by the scene exporter:
#   subdivision_shape(obj, depsgraph, ctx) -> dict | None
#       None: export the object's evaluated (tessellated) mesh as usual. Otherwise a Tessera
#       shape object whose control mesh the function has written (ctx.mesh_path(name) -> str
#       gives a path in the export directory, relative to the scene file), to be used instead.
#       The dict has "type", "file", "subdivision" and "displacement"; the exporter adds
#       "material" and "transform". Positions are in the object's own coordinates (Blender's
#       axes), as the exporter's transform expects of every mesh it writes.
#       ctx.texture(...) registers the height images (linear, as docs/displacement.md asks).
#       A relative ctx.mesh_path is written under ctx.directory (the scene file's directory).
#
# The control mesh is the object evaluated WITHOUT its last modifier (the Subdivision Surface):
# the original mesh when nothing else changes it, else the depsgraph evaluated with that
# modifier switched off (and restored). Polygons are kept, with one UV map (the active render
# one; corners of a vertex with equal UVs share a UV value), and, when the modifier uses
# creases, edge creases as OBJ `t crease` tags with OpenSubdiv sharpness 10 c^2 (Blender's
# BKE_subdiv_crease_to_sharpness_f).

import os

import bpy
import numpy as np
from bpy.props import (CollectionProperty, EnumProperty, FloatProperty, IntProperty,
                       PointerProperty)

MAX_LAYERS = 5


class TesseraDisplacementLayer(bpy.types.PropertyGroup):
    image: PointerProperty(name="Height", type=bpy.types.Image)
    channel: EnumProperty(name="Channel", default="r",
                          items=[("r", "R", ""), ("g", "G", ""), ("b", "B", ""), ("a", "A", "")])
    scale: FloatProperty(name="Scale", default=0.1, soft_min=-1.0, soft_max=1.0,
                         description="Object units per unit of texture value")
    midlevel: FloatProperty(name="Midlevel", default=0.5, soft_min=0.0, soft_max=1.0,
                            description="Texture value meaning no displacement")


class TesseraDisplacementSettings(bpy.types.PropertyGroup):
    layers: CollectionProperty(type=TesseraDisplacementLayer)
    layer_index: IntProperty(default=0)
    dicing: EnumProperty(name="Dicing", default="UNIFORM", items=[
        ("UNIFORM", "Uniform", "2^level segments per control edge, level = the modifier's "
         "render levels"),
        ("ADAPTIVE", "Adaptive", "segments per edge from its projected length in the camera")])
    max_edge_pixels: FloatProperty(name="Max Edge Pixels", default=2.0, min=0.1)
    max_level: IntProperty(name="Max Level", default=8, min=0, max=12)


def _subsurf(obj):
    """The object's last modifier when it is an enabled Subdivision Surface, else None."""
    if obj.type != "MESH" or len(obj.modifiers) == 0:
        return None
    mod = obj.modifiers[-1]
    if mod.type != "SUBSURF" or not mod.show_render:
        return None
    return mod


def mesh_arrays(mesh, with_creases):
    """Positions, polygon sizes (in loop order), loop vertices, loop UVs and creases."""
    n_v, n_p, n_l = len(mesh.vertices), len(mesh.polygons), len(mesh.loops)
    co = np.empty(n_v * 3, np.float32)
    mesh.vertices.foreach_get("co", co)
    sizes = np.empty(n_p, np.int32)
    mesh.polygons.foreach_get("loop_total", sizes)
    starts = np.empty(n_p, np.int32)
    mesh.polygons.foreach_get("loop_start", starts)
    loop_v = np.empty(n_l, np.int32)
    mesh.loops.foreach_get("vertex_index", loop_v)
    uv = None
    layer = mesh.uv_layers.active
    for candidate in mesh.uv_layers:
        if candidate.active_render:
            layer = candidate
    if layer is not None:
        uv = np.empty(n_l * 2, np.float32)
        layer.data.foreach_get("uv", uv)
        uv = uv.reshape(-1, 2)
    creases = _creases(mesh) if with_creases else None
    order = np.argsort(starts, kind="stable")
    sizes = sizes[order]
    if n_p and not np.array_equal(starts[order], np.cumsum(sizes) - sizes):
        raise RuntimeError(f"mesh '{mesh.name}': polygon loops are not contiguous")
    return co.reshape(-1, 3), sizes, loop_v, uv, creases


def _control_mesh_arrays(obj, depsgraph):
    """The control mesh: the object evaluated without its last (Subdivision Surface) modifier.
    With no other modifier for rendering and no shape keys that is the original mesh, read
    directly; otherwise the modifier is switched off, the depsgraph re-evaluated, read, and the
    modifier switched back on."""
    original = obj.original if obj.original is not None else obj
    mod = original.modifiers[-1]
    with_creases = getattr(mod, "use_creases", True)
    others = [m for m in original.modifiers[:-1] if m.show_render]
    if not others and original.data.shape_keys is None:
        return mesh_arrays(original.data, with_creases)
    saved = (mod.show_render, mod.show_viewport)
    mod.show_render = mod.show_viewport = False
    try:
        depsgraph.update()
        evaluated = original.evaluated_get(depsgraph)
        mesh = evaluated.to_mesh()
        try:
            return mesh_arrays(mesh, with_creases)
        finally:
            evaluated.to_mesh_clear()
    finally:
        mod.show_render, mod.show_viewport = saved
        depsgraph.update()


def _creases(mesh):
    n_e = len(mesh.edges)
    if n_e == 0:
        return None
    crease = np.zeros(n_e, np.float32)
    try:
        mesh.edges.foreach_get("crease", crease)
    except (AttributeError, TypeError, RuntimeError):
        attribute = mesh.attributes.get("crease")
        if attribute is None or attribute.domain != "EDGE":
            return None
        attribute.data.foreach_get("value", crease)
    keep = crease > 0.0
    if not keep.any():
        return None
    verts = np.empty(n_e * 2, np.int32)
    mesh.edges.foreach_get("vertices", verts)
    verts = verts.reshape(-1, 2)[keep]
    sharpness = 10.0 * crease[keep].astype(np.float64) ** 2
    return verts, sharpness


def shared_uvs(loop_v, uv):
    """UV values shared per (vertex, uv): (values, per-loop index). A loop whose UV equals its
    vertex's first loop's UV takes that vertex's value (linear time); only the others (UV
    seams) go through a sort."""
    n_l = len(loop_v)
    order = np.argsort(loop_v, kind="stable")
    used, first_at = np.unique(loop_v[order], return_index=True)
    first = np.full(int(loop_v.max()) + 1 if n_l else 0, -1, np.int64)
    first[used] = order[first_at]
    slot = np.full(len(first), -1, np.int64)
    slot[used] = np.arange(len(used))
    same = np.all(uv == uv[first[loop_v]], axis=1)
    index = np.where(same, slot[loop_v], -1)
    values = uv[first[used]]
    seam = np.flatnonzero(~same)
    if len(seam):
        keys = np.empty(len(seam), dtype=[("v", "<i4"), ("u", "<f4"), ("w", "<f4")])
        keys["v"], keys["u"], keys["w"] = loop_v[seam], uv[seam, 0], uv[seam, 1]
        unique, inverse = np.unique(keys.view("V12"), return_inverse=True)
        unique = unique.view(keys.dtype)
        index[seam] = len(values) + inverse.reshape(-1)
        values = np.concatenate([values, np.column_stack([unique["u"], unique["w"]])])
    return values, index


def _write_rows(out, line, rows, chunk=65536):
    """Writes `line` % row for each row: one formatting call per chunk of rows (much faster
    than a Python call per row, e.g. numpy.savetxt)."""
    for start in range(0, len(rows), chunk):
        block = rows[start:start + chunk]
        out.write((line * len(block)) % tuple(block.ravel().tolist()))


def write_control_obj(path, co, sizes, loop_v, uv, creases):
    """Writes an OBJ of polygons (vertex/uv indices, 1-based), UVs shared per (vertex, uv)."""
    with open(path, "w", encoding="ascii") as out:
        out.write("# Tessera control mesh (Blender object without its Subdivision Surface)\n")
        _write_rows(out, "v %.9g %.9g %.9g\n", co.astype(np.float64))
        if uv is not None:
            values, loop_uv = shared_uvs(loop_v, uv)
            _write_rows(out, "vt %.9g %.9g\n", values.astype(np.float64))
        starts = np.cumsum(sizes) - sizes
        for k in np.unique(sizes):
            first = starts[sizes == k]
            idx = first[:, None] + np.arange(k)[None, :]
            v = loop_v[idx] + 1
            if uv is not None:
                cols = np.empty((len(first), 2 * k), np.int64)
                cols[:, 0::2] = v
                cols[:, 1::2] = loop_uv[idx] + 1
                _write_rows(out, "f" + " %d/%d" * k + "\n", cols)
            else:
                _write_rows(out, "f" + " %d" * k + "\n", v.astype(np.int64))
        if creases is not None:
            verts, sharpness = creases
            rows = np.column_stack([verts.astype(np.float64), sharpness])
            _write_rows(out, "t crease 2/1 %d %d %.6g\n", rows)


def subdivision_shape(obj, depsgraph, ctx):
    """The subdivided Tessera shape of `obj`, or None (see the top of this file)."""
    settings = getattr(obj, "tessera_displacement", None)
    mod = _subsurf(obj)
    if mod is None or settings is None or len(settings.layers) == 0:
        return None
    layers = []
    for layer in list(settings.layers)[:MAX_LAYERS]:
        if layer.image is None:
            continue
        texture = ctx.texture(layer.image, color_space="linear", wrap="repeat", filter=None)
        layers.append({"texture": texture, "channel": layer.channel,
                       "scale": float(layer.scale), "midlevel": float(layer.midlevel)})
    if len(settings.layers) > MAX_LAYERS:
        ctx.warn(f"object '{obj.name}': only the first {MAX_LAYERS} displacement layers are "
                 "exported")
    if not layers:
        return None
    co, sizes, loop_v, uv, creases = _control_mesh_arrays(obj, depsgraph)
    if uv is None:
        ctx.warn(f"object '{obj.name}': displacement needs a UV map, Blender's subdivision "
                 "is exported instead")
        return None
    name = f"{obj.name}_control.obj"
    scene_path = os.fspath(ctx.mesh_path(name))
    write_path = scene_path
    if not os.path.isabs(scene_path):
        write_path = os.path.join(getattr(ctx, "directory", ""), scene_path)
    write_control_obj(write_path, co, sizes, loop_v, uv, creases)
    if mod.subdivision_type != "CATMULL_CLARK":
        ctx.warn(f"object '{obj.name}': Simple subdivision exported as bilinear")
    subdivision = {"scheme": "catmull-clark" if mod.subdivision_type == "CATMULL_CLARK"
                   else "bilinear"}
    if settings.dicing == "ADAPTIVE":
        subdivision["max_edge_pixels"] = float(settings.max_edge_pixels)
        subdivision["max_level"] = int(settings.max_level)
    else:
        subdivision["level"] = int(mod.render_levels)
    return {"type": "mesh", "file": scene_path, "subdivision": subdivision,
            "displacement": layers}


class TESSERA_UL_displacement(bpy.types.UIList):
    def draw_item(self, context, layout, data, item, icon, active_data, active_prop):
        row = layout.row(align=True)
        row.label(text=item.image.name if item.image else "(no image)", icon="MOD_DISPLACE")
        row.label(text=f"{item.scale:g}")


class TESSERA_OT_displacement_add(bpy.types.Operator):
    bl_idname = "tessera.displacement_add"
    bl_label = "Add Displacement Layer"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        obj = context.object
        return obj is not None and len(obj.tessera_displacement.layers) < MAX_LAYERS

    def execute(self, context):
        settings = context.object.tessera_displacement
        settings.layers.add()
        settings.layer_index = len(settings.layers) - 1
        return {"FINISHED"}


class TESSERA_OT_displacement_remove(bpy.types.Operator):
    bl_idname = "tessera.displacement_remove"
    bl_label = "Remove Displacement Layer"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        obj = context.object
        return obj is not None and len(obj.tessera_displacement.layers) > 0

    def execute(self, context):
        settings = context.object.tessera_displacement
        settings.layers.remove(settings.layer_index)
        settings.layer_index = max(0, min(settings.layer_index, len(settings.layers) - 1))
        return {"FINISHED"}


class TESSERA_PT_displacement(bpy.types.Panel):
    bl_idname = "TESSERA_PT_displacement"
    bl_label = "Tessera Displacement"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "modifier"
    COMPAT_ENGINES = {"TESSERA"}

    @classmethod
    def poll(cls, context):
        obj = context.object
        return (context.scene.render.engine in cls.COMPAT_ENGINES and obj is not None
                and obj.type == "MESH")

    def draw(self, context):
        layout = self.layout
        obj = context.object
        settings = obj.tessera_displacement
        if _subsurf(obj) is None:
            layout.label(text="Needs a Subdivision Surface as the last modifier", icon="INFO")
        layout.prop(settings, "dicing")
        if settings.dicing == "ADAPTIVE":
            row = layout.row(align=True)
            row.prop(settings, "max_edge_pixels")
            row.prop(settings, "max_level")
        row = layout.row()
        row.template_list("TESSERA_UL_displacement", "", settings, "layers", settings,
                          "layer_index", rows=2, maxrows=MAX_LAYERS)
        col = row.column(align=True)
        col.operator("tessera.displacement_add", icon="ADD", text="")
        col.operator("tessera.displacement_remove", icon="REMOVE", text="")
        if 0 <= settings.layer_index < len(settings.layers):
            layer = settings.layers[settings.layer_index]
            layout.template_ID(layer, "image", open="image.open")
            row = layout.row(align=True)
            row.prop(layer, "channel", expand=True)
            row = layout.row(align=True)
            row.prop(layer, "scale")
            row.prop(layer, "midlevel")


classes = (TesseraDisplacementLayer, TesseraDisplacementSettings, TESSERA_UL_displacement,
           TESSERA_OT_displacement_add, TESSERA_OT_displacement_remove, TESSERA_PT_displacement)


def register():
    for cls in classes:
        bpy.utils.register_class(cls)
    bpy.types.Object.tessera_displacement = PointerProperty(type=TesseraDisplacementSettings)


def unregister():
    del bpy.types.Object.tessera_displacement
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)
