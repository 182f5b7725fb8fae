#!/usr/bin/env bash
# make windows-check: cross-builds the window program for Windows (asst4.exe, MinGW-w64) against
# MinGW builds of freeglut, GLEW and libpng made here from Debian's source packages (zlib is
# Debian's libz-mingw-w64-dev), then runs it under Wine on Xvfb driven by real X events: a click
# picks a part, s writes a screenshot that shows both robots, Esc exits 0; then the same through a
# replayed script (asst4.exe --script). Usage: windows-check.sh [BUILD_DIR] (default build-windows).
# Relies on scripts/install-deps.sh windows, network access to the Debian archive (first run only)
# and scripts/cmake/mingw-w64.cmake. Everything it makes stays in BUILD_DIR; the dependencies built there
# are reused by later runs (delete BUILD_DIR/deps to rebuild them).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mkdir -p "${1:-$root/build-windows}"
build=$(cd "${1:-$root/build-windows}" && pwd)
jobs=${JOBS:-2}
triplet=x86_64-w64-mingw32
sysroot=/usr/$triplet
toolchain=$root/scripts/cmake/mingw-w64.cmake
deps=$build/deps  # the install prefix of the MinGW libraries (include/, lib/, share/cmake/)
# The Debian source packages, by source name. Their versions are the archive's current ones.
sources=(freeglut glew libpng1.6)

say() { echo "windows-check: $*"; }
die() { echo "windows-check: $*" >&2; exit 1; }
# Runs a build step with its output in LOG; on failure shows the end of the log.
logged() {
  local log=$1; shift
  if ! "$@" >"$log" 2>&1; then
    tail -40 "$log" >&2
    die "failed: $* (log: $log)"
  fi
}

for tool in cmake dpkg-source $triplet-gcc-posix $triplet-g++-posix Xvfb xdotool; do
  command -v "$tool" >/dev/null || die "needs $tool: run scripts/install-deps.sh windows"
done
[ -f "$sysroot/lib/libz.a" ] || die "needs MinGW zlib ($sysroot/lib/libz.a): run scripts/install-deps.sh windows"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

# ---- 1. Debian's sources, through a private sources list and apt state in BUILD_DIR/apt, so
# that the system's apt configuration and package lists are left as they are.
source_dir() { find "$build/src" -mindepth 1 -maxdepth 1 -type d -name "$1-[0-9]*" | head -1; }
fetch_sources() {
  local name missing=()
  mkdir -p "$build/src"
  for name in "${sources[@]}"; do [ -n "$(source_dir "$name")" ] || missing+=("$name"); done
  [ ${#missing[@]} -gt 0 ] || return 0
  local apt=$build/apt
  mkdir -p "$apt/state/lists/partial" "$apt/cache/archives/partial"
  echo "deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] http://deb.debian.org/debian bookworm main" \
    >"$apt/sources.list"
  local options=(-o "Dir::Etc::SourceList=$apt/sources.list" -o Dir::Etc::SourceParts=/dev/null
                 -o "Dir::State=$apt/state" -o "Dir::Cache=$apt/cache" -o "APT::Sandbox::User=$(id -un)")
  say "fetching the Debian sources of ${missing[*]} (private apt state: $apt)"
  logged "$apt/update.log" apt-get "${options[@]}" update
  # apt-get source checks each file against the signed index, then unpacks it with dpkg-source
  # (Debian's patches applied).
  (cd "$build/src" && logged "$apt/source.log" apt-get "${options[@]}" source "${missing[@]}")
  for name in "${missing[@]}"; do [ -n "$(source_dir "$name")" ] || die "apt-get source $name unpacked nothing"; done
}

# ---- 2. The MinGW libraries, static, installed into BUILD_DIR/deps. A stamp per library names
# the source it was built from; a library whose stamp matches is not built again.
built() { [ "$(cat "$deps/.built-$1" 2>/dev/null)" = "$(basename "$(source_dir "$1")")" ]; }
stamp() { basename "$(source_dir "$1")" >"$deps/.built-$1"; }
cross_cmake() {  # cross_cmake NAME SOURCE_SUBDIR OPTIONS...: configure, build and install one library
  local name=$1 src; src=$(source_dir "$1")/$2; shift 2
  local dir=$build/deps-build/$name
  rm -rf "$dir"; mkdir -p "$dir"
  say "building $(basename "$(source_dir "$name")") for MinGW"
  logged "$dir/configure.log" cmake -S "$src" -B "$dir" -DCMAKE_TOOLCHAIN_FILE="$toolchain" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_INSTALL_PREFIX="$deps" -DMINGW_DEPS_PREFIX="$deps" "${launcher[@]}" "$@"
  logged "$dir/build.log" cmake --build "$dir" -j"$jobs"
  logged "$dir/install.log" cmake --install "$dir"
  stamp "$name"
}
build_deps() {
  mkdir -p "$deps"
  built libpng1.6 || cross_cmake libpng1.6 . -DPNG_SHARED=OFF -DPNG_STATIC=ON -DPNG_TESTS=OFF -DPNG_EXECUTABLES=OFF \
    -DZLIB_LIBRARY="$sysroot/lib/libz.a" -DZLIB_INCLUDE_DIR="$sysroot/include"
  # GLEW's CMake build makes both the DLL and the static library (glew_s, with GLEW_STATIC in its
  # interface); the program links the static one. No utilities: they would need a GL at build time.
  built glew || cross_cmake glew build/cmake -DBUILD_UTILS=OFF
  built freeglut || cross_cmake freeglut . -DFREEGLUT_BUILD_SHARED_LIBS=OFF -DFREEGLUT_BUILD_STATIC_LIBS=ON \
    -DFREEGLUT_BUILD_DEMOS=OFF
  # nlohmann_json and CLI11 are header-only: Debian's headers and CMake package files, copied into
  # the prefix so that the cross-build sees them without seeing the rest of the host's /usr/include.
  # Copied again only when the Debian packages change (new copies would rebuild what includes them).
  local name versions
  versions=$(dpkg-query -W -f='${Package} ${Version}\n' nlohmann-json3-dev libcli11-dev 2>/dev/null || true)
  [ "$(cat "$deps/.built-headers" 2>/dev/null)" != "$versions" ] || return 0
  for name in nlohmann CLI; do
    [ -d "/usr/include/$name" ] || die "needs /usr/include/$name: run scripts/install-deps.sh windows"
    rm -rf "${deps:?}/include/$name"; mkdir -p "$deps/include"; cp -r "/usr/include/$name" "$deps/include/"
  done
  for name in nlohmann_json CLI11; do
    rm -rf "${deps:?}/share/cmake/$name"; mkdir -p "$deps/share/cmake"; cp -r "/usr/share/cmake/$name" "$deps/share/cmake/"
  done
  echo "$versions" >"$deps/.built-headers"
}

fetch_sources
build_deps
say "dependencies ready in $deps"

# ---- 3. asst4.exe: the project cross-built with the toolchain file, against the static libraries
# above (FREEGLUT_STATIC: freeglut's headers otherwise declare DLL imports; freeglut needs winmm and
# gdi32). -static links the MinGW runtime (libstdc++, libgcc, winpthread) into the executable, so it
# needs no DLL beside it; the shaders are copied next to it, where it looks for them. asst4-compare.exe
# is built too: it compares the two runs' frames and states.
exe_dir=$build/asst4
build_asst4() {
  say "cross-building asst4.exe in $exe_dir"
  mkdir -p "$exe_dir"
  logged "$exe_dir/configure.log" cmake -S "$root" -B "$exe_dir" -DCMAKE_TOOLCHAIN_FILE="$toolchain" \
    -DCMAKE_BUILD_TYPE=Release -DMINGW_DEPS_PREFIX="$deps" "${launcher[@]}" \
    -DBUILD_TESTING=OFF -DASST4_BENCH=OFF -DASST4_HEADLESS=OFF -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON \
    -DGLEW_USE_STATIC_LIBS=ON -DGLUT_INCLUDE_DIR="$deps/include" -DGLUT_glut_LIBRARY_RELEASE="$deps/lib/libfreeglut_static.a" \
    -DZLIB_LIBRARY="$sysroot/lib/libz.a" -DZLIB_INCLUDE_DIR="$sysroot/include" \
    -DCMAKE_CXX_FLAGS="-DFREEGLUT_STATIC" -DCMAKE_EXE_LINKER_FLAGS="-static" \
    -DCMAKE_CXX_STANDARD_LIBRARIES="-lwinmm -lgdi32 -luser32 -lkernel32"
  logged "$exe_dir/build.log" cmake --build "$exe_dir" -j"$jobs" --target asst4 asst4-compare
  if [ ! -f "$exe_dir/asst4.exe" ] || [ ! -f "$exe_dir/asst4-compare.exe" ]; then
    die "no asst4.exe or asst4-compare.exe in $exe_dir after the build"
  fi
  # The build log must show no compiler warning (the project builds warning-free).
  if grep -n "warning:" "$exe_dir/build.log" >&2; then die "the MinGW build has warnings (log: $exe_dir/build.log)"; fi
}

# The screenshot checker (tests/windows/robot_colours.cpp), built the same way, against the
# project's own PNG reader.
build_checker() {
  logged "$exe_dir/robot_colours.log" $triplet-g++-posix -std=c++17 -O2 -Wall -Wextra -Wpedantic -Wshadow -Wconversion \
    -Wno-sign-conversion -Werror -I"$root" -I"$deps/include" "$root/tests/windows/robot_colours.cpp" \
    "$exe_dir/libasst4_files.a" "$exe_dir/libasst4_platform.a" "$deps/lib/libpng16.a" "$sysroot/lib/libz.a" -static \
    -o "$exe_dir/robot_colours.exe"
}

# ---- 4. Wine on Xvfb. A private Wine prefix (BUILD_DIR/wine, made once by wineboot), 64-bit
# only; no Mono or Gecko (their install prompts would wait for a click). Wine's opengl32 draws
# through the X server's GLX: llvmpipe on Xvfb.
export WINEPREFIX=$build/wine WINEARCH=win64 WINEDEBUG=-all WINEDLLOVERRIDES="mscoree,mshtml="
wine=/usr/lib/wine/wine64  # the 64-bit loader itself: /usr/bin/wine warns that wine32 is missing
wineserver=/usr/lib/wine/wineserver
if [ ! -x "$wine" ] || [ ! -x "$wineserver" ]; then die "needs wine64 ($wine): run scripts/install-deps.sh windows"; fi
work=$build/check  # the runs' working folder: outputs, logs
xvfb_pid=""
app_pid=""
cleanup() {
  [ -n "$app_pid" ] && kill "$app_pid" 2>/dev/null || true
  [ -d "$WINEPREFIX" ] && "$wineserver" -k 2>/dev/null || true  # this prefix's Wine processes only
  stop_xvfb
}
start_wine() {
  rm -rf "$work"; mkdir -p "$work"
  # shellcheck source=../tests/window/xvfb.sh
  source "$root/tests/window/xvfb.sh"
  trap cleanup EXIT
  start_xvfb 1024x768x24 "$work/xvfb.log"
  # A Wine server left from a run that was killed would keep that run's display: end it.
  [ -d "$WINEPREFIX" ] && "$wineserver" -k 2>/dev/null || true
  if [ ! -f "$WINEPREFIX/.wineboot-done" ]; then
    say "making the Wine prefix $WINEPREFIX (once)"
    rm -rf "$WINEPREFIX"
    # wineboot reports that there is no 32-bit rundll32 (no wine32): harmless here.
    logged "$build/wineboot.log" "$wine" wineboot -i </dev/null
    "$wineserver" -w
    touch "$WINEPREFIX/.wineboot-done"
  fi
}

# On Windows, freeglut takes DISPLAY (which Wine passes on from Linux) for a Windows display name
# and warns that it cannot open it; nothing else may be on stderr.
stderr_clean() {
  grep -v -e "fgPlatformInitialize: CreateDC failed" -e "caused by a bad '-display' parameter" "$1" >"$1.rest" || true
  [ ! -s "$1.rest" ]
}
fail() {
  echo "windows-check: FAIL: $*" >&2
  for f in "$work"/out*.txt "$work"/err*.txt; do [ -f "$f" ] && { echo "--- $f"; cat "$f"; }; done >&2
  xvfb_report >&2
  exit 1
}
expect_line() {  # expect_line FILE LINE: waits up to 30 s for an exact line in the program's stdout
  # (a text-mode stream on Windows: lines end in CR LF)
  for _ in $(seq 300); do tr -d '\r' <"$1" | grep -qxF "$2" && return 0; sleep 0.1; done
  fail "expected the line '$2' in $1"
}
wait_exit() {  # wait_exit WHAT: waits up to 60 s for asst4.exe to end; it must exit 0
  for _ in $(seq 600); do kill -0 "$app_pid" 2>/dev/null || break; sleep 0.1; done
  kill -0 "$app_pid" 2>/dev/null && fail "$1: asst4.exe did not exit"
  local status=0
  wait "$app_pid" || status=$?
  app_pid=""
  [ "$status" = 0 ] || fail "$1: asst4.exe exited with status $status"
}
check_robots() {  # check_robots PNG: the screenshot shows both robots
  [ -s "$1" ] || fail "no screenshot $1"
  "$wine" "$exe_dir/robot_colours.exe" "$1" </dev/null >"$1.colours.txt" 2>&1 || { cat "$1.colours.txt"; fail "$1 does not show both robots"; }
  say "$(tr -d '\r' <"$1.colours.txt")"
}

# The window driven by real X events (xdotool), as tests/window/window_test.sh drives the Linux
# build. The default scene, 512x512: robot1's torso centre is drawn at window pixel (34, 173).
interactive_run() {
  say "interactive run: p, a click on robot1, s, Esc"
  cd "$work"
  "$wine" "$exe_dir/asst4.exe" --state-out "$work/state.json" </dev/null >"$work/out.txt" 2>"$work/err.txt" &
  app_pid=$!
  local window
  window=$(timeout 60 xdotool search --sync --name "Robots and Part Picking" | head -1) || fail "no window appeared"
  expect_line "$work/out.txt" "Press h for help."  # the GL set-up is done: the window takes events
  xdotool key --window "$window" p 2>/dev/null
  expect_line "$work/out.txt" "picking: left-click a part"
  xdotool mousemove --window "$window" 34 173 click 1
  expect_line "$work/out.txt" "picked: robot1"
  xdotool key --window "$window" s 2>/dev/null
  expect_line "$work/out.txt" "screenshot: screenshot-0000.png"
  xdotool key --window "$window" Escape 2>/dev/null || true  # the window may be gone before the release
  wait_exit "Esc"
  grep -q '"picked": "robot1"' "$work/state.json" || fail "the state written at exit has not picked robot1"
  stderr_clean "$work/err.txt" || fail "asst4.exe wrote errors"
  check_robots "$work/screenshot-0000.png"
  say "interactive run: passed (picked robot1, screenshot, Esc exit status 0)"
}

# The same through a script the window replays in its own window (asst4.exe --script), closing
# when it is done: the pick, a screenshot from the script and the final --screenshot.
replay_run() {
  cd "$work"
  if ! "$wine" "$exe_dir/asst4.exe" --help </dev/null 2>/dev/null | grep -q -- "--script"; then
    say "SKIPPED the replayed script: this asst4.exe has no --script option"
    return 0
  fi
  say "replayed script: p, a click on robot1, a screenshot"
  printf '%s\n' "key p" "click left 34 173" "screenshot replay-shot.png" >"$work/replay.txt"
  "$wine" "$exe_dir/asst4.exe" --script replay.txt --state-out replay-state.json --screenshot replay-final.png \
    </dev/null >"$work/out-replay.txt" 2>"$work/err-replay.txt" &
  app_pid=$!
  wait_exit "the replayed script"
  expect_line "$work/out-replay.txt" "picked: robot1"
  grep -q '"picked": "robot1"' "$work/replay-state.json" || fail "the replay's --state-out has not picked robot1"
  # Like asst4-headless, it names each file it wrote on stderr; there must be nothing else.
  stderr_clean "$work/err-replay.txt" ||
    [ "$(tr -d '\r' <"$work/err-replay.txt.rest" | sort)" = "$(printf '%s\n' "wrote replay-final.png" \
      "wrote replay-shot.png" "wrote replay-state.json")" ] || fail "asst4.exe --script wrote errors"
  check_robots "$work/replay-shot.png"
  check_robots "$work/replay-final.png"
  # The frame after the same pick, from the window driven by X events and from the replay, and the
  # states at their ends: the same within asst4-compare's default tolerances (asst4-compare.exe).
  "$wine" "$exe_dir/asst4-compare.exe" screenshot-0000.png replay-shot.png </dev/null >"$work/compare.txt" 2>&1 ||
    { cat "$work/compare.txt"; fail "the replayed frame differs from the interactive one"; }
  "$wine" "$exe_dir/asst4-compare.exe" state.json replay-state.json </dev/null >>"$work/compare.txt" 2>&1 ||
    { cat "$work/compare.txt"; fail "the replayed state differs from the interactive one"; }
  say "replayed script: passed (picked robot1, both screenshots, exit status 0; the same frame and state as the interactive run)"
}

build_asst4
build_checker
say "built $exe_dir/asst4.exe"
start_wine
interactive_run
replay_run
say "passed"
