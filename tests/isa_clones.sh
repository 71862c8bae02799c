#!/usr/bin/env bash
# The hot render loop's two builds (core/isa.h: AVX2 and the baseline x86-64 instruction set,
# picked by the CPU when the program loads) render the same images bit for bit. Both runs go
# through QEMU's user-mode emulator, once as a CPU without AVX (Nehalem) and once as one with
# AVX2 but without FMA (so that glibc's maths functions take their non-FMA code both times and
# only Tessera's clones differ); the emulator's instructions round the same way in both runs,
# whereas the fast reciprocal square root of a real CPU differs from QEMU's in the last bits.
# Each run's --stats-json must name the clones it took, so the comparison cannot pass by both
# runs taking the same one.
#   tests/isa_clones.sh TESSERA    exit 0 if every image matches, 1 if one differs, 77 (skipped)
#                                  without qemu-x86_64 (Debian: qemu-user) or off x86-64
set -euo pipefail
tessera=${1:?usage: isa_clones.sh TESSERA}
root=$(cd "$(dirname "$0")/.." && pwd)
if [ "$(uname -m)" != x86_64 ] || ! command -v qemu-x86_64 >/dev/null; then
  echo "isa-clones: skipped (needs qemu-x86_64 on x86-64: apt-get install qemu-user)"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The Lambert fast path with area and sky lights (cornell-box, room), the general material path
# and its lobes (materials), textures and their footprints (filtering/grazing-plane).
scenes=(cornell-box room materials filtering/grazing-plane)
status=0
for scene in "${scenes[@]}"; do
  tag=${scene//\//-}
  for cpu in Nehalem Haswell,-fma; do
    qemu-x86_64 -cpu "$cpu" "$tessera" render "$root/scenes/$scene.json" \
      -o "$work/$tag-$cpu.exr" --resolution 48x32 --spp 4 --threads 1 --quiet \
      --stats-json "$work/$tag-$cpu.json" 2> >(grep -v "TCG doesn't support" >&2)
  done
  isa() { python3 -c "import json, sys; print(json.load(open(sys.argv[1]))['isa'])" "$1"; }
  base=$(isa "$work/$tag-Nehalem.json") avx2=$(isa "$work/$tag-Haswell,-fma.json")
  if [ "$base" != baseline ] || [ "$avx2" != avx2 ]; then
    echo "isa-clones: $scene: the emulated CPUs ran the clones '$base' and '$avx2'," \
      "not 'baseline' and 'avx2'" >&2
    status=1
    continue
  fi
  a=$(sha256sum <"$work/$tag-Nehalem.exr") b=$(sha256sum <"$work/$tag-Haswell,-fma.exr")
  if [ "$a" != "$b" ]; then
    echo "isa-clones: $scene: the AVX2 build renders a different image" >&2
    status=1
  else
    echo "isa-clones: $scene: the same image from the baseline and the AVX2 build"
  fi
done
exit "$status"
