# Blender add-on test against Cycles (runs inside `blender -b --factory-startup`): one diffuse
# scene (a floor and a cube, Lambertian grey 0.8) lit in turn by each light type — point, spot,
# sun, rectangular and disk area lights, a uniform world — rendered by the Tessera engine and by
# Cycles (box filter one pixel wide, no denoising, no clamping, no adaptive sampling, max
# bounces = Tessera's max_depth - 1); the spot also with a radius. The mean colours must agree
# within
#
#     tolerance = MODEL + 4 sqrt(se_tessera^2 + se_cycles^2)      (relative to the mean)
#
# where se is each image mean's standard error, estimated from the variance of horizontally
# adjacent pixel differences (var(a - b) / 2 per pixel, an over-estimate where the image has
# gradients, so the bound is conservative) divided by the pixel count, and MODEL is 2 % (the
# light models coincide: the spots are exported with Tessera's "cycles" falloff, Cycles' cosine
# to the axis times a smoothstep over the blend region). Each case is compared block by block
# too (4 x 4 blocks, block_comparison): every
# surface is Lambertian in both, so there the BSDF models coincide and each block must agree
# within model x its Cycles mean + 4 x the standard error of the difference of its means.
#
#   blender -b --factory-startup --python-exit-code 1 --python cycles_agreement_test.py --
#       TESSERA OUT.json

import json
import math
import os
import sys

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_scene as bs  # noqa: E402

SAMPLES = 64
WIDTH, HEIGHT = 64, 48
MAX_BOUNCES = 8

LIGHTS = {
    "point": (0.02, lambda: bs.add_light("POINT", "light", 400.0, (2.0, -2.0, 4.0),
                                         shadow_soft_size=0.0)),
    # Out of the frame (Cycles shows a sphere light to the camera, Tessera its emissive sphere).
    "point_radius": (0.02, lambda: bs.add_light("POINT", "light", 600.0, (1.5, -6.0, 4.5),
                                                shadow_soft_size=0.6)),
    "spot": (0.02, lambda: bs.add_light("SPOT", "light", 600.0, (1.0, -2.0, 5.0), (0, 0, 0),
                                        spot_size=math.radians(50.0), spot_blend=0.15,
                                        shadow_soft_size=0.0)),
    # A spot with a radius: Tessera's spot disc (radius 0.5, facing the shading point, as in
    # Cycles); out of the frame like the point light with a radius.
    "spot_radius": (0.02, lambda: bs.add_light("SPOT", "light", 600.0, (1.0, -2.0, 5.0),
                                               (0, 0, 0), spot_size=math.radians(50.0),
                                               spot_blend=0.15, shadow_soft_size=0.5)),
    "sun": (0.02, lambda: bs.add_light("SUN", "light", 2.0, (0.0, 0.0, 5.0), (1.0, 2.0, 0.0),
                                       angle=math.radians(2.0))),
    "area_rect": (0.02, lambda: bs.add_light("AREA", "light", 300.0, (0.5, -1.0, 3.0),
                                             (0.0, 0.0, 0.0), shape="RECTANGLE", size=1.5,
                                             size_y=0.75)),
    "area_disk": (0.02, lambda: bs.add_light("AREA", "light", 300.0, (-0.5, -1.0, 3.0),
                                             (0.0, 0.0, 0.0), shape="DISK", size=1.2)),
    "world": (0.02, lambda: bs.set_world((0.4, 0.45, 0.5))),
    # Lens shift (right and down) and clipping: also compared quadrant by quadrant
    # (QUADRANT_CASES).
    "sun_shifted_camera": (0.02, lambda: _shifted_sun(0.3, -0.15)),
    # Clip start cuts the floor's near part and the cube's front, clip end the floor's far part.
    "sun_clipped_camera": (0.02, lambda: _clipped_sun(5.2, 7.5)),
}
# Cases whose 2 x 2 quadrant means are compared too, each against MODEL + 4 x its own standard
# error (a quadrant holds a quarter of the pixels, so twice the image's): a window shifted the
# wrong way shows other parts of the floor and cube in each quadrant.
QUADRANT_CASES = {"sun_shifted_camera", "sun_clipped_camera"}
# Every case is also compared block by block (BLOCKS x BLOCKS blocks of 16 x 12 pixels): the
# floor and cube are Lambertian in both renderers, so the BSDF models coincide everywhere and
# each block must agree within its own model allowance + 4 of its standard errors
# (block_comparison). The allowance is the case's MODEL except where BLOCK_MODEL states more.
BLOCKS = 4
BLOCK_MODEL = {}


def _shifted_sun(shift_x, shift_y):
    bs.add_light("SUN", "light", 2.0, (0.0, 0.0, 5.0), (1.0, 2.0, 0.0), angle=math.radians(2.0))
    bpy.context.scene.camera.data.shift_x = shift_x
    bpy.context.scene.camera.data.shift_y = shift_y


def _clipped_sun(start, end):
    bs.add_light("SUN", "light", 2.0, (0.0, 0.0, 5.0), (1.0, 2.0, 0.0), angle=math.radians(2.0))
    bs.set_world((0.1, 0.12, 0.15))
    bpy.context.scene.camera.data.clip_start = start
    bpy.context.scene.camera.data.clip_end = end


def quadrant_failures(name, model, tessera_image, cycles_image):
    """The quadrants of a QUADRANT_CASES image whose mean differs from Cycles' too much."""
    failed = []
    h, w = tessera_image.shape[:2]
    for qy in range(2):
        for qx in range(2):
            window = (slice(qy * h // 2, (qy + 1) * h // 2), slice(qx * w // 2, (qx + 1) * w // 2))
            t, c = tessera_image[window], cycles_image[window]
            mean_t, mean_c = float(t[..., :3].mean()), float(c[..., :3].mean())
            relative = (mean_t - mean_c) / mean_c
            tolerance = model + 4.0 * math.hypot(standard_error(t), standard_error(c)) / mean_c
            verdict = "ok" if abs(relative) <= tolerance else "FAIL"
            print(f"{verdict}: {name} quadrant {qx},{qy}: Tessera {mean_t:.4f} Cycles "
                  f"{mean_c:.4f} ({100 * relative:+.2f} %, tolerance {100 * tolerance:.2f} %)")
            if verdict != "ok":
                failed.append(f"{name} quadrant {qx},{qy}")
    return failed


def block_comparison(name, model, tessera_image, cycles_image):
    """Per-block means (BLOCKS x BLOCKS) of one case: the failing blocks and the worst block.

    A block passes when |Tessera - Cycles| <= model x Cycles + 4 x the standard error of the
    difference (each image's block standard error from its own adjacent-pixel differences),
    absolute rather than relative so that a black block (the sky of the lights without a
    world) passes only when both are black. The worst block is the one with the largest
    |difference| / its tolerance.
    """
    failed = []
    worst = None
    h, w = tessera_image.shape[:2]
    for by in range(BLOCKS):
        for bx in range(BLOCKS):
            window = (slice(by * h // BLOCKS, (by + 1) * h // BLOCKS),
                      slice(bx * w // BLOCKS, (bx + 1) * w // BLOCKS))
            t, c = tessera_image[window], cycles_image[window]
            mean_t, mean_c = float(t[..., :3].mean()), float(c[..., :3].mean())
            statistical = math.hypot(standard_error(t), standard_error(c))
            tolerance = model * mean_c + 4.0 * statistical + 1e-6
            ratio = abs(mean_t - mean_c) / tolerance
            if worst is None or ratio > worst["ratio"]:
                worst = {"block": [bx, by], "tessera_mean": mean_t, "cycles_mean": mean_c,
                         "relative_difference": (mean_t - mean_c) / mean_c if mean_c > 0 else 0.0,
                         "standard_error": statistical / mean_c if mean_c > 0 else 0.0,
                         "tolerance": tolerance / mean_c if mean_c > 0 else 0.0, "ratio": ratio}
            if ratio > 1.0:
                failed.append(f"{name} block {bx},{by}")
                print(f"FAIL: {name} block {bx},{by}: Tessera {mean_t:.4f} Cycles {mean_c:.4f} "
                      f"(tolerance {tolerance:.4f})")
    print(f"{'ok' if not failed else 'FAIL'}: {name} worst of {BLOCKS}x{BLOCKS} blocks "
          f"{worst['block']}: Tessera {worst['tessera_mean']:.4f} Cycles "
          f"{worst['cycles_mean']:.4f} ({100 * worst['relative_difference']:+.2f} %, tolerance "
          f"{100 * worst['tolerance']:.2f} %, standard error "
          f"{100 * worst['standard_error']:.2f} %)")
    return failed, worst


def check_spot_radius_export(directory):
    """The spot_radius case exports a Tessera spot with the Blender light's radius."""
    path = os.path.join(directory, "spot_radius.json")
    bpy.ops.export_scene.tessera(filepath=path)
    with open(path, encoding="utf-8") as file:
        lights = json.load(file)["lights"]
    if [(light["type"], light.get("radius")) for light in lights] != [("spot", 0.5)]:
        raise AssertionError(f"spot_radius: exported lights {lights}")


def build_scene(light):
    bs.clear_scene()
    bpy.context.scene.world = None
    bs.set_resolution(WIDTH, HEIGHT)
    grey = bs.diffuse_material("grey", (0.8, 0.8, 0.8))
    bs.add_mesh_object("floor", bs.plane_mesh("floor", 8), grey)
    bs.add_mesh_object("cube", bs.cube_mesh("cube", 1.0), grey, (0.3, 0.5, 0.5))
    bs.add_camera((0.0, -5.0, 3.0), (0.0, 0.0, 0.3), lens=30.0)
    light()
    settings = bpy.context.scene.tessera
    settings.samples = SAMPLES
    settings.max_bounces = MAX_BOUNCES
    settings.seed = 1
    bs.configure_cycles(SAMPLES, 1, MAX_BOUNCES)


def standard_error(image):
    """Standard error of the image's mean luminance from adjacent-pixel differences."""
    luminance = image[..., :3].mean(axis=-1)
    differences = luminance[:, 1:] - luminance[:, :-1]
    return math.sqrt(float(np.mean(differences ** 2)) / 2.0 / luminance.size)


def main():
    tessera, report_path = bs.arguments()[:2]
    bs.enable_addon(tessera)
    report = {}
    failures = []
    for name, (model, light) in LIGHTS.items():
        build_scene(light)
        tessera_image = bs.render_passes("TESSERA")["Combined"]
        cycles_image = bs.render_passes("CYCLES")["Combined"]
        if name == "spot_radius":
            check_spot_radius_export(os.path.dirname(os.path.abspath(report_path)))
        mean_t = float(tessera_image[..., :3].mean())
        mean_c = float(cycles_image[..., :3].mean())
        relative = (mean_t - mean_c) / mean_c
        statistical = math.hypot(standard_error(tessera_image),
                                 standard_error(cycles_image)) / mean_c
        tolerance = model + 4.0 * statistical
        report[name] = {"tessera_mean": mean_t, "cycles_mean": mean_c,
                        "relative_difference": relative, "tolerance": tolerance,
                        "standard_error": statistical}
        verdict = "ok" if abs(relative) <= tolerance else "FAIL"
        print(f"{verdict}: {name}: Tessera {mean_t:.4f} Cycles {mean_c:.4f} "
              f"({100 * relative:+.2f} %, tolerance {100 * tolerance:.2f} %, "
              f"standard error {100 * statistical:.2f} %)")
        if verdict != "ok":
            failures.append(name)
        if name in QUADRANT_CASES:
            failures += quadrant_failures(name, model, tessera_image, cycles_image)
        block_failures, report[name]["worst_block"] = block_comparison(
            name, BLOCK_MODEL.get(name, model), tessera_image, cycles_image)
        failures += block_failures
    with open(report_path, "w", encoding="utf-8") as file:
        json.dump(report, file, indent=1)
    if failures:
        raise AssertionError("differs from Cycles: " + ", ".join(failures))
    print("cycles_agreement_test: all light types agree")


main()
