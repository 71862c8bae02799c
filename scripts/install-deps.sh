#!/usr/bin/env bash
# Installs the Debian packages Tessera needs to build, test and benchmark.
# Non-interactive and idempotent: when every package is already installed it only checks and exits.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config
  libembree-dev embree-tools
  libopenimageio-dev openimageio-tools
  libopenexr-dev libimath-dev
  # libpng: the texturing library reads PNG textures with it directly.
  libpng-dev
  libosd-dev
  libtinygltf-dev libtinyobjloader-dev
  libglm-dev nlohmann-json3-dev libtbb-dev
  libgtest-dev libbenchmark-dev
  # The peer test against Blender Cycles (tests/peer_cycles): Blender and the numpy its glTF
  # importer needs.
  blender python3-numpy
  # The Blender add-on (plugins/blender) reads Tessera's multi-layer EXR with OpenImageIO's
  # Python module, which Debian's Blender (running the system Python) can import.
  python3-openimageio
  # clang and its runtimes (libFuzzer, the sanitizers: only a Recommends of clang, which
  # --no-install-recommends skips) for `make fuzz` (fuzz/); `make sanitize` uses the default
  # compiler.
  clang libclang-rt-14-dev
  # The farm workflow (scripts/slurm/tessera-farm.sh) and its test (tests/slurm, label slurm),
  # which brings up a single-node Slurm on this machine.
  slurm-wlm munge
  # QEMU's user-mode emulator: tests/isa_clones.sh renders on an emulated CPU with AVX2 and one
  # without, so that both builds of the hot render loop (core/isa.h) are checked on any machine.
  qemu-user
)

missing=()
for pkg in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
