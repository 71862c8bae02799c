#!/usr/bin/env python3
# Image error of the two path samplers (render setting "sampler"): RMSE against a high-spp
# reference rendered with the independent sampler and another seed, for every example scene at
# its own spp (scaled-down resolution), and as a function of spp for a few scenes.
#
#   python3 bench/sampler-error.py [--tessera build/bin/tessera] [--out DIR]
#       [--scale 4] [--reference-spp 1024] [--curve-scenes cornell-box,gltf-showcase]
#
# Prints Markdown tables; the RMSE is over pixels and R, G, B (oiiotool --diff).
import argparse
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
from textured import rmse  # noqa: E402  (oiiotool --diff, R, G, B)
SCENES = ["cornell-box", "room", "outdoor", "sky", "materials", "layered", "displacement",
          "filtering/curved", "filtering/glossy", "filtering/grazing-plane", "filtering/mirror",
          "gltf-showcase"]
SAMPLERS = ["independent", "padded-sobol"]


def scene_settings(name):
    with open(os.path.join(ROOT, "scenes", name + ".json"), encoding="utf-8") as f:
        scene = json.load(f)
    width, height = scene["camera"]["resolution"]
    return width, height, scene.get("render", {}).get("spp", 16)


def render(args, name, spp, sampler, seed, size):
    """Renders a scene once (cached in --out); the EXR's path."""
    out = os.path.join(args.out, "%s-%s-%d-%d.exr" % (name.replace("/", "_"), sampler, spp, seed))
    if not os.path.exists(out):
        subprocess.run([args.tessera, "render", os.path.join(ROOT, "scenes", name + ".json"),
                        "-o", out, "--spp", str(spp), "--seed", str(seed), "--sampler", sampler,
                        "--resolution", "%dx%d" % size, "--threads", str(args.threads),
                        "--quiet"], check=True)
    return out


def reduced_size(args, width, height):
    scale = 1 if width * height <= 200 * 120 else args.scale
    return max(1, width // scale), max(1, height // scale)


def reference(args, name, size, spp):
    ref_spp = max(args.reference_spp, 8 * spp)
    return render(args, name, ref_spp, "independent", 1000, size), ref_spp


def scene_table(args):
    print("| scene | resolution | spp | reference spp | RMSE independent | RMSE padded-sobol "
          "| ratio |")
    print("|---|---|---|---|---|---|---|")
    for name in SCENES:
        width, height, spp = scene_settings(name)
        size = reduced_size(args, width, height)
        ref, ref_spp = reference(args, name, size, spp)
        errors = [rmse(render(args, name, spp, s, 1, size), ref) for s in SAMPLERS]
        print("| %s | %dx%d | %d | %d | %.5f | %.5f | %.3f |" % (
            name, size[0], size[1], spp, ref_spp, errors[0], errors[1], errors[1] / errors[0]))
        sys.stdout.flush()


def curve_table(args):
    levels = [4, 16, 64]
    print("| scene | sampler | " + " | ".join("RMSE %d spp" % s for s in levels) + " |")
    print("|---|---|" + "---|" * len(levels))
    for name in args.curve_scenes.split(","):
        width, height, _ = scene_settings(name)
        size = reduced_size(args, width, height)
        ref, _ = reference(args, name, size, max(levels))
        for sampler in SAMPLERS:
            errors = [rmse(render(args, name, spp, sampler, 1, size), ref) for spp in levels]
            print("| %s | %s | %s |" % (name, sampler, " | ".join("%.5f" % e for e in errors)))
            sys.stdout.flush()


def main():
    parser = argparse.ArgumentParser(description="RMSE of the two path samplers.")
    parser.add_argument("--tessera", default=os.path.join(ROOT, "build", "bin", "tessera"))
    parser.add_argument("--out", default="/tmp/tessera-sampler-error")
    parser.add_argument("--scale", type=int, default=4,
                        help="divide larger scenes' resolution by this")
    parser.add_argument("--reference-spp", type=int, default=1024)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--curve-scenes", default="cornell-box,gltf-showcase")
    parser.add_argument("--only", choices=["scenes", "curves"], default=None)
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    if args.only != "curves":
        scene_table(args)
    if args.only != "scenes":
        curve_table(args)


if __name__ == "__main__":
    main()
