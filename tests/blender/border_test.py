# Blender add-on test of render borders (runs inside `blender -b --factory-startup`): a scene
# rendered by the Tessera engine over the whole frame, then with a render border (crop to
# border on and off, a ragged border and one a pixel wide). Cycles renders the same borders as
# the reference for what Blender expects: the result's size, where the border's pixels land in
# the frame and what lies outside it (zero). Checks: the Tessera result has Cycles' size, its
# pixels equal the same pixels of the whole-frame Tessera render bit for bit, the outside of an
# uncropped result equals Cycles' there (all zero), and File > Export writes the same region, so
# `tessera render` of the exported scene equals the border's Combined pass bit for bit.
#
#   blender -b --factory-startup --python-exit-code 1 --python border_test.py -- TESSERA DIR

import os
import subprocess
import sys

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_scene as bs  # noqa: E402

# (name, (min x, max x, min y, max y)): fractions whose products with the frame size are not
# integers, and a border about one pixel wide.
BORDERS = [("ragged", (0.213, 0.771, 0.1, 0.457)),
           ("one-pixel-wide", (0.5, 0.511, 0.3, 0.9))]


def build_scene():
    bs.clear_scene()
    bs.set_resolution(130, 82, percentage=75)  # 97 x 61: odd sizes, not multiples of 16
    red = bs.diffuse_material("red", (0.8, 0.2, 0.2))
    grey = bs.diffuse_material("grey", (0.7, 0.7, 0.7))
    bs.add_mesh_object("floor", bs.plane_mesh("floor", 10), grey)
    bs.add_mesh_object("ball", bs.sphere_mesh("ball", 0.8), red, (0.3, 0.0, 0.8))
    bs.add_mesh_object("box", bs.cube_mesh("box", 0.8), grey, (-1.2, 0.5, 0.4))
    bs.add_light("POINT", "point", 400.0, (2.0, -3.0, 4.0), shadow_soft_size=0.0)
    bs.set_world((0.2, 0.22, 0.25))
    bs.add_camera()
    bpy.context.view_layer.use_pass_z = True
    settings = bpy.context.scene.tessera
    settings.samples = 8
    settings.seed = 5


def render_tessera():
    """(saved Render Result passes, Combined as stored by the engine), both top row first."""
    from tessera_blender import engine
    engine.keep_combined = True
    try:
        passes = bs.render_passes("TESSERA")
    finally:
        engine.keep_combined = False
    return passes, engine.last_run["combined"][::-1]


def set_border(border, crop):
    r = bpy.context.scene.render
    r.use_border = border is not None
    if border is not None:
        r.border_min_x, r.border_max_x, r.border_min_y, r.border_max_y = border
    r.use_crop_to_border = crop


def cycles_reference(border):
    """Cycles' results for the border: (cropped Combined, uncropped Combined); the uncropped
    one's alpha says where the border's pixels land in the frame."""
    scene = bpy.context.scene
    scene.render.engine = "CYCLES"
    bs.configure_cycles(1, 0, 2)
    scene.render.film_transparent = False
    results = []
    for crop in (True, False):
        set_border(border, crop)
        results.append(bs.render_passes("CYCLES")["Combined"])
    return results


def where(uncropped):
    """(rows, columns) slices of the pixels Blender filled in an uncropped border render."""
    filled = np.argwhere(uncropped[..., 3] > 0)
    (y0, x0), (y1, x1) = filled.min(axis=0), filled.max(axis=0)
    return slice(y0, y1 + 1), slice(x0, x1 + 1)


def same_bits(a, b):
    return a.shape == b.shape and np.array_equal(a.view(np.uint32), b.view(np.uint32))


def check_border(name, border, full_stored, tessera, directory):
    cycles_cropped, cycles_uncropped = cycles_reference(border)
    rows, cols = where(cycles_uncropped)
    expected = full_stored[rows, cols]
    print(f"{name}: Cycles puts the border at rows {rows.start}..{rows.stop - 1}, columns "
          f"{cols.start}..{cols.stop - 1} of the frame")
    bs.check(cycles_cropped.shape[:2] == expected.shape[:2], f"{name}: Cycles' crop is that size")
    for crop in (True, False):
        label = f"{name}, crop {'on' if crop else 'off'}"
        set_border(border, crop)
        passes, stored = render_tessera()
        combined = passes["Combined"]
        reference = cycles_cropped if crop else cycles_uncropped
        bs.check(combined.shape == reference.shape,
                 f"{label}: the result is {combined.shape[1]}x{combined.shape[0]} as Cycles'")
        bs.check("Depth" in passes and passes["Depth"].shape[:2] == combined.shape[:2],
                 f"{label}: the Depth pass has the result's size")
        bs.check(same_bits(stored[..., :3], expected[..., :3]),
                 f"{label}: the border's pixels equal the whole-frame Tessera render bit for bit")
        inside = combined if crop else combined[rows, cols]
        bs.check(np.allclose(inside[..., :3], expected[..., :3], rtol=1e-6, atol=1e-7),
                 f"{label}: the saved result holds them where Cycles puts them")
        if not crop:
            outside = np.ones(combined.shape[:2], bool)
            outside[rows, cols] = False
            bs.check(np.array_equal(combined[outside], cycles_uncropped[outside]) and
                     not combined[outside].any(),
                     f"{label}: outside the border the result is zero, as Cycles'")
    # File > Export writes the same region: `tessera render` of it equals the border's pixels.
    scene_path = os.path.join(directory, f"border-{name}.json")
    bpy.ops.export_scene.tessera(filepath=scene_path)
    exr = os.path.join(directory, f"border-{name}.exr")
    subprocess.run([tessera, "render", scene_path, "-o", exr, "-q"], check=True)
    import OpenImageIO as oiio
    spec = oiio.ImageInput.open(exr).spec()
    bs.check((spec.x, spec.y, spec.width, spec.height, spec.full_width, spec.full_height) ==
             (cols.start, rows.start, cols.stop - cols.start, rows.stop - rows.start, 97, 61),
             f"{name}: the exported scene's EXR has the border as data window in the 97x61 frame")
    names, pixels = bs.read_exr(exr)
    rgb = np.stack([pixels[:, :, names.index(c)] for c in "RGB"], axis=-1)
    bs.check(same_bits(rgb, expected[..., :3]),
             f"{name}: `tessera render` of the exported scene equals the border's pixels")


def main():
    tessera, directory = bs.arguments()[:2]
    os.makedirs(directory, exist_ok=True)
    bs.enable_addon(tessera)
    build_scene()
    set_border(None, False)
    full, full_stored = render_tessera()
    bs.check(full["Combined"].shape == (61, 97, 4), "the whole frame is 97x61")
    for name, border in BORDERS:
        check_border(name, border, full_stored, tessera, directory)
    print("border_test: all checks passed")


main()
