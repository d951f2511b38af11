# The two commands a newcomer needs: `make run` and `make test`. Both install missing Debian packages,
# configure with CMake + Ninja and build; then run renders the default scene, test runs ctest.
BUILD_DIR ?= build
BUILD_TYPE ?= Release
SANITIZE ?= OFF
WERROR ?= $(if $(CI),ON,OFF)
ARGS ?=
# --- reliability (issue 7): `make test` also builds the CPU-only unit tests and the libFuzzer targets with
# clang + ASan+UBSan in $(SANITIZE_BUILD_DIR) and runs them there (ctest labels unit and fuzz, each fuzz
# target for a fixed number of executions from a fixed seed: tests/fuzz/CMakeLists.txt).
# SANITIZE_TESTS=OFF leaves this half out.
SANITIZE_BUILD_DIR ?= build-asan
SANITIZE_TESTS ?= ON

.PHONY: all deps configure build run test clean sanitize-build

all: build

deps:
	@scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) \
	  -DSALAMANDER_SANITIZE=$(SANITIZE) -DSALAMANDER_WERROR=$(WERROR) >/dev/null

build: configure
	@cmake --build $(BUILD_DIR)

run: build
	@scripts/run-default.sh $(BUILD_DIR) $(ARGS)

test: build $(if $(filter ON,$(SANITIZE_TESTS)),sanitize-build)
	@cd $(BUILD_DIR) && ctest --output-on-failure --timeout 900 $(if $(CTEST_ARGS),$(CTEST_ARGS),)
ifeq ($(SANITIZE_TESTS),ON)
	@cd $(SANITIZE_BUILD_DIR) && ctest --output-on-failure --timeout 900 -L 'unit|fuzz'
endif

# --- reliability (issue 7): only the targets the sanitizer half of `make test` runs (no shaders, no GPU tests).
# -gline-tables-only: file:line in sanitizer reports at little build cost.
sanitize-build: deps
	@cmake -S . -B $(SANITIZE_BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang \
	  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS=-gline-tables-only -DSALAMANDER_SANITIZE=ON \
	  -DSALAMANDER_FUZZ=ON >/dev/null
	@cmake --build $(SANITIZE_BUILD_DIR) --target unit_tests fuzz_gltf fuzz_image fuzz_hdr

clean:
	rm -rf $(BUILD_DIR) $(SANITIZE_BUILD_DIR) out
