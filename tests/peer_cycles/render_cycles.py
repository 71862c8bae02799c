"""Render a Tessera scene's glTF meshes with Blender Cycles, for the peer test.

Run inside Blender (Debian's blender 3.4):

    blender -b --factory-startup --python-exit-code 1 \
        --python render_cycles.py -- SCENE.json OUTPUT.exr --spp N --seed S

SCENE.json is the Tessera scene the test renders with `tessera render`
(docs/scene-format.md); this script reads the subset it needs and builds the
same scene in Blender:

- `camera`: perspective `position`, `look_at`, `up`, `fov_y` (vertical, as in
  Tessera) and `resolution`; or `gltf` (a file among the shapes): the camera
  Blender's importer made from that file, with the scene's `resolution`;
- `render.max_depth`: Tessera's maximum number of bounces (pbrt-v4 convention:
  a path has up to max_depth + 1 segments) becomes Cycles' max_bounces =
  max_depth - 1 (Cycles counts the bounces after the first hit: 0 is direct
  lighting only); transparent bounces (alpha) are not limited, as Tessera's
  alpha cut-outs are not bounces;
- `shapes`: `mesh` shapes whose `file` is a .gltf/.glb, imported with Blender's
  own glTF importer (no `transform`); a shape naming a Tessera `diffuse`
  material gets a Cycles Diffuse BSDF (roughness 0 = Lambert) of that
  `base_color` instead of the file's materials; a shape with
  `import_lights` keeps the lights the importer made from the file (its
  KHR_lights_punctual, converted with 683 lm/W as Tessera does), otherwise
  imported lights and cameras are deleted; `--lambert-principled` replaces
  each imported Principled BSDF by a Lambertian Diffuse BSDF keeping its base
  colour and normal (for glTF materials Tessera renders as exactly Lambert:
  metallic 0, KHR_materials_specular factor 0);
- `lights`: `directional` (irradiance in W/m^2 = Cycles sun strength;
  `angular_radius_deg` = half the sun's angle), `point` (intensity in W/sr; a
  Cycles point light of power P radiates P / (4 pi) W/sr, as Blender's glTF
  importer converts KHR_lights_punctual) and a uniform `environment` `radiance`
  (the world's background colour, strength 1).

Coordinates: Tessera uses the glTF frame (+Y up); Blender is +Z up and its glTF
importer maps a glTF point (x, y, z) to (x, -z, y), so every position and
direction here is mapped the same way.

Cycles is set up as an unbiased path tracer with Tessera's conventions: CPU,
box pixel filter one pixel wide, no denoising, no clamping, no adaptive
sampling, no light threshold, no glossy filter, Principled GGX with multiple
scattering (Tessera compensates the GGX energy loss), the "Standard" view
transform (no Filmic), and a 32-bit float linear OpenEXR output.
"""

import argparse
import json
import math
import os
import sys

import bpy
import mathutils
import numpy as np


def parse_arguments():
    """Return the command-line arguments given after Blender's `--`."""
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    parser = argparse.ArgumentParser(prog="render_cycles.py")
    parser.add_argument("scene", help="Tessera scene JSON")
    parser.add_argument("output", help="linear OpenEXR image to write")
    parser.add_argument("--spp", type=int, default=64,
                        help="samples per pixel")
    parser.add_argument("--seed", type=int, default=0, help="Cycles seed")
    parser.add_argument("--threads", type=int, default=0,
                        help="render threads, 0 = all cores")
    parser.add_argument("--lambert-principled", action="store_true",
                        help="replace each imported Principled BSDF by a "
                        "Diffuse BSDF (Lambert) with its base colour and "
                        "normal")
    return parser.parse_args(argv)


def to_blender(v):
    """Map a glTF / Tessera vector (+Y up) to Blender's frame (+Z up)."""
    return mathutils.Vector((v[0], -v[2], v[1]))


def vec3(value):
    """A Tessera vec3: three numbers or one number meaning all three."""
    if isinstance(value, (int, float)):
        return [float(value)] * 3
    return [float(x) for x in value]


def colour_and_strength(rgb):
    """Split an RGB quantity into a colour of maximum 1 and a strength."""
    strength = max(rgb)
    if strength <= 0.0:
        return (0.0, 0.0, 0.0), 0.0
    return tuple(c / strength for c in rgb), strength


def clear_scene():
    """Remove the factory start-up objects (cube, camera, light)."""
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj, do_unlink=True)


def import_gltf(path):
    """Import a glTF file with Blender's importer; return its new objects."""
    # Debian's numpy 1.24 removed the deprecated alias np.bool, which Blender
    # 3.4's importer still uses (io_scene_gltf2/blender/imp/
    # gltf2_blender_mesh.py); restore it.
    if not hasattr(np, "bool"):
        np.bool = bool
    before = set(bpy.data.objects)
    result = bpy.ops.import_scene.gltf(filepath=path)
    if result != {"FINISHED"}:
        raise RuntimeError("glTF import failed: " + path)
    return [obj for obj in bpy.data.objects if obj not in before]


def lambert_material(name, base_color):
    """A Cycles Diffuse BSDF of roughness 0: Lambert, like Tessera's."""
    material = bpy.data.materials.new(name)
    material.use_nodes = True
    nodes = material.node_tree.nodes
    nodes.clear()
    diffuse = nodes.new("ShaderNodeBsdfDiffuse")
    diffuse.inputs["Color"].default_value = (*base_color, 1.0)
    diffuse.inputs["Roughness"].default_value = 0.0
    output = nodes.new("ShaderNodeOutputMaterial")
    material.node_tree.links.new(diffuse.outputs["BSDF"],
                                 output.inputs["Surface"])
    return material


def lambert_from_principled(objects):
    """Swap each imported Principled BSDF for a Lambertian Diffuse BSDF.

    The Diffuse BSDF (roughness 0) takes the Principled node's Base Color
    and Normal inputs, links included (the importer's texture and Normal Map
    nodes), and feeds the material output in its place.
    """
    for obj in objects:
        for slot in getattr(obj, "material_slots", []):
            if slot.material is None or not slot.material.use_nodes:
                continue
            tree = slot.material.node_tree
            for node in list(tree.nodes):
                if node.type != "BSDF_PRINCIPLED":
                    continue
                diffuse = tree.nodes.new("ShaderNodeBsdfDiffuse")
                diffuse.inputs["Roughness"].default_value = 0.0
                for name in ("Color", "Normal"):
                    source = node.inputs["Base Color" if name == "Color"
                                         else name]
                    if name == "Color":
                        diffuse.inputs[name].default_value = \
                            source.default_value
                    for link in source.links:
                        tree.links.new(link.from_socket, diffuse.inputs[name])
                for link in list(node.outputs["BSDF"].links):
                    tree.links.new(diffuse.outputs["BSDF"], link.to_socket)
                tree.nodes.remove(node)


def use_multiscatter_ggx(objects):
    """Switch the imported Principled BSDFs to multiple-scattering GGX."""
    for obj in objects:
        for slot in getattr(obj, "material_slots", []):
            if slot.material is None or not slot.material.use_nodes:
                continue
            for node in slot.material.node_tree.nodes:
                if node.type == "BSDF_PRINCIPLED":
                    node.distribution = "MULTI_GGX"


def add_shapes(scene, base_dir, args):
    """Import every glTF mesh shape, applying diffuse material overrides.

    The file's lights are kept when the shape has Tessera's `import_lights`
    (converted by Blender's importer, as they come), its cameras when the
    scene's camera names this file (`camera.gltf`); otherwise both are
    removed, as Tessera ignores them.
    """
    materials = scene.get("materials", {})
    camera_file = scene.get("camera", {}).get("gltf")
    for index, shape in enumerate(scene.get("shapes", [])):
        if shape.get("type") != "mesh" or "transform" in shape:
            raise ValueError(
                "shapes[%d]: only mesh shapes without a transform" % index)
        objects = import_gltf(os.path.join(base_dir, shape["file"]))
        for obj in list(objects):
            keep = (obj.type == "LIGHT" and shape.get("import_lights")) or \
                (obj.type == "CAMERA" and camera_file == shape["file"])
            if obj.type in ("LIGHT", "CAMERA") and not keep:
                objects.remove(obj)
                bpy.data.objects.remove(obj, do_unlink=True)
        if "material" not in shape:
            if args.lambert_principled:
                lambert_from_principled(objects)
            use_multiscatter_ggx(objects)
            continue
        desc = materials[shape["material"]]
        if desc.get("type", "diffuse") != "diffuse":
            raise ValueError(
                "shapes[%d]: only diffuse material overrides" % index)
        override = lambert_material(shape["material"],
                                    vec3(desc.get("base_color", 0.8)))
        for obj in objects:
            if obj.type == "MESH":
                obj.data.materials.clear()
                obj.data.materials.append(override)


def set_resolution(scene, camera):
    """The image size of the Tessera camera's `resolution`."""
    width, height = camera.get("resolution", [640, 480])
    scene.render.resolution_x = int(width)
    scene.render.resolution_y = int(height)
    scene.render.resolution_percentage = 100
    scene.render.pixel_aspect_x = scene.render.pixel_aspect_y = 1.0


def add_camera(scene, camera):
    """A perspective camera with Tessera's vertical field of view.

    With `gltf` the camera is the one Blender's importer made from that
    file (vertical fit, its yfov as angle_y), as Tessera reads it.
    """
    set_resolution(scene, camera)
    if "gltf" in camera:
        cameras = [obj for obj in bpy.data.objects if obj.type == "CAMERA"]
        if len(cameras) != 1:
            raise ValueError("camera.gltf: expected one imported camera")
        cameras[0].data.clip_start = 1e-3
        scene.camera = cameras[0]
        return
    data = bpy.data.cameras.new("camera")
    data.sensor_fit = "VERTICAL"
    data.angle_y = math.radians(float(camera.get("fov_y", 40.0)))
    data.clip_start = 1e-3
    data.clip_end = 1e6
    obj = bpy.data.objects.new("camera", data)
    scene.collection.objects.link(obj)
    position = to_blender(vec3(camera.get("position", [0, 1, 5])))
    target = to_blender(vec3(camera.get("look_at", [0, 0, 0])))
    forward = (target - position).normalized()
    up_hint = to_blender(vec3(camera.get("up", [0, 1, 0])))
    right = forward.cross(up_hint).normalized()
    up = right.cross(forward)
    # A Blender camera looks down its local -Z with +Y up and +X right.
    rotation = mathutils.Matrix((right, up, -forward)).transposed()
    translation = mathutils.Matrix.Translation(position)
    obj.matrix_world = translation @ rotation.to_4x4()
    scene.camera = obj


def add_light(scene, index, desc):
    """A sun or point light with Tessera's radiometric quantities."""
    kind = desc["type"]
    if kind == "directional":
        light = bpy.data.lights.new("light%d" % index, "SUN")
        colour, light.energy = colour_and_strength(vec3(desc["irradiance"]))
        radius = float(desc.get("angular_radius_deg", 0.0))
        light.angle = 2.0 * math.radians(radius)
        travel = to_blender(vec3(desc["direction"])).normalized()
        # A sun shines down its local -Z axis.
        rotation = travel.to_track_quat("-Z", "Y").to_matrix().to_4x4()
        matrix = rotation
    elif kind == "point":
        light = bpy.data.lights.new("light%d" % index, "POINT")
        colour, strength = colour_and_strength(vec3(desc["intensity"]))
        light.energy = 4.0 * math.pi * strength
        light.shadow_soft_size = 0.0
        position = to_blender(vec3(desc["position"]))
        matrix = mathutils.Matrix.Translation(position)
    else:
        raise ValueError("lights[%d]: unsupported type %s" % (index, kind))
    light.color = colour
    obj = bpy.data.objects.new(light.name, light)
    obj.matrix_world = matrix
    scene.collection.objects.link(obj)


def set_world(scene, lights):
    """A uniform background of the environment's radiance (black if none)."""
    radiance = [0.0, 0.0, 0.0]
    for desc in lights:
        if desc["type"] == "environment":
            if "file" in desc:
                raise ValueError("lights: only a uniform environment radiance")
            radiance = vec3(desc["radiance"])
    world = bpy.data.worlds.new("world")
    world.use_nodes = True
    background = world.node_tree.nodes["Background"]
    background.inputs["Color"].default_value = (*radiance, 1.0)
    background.inputs["Strength"].default_value = 1.0
    scene.world = world


def configure_cycles(scene, args, max_depth):
    """Cycles as a plain unbiased path tracer writing a linear float EXR."""
    scene.render.engine = "CYCLES"
    cycles = scene.cycles
    cycles.device = "CPU"
    cycles.samples = args.spp
    cycles.seed = args.seed
    cycles.use_adaptive_sampling = False
    cycles.use_denoising = False
    cycles.sample_clamp_direct = 0.0
    cycles.sample_clamp_indirect = 0.0
    cycles.light_sampling_threshold = 0.0
    cycles.blur_glossy = 0.0
    cycles.pixel_filter_type = "BOX"
    cycles.filter_width = 1.0
    bounces = max(0, max_depth - 1)
    cycles.max_bounces = bounces
    cycles.diffuse_bounces = bounces
    cycles.glossy_bounces = bounces
    cycles.transmission_bounces = bounces
    # Tessera's alpha cut-outs and stochastic transparency are not bounces.
    cycles.transparent_max_bounces = 64
    cycles.volume_bounces = 0
    for layer in scene.view_layers:
        layer.cycles.use_denoising = False
    if args.threads > 0:
        scene.render.threads_mode = "FIXED"
        scene.render.threads = args.threads
    scene.render.film_transparent = False
    scene.view_settings.view_transform = "Standard"
    scene.view_settings.look = "None"
    scene.view_settings.exposure = 0.0
    scene.view_settings.gamma = 1.0
    settings = scene.render.image_settings
    settings.file_format = "OPEN_EXR"
    settings.color_mode = "RGB"
    settings.color_depth = "32"
    settings.exr_codec = "ZIP"


def main():
    """Build the scene of the Tessera JSON and render it with Cycles."""
    args = parse_arguments()
    with open(args.scene, encoding="utf-8") as file:
        desc = json.load(file)
    scene = bpy.context.scene
    clear_scene()
    add_shapes(desc, os.path.dirname(os.path.abspath(args.scene)), args)
    add_camera(scene, desc.get("camera", {}))
    lights = desc.get("lights", [])
    for index, light in enumerate(lights):
        if light["type"] != "environment":
            add_light(scene, index, light)
    set_world(scene, lights)
    max_depth = int(desc.get("render", {}).get("max_depth", 8))
    configure_cycles(scene, args, max_depth)
    scene.render.filepath = os.path.abspath(args.output)
    scene.render.use_file_extension = False
    bpy.ops.render.render(write_still=True)


if __name__ == "__main__":
    main()
