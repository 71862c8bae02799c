#!/usr/bin/env bash
# Collects the seed corpus of every fuzz target into OUT/<target>/ (default build-fuzz/corpus):
# the committed seeds (fuzz/corpus/<target>/, written by fuzz/make-seeds.py), the regression
# inputs (fuzz/regressions/<target>/), the example scenes and their assets (scenes/) by format,
# and, for the scene parser, every scene the tests write as a raw string literal (fragments are
# completed with a camera, as the tests do). Existing files in OUT are kept (a fuzzer's corpus
# grows there between runs); collected files are named by content hash, so reruns add nothing.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$root/build-fuzz/corpus}"

# add TARGET FILE...: copies each file under its SHA-1 name (libFuzzer's own naming).
add() {
  local target="$1"
  shift
  mkdir -p "$out/$target"
  local f
  for f in "$@"; do
    [ -f "$f" ] || continue
    cp "$f" "$out/$target/$(sha1sum "$f" | cut -d' ' -f1)"
  done
}

for target in scene_parser obj gltf image; do
  add "$target" "$root/fuzz/corpus/$target"/* "$root/fuzz/regressions/$target"/*
done
mapfile -t scenes < <(find "$root/scenes" -name '*.json')
mapfile -t objs < <(find "$root/scenes" "$root/tests" -name '*.obj')
mapfile -t gltfs < <(find "$root/scenes" "$root/tests" -name '*.gltf' -o -name '*.glb')
mapfile -t images < <(find "$root/scenes" "$root/tests" \( -name '*.png' -o -name '*.exr' \
  -o -name '*.jpg' -o -name '*.hdr' -o -name '*.tx' \) -size -64k)
add scene_parser "${scenes[@]}"
add obj "${objs[@]}"
add gltf "${gltfs[@]}"
add image "${images[@]}"

# Scenes of the tests: raw string literals R"(...)" that are JSON objects or scene fragments.
python3 - "$root" "$out/scene_parser" <<'PY'
import hashlib, pathlib, re, sys
root, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
camera = '"camera": {"position": [0, 1, 4], "look_at": [0, 0, 0], "resolution": [8, 8]}'
count = 0
for source in sorted(root.glob("*/tests/*.cpp")) + sorted(root.glob("tests/*.cpp")):
    for literal in re.findall(r'R"\((.*?)\)"', source.read_text(), re.S):
        text = literal.strip()
        if not text.startswith('{') and not text.startswith('"'):
            continue
        if text.startswith('"'):
            text = "{" + camera + ", " + text + "}"
        data = text.encode()
        (out / hashlib.sha1(data).hexdigest()).write_bytes(data)
        count += 1
print(f"make-corpus: {count} scenes from the tests' sources")
PY
for target in scene_parser obj gltf image; do
  echo "make-corpus: $target: $(find "$out/$target" -type f | wc -l) inputs in $out/$target"
done
