# The two set-up commands of the README. Both install what is missing, then build (Release).
#   make demo   runs the main job on the built-in default scene into runs/default/
#   make test   builds and runs the whole test suite
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: deps configure build demo test bench clean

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

bench: build
	./$(BUILD)/app/silo bench assets/scenes/paper.toml --steps 2000 --threads $(JOBS)

clean:
	rm -rf $(BUILD)
