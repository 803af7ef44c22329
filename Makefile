# Thin wrapper: every target installs what is missing first (scripts/install-deps), then builds.
BUILD ?= build
JOBS ?= 2
BIN := $(BUILD)/apps/forcegrid/forcegrid

.PHONY: deps build demo test bench clean

deps:
	@scripts/install-deps

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j$(JOBS)

demo: build
	$(BIN) demo --out out/demo

test: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

bench: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DFORCEGRID_BENCH=ON
	cmake --build $(BUILD) -j$(JOBS)
	bench/compare_gmsh --forcegrid $(BIN)
	bench/guided_grid --forcegrid $(BIN)
	bench/compare_frame --forcegrid $(BIN)
	$(BUILD)/bench/bench_shell_solve

clean:
	rm -rf $(BUILD)
