#!/usr/bin/env bash
# Renders every example scene at low resolution and spp and prints the SHA-256 of each image
# (EXR with the scene's own AOVs, plus the MIP-level/anisotropy PNG of one textured scene).
# A refactoring that must not change any pixel records the hashes before and checks them after.
#
#   scripts/image-hashes.sh record TESSERA [FILE]   write the hashes (default tests/golden/image-hashes.txt)
#   scripts/image-hashes.sh check TESSERA [FILE]    exit 0 if every hash matches, 1 if one differs
#                                                   or is missing, 77 (skipped) on another CPU
#                                                   model, whose fast reciprocal square root
#                                                   differs in the last bits (docs/ARCHITECTURE.md);
#                                                   images a FILE given on the command line does
#                                                   not list (scenes added after it was recorded)
#                                                   are named, not compared; the repository's own
#                                                   file must list every image
set -euo pipefail

mode=${1:?usage: image-hashes.sh record|check TESSERA [FILE]}
tessera=${2:?usage: image-hashes.sh record|check TESSERA [FILE]}
root=$(cd "$(dirname "$0")/.." && pwd)
file=${3:-$root/tests/golden/image-hashes.txt}

scenes=(cornell-box room outdoor sky materials layered displacement
        filtering/curved filtering/glossy filtering/grazing-plane filtering/mirror gltf-showcase
        parallax parallax-displaced parallax-layered texture-set triplanar decals)
cpu=$(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //')
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

hashes() {
  echo "# cpu: $cpu"
  for s in "${scenes[@]}"; do
    local out="$work/${s//\//_}.exr"
    "$tessera" render "$root/scenes/$s.json" -o "$out" --spp 4 --seed 7 --threads 2 \
      --resolution 96x64 --quiet
    echo "$s $(sha256sum "$out" | cut -d' ' -f1)"
  done
  "$tessera" render "$root/scenes/filtering/curved.json" -o "$work/lod.exr" --spp 1 --seed 7 \
    --resolution 96x64 --lod-png "$work/lod.png" --quiet
  echo "lod-png $(sha256sum "$work/lod.png" | cut -d' ' -f1)"
}

case "$mode" in
  record)
    mkdir -p "$(dirname "$file")"
    hashes >"$file"
    echo "image-hashes: recorded $(grep -vc '^#' "$file") images in $file"
    ;;
  check)
    if ! grep -qxF "# cpu: $cpu" "$file"; then
      echo "image-hashes: recorded on '$(sed -n 's/^# cpu: //p' "$file")', this is '$cpu': skipped"
      exit 77
    fi
    hashes >"$work/all.txt"
    : >"$work/now.txt"
    while read -r name hash; do
      if [[ $name == "#" ]] || grep -q "^$name " "$file"; then
        echo "$name $hash" >>"$work/now.txt"
      else
        echo "image-hashes: $name is not in $file: not compared"
        if [[ -z ${3:-} ]]; then
          echo "image-hashes: record it (scripts/image-hashes.sh record TESSERA)" >&2
          exit 1
        fi
      fi
    done <"$work/all.txt"
    if diff -u "$file" "$work/now.txt"; then
      echo "image-hashes: all $(grep -vc '^#' "$file") images bit-identical"
    else
      echo "image-hashes: images differ from $file"
      exit 1
    fi
    ;;
  *)
    echo "usage: image-hashes.sh record|check TESSERA [FILE]" >&2
    exit 2
    ;;
esac
