# The browser build's dependencies, included by CMakeLists.txt when configured with emscripten's
# toolchain (emcmake; scripts/web-build.sh does it, docs/web.md). Stands in for the desktop's
# find_package calls: GLEW::GLEW is emscripten's own GLEW stand-in with front/web/webgl2-glew.h (the
# WebGL2 context's view of what the app asks GLEW and GL), PNG (and zlib), nlohmann_json and
# CLI11 are found in ASST4_WEB_DEPS, the prefix scripts/web-build.sh builds and fills.
set(ASST4_WEB_DEPS "" CACHE PATH "Prefix of zlib, libpng, nlohmann_json and CLI11 for WebAssembly (scripts/web-build.sh)")
if(NOT ASST4_WEB_DEPS OR NOT EXISTS "${ASST4_WEB_DEPS}/lib/libpng16.a")
  message(FATAL_ERROR "The browser build needs libpng and zlib built for WebAssembly: run make web "
                      "(scripts/web-build.sh), which builds them into build-web/deps and passes "
                      "-DASST4_WEB_DEPS=that folder.")
endif()
# emscripten's toolchain looks for packages inside its sysroot only; the prefix is searched too.
list(APPEND CMAKE_FIND_ROOT_PATH "${ASST4_WEB_DEPS}")
list(APPEND CMAKE_PREFIX_PATH "${ASST4_WEB_DEPS}")
set(ZLIB_ROOT "${ASST4_WEB_DEPS}")
find_package(PNG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

add_library(GLEW::GLEW INTERFACE IMPORTED)
target_compile_options(GLEW::GLEW INTERFACE "SHELL:-include ${CMAKE_CURRENT_LIST_DIR}/webgl2-glew.h")

# The app reports errors with exceptions: emscripten catches them only when asked (JS-based).
add_compile_options(-fexceptions)
add_link_options(-fexceptions)
