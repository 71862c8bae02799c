#!/usr/bin/env bash
# Streamed textures against loaded ones: one SIZE^2 8-bit RGB texture (value noise times a
# checker) on a plane seen from near to the horizon, rendered (a) with the PNG loaded, (b) with
# its linear tiled copy (`tessera texture make-tx`, uint16) loaded, (c) that copy streamed
# through tile caches of several sizes; then (a) and (c) under a memory limit smaller than the
# loaded texture. Prints per run: wall seconds (/usr/bin/time), peak resident MiB, texture load
# and render seconds, texture bytes held and the cache's tiles read, from --stats-json.
# Usage: bench/streaming.sh [SIZE] [SPP]   (default 8192 16; TESSERA=path/to/tessera,
#   THREADS=2, CACHES="64M 16M", LIMIT=256M, OUT=build/bench/streaming)
set -euo pipefail
SIZE=${1:-8192}
SPP=${2:-16}
TESSERA=${TESSERA:-build/bin/tessera}
THREADS=${THREADS:-2}
CACHES=${CACHES:-64M 16M}
LIMIT=${LIMIT:-256M}
OUT=${OUT:-build/bench/streaming}
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
TESSERA=$(cd "$(dirname "$TESSERA")" && pwd)/$(basename "$TESSERA")
command -v oiiotool >/dev/null || { echo "oiiotool missing (openimageio-tools)" >&2; exit 2; }

if [ ! -f "$OUT/tex-$SIZE.png" ]; then
  oiiotool --pattern noise:type=uniform:min=0:max=1 "${SIZE}x${SIZE}" 3 \
    --pattern checker:width=256:height=256:color1=0.1,0.1,0.1:color2=0.9,0.7,0.3 \
    "${SIZE}x${SIZE}" 3 --mul -d uint8 -o "$OUT/tex-$SIZE.png"
fi
if [ ! -f "$OUT/tex-$SIZE.tx" ]; then
  /usr/bin/time -f "make-tx: %e s wall, %M KiB peak" \
    "$TESSERA" texture make-tx "$OUT/tex-$SIZE.png" -o "$OUT/tex-$SIZE.tx"
fi
ls -l "$OUT/tex-$SIZE.png" "$OUT/tex-$SIZE.tx" | awk '{print $5, $9}'

scene() {  # $1 = file, $2 = colour space
  cat >"$OUT/scene-$(basename "$1").json" <<JSON
{
  "camera": {"position": [0, 0.5, 1.5], "look_at": [0, 0, -6], "fov_y": 50,
             "resolution": [320, 192]},
  "render": {"spp": $SPP, "max_depth": 2, "seed": 1},
  "output": {"aovs": ["beauty"]},
  "textures": {"t": {"file": "$1", "color_space": "$2"}},
  "materials": {"m": {"type": "diffuse", "base_color": {"texture": "t", "transform": {"scale": [4, 4]}}}},
  "shapes": [{"type": "quad", "material": "m", "transform": {"scale": 20}}],
  "lights": [{"type": "directional", "direction": [-0.3, -1, -0.2], "irradiance": 3}]
}
JSON
  echo "$OUT/scene-$(basename "$1").json"
}
PNG_SCENE=$(scene "$OUT/tex-$SIZE.png" srgb)
TX_SCENE=$(scene "$OUT/tex-$SIZE.tx" linear)

run() {  # $1 = label, then tessera render arguments
  local label=$1
  shift
  local json="$OUT/$label.json"
  rm -f "$json"
  if /usr/bin/time -f "%e %M" -o "$OUT/time" "$TESSERA" render "$@" --threads "$THREADS" \
    --stats-json "$json" -q -o "$OUT/$label.exr" 2>"$OUT/$label.err"; then
    python3 - "$label" "$OUT/time" "$json" <<'PY'
import json, sys
label, timefile, statsfile = sys.argv[1:]
wall, kib = open(timefile).read().split()[-2:]
s = json.load(open(statsfile))
cache = s.get("texture_cache", {})
print(f"{label:24s} wall {float(wall):6.2f} s  peak {int(kib) / 1024:7.1f} MiB  "
      f"load {s['texture_load_seconds']:5.2f} s  render {s['seconds']:6.2f} s  "
      f"held {s['texture_bytes'] / 2**20:7.1f} MiB  tiles read {cache.get('tiles_read', '-')}")
PY
  else
    echo "$label: failed: $(tail -c 300 "$OUT/$label.err")"
  fi
}

run loaded-png "$PNG_SCENE"
run loaded-tx "$TX_SCENE"
for c in $CACHES; do run "streamed-$c" "$TX_SCENE" --texture-cache "$c"; done
run "loaded-png-limit-$LIMIT" "$PNG_SCENE" --max-memory "$LIMIT"
run "streamed-16M-limit-$LIMIT" "$TX_SCENE" --texture-cache 16M --max-memory "$LIMIT"
for c in $CACHES; do
  echo "loaded-png vs streamed-$c: $(oiiotool "$OUT/loaded-png.exr" "$OUT/streamed-$c.exr" --diff 2>&1 | grep -E 'RMS error' | tr -s ' ')"
done
echo "loaded-tx vs loaded-png: $(oiiotool "$OUT/loaded-png.exr" "$OUT/loaded-tx.exr" --diff 2>&1 | grep -E 'RMS error' | tr -s ' ')"
