# Thin wrapper: every target installs what is missing first (scripts/install-deps), then builds.
BUILD ?= build
JOBS ?= 2
BIN := $(BUILD)/apps/forcegrid/forcegrid

.PHONY: deps build demo test test-asan fuzz bench clean format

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

# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer (gcc), in build-asan/.
test-asan: deps
	cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFORCEGRID_SANITIZE=ON -DFORCEGRID_WERROR=OFF
	cmake --build build-asan -j$(JOBS)
	cd build-asan && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp ctest --output-on-failure -j$(JOBS)

# libFuzzer targets (clang) for every reader, FUZZ_SECONDS each (default 60), in build-fuzz/.
FUZZ_SECONDS ?= 60
fuzz: deps
	scripts/install-deps fuzz
	CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFORCEGRID_FUZZ=ON \
	  -DFORCEGRID_TESTS=OFF -DFORCEGRID_WERROR=OFF
	cmake --build build-fuzz -j$(JOBS) --target fuzz_project fuzz_grid_obj fuzz_grid_msh fuzz_csv fuzz_cad_step fuzz_cad_igs
	fuzz/run build-fuzz $(FUZZ_SECONDS)

bench: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DFORCEGRID_BENCH=ON
	cmake --build $(BUILD) -j$(JOBS)
	bench/compare_gmsh --forcegrid $(BIN)
	bench/guided_grid --forcegrid $(BIN)
	bench/compare_frame --forcegrid $(BIN)
	bench/quad_grids --forcegrid $(BIN)
	bench/performance --forcegrid $(BIN)
	$(BUILD)/bench/bench_shell_solve

# Applies the committed style (.clang-format) to every C++ file; `make test` checks it.
format:
	clang-format -i $$(git ls-files '*.cpp' '*.h' | grep -v '^tests/data/')

clean:
	rm -rf $(BUILD) build-asan build-fuzz
