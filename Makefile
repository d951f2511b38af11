# The two commands a newcomer needs: `make run` and `make test`. Both install missing Debian packages,
# configure with CMake + Ninja and build; then run renders the default scene, test runs ctest.
BUILD_DIR ?= build
BUILD_TYPE ?= Release
SANITIZE ?= OFF
WERROR ?= $(if $(CI),ON,OFF)
ARGS ?=

.PHONY: all deps configure build run test clean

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

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure --timeout 900 $(if $(CTEST_ARGS),$(CTEST_ARGS),)

clean:
	rm -rf $(BUILD_DIR) out
