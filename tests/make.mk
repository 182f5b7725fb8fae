# The suite's targets (included by the top Makefile where tests/ is there: a starter tree has no
# tests/, and so none of these targets): make test, sanitize, window-only, windows-check, fuzz, soak.

.PHONY: test sanitize window-only windows-check fuzz soak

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
