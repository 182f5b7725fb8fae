#!/usr/bin/env bash
# The browser build's figures (bench/README.md, "The browser build"): bytes, first frame and the
# frame cost at 1,000 robots against asst4-headless, in one run (bench/web_bench.mjs).
# Usage: bench/web_bench.sh [BUILD_DIR [WEB_DIR]] (defaults build, build-web). Needs make web and the
# desktop build's asst4-headless; takes playwright-core from the web test's install
# (BUILD_DIR/web-test, made by ctest -R web_in_chromium). Options for the .mjs via WEB_BENCH_ARGS,
# e.g. WEB_BENCH_ARGS="--crowd=1000 --frames=20 --runs=5 --rounds=3".
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
web=$(cd "${2:-$root/build-web}" && pwd)
work=$build/web-test
[ -d "$work/node_modules/playwright-core" ] || { echo "web_bench: run ctest -R web_in_chromium in $build first (it installs playwright-core)" >&2; exit 1; }
cp "$root/bench/web_bench.mjs" "$work/web_bench.mjs"
echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; load: $(cut -d' ' -f1-3 /proc/loadavg); $(date -u '+%Y-%m-%d %H:%M UTC')"
# shellcheck disable=SC2086
exec node "$work/web_bench.mjs" --web="$web" --headless="$build/asst4-headless" ${WEB_BENCH_ARGS:-}
