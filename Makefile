# The two set-up commands of the README. Both install missing Debian packages first.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)

.PHONY: deps build demo test bench clean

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

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

bench: build
	$(BUILD_DIR)/mapray bench scenes/bench/cornell.toml -o out/bench

clean:
	rm -rf $(BUILD_DIR) out
