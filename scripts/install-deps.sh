#!/usr/bin/env bash
# Installs the Debian/Ubuntu packages one use of this project needs, and only those that are
# missing. Usage: install-deps.sh [window|headless|autograder|packer|cross|web|all|windows]  (default:
# all; windows is what `make windows-check` needs, and is not part of all; all includes web). Relies on dpkg-query and
# apt-get (and sudo when not root).
set -euo pipefail

# The window program: compiler, CMake, OpenGL (Mesa), freeglut, GLEW, libpng, and the header-only
# nlohmann_json and CLI11.
WINDOW="build-essential cmake freeglut3-dev libglew-dev libgl1-mesa-dri libpng-dev nlohmann-json3-dev libcli11-dev"
# The headless runner adds OSMesa, found through pkg-config; the grader adds bubblewrap, which
# confines the programs it runs (grading/instructor/grading.md, "Confinement levels"), and lld, the fastest
# linker for a submission's builds (grade.sh falls back to gold, then the default, without it), and
# git, whose list of the tracked files says what the starter, the autograder and the harness get
# (grading/pipeline/files-for.sh) and which applies the tests' patches.
HEADLESS="$WINDOW pkg-config libosmesa6-dev bubblewrap lld git"
# The tests (GoogleTest, valgrind, the real window under Xvfb driven by xdotool, jq for the grader's
# report.json), the benchmarks,
# the sanitizer build and the fuzzers (clang with its runtime), the format check (clang-format).
# The Windows compile check (tests/cross): MinGW-w64's C++ compiler with POSIX threads.
CROSS="g++-mingw-w64-x86-64-posix"
# Grading inside a grading service's container (grading/services/setup.sh): the headless set
# and jq, which turns the grader's report into the service's results file.
AUTOGRADER="$HEADLESS jq"
# make autograder: what packs the grader's zip (git's file list, zip).
PACKER="git zip"
# The browser build (make web, docs/web.md): Debian's emscripten (3.1.6) with the acorn parser its
# JS optimizer loads, and the browser test's Chromium (run headless; nothing downloads a browser).
# The test's DevTools client (playwright-core) comes from the npm registry (tests/web/package.json),
# through npm: Debian's npm package unless the machine's Node.js brings its own.
WEB="emscripten node-acorn chromium"
if ! command -v npm >/dev/null 2>&1; then WEB="$WEB npm"; fi
ALL="$HEADLESS $CROSS $WEB libgtest-dev libbenchmark-dev valgrind clang libclang-rt-14-dev clang-format xvfb xauth xdotool jq zip unzip"
# make windows-check: the MinGW-w64 C compiler besides CROSS, MinGW zlib, what unpacks Debian
# source packages (dpkg-source), Wine (64-bit) and the X server it draws on, and CMake plus the
# header-only libraries, whose headers the cross-build reuses.
WINDOWS="$CROSS cmake make dpkg-dev xz-utils gcc-mingw-w64-x86-64-posix libz-mingw-w64-dev
  wine wine64 xvfb xauth xdotool nlohmann-json3-dev libcli11-dev libgl1-mesa-dri"

case "${1:-all}" in
  window) PACKAGES=$WINDOW ;;
  headless) PACKAGES=$HEADLESS ;;
  autograder) PACKAGES=$AUTOGRADER ;;
  packer) PACKAGES=$PACKER ;;
  cross) PACKAGES=$CROSS ;;
  web) PACKAGES=$WEB ;;
  all) PACKAGES=$ALL ;;
  windows) PACKAGES=$WINDOWS ;;
  *) echo "install-deps: unknown set '$1'; use window, headless, autograder, packer, cross, web, all or windows" >&2; exit 2 ;;
esac

if ! command -v dpkg-query >/dev/null 2>&1; then
  echo "install-deps: dpkg-query not found. This script supports Debian/Ubuntu only;" \
       "install these packages by other means: $PACKAGES (docs/building.md lists them)" >&2
  exit 1
fi

missing=()
for pkg in $PACKAGES; do
  # Status is "install ok installed" only for a fully installed package; removed or
  # half-configured packages count as missing.
  status=$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)
  if [ "$status" != "install ok installed" ]; then
    missing+=("$pkg")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "dependencies (${1:-all}): all present"
  exit 0
fi

echo "dependencies (${1:-all}): installing missing packages: ${missing[*]}"

if [ "$(id -u)" -eq 0 ]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
else
  echo "install-deps: missing packages (${missing[*]}) need root to install, and sudo is" \
       "not available. Run this script as root, or install them:" \
       "apt-get install ${missing[*]}" >&2
  exit 1
fi

${as_root[@]+"${as_root[@]}"} apt-get update
${as_root[@]+"${as_root[@]}"} env DEBIAN_FRONTEND=noninteractive \
  apt-get install -y --no-install-recommends "${missing[@]}"
