#!/usr/bin/env bash
# Installs the Debian/Ubuntu packages this project needs to build, test and run, but
# only those that are missing. Relies on dpkg-query and apt-get (and sudo when not root).
set -euo pipefail

# Everything the build, the tests (headless OSMesa and Xvfb), the benchmarks and the
# sanitizer/valgrind runs use. Keep this the only list.
PACKAGES="build-essential cmake pkg-config freeglut3-dev libglew-dev libosmesa6-dev \
libgl1-mesa-dri libpng-dev libgtest-dev libbenchmark-dev nlohmann-json3-dev libcli11-dev \
valgrind clang libclang-rt-14-dev xvfb xauth xdotool"

if ! command -v dpkg-query >/dev/null 2>&1; then
  echo "install-deps: dpkg-query not found. This script supports Debian/Ubuntu only;" \
       "install these packages by other means: $PACKAGES" >&2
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
  echo "dependencies: all present"
  exit 0
fi

echo "dependencies: installing missing packages: ${missing[*]}"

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
