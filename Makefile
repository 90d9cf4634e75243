# Facet's front door. `make run` renders the default scene; `make test` builds and runs every test.
# PRESET selects a CMake preset from CMakePresets.json: release (default), debug, asan, tsan.

MAKEFLAGS += --no-print-directory

PRESET ?= release
BUILD  := build/$(PRESET)
JOBS   ?= $(shell nproc 2>/dev/null || echo 2)
WERROR ?= OFF
FACET  := $(BUILD)/apps/facet/facet

.PHONY: all deps configure build run test bench format format-check update-goldens clean

all: build

deps:
	@scripts/deps.sh

configure: deps
	@cmake --preset $(PRESET) -DFACET_WERROR=$(WERROR) >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# Builds the CLI and the drop-in GL and GLUT libraries (and the libraries they link), not the
# tests and benchmarks.
run: configure
	@cmake --build $(BUILD) -j $(JOBS) --target facet facet_dropin
	@mkdir -p out
	@$(FACET) render -o out/default.png --msaa 4

test: build
	@ctest --preset $(PRESET) -j $(JOBS)

bench: build
	@$(BUILD)/bench/facet_bench
	@$(BUILD)/bench/facet_clip_bench
	@$(BUILD)/bench/facet_raster_bench

format: deps
	@git ls-files --cached --others --exclude-standard '*.cpp' '*.hpp' | xargs clang-format -i

format-check: deps
	@git ls-files --cached --others --exclude-standard '*.cpp' '*.hpp' | xargs clang-format --dry-run -Werror

# Rewrites tests/golden/ from the current renderer; review the images before committing them.
update-goldens: build
	@FACET_UPDATE_GOLDENS=1 ctest --preset $(PRESET) -R Golden -j $(JOBS)

clean:
	@rm -rf build out
