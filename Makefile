# Thin wrapper around CMake. `make demo` and `make test` install the Debian dependencies first.
BUILD_DIR ?= build
BUILD_TYPE ?= Release
JOBS ?= $(shell nproc)

.PHONY: all deps configure build demo test bench bench-textured format clean sanitize fuzz \
	blender-addon

all: build

deps:
	@bash scripts/install-deps.sh

configure:
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) >/dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

demo: deps build
	$(BUILD_DIR)/bin/tessera render -o tessera-default.exr --preview

test: deps build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

bench: deps build
	bash bench/cornell.sh

# Textured glTF scene (twelve generated 2048^2 maps): throughput, memory and time to equal error
# against Blender Cycles (docs/BENCHMARKS.md, "Textured scene and Cycles"); several minutes.
bench-textured: deps build
	python3 bench/textured.py

format:
	@git ls-files '*.cpp' '*.h' | xargs clang-format -i

clean:
	rm -rf $(BUILD_DIR)

# AddressSanitizer + UBSan build of everything (build-sanitize/) and the CTest suite under it
# (docs/robustness.md, "Sanitizers and fuzzing").
sanitize: deps
	bash scripts/sanitize.sh

# libFuzzer runs of the fuzz targets (build-fuzz/), FUZZ_SECONDS each (default 60).
fuzz: deps
	bash fuzz/run-fuzzers.sh

# The Blender add-on as an installable zip, $(BUILD_DIR)/tessera_blender.zip (docs/blender.md).
blender-addon:
	@python3 scripts/make-blender-addon.py $(BUILD_DIR)/tessera_blender.zip
