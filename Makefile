# Convenience front end for the CMake build: install dependencies, configure, build,
# run (window if an X display answers, else offscreen), test and benchmark.
# Relies on GNU make, scripts/install-deps.sh and CMake/CTest; CMakeLists.txt is the build.

BUILD ?= build
JOBS ?= 2
ARGS ?=
HEADLESS_SHOT := out/default-scene.png

.DEFAULT_GOAL := build
.PHONY: deps configure build run test bench fuzz clean

deps:
	@scripts/install-deps.sh

# Configure once; later builds let CMake re-run itself when CMakeLists.txt changes.
# (Depends on deps so that cmake exists, also under make -j.)
configure: deps
	@if [ ! -f "$(BUILD)/CMakeCache.txt" ]; then \
	  cmake -S . -B "$(BUILD)" -DCMAKE_BUILD_TYPE=Release; \
	fi

build: deps configure
	cmake --build "$(BUILD)" -j$(JOBS)

# The window program needs an X server that answers. With DISPLAY set, ask it with
# xset or xdpyinfo when one of them is installed (otherwise trust DISPLAY); without
# one, render the default scene with the headless (OSMesa) program instead.
run: build
	@set -e; reason=""; \
	if [ -z "$$DISPLAY" ]; then \
	  reason="DISPLAY is not set"; \
	elif command -v xset >/dev/null 2>&1; then \
	  xset q >/dev/null 2>&1 || reason="no X server answers on DISPLAY=$$DISPLAY"; \
	elif command -v xdpyinfo >/dev/null 2>&1; then \
	  xdpyinfo >/dev/null 2>&1 || reason="no X server answers on DISPLAY=$$DISPLAY"; \
	fi; \
	if [ -z "$$reason" ]; then \
	  exec "$(BUILD)/asst4" $(ARGS); \
	fi; \
	echo "No display available ($$reason): rendering the default scene offscreen instead."; \
	mkdir -p "$(dir $(HEADLESS_SHOT))"; \
	"$(BUILD)/asst4-headless" --screenshot "$(HEADLESS_SHOT)"; \
	echo "Wrote $(HEADLESS_SHOT)"

test: build
	cd "$(BUILD)" && ctest --output-on-failure -j$(JOBS)

bench: build
	"$(BUILD)/bench/asst4-bench" $(ARGS)

fuzz:
	@echo "fuzz targets: see issue 7"

clean:
	rm -rf "$(BUILD)"
