#!/usr/bin/env bash
# make web: builds the app as a WebGL2 page, build-web/asst4.html with its .js, .wasm and
# .data (the shaders), with Debian's emscripten from the same CMakeLists.txt and the same App,
# scene graph, Drawer, Picker and arcball code as the desktop programs (docs/web.md). zlib and
# libpng, which the screenshot (s) encodes with, are built for WebAssembly here from Debian's
# source packages, as scripts/windows-check.sh builds the MinGW ones. Usage: web-build.sh
# [BUILD_DIR] (default build-web). Relies on scripts/install-deps.sh web and, on the first run
# only, the Debian archive's sources. The libraries built stay in BUILD_DIR/deps for later runs
# (delete that folder to rebuild them).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mkdir -p "${1:-$root/build-web}"
build=$(cd "${1:-$root/build-web}" && pwd)
jobs=${JOBS:-2}
deps=$build/deps  # the install prefix of the WebAssembly libraries (include/, lib/, share/cmake/)
sources=(zlib libpng1.6)

say() { echo "web-build: $*"; }
die() { echo "web-build: $*" >&2; exit 1; }
logged() {
  local log=$1; shift
  if ! "$@" >"$log" 2>&1; then
    tail -40 "$log" >&2
    die "failed: $* (log: $log)"
  fi
}

for tool in emcmake emcc cmake dpkg-source node; do
  command -v "$tool" >/dev/null || die "needs $tool: run scripts/install-deps.sh web"
done
# emcc's JS optimizer loads acorn, which Debian's node-acorn puts in /usr/share/nodejs; a Node.js
# that is not Debian's own does not look there.
[ -d /usr/share/nodejs/acorn ] || die "needs Debian's node-acorn (/usr/share/nodejs/acorn): run scripts/install-deps.sh web"
export NODE_PATH=/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}
# Debian's emscripten keeps its prebuilt system libraries in a frozen cache; nothing is downloaded.

# ---- 1. Debian's sources, through a private sources list and apt state in BUILD_DIR/apt.
source_dir() { find "$build/src" -mindepth 1 -maxdepth 1 -type d -name "$1-[0-9]*" | head -1; }
fetch_sources() {
  local name missing=()
  mkdir -p "$build/src"
  for name in "${sources[@]}"; do [ -n "$(source_dir "$name")" ] || missing+=("$name"); done
  [ ${#missing[@]} -gt 0 ] || return 0
  local apt=$build/apt
  mkdir -p "$apt/state/lists/partial" "$apt/cache/archives/partial"
  # The machine's own Debian archive (its first URI in apt's sources that serves the release's
  # main suite), for the sources of the release it runs.
  local suite archive
  suite=$(. /etc/os-release && echo "${VERSION_CODENAME:-}")
  [ -n "$suite" ] || die "cannot tell the Debian release (VERSION_CODENAME in /etc/os-release)"
  archive=$({ awk '/^URIs:/ {uri=$2} /^Suites:/ {for (i = 2; i <= NF; i++) if ($i == s) print uri}' s="$suite" \
                /etc/apt/sources.list.d/*.sources 2>/dev/null || true
              awk '$1 == "deb" {for (i = 2; i < NF; i++) if ($i ~ /^[a-z]+:\/\//) { if ($(i + 1) == s) print $i; break }}' \
                s="$suite" /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null || true; } | head -1)
  # (either list may be missing: a Debian 12 machine may have only deb822 .sources files)
  [ -n "$archive" ] || die "no Debian archive for $suite in apt's sources (/etc/apt/sources.list*)"
  echo "deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] $archive $suite main" >"$apt/sources.list"
  local options=(-o "Dir::Etc::SourceList=$apt/sources.list" -o Dir::Etc::SourceParts=/dev/null
                 -o "Dir::State=$apt/state" -o "Dir::Cache=$apt/cache" -o "APT::Sandbox::User=$(id -un)")
  say "fetching the Debian sources of ${missing[*]} (private apt state: $apt)"
  logged "$apt/update.log" apt-get "${options[@]}" update
  (cd "$build/src" && logged "$apt/source.log" apt-get "${options[@]}" source "${missing[@]}")
  for name in "${missing[@]}"; do [ -n "$(source_dir "$name")" ] || die "apt-get source $name unpacked nothing"; done
}

# ---- 2. zlib and libpng for WebAssembly, static, into BUILD_DIR/deps; a stamp per library names
# the source it was built from, and a library whose stamp matches is not built again.
built() { [ "$(cat "$deps/.built-$1" 2>/dev/null)" = "$(basename "$(source_dir "$1")")" ]; }
stamp() { basename "$(source_dir "$1")" >"$deps/.built-$1"; }
build_deps() {
  mkdir -p "$deps/include" "$deps/lib"
  local dir
  if ! built zlib; then
    dir=$build/deps-build/zlib; rm -rf "$dir"; mkdir -p "$dir"
    say "building $(basename "$(source_dir zlib)") for WebAssembly"
    # Its CMake build wants the Windows resource file Debian's source drops: the library's C files
    # (those of zlib's own Makefile), compiled and archived directly.
    local src file objects=()
    src=$(source_dir zlib)
    cp "$src/zconf.h.in" "$dir/zconf.h"  # what zlib's configure writes when it changes nothing
    for file in adler32 crc32 deflate infback inffast inflate inftrees trees zutil compress uncompr gzclose gzlib \
                gzread gzwrite; do
      logged "$dir/$file.log" emcc -O2 -DHAVE_UNISTD_H -DHAVE_STDARG_H -I"$dir" -I"$src" -c "$src/$file.c" -o "$dir/$file.o"
      objects+=("$dir/$file.o")
    done
    rm -f "$deps/lib/libz.a"
    logged "$dir/ar.log" emar rcs "$deps/lib/libz.a" "${objects[@]}"
    cp "$src/zlib.h" "$dir/zconf.h" "$deps/include/"
    stamp zlib
  fi
  if ! built libpng1.6; then
    dir=$build/deps-build/libpng1.6; rm -rf "$dir"; mkdir -p "$dir"
    say "building $(basename "$(source_dir libpng1.6)") for WebAssembly"
    logged "$dir/configure.log" emcmake cmake -S "$(source_dir libpng1.6)" -B "$dir" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_INSTALL_PREFIX="$deps" -DPNG_SHARED=OFF -DPNG_STATIC=ON -DPNG_TESTS=OFF -DPNG_EXECUTABLES=OFF \
      -DPNG_HARDWARE_OPTIMIZATIONS=OFF -DZLIB_LIBRARY="$deps/lib/libz.a" -DZLIB_INCLUDE_DIR="$deps/include"
    logged "$dir/build.log" cmake --build "$dir" -j"$jobs"
    logged "$dir/install.log" cmake --install "$dir"
    stamp libpng1.6
  fi
  # nlohmann_json and CLI11 are header-only: Debian's headers and CMake package files, copied into
  # the prefix so that the WebAssembly build sees them without the rest of the host's /usr/include.
  local name versions
  versions=$(dpkg-query -W -f='${Package} ${Version}\n' nlohmann-json3-dev libcli11-dev 2>/dev/null || true)
  [ "$(cat "$deps/.built-headers" 2>/dev/null)" != "$versions" ] || return 0
  for name in nlohmann CLI; do
    [ -d "/usr/include/$name" ] || die "needs /usr/include/$name: run scripts/install-deps.sh window"
    rm -rf "${deps:?}/include/$name"; cp -r "/usr/include/$name" "$deps/include/"
  done
  for name in nlohmann_json CLI11; do
    rm -rf "${deps:?}/share/cmake/$name"; mkdir -p "$deps/share/cmake"; cp -r "/usr/share/cmake/$name" "$deps/share/cmake/"
  done
  echo "$versions" >"$deps/.built-headers"
}

fetch_sources
build_deps

# ---- 3. The page: the project's own CMakeLists.txt, configured with emscripten's toolchain
# (its EMSCRIPTEN branch), target asst4-web.
if [ ! -f "$build/CMakeCache.txt" ] || [ ! -f "$build/Makefile" ]; then  # not configured, or a configure failed
  say "configuring $build with emcmake"
  logged "$build/configure.log" emcmake cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release \
    -DASST4_WEB_DEPS="$deps"
fi
cmake --build "$build" -j"$jobs" --target asst4-web
say "built $build/asst4.html (serve the folder over HTTP: docs/web.md)"
