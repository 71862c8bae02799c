#!/usr/bin/env bash
# Whole-process Cornell box: what a user waits for, start-up to written image. Tessera
# (`tessera render scenes/cornell-box.json`, its EXR with the scene's AOVs) against Embree's
# tutorial `pathtracer` (Debian's embree-tools, `-o` renders one frame and writes it), the same
# scene and camera, max path length 8, at 256x256 x 16 spp and 512x512 x 64 spp, 1 and 2
# threads. Each process is timed by /usr/bin/time (wall, user + sys CPU); the two renderers
# alternate run by run (Tessera first in odd repetitions, the tutorial first in even ones).
# Prints per configuration the medians and the ratios tutorial / Tessera (>= 1: Tessera is
# faster), plus Tessera's render-only seconds (--stats-json) for the share of start-up.
# Usage: bench/cornell-process.sh [REPEATS]   (default 3)
#   e.g. CONFIGS="256 16 1;256 16 2" bench/cornell-process.sh 5; TESSERA=path/to/tessera;
#   TESSERA_ARGS="--sampler independent" (extra render options; the tutorial's estimator draws
#   independent random numbers, Tessera's default sampler does not);
#   OUTPUT=beauty (Tessera writes only the beauty, as the tutorial writes only its RGB image:
#   the scene's copy with output.aovs = ["beauty"]; default: the scene's four layers)
set -euo pipefail
source "$(dirname "$0")/cornell-setup.sh" "$@"
[ -x /usr/bin/time ] || { echo "/usr/bin/time missing: apt-get install time" >&2; exit 2; }

# One-thread runs are pinned to one core, as in bench/cornell.sh (this VM's cores differ in
# speed); PIN_CORE= disables it.
PIN_CORE=${PIN_CORE-0}
timed() {  # $1 = result file, $2 = threads, then the command; appends "wall cpu" to the file
  local f=$1 threads=$2
  shift 2
  local prefix=()
  if [ "$threads" = 1 ] && [ -n "$PIN_CORE" ] && command -v taskset >/dev/null; then
    prefix=(taskset -c "$PIN_CORE")
  fi
  /usr/bin/time -f "%e %U %S" -o "$OUT/time" "${prefix[@]}" "$@" >/dev/null 2>&1
  awk '{printf "%s %.3f\n", $1, $2 + $3}' "$OUT/time" >>"$f"
}

SCENE=scenes/cornell-box.json
if [ "${OUTPUT:-}" = beauty ]; then
  SCENE=$OUT/cornell-box-beauty.json
  python3 - scenes/cornell-box.json "$SCENE" <<'PY'
import json, sys
scene = json.load(open(sys.argv[1]))
scene["output"]["aovs"] = ["beauty"]
json.dump(scene, open(sys.argv[2], "w"), indent=1)
PY
fi

run_tessera() {  # $1 = size, $2 = spp, $3 = threads, $4 = tag
  timed "$OUT/$4.tessera" "$3" "$TESSERA" render "$SCENE" -o "$OUT/t.exr" \
    --resolution "$1x$1" --spp "$2" --max-depth 8 --threads "$3" --quiet \
    --stats-json "$OUT/s.json" ${TESSERA_ARGS:-}
  python3 -c "import json; print(json.load(open('$OUT/s.json'))['seconds'])" >>"$OUT/$4.render"
}

run_tutorial() {  # $1 = size, $2 = spp, $3 = threads, $4 = tag
  local log="$OUT/$4.tutorial"
  (cd "$(dirname "$ECS")" && timed "$log" "$3" pathtracer -c "$ECS" --size "$1" "$1" \
    --spp "$2" --max-path-length 8 --threads "$3" -o "$OUT/p.ppm")
}

# CONFIGS="SIZE SPP THREADS;..." overrides the four configurations.
IFS=';' read -r -a CONFIGS <<<"${CONFIGS:-256 16 1;256 16 2;512 64 1;512 64 2}"
for r in $(seq "$REPEATS"); do
  for c in "${CONFIGS[@]}"; do
    read -r size spp threads <<<"$c"
    tag="${size}_${spp}_${threads}"
    if ((r % 2)); then
      run_tessera "$size" "$spp" "$threads" "$tag"; run_tutorial "$size" "$spp" "$threads" "$tag"
    else
      run_tutorial "$size" "$spp" "$threads" "$tag"; run_tessera "$size" "$spp" "$threads" "$tag"
    fi
  done
  echo "  repetition $r of $REPEATS done" >&2
done

python3 - "$OUT" "$REPEATS" "${CONFIGS[@]}" <<'PY'
import os, statistics, sys
out, reps, configs = sys.argv[1], sys.argv[2], sys.argv[3:]
def rows(path):
    return [list(map(float, line.split())) for line in open(path)]
print(f"cornell box, whole process (start-up to written image), max depth 8, median of {reps} runs"
      f", Tessera writing {'the beauty only' if os.environ.get('OUTPUT') == 'beauty' else 'the scene layers'}")
print(f"  {'size x spp, threads':22} {'tessera wall':>12} {'tutorial':>9} {'ratio':>6}"
      f" {'tessera cpu':>12} {'tutorial':>9} {'ratio':>6} {'tessera render':>15}")
for c in configs:
    size, spp, threads = c.split()
    tag = f"{size}_{spp}_{threads}"
    t, p = rows(f"{out}/{tag}.tessera"), rows(f"{out}/{tag}.tutorial")
    render = statistics.median(float(x) for x in open(f"{out}/{tag}.render"))
    tw, pw = statistics.median(r[0] for r in t), statistics.median(r[0] for r in p)
    tc, pc = statistics.median(r[1] for r in t), statistics.median(r[1] for r in p)
    label = f"{size}^2 x {spp}, {threads}"
    print(f"  {label:22} {tw:11.2f}s {pw:8.2f}s {pw / tw:6.2f} {tc:11.2f}s {pc:8.2f}s"
          f" {pc / tc:6.2f} {render:14.2f}s")
print("  ratio = tutorial / tessera (>= 1: tessera is faster); seconds are medians")
PY
