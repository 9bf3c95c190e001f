# The two set-up commands of the README. Both install what is missing, then build (Release).
#   make demo   runs the main job on the built-in default scene into runs/default/
#   make test   builds and runs the whole test suite (and the pipeline under ThreadSanitizer)
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: deps configure build demo test test-tsan test-asan fuzz bench clean

deps:
	./scripts/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	./$(BUILD)/app/silo run --out runs/default

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)
	$(MAKE) test-tsan
	$(MAKE) test-asan
	$(MAKE) fuzz

bench: build
	./$(BUILD)/app/silo bench assets/scenes/paper.toml --steps 2000 --threads $(JOBS)

clean:
	rm -rf $(BUILD)

# The threaded pipeline under ThreadSanitizer (only that binary: OpenMP code gives TSan false positives).
test-tsan: deps
	cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSILO_TSAN=ON
	cmake --build build-tsan --target test_app_pipeline -j $(JOBS)
	TSAN_OPTIONS=halt_on_error=1 ./build-tsan/tests/app/test_app_pipeline --gtest_repeat=5

# The sim, analysis and app suites under AddressSanitizer + UndefinedBehaviorSanitizer (issue 15;
# docs/hardening.md): any report fails the test that made it.
# Then the GUI tests under a virtual X server (scripts/run-asan-gui.sh).
ASAN_SUITES = sim_tests silo_analysis_tests test_app_pipeline test_app_store test_app_cli silo test_app_gui test_app_gui_render
test-asan: deps
	cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSILO_ASAN=ON
	cmake --build build-asan --target $(ASAN_SUITES) -j $(JOBS)
	./scripts/run-asan-suites.sh build-asan
	./scripts/run-asan-gui.sh build-asan

# The libFuzzer targets (clang-14), each for FUZZ_SECONDS on its seed corpus (docs/hardening.md).
FUZZ_SECONDS ?= 120
FUZZ_SEED ?= 1
fuzz: deps
	CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSILO_FUZZ=ON -DSILO_BUILD_TESTS=OFF
	cmake --build build-fuzz --target fuzz_scene fuzz_checkpoint fuzz_store -j $(JOBS)
	FUZZ_SEED=$(FUZZ_SEED) ./scripts/run-fuzzers.sh build-fuzz $(FUZZ_SECONDS)
