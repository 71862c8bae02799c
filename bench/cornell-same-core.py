#!/usr/bin/env python3
"""Cornell box, one thread: Tessera against Embree's tutorial path tracer, both running at the
same time on the same core, so that both see the same machine (this VM's speed drifts by up to
+-15 % within minutes, which sequential runs cannot separate from the renderers).

Each renderer's rate is paths per CPU second of its render:
  - Tessera: `paths_per_cpu_s` from --stats-json (render only);
  - the tutorial: 512*512*64 paths over the CPU time of its process (one frame, `--benchmark 0 1`,
    from wait4), minus its start-up, which is estimated on its own from a 1-spp and a 16-spp
    run: startup = (16 cpu(1) - cpu(16)) / 15.
Time-sharing one core halves both wall-clock rates alike and leaves CPU-time rates as they are.
Prints each repetition's ratio and the median.

WHOLE=1: the whole process instead, start-up to written image: each renderer's CPU seconds
(wait4) for the same image, Tessera writing its scene's EXR, the tutorial its PPM; ratio =
tutorial / Tessera; SIZE and SPP (defaults 512, 64) set the image, THREADS (default 1) the
threads of each, which then share the cores CORE names (e.g. CORE=0,1 THREADS=2).

Usage: bench/cornell-same-core.py [REPEATS] [TESSERA_BINARY]   (defaults: 5, build/bin/tessera)
  e.g. WHOLE=1 SIZE=256 SPP=16 bench/cornell-same-core.py 9
"""
import json
import os
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MODELS = "/usr/share/doc/embree3/models"
CORE = os.environ.get("CORE", "0")
WHOLE = os.environ.get("WHOLE") == "1"
THREADS = os.environ.get("THREADS", "1")
SIZE = int(os.environ.get("SIZE", "512"))
SPP = int(os.environ.get("SPP", "64"))
PATHS = SIZE * SIZE * SPP


def start(args, cwd):
    return subprocess.Popen(["taskset", "-c", CORE] + args, cwd=cwd, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)


def wait_cpu(proc):
    _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode != 0:
        sys.exit(f"{proc.args} failed with exit code {proc.returncode}")
    return usage.ru_utime + usage.ru_stime


def pathtracer(spp, output=None):
    frame = ["-o", output] if output else ["--benchmark", "0", "1"]
    return start(["pathtracer", "-c", "cornell_box.ecs", "--size", str(SIZE), str(SIZE), "--spp",
                  str(spp), "--max-path-length", "8", "--threads", THREADS] + frame, MODELS)


def whole_process(repeats, tessera):
    ratios = []
    with tempfile.TemporaryDirectory() as out:
        for r in range(repeats):
            t = start([tessera, "render", "scenes/cornell-box.json", "-o", os.path.join(out, "t.exr"),
                       "--spp", str(SPP), "--resolution", f"{SIZE}x{SIZE}", "--max-depth", "8",
                       "--threads", THREADS, "--quiet"], ROOT)
            p = pathtracer(SPP, os.path.join(out, "p.ppm"))
            p_cpu, t_cpu = wait_cpu(p), wait_cpu(t)
            ratios.append(p_cpu / t_cpu)
            print(f"run {r + 1}: tessera {t_cpu:.3f}, tutorial {p_cpu:.3f} CPU s, "
                  f"ratio {ratios[-1]:.3f}", flush=True)
    print(f"median ratio tutorial / tessera, whole process CPU seconds ({SIZE}^2 x {SPP}, "
          f"{THREADS} thread(s), cores {CORE}): {statistics.median(ratios):.3f}"
          f" (range {min(ratios):.3f}-{max(ratios):.3f})")


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    tessera = sys.argv[2] if len(sys.argv) > 2 else os.path.join(ROOT, "build/bin/tessera")
    if WHOLE:
        return whole_process(repeats, tessera)
    one, sixteen = wait_cpu(pathtracer(1)), wait_cpu(pathtracer(16))
    startup = max(0.0, (16 * one - sixteen) / 15)
    print(f"tutorial start-up: {startup:.3f} CPU s (1 spp: {one:.3f} s, 16 spp: {sixteen:.3f} s)")
    ratios = []
    with tempfile.TemporaryDirectory() as out:
        stats = os.path.join(out, "stats.json")
        for r in range(repeats):
            t = start([tessera, "render", "scenes/cornell-box.json", "-o", os.path.join(out, "t.exr"),
                       "--spp", str(SPP), "--resolution", f"{SIZE}x{SIZE}", "--max-depth", "8",
                       "--threads", "1", "--stats-json", stats, "--quiet"], ROOT)
            p = pathtracer(SPP)
            p_cpu = wait_cpu(p)
            wait_cpu(t)
            t_rate = json.load(open(stats))["paths_per_cpu_s"]
            p_rate = PATHS / (p_cpu - startup)
            ratios.append(t_rate / p_rate)
            print(f"run {r + 1}: tessera {t_rate:.0f}, tutorial {p_rate:.0f} paths per CPU second, "
                  f"ratio {ratios[-1]:.3f}", flush=True)
    print(f"median ratio tessera / tutorial (1 thread, same core): {statistics.median(ratios):.3f}"
          f" (range {min(ratios):.3f}-{max(ratios):.3f})")


if __name__ == "__main__":
    main()
