# CMake toolchain file for cross-building Windows (x86-64) programs on Debian with MinGW-w64's
# posix-thread compilers (gcc-mingw-w64-x86-64-posix, g++-mingw-w64-x86-64-posix). Libraries are
# searched only in the MinGW sysroot and in MINGW_DEPS_PREFIX, a folder with include/ and lib/ of
# libraries built for MinGW (scripts/windows-check.sh puts freeglut, GLEW and libpng there);
# programs (the build tools) come from the host.
set(CMAKE_SYSTEM_NAME Windows)
set(CMAKE_SYSTEM_PROCESSOR x86_64)

set(MINGW_TRIPLET x86_64-w64-mingw32)
set(CMAKE_C_COMPILER ${MINGW_TRIPLET}-gcc-posix)
set(CMAKE_CXX_COMPILER ${MINGW_TRIPLET}-g++-posix)
set(CMAKE_RC_COMPILER ${MINGW_TRIPLET}-windres)

set(MINGW_DEPS_PREFIX "" CACHE PATH "Prefix of libraries built for MinGW (include/, lib/, share/cmake/)")
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES MINGW_DEPS_PREFIX)
set(CMAKE_FIND_ROOT_PATH ${MINGW_DEPS_PREFIX} /usr/${MINGW_TRIPLET})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
