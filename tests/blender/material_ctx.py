# A stand-in for the scene exporter's material context, for the material tests run inside
# Blender: registers images as Tessera textures (saving generated images as PNG), maps UV map
# names to UV sets, collects warnings, and builds a minimal Tessera scene (one shape, a camera,
# a light) around a material so that `tessera render` can render it.

import json
import os

import bpy


class StandInCtx:
    """The ctx interface of plugins/blender/tessera_blender/materials.py."""

    def __init__(self, directory, uv_maps=("UVMap", "UVMap.001")):
        self.directory = directory
        self.uv_maps = list(uv_maps)
        self.textures = {}
        self.warnings = []
        self.calls = []
        os.makedirs(directory, exist_ok=True)

    def texture(self, image, color_space=None, wrap="repeat", filter=None):
        self.calls.append((image.name, color_space, wrap, filter))
        base = "".join(c if c.isalnum() else "_" for c in image.name)
        name = f"{base}_{color_space or 'auto'}_{wrap}_{filter or 'default'}"
        if name not in self.textures:
            path = bpy.path.abspath(image.filepath) if image.filepath else ""
            if not path or not os.path.exists(path):
                path = os.path.join(self.directory, base + ".png")
                image.filepath_raw = path
                image.file_format = "PNG"
                image.save()
            entry = {"file": path, "wrap": wrap}
            if color_space:
                entry["color_space"] = color_space
            if filter:
                entry["filter"] = filter
            self.textures[name] = entry
        return name

    def uv_set(self, uv_map_name):
        return self.uv_maps.index(uv_map_name) if uv_map_name in self.uv_maps[:2] else 0

    def warn(self, message):
        self.warnings.append(message)

    def mesh_path(self, name):
        """Relative to the scene file, as the exporter's context gives it."""
        os.makedirs(os.path.join(self.directory, "meshes"), exist_ok=True)
        return os.path.join("meshes", name)

    def world_direction(self, direction):
        """The stand-in scenes keep Blender's axes."""
        return list(direction)


def scene(ctx, material, shape, *, camera, lights=(), resolution=(48, 48), spp=16,
          output="out.exr", aovs=("beauty",)):
    """A Tessera scene dict: `shape` (a dict without material) rendered with `material`.
    Blender's axes are kept (+Z up): the camera's `up` says so."""
    shape = dict(shape, material="m")
    return {
        "camera": dict(camera, resolution=list(resolution)),
        "render": {"spp": spp, "max_depth": 4, "seed": 1},
        "output": {"path": os.path.join(ctx.directory, output), "aovs": list(aovs)},
        "textures": ctx.textures,
        "materials": {"m": material},
        "shapes": [shape],
        "lights": list(lights),
    }


def write_scene(ctx, scene_dict, name):
    path = os.path.join(ctx.directory, name)
    with open(path, "w", encoding="utf-8") as out:
        json.dump(scene_dict, out, indent=1)
    return path


def write_mesh_obj(ctx, obj, name):
    """An OBJ of the object's mesh (object space, polygons, the render UV map), for a Tessera
    `mesh` shape with exactly Blender's UVs."""
    from tessera_blender import displacement
    arrays = displacement.mesh_arrays(obj.data, with_creases=False)
    path = os.path.join(ctx.directory, name)
    displacement.write_control_obj(path, *arrays)
    return path
