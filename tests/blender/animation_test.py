# Blender add-on test of animation rendering (runs inside `blender -b --factory-startup`): an
# object keyframed to move and a light whose power is keyframed, rendered as a three-frame
# animation by the Tessera engine (bpy.ops.render.render(animation=True)). Checks: each frame's
# file is written; each frame's exported scene (kept with TESSERA_BLENDER_KEEP_EXPORT) holds the
# object's transform and the light's power evaluated at that frame; each frame's Combined pass
# equals `tessera render` of that frame's exported scene, and of File > Export after
# frame_set, bit for bit; the seed stays the same on every frame unless Animated Seed is on
# (as Cycles).
#
#   blender -b --factory-startup --python-exit-code 1 --python animation_test.py -- TESSERA DIR

import glob
import json
import math
import os
import shutil
import struct
import subprocess
import sys

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_scene as bs  # noqa: E402

FRAMES = (1, 2, 3)
BALL_X = {1: -1.0, 2: 0.25, 3: 1.5}  # keyframed on every frame: no interpolation in between
POWER = {1: 200.0, 2: 450.0, 3: 800.0}


def build_scene():
    bs.clear_scene()
    bs.set_resolution(64, 40)
    grey = bs.diffuse_material("grey", (0.7, 0.7, 0.7))
    red = bs.diffuse_material("red", (0.8, 0.2, 0.2))
    bs.add_mesh_object("floor", bs.plane_mesh("floor", 10), grey)
    ball = bs.add_mesh_object("ball", bs.sphere_mesh("ball", 0.6), red, (0.0, 0.0, 0.6))
    light = bs.add_light("POINT", "point", 100.0, (2.0, -3.0, 4.0), shadow_soft_size=0.0)
    for frame in FRAMES:
        ball.location.x = BALL_X[frame]
        ball.keyframe_insert("location", index=0, frame=frame)
        light.data.energy = POWER[frame]
        light.data.keyframe_insert("energy", frame=frame)
    bs.set_world((0.1, 0.1, 0.12))
    bs.add_camera()
    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = FRAMES[0], FRAMES[-1]
    scene.tessera.samples = 4
    scene.tessera.seed = 7


def glb_translations(path):
    with open(path, "rb") as file:
        data = file.read()
    length = struct.unpack_from("<I", data, 12)[0]
    nodes = json.loads(data[20:20 + length])["nodes"]
    return [node["matrix"][12:15] for node in nodes]


def exported_ball_and_power(scene_path):
    """(the ball's x in the exported scene, the point light's exported intensity)."""
    with open(scene_path, encoding="utf-8") as file:
        desc = json.load(file)
    directory = os.path.dirname(scene_path)
    ball = [s for s in desc["shapes"] if s.get("file", "").endswith("ball.glb")]
    x = glb_translations(os.path.join(directory, ball[0]["file"]))[0][0]
    point = [light for light in desc["lights"] if light["type"] == "point"]
    return x, point[0]["intensity"][0], desc["render"]["seed"]


def render_animation(directory):
    """Render the animation; return {frame: (Combined as stored, kept scene path)}."""
    from tessera_blender import engine
    frames = {}

    def after_frame(scene, _=None):
        frames[scene.frame_current] = (engine.last_run["combined"][::-1].copy(),
                                       engine.last_run["scene_path"])

    scene = bpy.context.scene
    scene.render.engine = "TESSERA"
    scene.view_settings.view_transform = "Standard"
    settings = scene.render.image_settings
    settings.file_format = "OPEN_EXR"
    settings.color_depth = "32"
    scene.render.filepath = os.path.join(directory, "frame_")
    os.environ["TESSERA_BLENDER_KEEP_EXPORT"] = "1"
    engine.keep_combined = True
    bpy.app.handlers.render_post.append(after_frame)
    try:
        bpy.ops.render.render(animation=True)
    finally:
        bpy.app.handlers.render_post.remove(after_frame)
        engine.keep_combined = False
        del os.environ["TESSERA_BLENDER_KEEP_EXPORT"]
    return frames


def render_rgb(tessera, scene_path, exr):
    subprocess.run([tessera, "render", scene_path, "-o", exr, "-q"], check=True)
    names, pixels = bs.read_exr(exr)
    return np.stack([pixels[:, :, names.index(c)] for c in "RGB"], axis=-1)


def same_bits(a, b):
    return a.shape == b.shape and np.array_equal(a.view(np.uint32), b.view(np.uint32))


def main():
    tessera, directory = bs.arguments()[:2]
    os.makedirs(directory, exist_ok=True)
    for old in glob.glob(os.path.join(directory, "frame_*")):
        os.remove(old)
    bs.enable_addon(tessera)
    build_scene()
    frames = render_animation(directory)
    bs.check(sorted(frames) == list(FRAMES), f"the engine rendered frames {sorted(frames)}")
    images = {}
    seeds = set()
    for frame in FRAMES:
        stored, scene_path = frames[frame]
        path = os.path.join(directory, "frame_%04d.exr" % frame)
        bs.check(os.path.isfile(path), f"frame {frame}: {os.path.basename(path)} written")
        _, saved = bs.read_exr(path)
        bs.check(np.allclose(saved[..., :3], stored[..., :3], rtol=1e-6, atol=1e-7),
                 f"frame {frame}: the file holds the frame's Combined pass")
        x, intensity, seed = exported_ball_and_power(scene_path)
        seeds.add(seed)
        bs.check(abs(x - BALL_X[frame]) < 1e-6, f"frame {frame}: the ball exported at x = {x:.3f}")
        expected = POWER[frame] / (4.0 * math.pi)
        bs.check(abs(intensity - expected) < 1e-4 * expected,
                 f"frame {frame}: the light exported with the frame's power ({intensity:.3f} W/sr)")
        rgb = render_rgb(tessera, scene_path, os.path.join(directory, f"kept-{frame}.exr"))
        bs.check(same_bits(rgb, stored[..., :3]),
                 f"frame {frame}: Combined equals `tessera render` of its exported scene")
        bpy.context.scene.frame_set(frame)
        exported = os.path.join(directory, f"export-{frame}.json")
        bpy.ops.export_scene.tessera(filepath=exported)
        rgb = render_rgb(tessera, exported, os.path.join(directory, f"export-{frame}.exr"))
        bs.check(same_bits(rgb, stored[..., :3]),
                 f"frame {frame}: Combined equals `tessera render` of File > Export at the frame")
        images[frame] = stored
        shutil.rmtree(os.path.dirname(scene_path), ignore_errors=True)
    bs.check(len(seeds) == 1, "the seed is the same on every frame (Animated Seed off)")
    bs.check(not same_bits(images[1], images[3]), "the frames differ")
    bpy.context.scene.tessera.animated_seed = True
    from tessera_blender import scene_export
    animated = set()
    for frame in FRAMES:
        bpy.context.scene.frame_set(frame)
        animated.add(scene_export.render_seed(bpy.context.scene))
    bs.check(len(animated) == 3, "with Animated Seed each frame has its own seed")
    print("animation_test: all checks passed")


main()
