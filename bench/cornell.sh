#!/usr/bin/env bash
# Cornell box throughput: Tessera vs Embree's tutorial path tracer (Debian's embree-tools), same
# machine, same run. 512x512, 64 spp, max path length 8, point light at (213, 300, 227).
# Prints paths/s of both, their ratio (of the medians, and the median of adjacent pairs), and the
# 1 -> N thread speed-ups.
# Usage: bench/cornell.sh [REPEATS]   (default 3; medians are reported)
set -euo pipefail
source "$(dirname "$0")/cornell-setup.sh" "$@"
NPROC=$(nproc)
PATHS=$((512 * 512 * 64))

median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }

# One-thread runs of both renderers are pinned to the same core (this VM's second core runs
# about 20 % slower than its first; unpinned, a run lands on either). PIN_CORE= disables it.
PIN_CORE=${PIN_CORE-0}
pin() {  # $1 = threads, then the command
  local threads=$1
  shift
  if [ "$threads" = 1 ] && [ -n "$PIN_CORE" ] && command -v taskset >/dev/null; then
    taskset -c "$PIN_CORE" "$@"
  else
    "$@"
  fi
}

tessera_pps() {  # $1 = threads
  pin "$1" "$TESSERA" render scenes/cornell-box.json -o "$OUT/t.exr" --spp 64 --resolution 512x512 --max-depth 8 \
    --threads "$1" --stats-json "$OUT/s.json" --quiet
  python3 -c "import json; print(json.load(open('$OUT/s.json'))['paths_per_s'])"
}

pathtracer_pps() {  # $1 = threads
  # The tutorial renders --spp samples per pixel per frame; --benchmark 1 3 skips one warm-up
  # frame and reports the average frame rate of the next three (render time only, like
  # Tessera's --stats-json, which excludes start-up, BVH build and output).
  local fps
  fps=$(cd "$(dirname "$ECS")" && pin "$1" pathtracer -c "$ECS" --size 512 512 --spp 64 --max-path-length 8 \
      --threads "$1" --benchmark 1 3 2>&1 | awk '/BENCHMARK_RENDER_AVG /{print $2}')
  python3 -c "print($fps * $PATHS)"
}

# Each repetition runs the two renderers back to back at N threads and at one thread, Tessera
# first in odd repetitions and the tutorial first in even ones: this VM's speed drifts by up to
# +-15 % over minutes, so the ratio of each adjacent pair is steadier than a ratio of medians
# taken minutes apart (both are printed).
declare -a T1 TN P1 PN R1 RN
pair() {  # $1 = threads, $2 = repetition; prints "tessera pathtracer"
  local t p
  if (($2 % 2)); then t=$(tessera_pps "$1"); p=$(pathtracer_pps "$1")
  else p=$(pathtracer_pps "$1"); t=$(tessera_pps "$1"); fi
  echo "$t $p"
}
for r in $(seq "$REPEATS"); do
  read -r t p <<<"$(pair "$NPROC" "$r")"
  TN+=("$t"); PN+=("$p"); RN+=("$(python3 -c "print($t / $p)")")
  read -r t p <<<"$(pair 1 "$r")"
  T1+=("$t"); P1+=("$p"); R1+=("$(python3 -c "print($t / $p)")")
  echo "  run $r: ratio $(printf '%.3f' "${R1[-1]}") (1 thread), $(printf '%.3f' "${RN[-1]}") ($NPROC threads)" >&2
done
tn=$(printf '%s\n' "${TN[@]}" | median)
t1=$(printf '%s\n' "${T1[@]}" | median)
pn=$(printf '%s\n' "${PN[@]}" | median)
p1=$(printf '%s\n' "${P1[@]}" | median)
r1=$(printf '%s\n' "${R1[@]}" | median)
rn=$(printf '%s\n' "${RN[@]}" | median)
python3 - "$tn" "$t1" "$pn" "$p1" "$r1" "$rn" "$NPROC" "$REPEATS" <<'PY'
import sys
tn, t1, pn, p1, r1, rn = map(float, sys.argv[1:7])
n, reps = int(sys.argv[7]), sys.argv[8]
print(f"cornell box 512x512, 64 spp, max depth 8, median of {reps} runs")
print(f"  {'':12} {'1 thread':>14} {f'{n} threads':>14} {'speed-up':>9}")
print(f"  {'tessera':12} {t1:14.0f} {tn:14.0f} {tn / t1:9.2f}  paths/s")
print(f"  {'pathtracer':12} {p1:14.0f} {pn:14.0f} {pn / p1:9.2f}  paths/s")
print(f"  ratio tessera / pathtracer, of the medians: {t1 / p1:.2f} (1 thread), {tn / pn:.2f} ({n} threads)")
print(f"  ratio tessera / pathtracer, median of the pairs: {r1:.2f} (1 thread), {rn:.2f} ({n} threads)")
PY
