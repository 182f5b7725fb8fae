# The page (make web; docs/web.md): asst4.js and asst4.wasm from the same libraries as the desktop
# programs (asst4_session: the App, scene graph, Drawer, Picker, arcball, state and pose files),
# with front/web/main.cpp as the browser's window; asst4.data holds the GLSL ES 3.00 shaders, preloaded
# into the page's file system at /shaders; asst4.html is this folder's page, copied beside them.
# emcc links to .js, not .html: its HTML minifier fails at -O2 in Debian's emscripten 3.1.6.
set(ASST4_WEB_SHADERS basic-es3.vshader diffuse-es3.fshader solid-es3.fshader pick-es3.fshader)
set(preload)
set(shader_files)
foreach(shader ${ASST4_WEB_SHADERS})
  list(APPEND preload "SHELL:--preload-file ${PROJECT_SOURCE_DIR}/shaders/${shader}@/shaders/${shader}")
  list(APPEND shader_files ${PROJECT_SOURCE_DIR}/shaders/${shader})
endforeach()

add_executable(asst4-web main.cpp)
set_target_properties(asst4-web PROPERTIES OUTPUT_NAME asst4 SUFFIX .js RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                                           LINK_DEPENDS "${shader_files}")
target_link_libraries(asst4-web PRIVATE asst4_session)
target_compile_definitions(asst4-web PRIVATE ASST4_VERSION="${PROJECT_VERSION}")
target_link_options(asst4-web PRIVATE
  -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2  # WebGL2 only: OpenGL ES 3.0, GLSL ES 3.00
  -sALLOW_MEMORY_GROWTH=1                      # a --crowd of 5000 robots needs more than 16 MB
  -sEXPORTED_FUNCTIONS=_main,_asst4_state_json,_asst4_help_text
  -sEXPORTED_RUNTIME_METHODS=ccall,UTF8ToString
  ${preload})

# The page itself, next to the .js.
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/asst4.html
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/asst4.html ${CMAKE_BINARY_DIR}/asst4.html
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/asst4.html)
add_custom_target(asst4_web_page DEPENDS ${CMAKE_BINARY_DIR}/asst4.html)
add_dependencies(asst4-web asst4_web_page)
