# Shared set-up of the Cornell-box comparisons against Embree's tutorial (cornell.sh,
# cornell-process.sh), sourced by them after `set -euo pipefail`: moves to the repository root,
# takes REPEATS from the caller's first argument (default 3), checks the Tessera binary
# (TESSERA, default build/bin/tessera) and the tutorial `pathtracer`, names the tutorial's
# Cornell box (ECS) and makes OUT, a temporary directory removed on exit. Exits 2 with the fix
# when a tool is missing.
cd "$(dirname "${BASH_SOURCE[0]}")/.."
REPEATS=${1:-3}
TESSERA=${TESSERA:-build/bin/tessera}
ECS=/usr/share/doc/embree3/models/cornell_box.ecs
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
[ -x "$TESSERA" ] || { echo "build first: make build" >&2; exit 2; }
command -v pathtracer >/dev/null || { echo "pathtracer missing: apt-get install embree-tools" >&2; exit 2; }
