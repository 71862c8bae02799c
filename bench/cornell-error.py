#!/usr/bin/env python3
"""Cornell box, time to equal error: Tessera against Embree's tutorial `pathtracer`
(docs/BENCHMARKS.md, "Cornell box: time to equal error").

    python3 bench/cornell-error.py [--resolution 128] [--spp 4,16,64,256]
        [--reference-spp 4096] [--threads 2] [--repeats 3] [--out DIR]

The whole-process comparison at equal spp (bench/cornell-process.sh) times the same number of
samples; the two renderers' samples are not worth the same, though: the tutorial draws
independent random numbers, Tessera's default sampler (padded Owen-scrambled Sobol) stratifies.
What a user waits for is an image of a given noise level, so this script measures each
renderer's RMSE (linear RGB, `oiiotool --diff`) against its own high-spp reference as a
function of the whole process's wall time, and the time each needs to reach the other's errors.

- Tessera's reference is the mean of two renders of half --reference-spp with other seeds than
  the measured renders; its own noise, known from the two halves, is removed from the measured
  errors. The tutorial has no seed option: its renders at fewer spp draw the first of the
  reference's samples, a correlation removed exactly for an unbiased estimator
  (tutorial_reference).
- The tutorial writes its image clamped to [0, 1] and quantised to 8 bits (also in a .pfm),
  which removes the brightest noise (the light's direct reflections exceed 1). Tessera's images
  are clamped and quantised the same way (`oiiotool --clamp`, 8-bit) before their errors are
  measured, so both errors are those of the same displayed image.
- Times are medians of --repeats runs, the renderers alternating run by run.
Standard library only; needs oiiotool (openimageio-tools) and pathtracer (embree-tools).
"""

import argparse
import math
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from textured import rmse, run, time_to_error, without_reference_noise  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ECS = "/usr/share/doc/embree3/models/cornell_box.ecs"


def parse_arguments():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--tessera", default=os.path.join(ROOT, "build", "bin", "tessera"))
    p.add_argument("--resolution", type=int, default=128)
    p.add_argument("--spp", default="4,16,64,256")
    p.add_argument("--reference-spp", type=int, default=4096)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--sampler", default="", help="Tessera --sampler (default: the scene's)")
    p.add_argument("--out", default="")
    return p.parse_args()


def tessera(args, output, spp, seed):
    command = [args.tessera, "render", os.path.join(ROOT, "scenes", "cornell-box.json"), "-o",
               output, "--resolution", "%dx%d" % (args.resolution, args.resolution), "--spp",
               str(spp), "--max-depth", "8", "--threads", str(args.threads), "--seed", str(seed),
               "--quiet"]
    command += ["--sampler", args.sampler] if args.sampler else []
    return run(command, output + ".log", args.threads, "0")


def tutorial(args, output, spp, seed):
    del seed  # the tutorial has none
    command = ["pathtracer", "-c", ECS, "--size", str(args.resolution), str(args.resolution),
               "--spp", str(spp), "--max-path-length", "8", "--threads", str(args.threads),
               "-o", output]
    return run(command, output + ".log", args.threads, "0")


def displayed(path):
    """The image as the tutorial writes it: clamped to [0, 1], 8-bit (Tessera's EXRs)."""
    if not path.endswith(".exr"):
        return path
    out = path[:-4] + "-displayed.png"
    subprocess.run(["oiiotool", path, "--ch", "R,G,B", "--clamp:min=0:max=1", "-d", "uint8",
                    "-o", out], check=True)
    return out


RENDERERS = {"tessera": (tessera, ".exr"), "tutorial": (tutorial, ".pfm")}


def tessera_reference(args):
    """The mean of two renders of half the reference spp (seeds 1000, 1001) and its own noise:
    for independent halves h1, h2 the mean's error variance is E|h1 - h2|^2 / 4, whatever the
    sampler's convergence rate."""
    halves = []
    for seed in (1000, 1001):
        path = os.path.join(args.out, "tessera-reference-%d.exr" % seed)
        tessera(args, path, args.reference_spp // 2, seed)
        halves.append(path)
    path = os.path.join(args.out, "tessera-reference.exr")
    subprocess.run(["oiiotool", halves[0], "--ch", "R,G,B", halves[1], "--ch", "R,G,B", "--add",
                    "--mulc", "0.5", "-d", "float", "-o", path], check=True)
    noise = rmse(displayed(halves[0]), displayed(halves[1])) / 2.0
    return displayed(path), lambda spp, measured: without_reference_noise(measured, noise)


def tutorial_reference(args):
    """One render at the reference spp. Its renders at s spp are the first s of the reference's
    samples per pixel (checked: the errors of 4- and 8-spp images correlate 0.68, the 0.71 of
    nested sample sets), so for an unbiased estimator the measured mean square error is
    sigma^2 / s * (1 - s / R), which gives sigma^2 / s back."""
    path = os.path.join(args.out, "tutorial-reference.pfm")
    tutorial(args, path, args.reference_spp, 0)
    return path, lambda spp, measured: measured / math.sqrt(1.0 - spp / args.reference_spp)


def measure(args):
    """Each renderer's reference, then every spp --repeats times, the renderers alternating."""
    curves = {}
    for name, reference in (("tessera", tessera_reference), ("tutorial", tutorial_reference)):
        path, correct = reference(args)
        curves[name] = {"reference": path, "correct": correct, "points": []}
    for spp in (int(s) for s in args.spp.split(",")):
        times = {name: [] for name in RENDERERS}
        for rep in range(args.repeats):
            order = list(RENDERERS) if rep % 2 == 0 else list(reversed(RENDERERS))
            for name in order:
                render, ext = RENDERERS[name]
                path = os.path.join(args.out, "%s-%d%s" % (name, spp, ext))
                times[name].append(render(args, path, spp, 1))
        for name, (render, ext) in RENDERERS.items():
            path = os.path.join(args.out, "%s-%d%s" % (name, spp, ext))
            measured = rmse(displayed(path), curves[name]["reference"])
            curves[name]["points"].append({
                "spp": spp, "rmse_measured": measured,
                "rmse": curves[name]["correct"](spp, measured),
                "wall_s": statistics.median(t["wall_s"] for t in times[name]),
                "cpu_s": statistics.median(t["cpu_s"] for t in times[name])})
    return curves


def print_table(curves, args):
    print("\nCornell box %d^2, max depth 8, %d threads, whole process, medians of %d"
          % (args.resolution, args.threads, args.repeats))
    print("| renderer | spp | RMSE | wall s | CPU s |\n|---|---:|---:|---:|---:|")
    for name, curve in curves.items():
        for p in curve["points"]:
            print("| %s | %d | %.4f | %.3f | %.3f |"
                  % (name, p["spp"], p["rmse"], p["wall_s"], p["cpu_s"]))
    print("\nTime to reach an RMSE, tutorial / Tessera (>= 1: Tessera is faster; "
          "* = extrapolated):")
    print("| RMSE | Tessera wall s | tutorial wall s | wall ratio | CPU ratio |"
          "\n|---:|---:|---:|---:|---:|")
    targets = sorted({p["rmse"] for c in curves.values() for p in c["points"]}, reverse=True)
    for target in targets:
        tw, te = time_to_error(curves["tessera"]["points"], target, "wall_s")
        pw, pe = time_to_error(curves["tutorial"]["points"], target, "wall_s")
        tc, _ = time_to_error(curves["tessera"]["points"], target, "cpu_s")
        pc, _ = time_to_error(curves["tutorial"]["points"], target, "cpu_s")
        mark = "*" if te or pe else ""
        print("| %.4f | %.3f | %.3f | %.2f%s | %.2f%s |"
              % (target, tw, pw, pw / tw, mark, pc / tc, mark))


def main():
    args = parse_arguments()
    for tool in ("oiiotool", "pathtracer"):
        if not shutil.which(tool):
            sys.exit("%s missing (apt-get install openimageio-tools embree-tools)" % tool)
    if not os.access(args.tessera, os.X_OK):
        sys.exit("build first: %s missing (make build)" % args.tessera)
    args.out = args.out or tempfile.mkdtemp(prefix="cornell-error-")
    os.makedirs(args.out, exist_ok=True)
    load = os.getloadavg()
    curves = measure(args)
    print_table(curves, args)
    print("\n%s, load average before %.1f, after %.1f; images in %s" % (
        time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), load[0], os.getloadavg()[0],
        args.out))


if __name__ == "__main__":
    main()
