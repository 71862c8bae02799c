#!/usr/bin/env bash
# A/B comparison of two Tessera binaries on this noisy VM: both render the same scene at the
# same time, pinned to the same core, so they share whatever else the machine is doing; the
# figure is the ratio of their paths per CPU second (--stats-json paths_per_cpu_s), one per
# repetition, and the median. Two copies of one binary give ratios within about 0.3 % of 1.
# Usage: bench/ab-compare.sh BIN_A BIN_B [REPEATS] [SCENE] [SPP]
#   (defaults: 5 repeats, scenes/cornell-box.json, 16 spp at 512x512, max depth 8, 1 thread)
set -euo pipefail
cd "$(dirname "$0")/.."
A=$1; B=$2; REPEATS=${3:-5}; SCENE=${4:-scenes/cornell-box.json}; SPP=${5:-16}
CORE=${CORE:-0}
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
run() {  # $1 = binary, $2 = tag
  taskset -c "$CORE" "$1" render "$SCENE" -o "$OUT/$2.exr" --spp "$SPP" --resolution 512x512 \
    --max-depth 8 --threads 1 --stats-json "$OUT/$2.json" --quiet
}
ratios=()
for r in $(seq "$REPEATS"); do
  run "$A" a & run "$B" b & wait
  line=$(python3 - "$OUT/a.json" "$OUT/b.json" <<'PY'
import json, sys
a, b = (json.load(open(f))["paths_per_cpu_s"] for f in sys.argv[1:3])
print(f"{b / a:.4f} {a:.0f} {b:.0f}")
PY
)
  echo "rep $r: B/A $line  (A, B paths per CPU second)"
  ratios+=("${line%% *}")
done
printf '%s\n' "${ratios[@]}" | sort -g | awk '{a[NR]=$1} END {print "median B/A: " a[int((NR + 1) / 2)]}'
