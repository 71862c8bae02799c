# Blender add-on test (inside `blender -b --factory-startup`): an Environment Texture behind a
# Mapping node (Z rotation ROTATION degrees) lights the world; an image with a red band at
# u = 0.5 and a blue one at u = 0.25 is looked at along +X, -X, +Y and -Y by the Tessera
# engine and by Cycles, which must see the same colour (each channel within 0.05) in each
# direction: the equirectangular orientation and the Mapping rotation are converted right.
#
#   blender -b --factory-startup --python environment_test.py -- TESSERA ROTATION WORKDIR

import math
import os
import sys

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_scene as bs  # noqa: E402


def main():
    tessera, rotation, workdir = bs.arguments()[:3]
    bs.enable_addon(tessera)
    bs.clear_scene()
    image = bpy.data.images.new("env", 64, 32, float_buffer=True)
    pixels = np.zeros((32, 64, 4), np.float32)
    pixels[..., 3] = 1.0
    pixels[:, 28:36, 0] = 1.0  # red band around u = 0.5
    pixels[:, 12:20, 2] = 1.0  # blue band around u = 0.25
    image.pixels.foreach_set(pixels.ravel())
    image.filepath_raw = os.path.join(workdir, "env.exr")
    image.file_format = "OPEN_EXR"
    image.save()
    world = bpy.data.worlds.new("world")
    world.use_nodes = True
    bpy.context.scene.world = world
    tree = world.node_tree
    environment = tree.nodes.new("ShaderNodeTexEnvironment")
    environment.image = bpy.data.images.load(image.filepath_raw)
    mapping = tree.nodes.new("ShaderNodeMapping")
    coordinates = tree.nodes.new("ShaderNodeTexCoord")
    mapping.inputs["Rotation"].default_value[2] = math.radians(float(rotation))
    tree.links.new(coordinates.outputs["Generated"], mapping.inputs["Vector"])
    tree.links.new(mapping.outputs["Vector"], environment.inputs["Vector"])
    tree.links.new(environment.outputs["Color"], tree.nodes["Background"].inputs["Color"])
    bs.set_resolution(8, 4)
    failures = []
    for name, target in (("+X", (1, 0, 0)), ("-X", (-1, 0, 0)), ("+Y", (0, 1, 0)),
                         ("-Y", (0, -1, 0))):
        for obj in [o for o in bpy.data.objects if o.type == "CAMERA"]:
            bpy.data.objects.remove(obj)
        bs.add_camera((0, 0, 0), target, lens=50)
        bpy.context.scene.tessera.samples = 16
        bs.configure_cycles(4, 0, 2)
        seen_t = bs.render_passes("TESSERA")["Combined"][..., :3].mean(axis=(0, 1))
        seen_c = bs.render_passes("CYCLES")["Combined"][..., :3].mean(axis=(0, 1))
        verdict = "ok" if np.abs(seen_t - seen_c).max() <= 0.05 else "FAIL"
        print(f"{verdict}: looking along {name}: Tessera {np.round(seen_t, 3)} "
              f"Cycles {np.round(seen_c, 3)}")
        if verdict != "ok":
            failures.append(name)
    if failures:
        raise AssertionError("environment orientation differs along " + ", ".join(failures))


main()
