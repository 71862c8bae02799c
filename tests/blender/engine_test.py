# Blender add-on test (runs inside `blender -b --factory-startup`): a scene built by script
# with meshes (custom split normals, two UV maps, a colour attribute, two material slots),
# every light type, a depth-of-field camera focused on an object and instanced objects is
# rendered with the Tessera engine. Checks: the result has Blender's resolution (with the
# percentage) and the passes asked for; the meshes are instanced (one .glb node per instance);
# File > Export writes a scene whose `tessera render` equals the Combined pass bit for bit;
# cancelling a render stops the CLI within a second.
#
#   blender -b --factory-startup --python-exit-code 1 --python engine_test.py -- TESSERA DIR

import json
import os
import struct
import subprocess
import sys
import time

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_scene as bs  # noqa: E402


def build_scene():
    bs.clear_scene()
    bs.set_resolution(96, 64, percentage=50)  # renders 48 x 32
    red = bs.diffuse_material("red", (0.8, 0.2, 0.2))
    grey = bs.diffuse_material("grey", (0.8, 0.8, 0.8))
    bs.add_mesh_object("floor", bs.plane_mesh("floor", 12), grey)

    cube = bs.cube_mesh("cube", 1.0)
    cube.materials.append(bs.vertex_colour_material("tinted", "tint"))
    cube.materials.append(red)
    for polygon in cube.polygons:
        polygon.material_index = polygon.index % 2
    cube.uv_layers.new(name="first")
    cube.uv_layers.new(name="second")
    colours = cube.color_attributes.new("tint", "FLOAT_COLOR", "POINT")
    for i, value in enumerate(colours.data):
        value.color = (0.5 + 0.5 * (i % 2), 0.6, 0.4 + 0.1 * (i % 3), 1.0)
    cube.use_auto_smooth = True
    cube.normals_split_custom_set_from_vertices(
        [tuple(v.co.normalized()) for v in cube.vertices])
    # Three linked duplicates: one mesh datablock, three instances.
    for i, x in enumerate((-2.0, 0.0, 2.0)):
        obj = bpy.data.objects.new("cube%d" % i, cube)
        bpy.context.scene.collection.objects.link(obj)
        obj.location = (x, 1.0, 0.5)
        obj.rotation_euler = (0.0, 0.0, 0.3 * i)

    ball = bs.add_mesh_object("ball", bs.sphere_mesh("ball", 0.6), red, (0.0, -1.0, 0.6))
    # A modifier whose result is exact (Blender's Subdivision Surface evaluation is not
    # reproducible to the last bit between two evaluations, so a subdivided mesh exported
    # twice may differ in a vertex's last bit).
    modifier = ball.modifiers.new("array", "ARRAY")
    modifier.count = 2
    modifier.relative_offset_displace = (1.5, 0.0, 0.0)

    bs.add_light("POINT", "point", 300.0, (3.0, -3.0, 4.0), shadow_soft_size=0.0)
    bs.add_light("SPOT", "spot", 400.0, (-3.0, -2.0, 5.0), (0.0, 0.0, 0.0),
                 spot_size=0.8, spot_blend=0.2, shadow_soft_size=0.0)
    bs.add_light("SUN", "sun", 1.5, (0.0, 0.0, 10.0), (1.0, 2.0, 0.0), angle=0.05)
    bs.add_light("AREA", "rect", 200.0, (2.0, 3.0, 3.0), (0.0, 0.0, 0.0), shape="RECTANGLE",
                 size=1.0, size_y=0.5)
    bs.add_light("AREA", "disk", 150.0, (-2.0, 3.0, 3.0), (0.0, 0.0, 0.0), shape="DISK",
                 size=0.8)
    bs.set_world((0.05, 0.06, 0.08))
    camera = bs.add_camera()
    camera.data.dof.use_dof = True
    camera.data.dof.aperture_fstop = 2.8
    camera.data.dof.focus_object = ball

    layer = bpy.context.view_layer
    layer.use_pass_z = layer.use_pass_normal = layer.use_pass_diffuse_color = True
    settings = bpy.context.scene.tessera
    settings.samples = 16
    settings.seed = 3
    settings.aov_ao = True


def glb_document(path):
    with open(path, "rb") as file:
        data = file.read()
    length = struct.unpack_from("<I", data, 12)[0]
    return json.loads(data[20:20 + length])


def test_render_and_export(tessera, directory):
    from tessera_blender import engine
    engine.keep_combined = True
    passes = bs.render_passes("TESSERA")
    engine.keep_combined = False
    stored = engine.last_run["combined"][::-1]  # top row first, as the EXR
    for name in ("Combined", "Depth", "Normal", "DiffCol", "AO Mask"):
        bs.check(name in passes, f"pass {name} present")
    combined = passes["Combined"]
    bs.check(combined.shape == (32, 48, 4), f"Combined is 48x32 (got {combined.shape})")
    bs.check(float(combined[..., :3].mean()) > 0.01, "the image is not black")

    scene_path = os.path.join(directory, "exported.json")
    # A tile cache streams only tiled, MIP-mapped files: this scene's PNGs still load whole and
    # the render below stays bit-identical.
    bpy.context.scene.tessera.texture_cache_mb = 64
    bpy.ops.export_scene.tessera(filepath=scene_path)
    with open(scene_path, encoding="utf-8") as file:
        desc = json.load(file)
    bs.check(desc["render"].get("texture_cache_mb") == 64, "the texture cache exported")
    kinds = sorted(light["type"] for light in desc["lights"])
    bs.check(kinds == ["directional", "environment", "point", "spot"], f"lights {kinds}")
    bs.check(sum(s["type"] in ("quad", "disk") for s in desc["shapes"]) == 2,
             "two emissive area-light shapes")
    bs.check(desc["camera"]["aperture"] > 0.0, "depth of field exported")
    cube_shapes = [s for s in desc["shapes"] if s.get("file", "").endswith("cube.glb")]
    bs.check(len(cube_shapes) == 1, "one shape for the three linked duplicates")
    document = glb_document(os.path.join(directory, cube_shapes[0]["file"]))
    bs.check(len(document["nodes"]) == 3, "the cube mesh is placed by three nodes")
    attributes = document["meshes"][0]["primitives"][0]["attributes"]
    for name in ("POSITION", "NORMAL", "TEXCOORD_0", "TEXCOORD_1", "COLOR_0"):
        bs.check(name in attributes, f"cube attribute {name}")
    bs.check(len(document["meshes"][0]["primitives"]) == 2, "two material slots, two primitives")

    exr = os.path.join(directory, "exported.exr")
    subprocess.run([tessera, "render", scene_path, "-o", exr, "-q"], check=True)
    names, pixels = bs.read_exr(exr)
    rgb = np.stack([pixels[:, :, names.index(c)] for c in "RGB"], axis=-1)
    same = np.array_equal(rgb.view(np.uint32), stored[..., :3].view(np.uint32))
    if not same:
        print("max |difference|", float(np.abs(rgb - stored[..., :3]).max()))
    bs.check(same, "Combined (as stored in the render result) equals `tessera render` of the "
             "exported scene bit for bit")
    # The saved Render Result went through Blender's colour management (last-bit rounding).
    close = np.allclose(rgb, combined[..., :3], rtol=1e-6, atol=1e-7)
    bs.check(close, "the saved Render Result matches to float rounding")


def test_cancel():
    from tessera_blender import engine
    settings = bpy.context.scene.tessera
    settings.samples = 1 << 20
    bs.set_resolution(320, 240, percentage=100)
    start = time.monotonic()
    # Blender's cancel (Esc) arrives as test_break() turning true; here after 2 seconds.
    original = engine.should_stop
    engine.should_stop = lambda render_engine: time.monotonic() - start > 2.0
    try:
        bpy.ops.render.render()
    finally:
        engine.should_stop = original
    run = engine.last_run
    bs.check("cancel_seconds" in run, "the render was cancelled")
    bs.check(run["cancel_seconds"] < 1.0,
             f"the CLI stopped {run['cancel_seconds']:.2f} s after SIGINT (< 1 s)")
    bs.check(run["status"] == 130, f"the CLI exited 130 (got {run['status']})")


def main():
    tessera, directory = bs.arguments()[:2]
    os.makedirs(directory, exist_ok=True)
    bs.enable_addon(tessera)
    build_scene()
    test_render_and_export(tessera, directory)
    test_cancel()
    print("engine_test: all checks passed")


main()
