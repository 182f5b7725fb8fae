# The benchmarks' target (included by the top Makefile where bench/ is there; a starter has none).

.PHONY: bench
bench: deps
	cmake -S . -B "$(BUILD)" -DCMAKE_BUILD_TYPE=Release -DASST4_BENCH=ON -DASST4_HEADLESS=ON
	cmake --build "$(BUILD)" -j$(JOBS) --target asst4-bench
	"$(BUILD)/bench/asst4-bench" $(ARGS)
