# The two set-up commands of the README. Both install what is missing, then build (Release).
#   make demo   runs the main job on the built-in default scene into runs/default/
#   make test   builds and runs the whole test suite (and the pipeline under ThreadSanitizer)
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: deps configure build demo test test-tsan bench clean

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

bench: build
	./$(BUILD)/app/silo bench assets/scenes/paper.toml --steps 2000 --threads $(JOBS)

clean:
	rm -rf $(BUILD)

# The threaded pipeline under ThreadSanitizer (only that binary: OpenMP code gives TSan false positives).
test-tsan: deps
	cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSILO_TSAN=ON
	cmake --build build-tsan --target test_app_pipeline -j $(JOBS)
	TSAN_OPTIONS=halt_on_error=1 ./build-tsan/tests/app/test_app_pipeline --gtest_repeat=5
