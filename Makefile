# Front end for the CMake build: install dependencies, configure, build, run (the window if an X
# display answers, else one frame offscreen), test (the suite, then again under AddressSanitizer +
# UBSan), benchmark, fuzz and soak. Relies on GNU make, scripts/install-deps.sh and CMake/CTest;
# CMakeLists.txt is the build.

BUILD ?= build
JOBS ?= 2
ARGS ?=
HEADLESS_SHOT := out/default-scene.png
ASAN_BUILD ?= build-asan
FUZZ_BUILD ?= build-fuzz
WINDOW_ONLY_BUILD ?= build-window-only
WINDOWS_BUILD ?= build-windows
WEB_BUILD ?= build-web
FUZZ_SECONDS ?= 60
FUZZ_TARGETS := fuzz_script fuzz_pose
SOAK_EVENTS ?= 1000000
SOAK_SEED ?= 20240607

.DEFAULT_GOAL := build
.PHONY: deps deps-window deps-headless configure build run clean grader check docs-pictures web

# The targets of the folders an instructor's tree has and a starter's has not: the suite's (test,
# sanitize, window-only, windows-check, fuzz, soak), the benchmarks' and the instructor's (starter,
# grade, grade-all, autograder). Each folder's make.mk says what its targets need.
-include tests/make.mk bench/make.mk grading/instructor/make.mk

deps:
	@scripts/install-deps.sh all
deps-window:
	@scripts/install-deps.sh window
deps-headless:
	@scripts/install-deps.sh headless

# Configure once with the defaults (the window program, and the headless runner where OSMesa is
# installed); later builds let CMake re-run itself when CMakeLists.txt changes.
configure: deps-window
	@if [ ! -f "$(BUILD)/CMakeCache.txt" ]; then \
	  cmake -S . -B "$(BUILD)" -DCMAKE_BUILD_TYPE=Release; \
	fi

# The window program and what it links, nothing else.
build: configure
	cmake --build "$(BUILD)" -j$(JOBS) --target asst4

# The window program needs an X server that answers. With DISPLAY set, ask it with xset or
# xdpyinfo when one of them is installed (otherwise trust DISPLAY); without one, build the
# headless (OSMesa) program and render the default scene with it instead.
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
	scripts/install-deps.sh headless; \
	cmake -S . -B "$(BUILD)" -DASST4_HEADLESS=ON >/dev/null; \
	cmake --build "$(BUILD)" -j$(JOBS) --target asst4-headless; \
	mkdir -p "$(dir $(HEADLESS_SHOT))"; \
	"$(BUILD)/asst4-headless" --screenshot "$(HEADLESS_SHOT)"

# The documents' pictures (docs/*.png), drawn by the headless runner from docs/*-demo.txt.
docs-pictures: configure
	scripts/install-deps.sh headless
	cmake -S . -B "$(BUILD)" -DASST4_HEADLESS=ON >/dev/null
	cmake --build "$(BUILD)" -j$(JOBS) --target asst4-headless
	scripts/docs-pictures.sh "$(BUILD)/asst4-headless" docs

# The app as a WebGL2 page (docs/web.md): $(WEB_BUILD)/asst4.html with its .js, .wasm and
# .data, built with Debian's emscripten from the same CMakeLists.txt (scripts/web-build.sh).
web:
	@scripts/install-deps.sh web
	JOBS=$(JOBS) scripts/web-build.sh "$(WEB_BUILD)"

# ---- the assignment: checks, the starter tree and grading (grading/instructor/grading.md)

# The checks' runner: asst4-headless where OSMesa is installed (CHECK_HEADLESS=auto), else the
# window program replaying each check in a window on DISPLAY (asst4 --script). CHECK_HEADLESS=OFF
# picks the window where OSMesa is there too.
CHECK_HEADLESS ?= auto
grader: deps-headless
	@set -e; headless=$(CHECK_HEADLESS); \
	if [ "$$headless" = auto ]; then \
	  if pkg-config --exists osmesa 2>/dev/null; then headless=ON; else headless=OFF; fi; \
	fi; \
	if [ $$headless = ON ]; then nopkg=OFF; else nopkg=ON; fi; \
	cmake -S . -B "$(BUILD)" -DASST4_HEADLESS=$$headless -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=$$nopkg >/dev/null; \
	if [ $$headless = ON ]; then runner=asst4-headless; else runner=asst4; fi; \
	cmake --build "$(BUILD)" -j$(JOBS) --target asst4-probe asst4-grade asst4-compare $$runner

# The checks against this tree's own build: in a starter tree the public checks with the expected
# files it ships, once the task files' code outside the regions is the starter's (grading/checks/given/:
# the grade compiles the starter's there, so make check stops and names the lines that differ); in
# the instructor's tree (the answers in its regions) all checks, with expected files made by this build. It is the code of whoever
# runs it, so it runs with limits only (--unconfined), as that user.
check: grader
	@program="$(BUILD)/asst4-headless"; runner="--headless $$program"; \
	if ! grep -q '^ASST4_HEADLESS:BOOL=ON' "$(BUILD)/CMakeCache.txt"; then \
	  echo "check: no OSMesa, so the checks replay in the window (asst4 --script) on DISPLAY=$$DISPLAY"; \
	  program="$(BUILD)/asst4"; runner="--headless $$program --display"; \
	fi; \
	if [ -d grading/checks/expected ]; then \
	  changed=""; \
	  for f in $$(cat grading/task-files.txt); do \
	    note=$$(sh grading/checks/given/given-diff.sh grading/checks/given grading/checks/given/$$f $$f $$f) || exit 2; \
	    [ -z "$$note" ] || changed="$$changed$$note\n"; \
	  done; \
	  if [ -n "$$changed" ]; then \
	    printf '%s\n%b' "check: the grade compiles only the code inside the task regions, and the starter's code outside them:" "$$changed" >&2; \
	    echo "check: undo those changes (or move them into a task region), then run make check again" >&2; exit 1; \
	  fi; \
	  signatures=""; [ ! -d grading/checks/signatures ] || signatures="--signatures grading/checks/signatures"; \
	  "$(BUILD)/grading/asst4-grade" --checks grading/checks/public --expected grading/checks/expected $$signatures \
	    $$runner --probe "$(BUILD)/grading/asst4-probe" --out "$(BUILD)/check-report" --unconfined; \
	else \
	  "$(BUILD)/grading/asst4-grade" --checks grading/checks/public --checks grading/instructor/checks/private \
	    --reference "$$program" --expected "$(BUILD)/grade-expected" \
	    $$runner --probe "$(BUILD)/grading/asst4-probe" --out "$(BUILD)/check-report" --unconfined; \
	fi

clean:
	rm -rf "$(BUILD)" "$(ASAN_BUILD)" "$(FUZZ_BUILD)" "$(WINDOW_ONLY_BUILD)" "$(WINDOWS_BUILD)" "$(WEB_BUILD)"
