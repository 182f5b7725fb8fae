#!/usr/bin/env bash
# Installs the Debian/Ubuntu packages one use of this project needs, and only those that are
# missing. Usage: install-deps.sh [window|headless|all]  (default: all). Relies on dpkg-query and
# apt-get (and sudo when not root).
set -euo pipefail

# The window program: compiler, CMake, OpenGL (Mesa), freeglut, GLEW, libpng, and the header-only
# nlohmann_json and CLI11.
WINDOW="build-essential cmake freeglut3-dev libglew-dev libgl1-mesa-dri libpng-dev nlohmann-json3-dev libcli11-dev"
# The headless runner adds OSMesa, found through pkg-config.
HEADLESS="$WINDOW pkg-config libosmesa6-dev"
# The tests (GoogleTest, valgrind, the real window under Xvfb driven by xdotool, jq for the grader's
# report.json), the benchmarks, the sanitizer build and the fuzzers (clang with its runtime).
ALL="$HEADLESS libgtest-dev libbenchmark-dev valgrind clang libclang-rt-14-dev xvfb xauth xdotool jq"

case "${1:-all}" in
  window) PACKAGES=$WINDOW ;;
  headless) PACKAGES=$HEADLESS ;;
  all) PACKAGES=$ALL ;;
  *) echo "install-deps: unknown set '$1'; use window, headless or all" >&2; exit 2 ;;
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
