# Robots and Part Picking: the window program (freeglut + GLEW), the headless runner and the tests
# (OSMesa + GLEW), built from one core library. Debian packages: scripts/install-deps.sh.
cmake_minimum_required(VERSION 3.18)
project(robots_and_part_picking VERSION 1.0.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ASST4_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(ASST4_BENCH "Build the benchmarks (needs libbenchmark-dev)" ON)
option(ASST4_FUZZ "Build the libFuzzer targets in fuzz/ (clang only: CC=clang CXX=clang++; make fuzz)" OFF)

find_package(PkgConfig REQUIRED)
pkg_check_modules(GLEW REQUIRED IMPORTED_TARGET glew)
pkg_check_modules(GLUT REQUIRED IMPORTED_TARGET glut)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
find_package(OpenGL REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)

set(ASST4_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(ASST4_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12's -Wmaybe-uninitialized misfires inside libstdc++ (std::regex's std::function) when
  # ASan instruments it; the plain build keeps the warning.
  add_compile_options($<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endif()
if(ASST4_FUZZ)  # everything instrumented for libFuzzer; fuzz/CMakeLists.txt links the fuzzer's main
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Everything but the GL context: scene graph, drawing, picking, manipulation, state dump, options.
add_library(asst4_core STATIC
  app.cpp geometry.cpp glsupport.cpp image.cpp options.cpp picker.cpp posefile.cpp scene.cpp scenegraph.cpp script.cpp statejson.cpp)
target_include_directories(asst4_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(asst4_core PUBLIC ${ASST4_WARNINGS})
target_link_libraries(asst4_core PUBLIC PkgConfig::GLEW PkgConfig::PNG nlohmann_json::nlohmann_json CLI11::CLI11)

# The OSMesa context. libOSMesa must come ahead of libGL (GLEW pulls libGL in), and GLEW's GLX
# lookups are routed to OSMesaGetProcAddress inside offscreen.cpp (see PLATFORM.md).
# asst4_link_offscreen(target) puts libOSMesa first on the target's link line.
add_library(asst4_offscreen STATIC offscreen.cpp)
target_link_libraries(asst4_offscreen PUBLIC asst4_core PkgConfig::OSMESA)
function(asst4_link_offscreen target)
  target_link_libraries(${target} PRIVATE "-Wl,--no-as-needed" ${OSMESA_LINK_LIBRARIES} "-Wl,--as-needed" asst4_offscreen)
endfunction()

# The shaders are found next to the executables.
set(ASST4_SHADERS basic-gl2.vshader basic-gl3.vshader diffuse-gl2.fshader diffuse-gl3.fshader
  solid-gl2.fshader solid-gl3.fshader pick-gl2.fshader pick-gl3.fshader)
set(ASST4_SHADER_COPIES)
foreach(shader ${ASST4_SHADERS})
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/shaders/${shader}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/shaders/${shader}
            ${CMAKE_BINARY_DIR}/shaders/${shader}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/${shader})
  list(APPEND ASST4_SHADER_COPIES ${CMAKE_BINARY_DIR}/shaders/${shader})
endforeach()
add_custom_target(asst4_shaders ALL DEPENDS ${ASST4_SHADER_COPIES})

add_executable(asst4 asst4.cpp)
target_link_libraries(asst4 PRIVATE asst4_core PkgConfig::GLUT OpenGL::GL)
add_dependencies(asst4 asst4_shaders)

add_executable(asst4-headless headless.cpp replay.cpp)
asst4_link_offscreen(asst4-headless)
add_dependencies(asst4-headless asst4_shaders)

install(TARGETS asst4 asst4-headless RUNTIME DESTINATION bin)
install(DIRECTORY shaders/ DESTINATION share/asst4/shaders)

enable_testing()
add_subdirectory(tests)
if(ASST4_BENCH)
  add_subdirectory(bench)  # asst4-bench, run by `make bench`; not a test
endif()
if(ASST4_FUZZ)
  add_subdirectory(fuzz)  # fuzz_script, fuzz_pose: run by `make fuzz`
endif()
