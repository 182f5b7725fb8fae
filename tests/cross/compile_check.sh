#!/bin/sh
# Compiles every source of the window program as another system's compiler would see it, syntax
# only: `windows` with MinGW-w64 (x86_64-w64-mingw32-g++-posix), `macos` with this machine's g++
# pretending to be macOS (__APPLE__, macOS's own GLUT/glut.h with the classic GLUT API only).
# Either way the compiler sees the libraries' headers (GLEW, freeglut or GLUT, libpng,
# nlohmann_json, CLI11) through a private include folder that holds only those, and the project's
# warnings are errors. Usage: compile_check.sh windows|macos SOURCE_DIR WORK_DIR FILE...
# (FILE relative to SOURCE_DIR). Exit 77 (skipped) when the MinGW compiler is not installed.
set -eu
system=$1 source_dir=$2 work=$3
shift 3
warnings="-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Werror"
# What CMake defines for the sources (CMakeLists.txt): the version, for --version.
defines="-DASST4_VERSION=\"compile-check\""
include="$work/include"
rm -rf "$work"
mkdir -p "$include/GL"
# Debian's headers of the libraries (not the C library's): the same on every system for syntax.
for header in glew.h; do ln -s /usr/include/GL/$header "$include/GL/$header"; done
for header in png.h pngconf.h pnglibconf.h; do ln -s /usr/include/$header "$include/$header"; done
ln -s /usr/include/nlohmann "$include/nlohmann"
ln -s /usr/include/CLI "$include/CLI"

case $system in
  windows)
    compiler=x86_64-w64-mingw32-g++-posix
    if ! command -v $compiler >/dev/null 2>&1; then
      echo "compile_check: $compiler is not installed (scripts/install-deps.sh cross); skipped"
      exit 77
    fi
    # freeglut as on Windows; GL/gl.h and GL/glu.h are MinGW's own.
    for header in freeglut.h freeglut_std.h freeglut_ext.h freeglut_ucall.h glut.h; do
      ln -s /usr/include/GL/$header "$include/GL/$header"
    done
    # MinGW's compiler never searches /usr/include. Its own POSIX headers, which MSVC has not,
    # are refused, so that only what both Windows compilers offer is used.
    mkdir -p "$include/sys"
    for header in unistd.h dirent.h sys/time.h sys/wait.h sys/mman.h; do
      printf '#error "<%s> is not in MSVC: use app/platform/platform.h"\n' $header >"$include/$header"
    done
    flags="-isystem $include"
    ;;
  macos)
    compiler=${CXX:-g++}
    # macOS's headers as far as the window needs them: GLUT/glut.h is the classic API
    # (freeglut_std.h) plus the core-profile flag; freeglut's own headers are refused.
    mkdir -p "$include/GLUT" "$include/OpenGL" "$include/mach-o"
    ln -s /usr/include/GL/freeglut_std.h "$include/GLUT/freeglut_std.h"
    cat >"$include/GLUT/glut.h" <<'HEADER'
/* Stand-in for macOS's GLUT.framework header: the classic GLUT API and Apple's profile flags. */
#include "freeglut_std.h"
#define GLUT_3_2_CORE_PROFILE 0x0800
HEADER
    for header in freeglut.h freeglut_ext.h glut.h; do
      printf '#error "<GL/%s> is not on macOS: use the classic GLUT API of <GLUT/glut.h>"\n' $header \
        >"$include/GL/$header"
    done
    printf '#include <GL/gl.h>\n' >"$include/OpenGL/gl.h"
    printf '#include <GL/glu.h>\n' >"$include/OpenGL/glu.h"
    printf '/* Stand-in: Availability.h declares nothing the window uses. */\n' >"$include/Availability.h"
    cat >"$include/mach-o/dyld.h" <<'HEADER'
/* Stand-in for macOS's mach-o/dyld.h: the one call app/platform/posix.cpp makes. */
#include <stdint.h>
extern "C" int _NSGetExecutablePath(char* buf, uint32_t* bufsize);
HEADER
    flags="-D__APPLE__ -D__MACH__ -U__linux__ -U__linux -Ulinux -U__gnu_linux__ -I$include"
    ;;
  *)
    echo "usage: compile_check.sh windows|macos SOURCE_DIR WORK_DIR FILE..." >&2
    exit 2
    ;;
esac

failed=0
count=0
for file in "$@"; do
  count=$((count + 1))
  # shellcheck disable=SC2086
  if ! $compiler -std=c++17 -fsyntax-only $warnings $defines $flags -I"$source_dir" "$source_dir/$file"; then
    echo "compile_check ($system): $file does not compile" >&2
    failed=$((failed + 1))
  fi
done
if [ $failed -ne 0 ]; then
  echo "compile_check ($system): $failed of $count sources failed" >&2
  exit 1
fi
echo "compile_check ($system): all $count sources compile"
