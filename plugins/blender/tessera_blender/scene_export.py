# Evaluated Blender depsgraph -> Tessera scene (docs/scene-format.md): the scene JSON object
# plus one .glb per unique mesh (placed by one glTF node per instance, so Tessera stores it
# once), the camera, the lights and the world. Used by the render engine (engine.py) and by
# File > Export > Tessera scene (operators.py), so both write the same scene.
#
# Frames: Blender is +Z up, Tessera (like glTF) +Y up. BLENDER_TO_TESSERA below is the one
# place the axes are converted; every world matrix, position and direction goes through it.

import json
import math
import os
import re
import shutil

import bpy
import numpy as np

from . import displacement, glb, lights, materials, mesh_data

# (x, y, z) in Blender -> (x, z, -y) in Tessera.
BLENDER_TO_TESSERA = np.array([[1.0, 0.0, 0.0, 0.0],
                               [0.0, 0.0, 1.0, 0.0],
                               [0.0, -1.0, 0.0, 0.0],
                               [0.0, 0.0, 0.0, 1.0]])

MESH_TYPES = {"MESH", "CURVE", "SURFACE", "META", "FONT", "CURVES"}


def to_tessera_matrix(matrix_world):
    """A Blender world matrix (mathutils.Matrix) as a Tessera-frame numpy 4x4 matrix."""
    return BLENDER_TO_TESSERA @ np.array(matrix_world, dtype=np.float64)


def to_tessera_point(point):
    return [float(v) for v in (BLENDER_TO_TESSERA[:3, :3] @ np.array(point[:3]))]


def to_tessera_direction(direction):
    d = BLENDER_TO_TESSERA[:3, :3] @ np.array(direction[:3], dtype=np.float64)
    n = np.linalg.norm(d)
    return [float(v) for v in (d / n if n > 0 else d)]


def safe_name(name):
    """A file-name-safe version of a datablock name."""
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name)[:80] or "unnamed"


class ExportContext:
    """What materials.py and displacement.py call back into while a scene is exported.

    texture(image, color_space=None, wrap="repeat", filter=None) -> str
        registers a bpy.types.Image as a scene texture (files on disk by absolute path;
        packed, generated or modified images saved into the export directory) and returns its
        name; identical requests return the same name.
    uv_set(uv_map_name) -> int
        0 or 1: which of the exported mesh's two UV sets a UV map is.
    warn(message)
        one warning per distinct message in Blender's report.
    mesh_path(name) -> str
        a path for a new file in the export directory, relative to the scene file.
    """

    def __init__(self, directory, prefix=""):
        self.directory = directory
        self.mesh_dir = prefix + "meshes"
        self.texture_dir = prefix + "textures"
        self.textures = {}
        self.warnings = []
        self._texture_keys = {}
        self._uv_names = []

    def warn(self, message):
        if message not in self.warnings:
            self.warnings.append(message)

    def mesh_path(self, name):
        relative = os.path.join(self.mesh_dir, safe_name(name))
        os.makedirs(os.path.join(self.directory, self.mesh_dir), exist_ok=True)
        return relative

    def uv_set(self, uv_map_name):
        if not uv_map_name:
            return 0
        if uv_map_name in self._uv_names:
            index = self._uv_names.index(uv_map_name)
            if index < 2:
                return index
        self.warn(f"UV map '{uv_map_name}': only the first two UV maps of a mesh are exported;"
                  " UV set 0 used")
        return 0

    def _image_file(self, image):
        """A file Tessera can read holding the image's pixels (absolute or scene-relative)."""
        path = bpy.path.abspath(image.filepath_raw, library=image.library) \
            if image.filepath_raw else ""
        on_disk = image.source in {"FILE", "SEQUENCE", "TILED"} and path and \
            os.path.isfile(path) and image.packed_file is None and not image.is_dirty
        if on_disk:
            return os.path.abspath(path)
        extension = ".exr" if image.is_float else ".png"
        relative = os.path.join(self.texture_dir, safe_name(image.name) + extension)
        target = os.path.join(self.directory, relative)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        copy = image.copy()
        try:
            copy.filepath_raw = target
            copy.file_format = "OPEN_EXR" if image.is_float else "PNG"
            copy.save()
        finally:
            bpy.data.images.remove(copy)
        return relative

    def texture(self, image, color_space=None, wrap="repeat", filter=None):
        if color_space is None:
            space = image.colorspace_settings.name
            color_space = "srgb" if space in {"sRGB", "Filmic sRGB"} else "linear"
        key = (image.name, image.library, color_space, wrap, filter)
        if key in self._texture_keys:
            return self._texture_keys[key]
        name = safe_name(image.name)
        while name in self.textures:
            name += "_"
        desc = {"type": "image", "file": self._image_file(image),
                "color_space": color_space, "wrap": wrap}
        if filter:
            desc["filter"] = filter
        self.textures[name] = desc
        self._texture_keys[key] = name
        return name


def _camera(scene, depsgraph, ctx, width, height):
    camera_object = scene.camera
    if camera_object is None:
        raise ExportError("the scene has no active camera")
    camera_object = camera_object.evaluated_get(depsgraph)
    data = camera_object.data
    if data.type != "PERSP":
        ctx.warn(f"camera '{camera_object.name}': {data.type.lower()} cameras are not "
                 "supported, rendered as perspective")
    fit = data.sensor_fit
    if fit == "AUTO":
        fit = "HORIZONTAL" if width >= height else "VERTICAL"
        sensor = data.sensor_width
    else:
        sensor = data.sensor_width if fit == "HORIZONTAL" else data.sensor_height
    half = math.atan(0.5 * sensor / data.lens)  # half angle along the fitted axis
    if fit == "HORIZONTAL":
        half = math.atan(math.tan(half) * height / width)
    matrix = to_tessera_matrix(camera_object.matrix_world)
    axes = matrix[:3, :3]
    scale = np.linalg.norm(axes, axis=0)
    axes = axes / np.where(scale > 0, scale, 1.0)
    position = matrix[:3, 3]
    forward = -axes[:, 2]
    desc = {"type": "perspective", "resolution": [width, height],
            "fov_y": math.degrees(2.0 * half)}
    # Blender clips camera rays at planes along the view axis, as Tessera's `clip` does.
    desc["clip"] = [float(data.clip_start), float(max(data.clip_end, data.clip_start * 1.0001))]
    if data.shift_x != 0.0 or data.shift_y != 0.0:
        # Blender's shift is in units of the fitted side; Tessera's of the larger side.
        fitted = width if fit == "HORIZONTAL" else height
        unit = fitted / max(width, height)
        desc["shift"] = [data.shift_x * unit, data.shift_y * unit]
    focus = 1.0
    if data.dof.use_dof:
        if data.dof.focus_object is not None:
            target = data.dof.focus_object.evaluated_get(depsgraph).matrix_world.translation
            delta = np.array(to_tessera_point(target)) - position
            focus = max(float(delta @ forward), 1e-4)
        else:
            focus = max(data.dof.focus_distance, 1e-4)
        # Thin lens (as Cycles): aperture radius = focal length / (2 f-number), in metres.
        desc["aperture"] = 0.5 * data.lens * 1e-3 / max(data.dof.aperture_fstop, 1e-6) \
            / scene.unit_settings.scale_length
        desc["focus_distance"] = focus
        if data.dof.aperture_blades > 0:
            ctx.warn(f"camera '{camera_object.name}': polygonal bokeh is not supported, "
                     "a round aperture is used")
    desc["position"] = [float(v) for v in position]
    desc["look_at"] = [float(v) for v in position + focus * forward]
    desc["up"] = [float(v) for v in axes[:, 1]]
    return desc


class ExportError(Exception):
    """A scene Tessera cannot render (the message is shown in Blender's report)."""


def render_seed(scene):
    """The seed of the current frame: the Seed setting, the same on every frame (as Cycles), or
    with Animated Seed a different one per frame (the seed plus the frame number times a large
    odd constant, modulo 2^64; Tessera hashes the seed with each pixel, so any change gives
    independent noise)."""
    settings = scene.tessera
    seed = int(settings.seed)
    if settings.animated_seed:
        seed = (seed + (scene.frame_current % (1 << 32)) * 0x9E3779B97F4A7C15) % (1 << 64)
    return seed


def render_region(scene):
    """Blender's render border as a Tessera `render.region` [x0, y0, x1, y1], or None.

    Blender's own rounding (render_init_from_main): each edge is the border fraction times the
    frame size (after the percentage) in single precision, truncated to an integer, with y from
    the bottom. The engine then gets a render result of exactly that rectangle, with crop to
    border on or off (without crop Blender pastes it into the frame itself, zero outside, as
    for Cycles). Tessera's rows count from the top, hence y0 = height - ymax.
    """
    r = scene.render
    if not r.use_border:
        return None
    width, height = resolution(scene)

    def edge(fraction, size):
        return int(np.float32(fraction) * np.float32(size))

    x0, x1 = edge(r.border_min_x, width), edge(r.border_max_x, width)
    y_min, y_max = edge(r.border_min_y, height), edge(r.border_max_y, height)
    if x1 <= x0 or y_max <= y_min:
        raise ExportError(f"the render border is empty at {width}x{height} pixels (x {x0}..{x1}, "
                          f"y {y_min}..{y_max})")
    return [x0, height - y_max, x1, height - y_min]


def _render_settings(scene):
    settings = scene.tessera
    desc = {"spp": int(settings.samples), "seed": render_seed(scene),
            "max_depth": int(settings.max_bounces), "shadows": not settings.look_dev,
            "bend_normals": bool(settings.bend_normals),
            "bump_shadowing": bool(settings.bump_shadowing)}
    if settings.texture_cache_mb > 0:
        desc["texture_cache_mb"] = int(settings.texture_cache_mb)
    region = render_region(scene)
    if region is not None:
        desc["region"] = region
    return desc


def output_aovs(scene, view_layer):
    """The Tessera AOVs the render needs: Blender's enabled passes and the Tessera ones."""
    settings = scene.tessera
    aovs = ["beauty"]
    if view_layer is not None:
        if view_layer.use_pass_diffuse_color:
            aovs.append("albedo")
        if view_layer.use_pass_normal:
            aovs.append("normal")
        if view_layer.use_pass_z:
            aovs.append("depth")
    for name in ("mask", "ao", "cavity", "mip_level", "anisotropy"):
        if getattr(settings, "aov_" + name) or settings.preview_aov.startswith(name):
            aovs.append(name)
    return aovs


def resolution(scene):
    r = scene.render
    return (max(1, int(r.resolution_x * r.resolution_percentage / 100)),
            max(1, int(r.resolution_y * r.resolution_percentage / 100)))


class _MeshGroup:
    """One unique (mesh datablock, materials) pair and the world matrices placing it."""

    def __init__(self, obj):
        self.object = obj
        self.matrices = []


def _object_materials(obj):
    return tuple(slot.material for slot in obj.material_slots) or (None,)


def _material_name(ctx, cache, scene_materials, material, uv_names):
    key = (material.as_pointer() if material is not None else 0, tuple(uv_names))
    if key in cache:
        return cache[key]
    ctx._uv_names = list(uv_names)
    desc = materials.export_material(material, ctx)
    name = safe_name(material.name) if material is not None else "default"
    while name in scene_materials:
        name += "_"
    scene_materials[name] = desc
    cache[key] = name
    return name


def _export_meshes(depsgraph, ctx, scene_materials, shapes):
    """Every renderable mesh instance: one .glb per unique mesh, one node per instance."""
    groups = {}
    subdivided = {}
    for instance in depsgraph.object_instances:
        obj = instance.object
        if obj.type not in MESH_TYPES:
            continue
        matrix = to_tessera_matrix(instance.matrix_world)
        if not instance.is_instance:
            shape = displacement.subdivision_shape(obj.original, depsgraph, ctx)
            if shape is not None:
                subdivided[obj.name] = (obj, shape, matrix)
                continue
        data = obj.data
        key = (data.as_pointer() if data is not None else obj.as_pointer(),
               tuple(m.as_pointer() if m else 0 for m in _object_materials(obj)))
        if key not in groups:
            groups[key] = _MeshGroup(obj)
        groups[key].matrices.append(matrix)
    material_cache = {}
    used_files = set()
    for group in groups.values():
        obj = group.object
        # A mesh object's evaluated data is its mesh after modifiers (read as it is, no copy);
        # curves, text and metaballs are converted with to_mesh.
        converted = obj.type != "MESH"
        mesh = obj.to_mesh(preserve_all_data_layers=False, depsgraph=depsgraph) \
            if converted else obj.data
        try:
            uv_names = [layer.name for layer in mesh.uv_layers]
            if len(uv_names) > 2:
                ctx.warn(f"mesh '{obj.data.name}': {len(uv_names)} UV maps, only the first two "
                         "are exported")
            with_colour = any(materials.uses_vertex_color(m) for m in _object_materials(obj))
            arrays = mesh_data.mesh_arrays(mesh, uv_names[:2], with_colour)
        finally:
            if converted:
                obj.to_mesh_clear()
        if arrays is None:
            continue
        attributes, primitives = arrays
        slots = _object_materials(obj)
        names = ["slot%d" % i for i in range(len(slots))]
        stem = safe_name(obj.data.name if obj.data is not None else obj.name)
        while stem in used_files:
            stem += "_"
        used_files.add(stem)
        relative = ctx.mesh_path(stem + ".glb")
        glb.write_glb(os.path.join(ctx.directory, relative), attributes, primitives, names,
                      group.matrices)
        mapping = {}
        for slot_index in sorted({p[0] for p in primitives}):
            mapping[names[slot_index]] = _material_name(ctx, material_cache, scene_materials,
                                                        slots[slot_index], uv_names[:2])
        shapes.append({"type": "mesh", "file": relative, "materials": mapping})
    for obj, shape, matrix in subdivided.values():
        shape = dict(shape)
        shape.setdefault("transform", {"matrix": [float(v) for v in matrix.reshape(-1)]})
        if "material" not in shape and "materials" not in shape:
            shape["material"] = _material_name(ctx, material_cache, scene_materials,
                                               _object_materials(obj)[0], [])
        shapes.append(shape)


def export_scene(depsgraph, directory, output_name="result.exr", prefix=""):
    """Write the meshes of the evaluated scene into `directory`; return (scene dict, warnings).

    The scene dict is JSON-ready; its relative paths are relative to `directory`. Mesh and
    texture files go to `directory`/`prefix`meshes and `prefix`textures.
    """
    scene = depsgraph.scene_eval
    view_layer = depsgraph.view_layer_eval
    ctx = ExportContext(directory, prefix)
    width, height = resolution(scene)
    desc = {"camera": _camera(scene, depsgraph, ctx, width, height),
            "render": _render_settings(scene),
            "output": {"path": output_name, "aovs": output_aovs(scene, view_layer)}}
    scene_materials = {}
    shapes = []
    _export_meshes(depsgraph, ctx, scene_materials, shapes)
    light_list = []
    for instance in depsgraph.object_instances:
        if instance.object.type == "LIGHT":
            lights.export_light(instance.object, to_tessera_matrix(instance.matrix_world), ctx,
                                scene_materials, shapes, light_list)
    environment = lights.export_world(scene.world, ctx)
    if environment is not None:
        light_list.append(environment)
    desc["textures"] = ctx.textures
    desc["materials"] = scene_materials
    desc["shapes"] = shapes
    desc["lights"] = light_list
    return desc, ctx.warnings


def write_scene(depsgraph, path, output_name):
    """Export the scene to the JSON file `path` (meshes next to it); return the warnings."""
    directory = os.path.dirname(os.path.abspath(path))
    stem = os.path.splitext(os.path.basename(path))[0]
    desc, warnings = export_scene(depsgraph, directory, output_name, prefix=stem + "_")
    with open(path, "w", encoding="utf-8") as file:
        json.dump(desc, file, indent=1)
        file.write("\n")
    return warnings


def clear_directory(directory):
    """Remove an export directory made by the engine."""
    shutil.rmtree(directory, ignore_errors=True)
