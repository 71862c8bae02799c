#!/usr/bin/env bash
# The cost of splitting a frame: one `tessera render` against N partial renders
# (--sample-part K/N or --region-part K/N) run at the same time on this machine, as a farm's
# nodes would, plus `tessera merge`, for N = 1, 2, 4. Prints wall seconds per repetition and the
# medians as JSON lines. Each part uses all cores (--threads 0), so on a 2-core machine N > 1
# parts share the cores: the figure is the overhead of splitting (scene load and BVH per part,
# partial EXR write and read, merge), not a speed-up; every merged image is checked bit-identical
# to the single render. With a Slurm cluster use scripts/slurm/tessera-farm.sh instead.
#   bench/farm.sh TESSERA [SCENE] [SPP] [RESOLUTION] [REPEATS] [SPLIT]
#   (defaults: scenes/cornell-box.json, 64 spp, 256x256, 3 repeats, samples)
set -euo pipefail
cd "$(dirname "$0")/.."
T=$(realpath "${1:?usage: bench/farm.sh TESSERA [SCENE] [SPP] [RESOLUTION] [REPEATS] [SPLIT]}")
SCENE=${2:-scenes/cornell-box.json}; SPP=${3:-64}; RES=${4:-256x256}; REPEATS=${5:-3}
SPLIT=${6:-samples}
case "$SPLIT" in samples) PART=--sample-part ;; regions) PART=--region-part ;;
  *) echo "split: samples or regions" >&2; exit 2 ;; esac
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
now() { date +%s.%N; }
render=("$T" render "$SCENE" --spp "$SPP" --resolution "$RES" -q)

median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print a[int((NR + 1) / 2)]}'; }
single=()
declare -A farm merge
for r in $(seq "$REPEATS"); do
  t0=$(now); "${render[@]}" -o "$OUT/single.exr"; t1=$(now)
  single+=("$(echo "$t1 - $t0" | bc)")
  for n in 1 2 4; do
    rm -f "$OUT"/part-*.exr
    t0=$(now)
    for k in $(seq 0 $((n - 1))); do "${render[@]}" "$PART" "$k/$n" -o "$OUT/part-$k.exr" & done
    wait
    t1=$(now)
    "$T" merge "$OUT"/part-*.exr -o "$OUT/merged.exr" -q
    t2=$(now)
    cmp -s "$OUT/merged.exr" "$OUT/single.exr" || { echo "N=$n: merged image differs" >&2; exit 1; }
    farm[$n]+="$(echo "$t2 - $t0" | bc) "
    merge[$n]+="$(echo "$t2 - $t1" | bc) "
    echo "rep $r N=$n: parts + merge $(echo "$t2 - $t0" | bc) s (merge $(echo "$t2 - $t1" | bc) s)," \
      "single ${single[-1]} s" >&2
  done
done
s=$(median "${single[@]}")
echo "{\"scene\": \"$SCENE\", \"spp\": $SPP, \"resolution\": \"$RES\", \"split\": \"$SPLIT\", \"single_s\": $s}"
for n in 1 2 4; do
  # shellcheck disable=SC2086  # the lists of figures split into arguments
  f=$(median ${farm[$n]})
  # shellcheck disable=SC2086
  m=$(median ${merge[$n]})
  echo "{\"parts\": $n, \"farm_s\": $f, \"merge_s\": $m, \"farm_over_single\": $(echo "scale=3; $f / $s" | bc)}"
done
