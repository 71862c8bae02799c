#!/usr/bin/env bash
# Bake throughput (docs/BENCHMARKS.md, "Baking"): `tessera bake --json` of one shape at 2048^2,
# every map of the list, repeated; prints each run's texels per second per map and the median.
# Usage: bench/bake.sh TESSERA [REPEATS] [SCENE] [SHAPE] [MAPS] [RESOLUTION] [THREADS]
#   (defaults: 3 repeats, scenes/layered.json shape 1 (the mossy block, whose layered material
#   has curvature, AO and vertex-colour masks), ao,albedo,roughness,metallic,normal,cavity,
#   curvature,position,object_normal, 2048, 2 threads; AO at 16 rays)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=$1; REPEATS=${2:-3}; SCENE=${3:-scenes/layered.json}; SHAPE=${4:-1}
MAPS=${5:-ao,albedo,roughness,metallic,normal,cavity,curvature,position,object_normal}
RES=${6:-2048}; THREADS=${7:-2}
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
for r in $(seq "$REPEATS"); do
  "$BIN" bake "$SCENE" --shape "$SHAPE" --maps "$MAPS" --resolution "$RES" --rays 16 \
    --threads "$THREADS" -o "$OUT/maps" --json --quiet > "$OUT/run$r.json"
done
python3 - "$OUT"/run*.json <<'PY'
import json
import statistics
import sys
runs = [json.load(open(f)) for f in sys.argv[1:]]
print(f"{runs[0]['shape']} at {runs[0]['resolution']}^2: {runs[0]['covered_texels']} texels "
      f"covered, {len(runs)} runs")
for i, m in enumerate(runs[0]["maps"]):
    rates = [r["maps"][i]["texels_per_s"] for r in runs]
    runs_text = " ".join(f"{x / 1e6:.2f}" for x in rates)
    print(f"  {m['map']:14s} median {statistics.median(rates) / 1e6:7.2f} M texels/s "
          f"(runs: {runs_text})")
PY
