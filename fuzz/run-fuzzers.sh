#!/usr/bin/env bash
# `make fuzz`: builds the fuzz targets with clang's libFuzzer, AddressSanitizer and
# UndefinedBehaviorSanitizer (build-fuzz/), collects the seed corpora (fuzz/make-corpus.sh) and
# runs each target in turn for FUZZ_SECONDS with its dictionary. Inputs that crash, time out or
# exceed the memory bounds are written to build-fuzz/findings/<target>/ and make the run fail;
# add each (minimised: `<target> -minimize_crash=1 -runs=100000 FILE`) to fuzz/regressions/.
# Environment:
#   FUZZ_SECONDS  seconds per target (default 60)
#   FUZZ_TARGETS  targets to run (default: scene_parser obj gltf image)
#   FUZZ_BUILD_DIR (default build-fuzz), FUZZ_ARGS extra libFuzzer arguments, JOBS (build jobs)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${FUZZ_BUILD_DIR:-$root/build-fuzz}"
seconds="${FUZZ_SECONDS:-60}"
targets=(${FUZZ_TARGETS:-scene_parser obj gltf image})
supp="$root/scripts/sanitizers"

export ASAN_OPTIONS="suppressions=$supp/asan.supp:detect_leaks=1"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="suppressions=$supp/ubsan.supp:print_stacktrace=1:halt_on_error=1"

CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DTESSERA_FUZZ=ON -DTESSERA_BUILD_TESTS=OFF -DTESSERA_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j "${JOBS:-$(nproc)}" --target "${targets[@]/%/_fuzz}"
bash "$root/fuzz/make-corpus.sh" "$build/corpus"

# The longest input each target mutates: room for every seed that matters, small enough that
# the known slow inputs (a face of thousands of vertices) stay within the timeout.
declare -A max_len=([scene_parser]=8192 [obj]=16384 [gltf]=65536 [image]=32768)
declare -A dict=([scene_parser]=scene.dict [obj]=obj.dict [gltf]=gltf.dict [image]=image.dict)

status=0
for target in "${targets[@]}"; do
  findings="$build/findings/$target"
  mkdir -p "$findings"
  log="$build/fuzz-$target.log"
  echo "fuzz: $target for ${seconds} s (log: $log)"
  # A bad input is a crash, a sanitizer report, an exception other than the expected one, more
  # than 10 s, or more than 2 GiB (resident or in one allocation).
  if ! "$build/bin/${target}_fuzz" "$build/corpus/$target" -dict="$root/fuzz/${dict[$target]}" \
      -max_len="${max_len[$target]}" -max_total_time="$seconds" -timeout=10 \
      -rss_limit_mb=2048 -malloc_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$findings/" ${FUZZ_ARGS:-} >"$log" 2>&1; then
    status=1
    echo "fuzz: $target: FINDING, see $log and $findings/"
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$log" | sed "s/^/fuzz: $target: /"
done
exit $status
