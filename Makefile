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

# What `make test` turns on: the suite and the benchmarks (built so that they keep compiling).
TEST_CONFIG := -DBUILD_TESTING=ON -DASST4_BENCH=ON -DASST4_HEADLESS=ON

# The sanitizer suite's settings: any report fails the test that produced it. LeakSanitizer's
# suppressions cover third-party libraries only (tests/sanitizers/lsan.supp).
SANITIZER_ENV := ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitizers/lsan.supp:print_suppressions=0
# The window tests (window_*) use Mesa's GLX driver, which is unloaded at exit, so LeakSanitizer
# cannot name the frames of the driver's own leaks there; they run with ASan's other checks only.
SANITIZER_ENV_WINDOW := $(subst detect_leaks=1,detect_leaks=0,$(SANITIZER_ENV))

.DEFAULT_GOAL := build
.PHONY: deps deps-window deps-headless configure build run test sanitize window-only bench fuzz soak clean \
  grader check starter grade grade-all autograder windows-check docs-pictures web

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

# The one command that proves everything: the suite (with the valgrind run, the short soak, the
# fuzz regressions and the browser build in Chromium), then the same suite built with ASan + UBSan.
test: deps
	cmake -S . -B "$(BUILD)" -DCMAKE_BUILD_TYPE=Release $(TEST_CONFIG) -DASST4_WEB_BUILD="$(abspath $(WEB_BUILD))"
	cmake --build "$(BUILD)" -j$(JOBS)
	$(MAKE) --no-print-directory web
	cd "$(BUILD)" && ctest --output-on-failure -j$(JOBS)
	$(MAKE) --no-print-directory sanitize

# The suite under AddressSanitizer + UndefinedBehaviorSanitizer, in its own build directory.
sanitize: deps
	@if [ ! -f "$(ASAN_BUILD)/CMakeCache.txt" ]; then \
	  cmake -S . -B "$(ASAN_BUILD)" -DASST4_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUILD_TESTING=ON -DASST4_HEADLESS=ON; \
	fi
	cmake --build "$(ASAN_BUILD)" -j$(JOBS)
	cd "$(ASAN_BUILD)" && $(SANITIZER_ENV) ctest --output-on-failure -j$(JOBS) -E '^window_'
	cd "$(ASAN_BUILD)" && $(SANITIZER_ENV_WINDOW) ctest --output-on-failure -R '^window_'

# The window program configured and built as a student without GoogleTest, Google Benchmark or
# OSMesa would: proves that none of them is needed for it. CI (.ci/run) runs it after make test.
window-only: deps-window
	rm -rf "$(WINDOW_ONLY_BUILD)"
	cmake -S . -B "$(WINDOW_ONLY_BUILD)" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF -DASST4_BENCH=OFF \
	  -DASST4_HEADLESS=OFF -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON \
	  -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON
	cmake --build "$(WINDOW_ONLY_BUILD)" -j$(JOBS)
	@test -x "$(WINDOW_ONLY_BUILD)/asst4" && echo "window-only: $(WINDOW_ONLY_BUILD)/asst4 built without GoogleTest, Google Benchmark or OSMesa"

# The window program cross-built for Windows (MinGW-w64) and run under Wine on Xvfb: a click picks,
# s writes a screenshot with both robots, Esc exits 0, and a replayed script does the same
# (scripts/windows-check.sh). The MinGW libraries it builds stay in $(WINDOWS_BUILD) for the next run.
windows-check:
	@scripts/install-deps.sh windows
	JOBS=$(JOBS) scripts/windows-check.sh "$(WINDOWS_BUILD)"

# The reference as a WebGL2 page (docs/web.md): $(WEB_BUILD)/asst4.html with its .js, .wasm and
# .data, built with Debian's emscripten from the same CMakeLists.txt (scripts/web-build.sh).
web:
	@scripts/install-deps.sh web
	JOBS=$(JOBS) scripts/web-build.sh "$(WEB_BUILD)"

bench: deps
	cmake -S . -B "$(BUILD)" -DCMAKE_BUILD_TYPE=Release -DASST4_BENCH=ON -DASST4_HEADLESS=ON
	cmake --build "$(BUILD)" -j$(JOBS) --target asst4-bench
	"$(BUILD)/bench/asst4-bench" $(ARGS)

# libFuzzer targets (clang) for the files the programs read: event scripts and pose files. Each
# runs FUZZ_SECONDS on a working copy of its seed corpus (tests/fuzz/corpus/TARGET, which stays
# small). A crash stops here: add the input it names to tests/fuzz/regressions/TARGET.
fuzz: deps
	@if [ ! -f "$(FUZZ_BUILD)/CMakeCache.txt" ]; then \
	  CC=clang CXX=clang++ cmake -S . -B "$(FUZZ_BUILD)" -DASST4_FUZZ=ON -DASST4_HEADLESS=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo; \
	fi
	cmake --build "$(FUZZ_BUILD)" -j$(JOBS) --target $(FUZZ_TARGETS)
	@set -e; for target in $(FUZZ_TARGETS); do \
	  corpus="$(FUZZ_BUILD)/corpus/$$target"; artifacts="$(FUZZ_BUILD)/artifacts/$$target"; \
	  mkdir -p "$$corpus" "$$artifacts"; cp tests/fuzz/corpus/$$target/* tests/fuzz/regressions/$$target/* "$$corpus"/; \
	  echo "fuzz: $$target for $(FUZZ_SECONDS) s"; \
	  if ! "$(FUZZ_BUILD)/tests/fuzz/$$target" -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=2048 \
	      -print_final_stats=1 -dict=tests/fuzz/$$target.dict -artifact_prefix="$$artifacts/" "$$corpus" \
	      >"$(FUZZ_BUILD)/$$target.log" 2>&1; then \
	    grep -E "ERROR|SUMMARY|contract|Test unit written" "$(FUZZ_BUILD)/$$target.log" || tail -20 "$(FUZZ_BUILD)/$$target.log"; \
	    echo "fuzz: $$target crashed; the input is in $$artifacts (log: $(FUZZ_BUILD)/$$target.log)."; \
	    echo "      Fix the bug, then add the input to tests/fuzz/regressions/$$target/."; \
	    exit 1; \
	  fi; \
	  grep -E "^stat::number_of_executed_units|^stat::new_units_added|^stat::peak_rss_mb" "$(FUZZ_BUILD)/$$target.log" \
	    | sed "s/^/fuzz: $$target: /"; \
	done

# The long soak: SOAK_EVENTS random events (default 10^6) with seed SOAK_SEED through the headless
# runner; `make test` runs 10^4 of them.
soak: deps
	cmake -S . -B "$(BUILD)" -DCMAKE_BUILD_TYPE=Release $(TEST_CONFIG)
	cmake --build "$(BUILD)" -j$(JOBS) --target asst4-soak
	"$(BUILD)/tests/asst4-soak" --events $(SOAK_EVENTS) --seed $(SOAK_SEED)

# ---- the assignment: checks, the starter tree and grading (grading/README.md)
REPORT ?= out/grade/$(notdir $(patsubst %/,%,$(SUBMISSION)))
REPORTS ?= reports
FORMAT ?= gradescope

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
	cmake --build "$(BUILD)" -j$(JOBS) --target asst4-probe asst4-grade $$runner

# The checks against this tree's own build: in a starter tree the public checks with the expected
# files it ships; in the reference tree all checks, with expected files made by this build. It is
# the code of whoever runs it, so it runs with limits only (--unconfined), as that user.
check: grader
	@program="$(BUILD)/asst4-headless"; runner="--headless $$program"; \
	if ! grep -q '^ASST4_HEADLESS:BOOL=ON' "$(BUILD)/CMakeCache.txt"; then \
	  echo "check: no OSMesa, so the checks replay in the window (asst4 --script) on DISPLAY=$$DISPLAY"; \
	  program="$(BUILD)/asst4"; runner="--headless $$program --display"; \
	fi; \
	if [ -d grading/checks/expected ]; then \
	  "$(BUILD)/grading/asst4-grade" --checks grading/checks/public --expected grading/checks/expected \
	    $$runner --probe "$(BUILD)/grading/asst4-probe" --out "$(BUILD)/check-report" --unconfined; \
	else \
	  "$(BUILD)/grading/asst4-grade" --checks grading/checks/public --checks grading/checks/private \
	    --reference "$$program" --expected "$(BUILD)/grade-expected" \
	    $$runner --probe "$(BUILD)/grading/asst4-probe" --out "$(BUILD)/check-report" --unconfined; \
	fi

starter: grader
	@test -n "$(OUT)" || { echo "usage: make starter OUT=DIR"; exit 2; }
	grading/make-starter.sh . "$(OUT)" "$(BUILD)"

grade: grader
	@test -n "$(SUBMISSION)" || { echo "usage: make grade SUBMISSION=DIR [REPORT=DIR]"; exit 2; }
	cmake --build "$(BUILD)" -j$(JOBS) --target asst4-sandbox
	grading/grade.sh . "$(BUILD)" "$(SUBMISSION)" "$(REPORT)"

# Every folder of SUBMISSIONS into REPORTS/NAME/, with REPORTS/scores.csv; folders graded before
# whose files did not change are not graded again (grading/README.md).
grade-all: grader
	@test -n "$(SUBMISSIONS)" || { echo "usage: make grade-all SUBMISSIONS=DIR [REPORTS=DIR]"; exit 2; }
	@scripts/install-deps.sh autograder
	cmake --build "$(BUILD)" -j$(JOBS) --target asst4-sandbox
	grading/grade-all.sh . "$(BUILD)" "$(SUBMISSIONS)" "$(REPORTS)"

# The grader packed for a grading service: FORMAT=gradescope (default) or prairielearn. Needs git,
# tar and zip (scripts/install-deps.sh packer).
autograder:
	@test -n "$(OUT)" || { echo "usage: make autograder OUT=autograder.zip [FORMAT=gradescope|prairielearn]"; exit 2; }
	@scripts/install-deps.sh packer
	grading/make-autograder.sh . "$(OUT)" "$(FORMAT)"

clean:
	rm -rf "$(BUILD)" "$(ASAN_BUILD)" "$(FUZZ_BUILD)" "$(WINDOW_ONLY_BUILD)" "$(WINDOWS_BUILD)" "$(WEB_BUILD)"
