# The two set-up commands of the README. Both install missing Debian packages first.
BUILD_DIR ?= build
ASAN_BUILD_DIR ?= build-asan
JOBS ?= $(shell nproc)
# `make fuzz`: how long, and which run (input i of a seed is always the same scene text).
FUZZ_SECONDS ?= 600
FUZZ_SEED ?= $(shell date +%s)
# `make bench-peers`: the Mitsuba 3 environment (tools/peers/setup-mitsuba.sh) and the worker
# threads of both renderers (0: all cores).
MAPRAY_PEERS_VENV ?= out/peers-venv
PEERS_THREADS ?= 0
# Any sanitizer report ends the process with an error, so the test or the fuzzer fails. An
# allocation too large to make throws std::bad_alloc as it does without the sanitizers (a
# damaged asset may claim any size), rather than ending the process.
SANITIZER_ENV = ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:allocator_may_return_null=1 \
	UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	LSAN_OPTIONS=suppressions=$(CURDIR)/tools/lsan.supp

.PHONY: deps build build-asan demo test test-asan fuzz bench bench-peers bench-textures microbench \
	bench-scaling clean

deps:
	bash tools/install-deps.sh

build: deps
	cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD_DIR) -j $(JOBS)

demo: build
	$(BUILD_DIR)/mapray render scenes/showcase.toml -o out/showcase/showcase.png
	$(BUILD_DIR)/mapray compare scenes/showcase.toml -o out/showcase
	@echo "image:  out/showcase/showcase.png"
	@echo "report: out/showcase/report.html (metrics in out/showcase/report.json)"

# The whole suite (with a 20 s fuzz run), then the whole suite again under the sanitizers
# (with a 60 s fuzz run).
test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)
	$(MAKE) test-asan

build-asan: deps
	cmake -S . -B $(ASAN_BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Release -DMAPRAY_SANITIZE=ON \
		-DMAPRAY_FUZZ_SECONDS=60
	cmake --build $(ASAN_BUILD_DIR) -j $(JOBS)

test-asan: build-asan
	cd $(ASAN_BUILD_DIR) && $(SANITIZER_ENV) ctest --output-on-failure -j $(JOBS)

# A long fuzz run under the sanitizers; findings land in $(ASAN_BUILD_DIR)/fuzz-long.
fuzz: build-asan
	$(SANITIZER_ENV) $(ASAN_BUILD_DIR)/mapray_fuzz --corpus scenes --seconds $(FUZZ_SECONDS) \
		--seed $(FUZZ_SEED) --findings $(ASAN_BUILD_DIR)/fuzz-long

bench: build
	$(BUILD_DIR)/mapray bench scenes/bench/cornell.toml -o out/bench

# The bench scenes in Mitsuba 3 beside mapray (tools/peers/README.md); results in
# out/peers/mitsuba.json. Needs network access the first time; never part of build or test.
bench-peers: build
	MAPRAY_PEERS_VENV=$(MAPRAY_PEERS_VENV) bash tools/peers/setup-mitsuba.sh
	$(MAPRAY_PEERS_VENV)/bin/python tools/peers/mitsuba_bench.py --threads $(PEERS_THREADS) \
		--mapray $(BUILD_DIR)/mapray

# mapray's texture filters against OpenImageIO's TextureSystem on a mip scene's footprints.
bench-textures: build
	cmake --build $(BUILD_DIR) --target mapray_texture_peers
	mkdir -p out/peers
	$(BUILD_DIR)/mapray_texture_peers -o out/peers/textures.json

# Texture lookups per second (Google Benchmark).
microbench: build
	cmake --build $(BUILD_DIR) --target mapray_microbench
	$(BUILD_DIR)/mapray_microbench

# How frame and visibility-query time grow with triangles, per shadow method (about 10 min).
bench-scaling: build
	/usr/bin/env python3 tools/bench_scaling.py -o out/scaling --mapray $(BUILD_DIR)/mapray

clean:
	rm -rf $(BUILD_DIR) $(ASAN_BUILD_DIR) out
