# Robots and Part Picking. The window program `asst4` needs OpenGL, GLUT (freeglut), GLEW, libpng
# and the header-only nlohmann_json and CLI11, found with CMake's own find modules. The headless
# runner (OSMesa, through pkg-config), the tests (GoogleTest) and the benchmarks (Google Benchmark)
# are optional: see docs/building.md. Debian packages: scripts/install-deps.sh.
cmake_minimum_required(VERSION 3.18)
project(robots_and_part_picking VERSION 1.0.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_TESTING "Build the test suite (needs GoogleTest and OSMesa); make test turns it on" OFF)
option(ASST4_BENCH "Build the benchmarks (needs Google Benchmark and OSMesa)" OFF)
option(ASST4_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(ASST4_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only: CC=clang CXX=clang++; make fuzz)" OFF)

if(EMSCRIPTEN)
  # The browser build (make web, docs/web.md): emscripten's WebGL2 and GLUT, and libpng, zlib and
  # the header-only libraries from scripts/web-build.sh's prefix. The same libraries below, then
  # front/web/CMakeLists.txt's page instead of the desktop programs.
  include(front/web/web.cmake)
else()
  find_package(OpenGL REQUIRED)
  find_package(GLUT REQUIRED)
  find_package(GLEW REQUIRED)
  find_package(PNG REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(CLI11 REQUIRED)
endif()

# OSMesa is needed by the headless runner, the tests and the benchmarks only.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND AND NOT EMSCRIPTEN)
  pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
endif()
if(OSMESA_FOUND)
  set(ASST4_HEADLESS_DEFAULT ON)
else()
  set(ASST4_HEADLESS_DEFAULT OFF)
endif()
option(ASST4_HEADLESS "Build asst4-headless, the offscreen (OSMesa) runner" ${ASST4_HEADLESS_DEFAULT})
if((BUILD_TESTING OR ASST4_BENCH OR ASST4_FUZZ) AND NOT ASST4_HEADLESS)
  message(FATAL_ERROR "The tests, benchmarks and fuzz targets run on OSMesa: install it (libosmesa6-dev, "
                      "with pkg-config) or configure with -DBUILD_TESTING=OFF -DASST4_BENCH=OFF.")
endif()
if(ASST4_HEADLESS AND NOT OSMESA_FOUND)
  message(FATAL_ERROR "ASST4_HEADLESS needs OSMesa through pkg-config (Debian: libosmesa6-dev pkg-config).")
endif()

if(MSVC)  # the C runtime's "use _s functions" warnings are about calls the standard offers
  set(ASST4_WARNINGS /W3 /permissive- /utf-8 /D_CRT_SECURE_NO_WARNINGS)
else()
  set(ASST4_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
endif()
if(ASST4_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12's -Wmaybe-uninitialized misfires inside libstdc++ (std::regex's std::function) when
  # ASan instruments it; the plain build keeps the warning.
  add_compile_options($<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endif()
if(ASST4_FUZZ)  # everything instrumented for libFuzzer; tests/fuzz/CMakeLists.txt links the fuzzer's main
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# What differs between POSIX, Windows and the browser (files, the executable's path, stop signals):
# one header, one implementation per system.
if(WIN32)
  add_library(asst4_platform STATIC app/platform/windows.cpp)
elseif(EMSCRIPTEN)
  add_library(asst4_platform STATIC app/platform/web.cpp)
else()
  add_library(asst4_platform STATIC app/platform/posix.cpp)
endif()
target_include_directories(asst4_platform PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(asst4_platform PUBLIC ${ASST4_WARNINGS})

# Files on disk: PNG images, whole-file reads, atomic replacement. No OpenGL. Used by the app
# (screenshots), asst4-compare and the grader.
add_library(asst4_files STATIC app/files/fileio.cpp app/files/image.cpp)
target_link_libraries(asst4_files PUBLIC asst4_platform PNG::PNG)

# The keys: one table of codes, names, help lines and commands (app/keys.h), which the app, the help and
# the event scripts' parser all read. Text only, so that the grader's script parser has it too.
add_library(asst4_keys STATIC app/keys.cpp)
target_link_libraries(asst4_keys PUBLIC asst4_platform)

# The course's code: scene graph, drawing, picking, manipulation, the app's state, and the GL layer
# (glsupport: shaders, frame read-back). Makes no GL context.
add_library(asst4_core STATIC asst4.cpp app/crowd.cpp app/events.cpp geometry.cpp glsupport.cpp app/history.cpp picker.cpp app/sceneinit.cpp
            scenegraph.cpp app/views.cpp app/graph/paths.cpp app/oracle/pathproduct.cpp app/oracle/raypick.cpp app/oracle/standin.cpp app/oracle/standindraw.cpp app/pick/apppick.cpp
            app/pick/idcolor.cpp app/pick/idpass.cpp app/pick/pickcull.cpp app/pick/pickerutil.cpp)
target_link_libraries(asst4_core PUBLIC asst4_files asst4_keys GLEW::GLEW)

# State files read back (session/statefile/statefile.h): needs no App, so that the grader reads them too.
add_library(asst4_statefile STATIC session/statefile/robotrule.cpp session/statefile/statefile.cpp)
target_link_libraries(asst4_statefile PUBLIC asst4_files nlohmann_json::nlohmann_json)

# The headless runner's event scripts, parsed (session/replay/script.h): text only, so that the grader
# reads its check files' expectations with the same parser.
add_library(asst4_script STATIC session/replay/script.cpp)
target_link_libraries(asst4_script PUBLIC asst4_files asst4_keys)

# What a session reads and writes: the command line, the state file and pose files.
add_library(asst4_session STATIC session/createapp.cpp session/options.cpp session/posefile.cpp
  session/shell.cpp session/statejson.cpp)
target_link_libraries(asst4_session PUBLIC asst4_core asst4_statefile nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_definitions(asst4_session PRIVATE ASST4_VERSION="${PROJECT_VERSION}")  # kVersion, for --version

# Comparing two states or two frames within tolerances: asst4-compare, and scripts' expectations.
# The image part needs app/files/ only, so that the grader can use it without any task file.
add_library(asst4_imagecompare STATIC session/compare/imagecompare.cpp)
target_link_libraries(asst4_imagecompare PUBLIC asst4_files)
# The state part reads state files only: no App, no GL. The program asst4-compare links the
# session's command line (its --help and --version) besides.
add_library(asst4_compare STATIC session/compare/statecompare.cpp)
target_link_libraries(asst4_compare PUBLIC asst4_imagecompare asst4_statefile)
add_executable(asst4-compare session/compare/main.cpp)
target_link_libraries(asst4-compare PRIVATE asst4_compare asst4_session)
install(TARGETS asst4-compare RUNTIME DESTINATION bin)

# The shaders are found next to the executables (build/shaders).
# The -es3 ones are the browser's (make web); --shaders es3 runs them on a desktop context too.
set(ASST4_SHADERS basic-gl2.vshader basic-gl3.vshader diffuse-gl2.fshader diffuse-gl3.fshader
  solid-gl2.fshader solid-gl3.fshader pick-gl2.fshader pick-gl3.fshader
  basic-es3.vshader diffuse-es3.fshader solid-es3.fshader pick-es3.fshader)
set(ASST4_SHADER_COPIES)
foreach(shader ${ASST4_SHADERS})
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/shaders/${shader}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/shaders/${shader}
            ${CMAKE_BINARY_DIR}/shaders/${shader}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/${shader})
  list(APPEND ASST4_SHADER_COPIES ${CMAKE_BINARY_DIR}/shaders/${shader})
endforeach()
add_custom_target(asst4_shaders DEPENDS ${ASST4_SHADER_COPIES})

# Replaying an event script with its expectations and outputs, on any GL surface (no OSMesa): the
# headless runner and the window program's --script.
add_library(asst4_replay STATIC session/replay/expect.cpp session/replay/partpixel.cpp session/replay/replay.cpp session/replay/run.cpp)
target_link_libraries(asst4_replay PUBLIC asst4_session asst4_compare asst4_script)

# The batch summary's JSON lines and its status words (front/headless/batchsummary.h): what the batch
# writes and the grader reads, with no GL and no App, so that the grader links it without OSMesa.
add_library(asst4_batchsummary STATIC front/headless/batchsummary.cpp)
target_link_libraries(asst4_batchsummary PUBLIC asst4_platform nlohmann_json::nlohmann_json)

if(EMSCRIPTEN)
  add_subdirectory(front/web)  # asst4-web: the page, build-web/asst4.html with its .js, .wasm and .data
  return()
endif()

# The window program.
add_executable(asst4 front/glut.cpp)
target_link_libraries(asst4 PRIVATE asst4_replay GLUT::GLUT OpenGL::GL)
add_dependencies(asst4 asst4_shaders)
install(TARGETS asst4 RUNTIME DESTINATION bin)
install(DIRECTORY shaders/ DESTINATION share/asst4/shaders)

if(ASST4_HEADLESS)
  # The headless runner's own parts: the OSMesa context and the batch. libOSMesa must be the first
  # GL library on every executable's link line, ahead of the libGL that GLEW pulls in
  # (docs/platform.md); asst4_link_headless(target) does that.
  add_library(asst4_headless STATIC front/headless/batch.cpp front/headless/offscreen.cpp)
  target_link_libraries(asst4_headless PUBLIC asst4_replay asst4_batchsummary PkgConfig::OSMESA)
  function(asst4_link_headless target)
    target_link_libraries(${target} PRIVATE "-Wl,--no-as-needed" ${OSMESA_LINK_LIBRARIES} "-Wl,--as-needed"
                                            asst4_headless)
    add_dependencies(${target} asst4_shaders)
  endfunction()

  add_executable(asst4-headless front/headless/main.cpp)
  asst4_link_headless(asst4-headless)
  install(TARGETS asst4-headless RUNTIME DESTINATION bin)
endif()

add_subdirectory(grading)  # asst4-grade and asst4-probe: make grade, make check (grading/instructor/grading.md)

# A starter tree (make starter) has no tests/ and no bench/.
if(BUILD_TESTING AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ASST4_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)  # asst4-bench, run by `make bench`; not a test
endif()
if(ASST4_FUZZ)
  add_subdirectory(tests/fuzz)  # fuzz_script, fuzz_pose: run by `make fuzz`
endif()
