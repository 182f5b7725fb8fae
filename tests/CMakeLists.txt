# Tests: one GoogleTest executable per area, all headless (OSMesa where GL is needed).
include(GoogleTest)

function(asst4_test name)
  add_executable(${name} ${ARGN})
  asst4_link_offscreen(${name})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main)
  add_dependencies(${name} asst4_shaders)
  # Run from the build tree so that the shaders next to the executables are found.
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

asst4_test(test_math test_math.cpp)
asst4_test(test_offscreen test_offscreen.cpp)
asst4_test(test_scenegraph test_scenegraph.cpp)
asst4_test(test_render test_render.cpp)
asst4_test(test_pick test_pick.cpp)
asst4_test(test_pick_cull test_pick_cull.cpp)
asst4_test(test_manipulation test_manipulation.cpp)

# The real window program under Xvfb, driven by X events (xdotool).
add_test(NAME window_under_xvfb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/window/window_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(window_under_xvfb PROPERTIES TIMEOUT 120)
asst4_test(test_pose test_pose.cpp)

# The headless runner: the script parser, and the real asst4-headless run as a child process.
asst4_test(test_script test_script.cpp)
asst4_test(test_headless test_headless.cpp ${PROJECT_SOURCE_DIR}/replay.cpp)
target_compile_definitions(test_headless PRIVATE ASST4_HEADLESS="$<TARGET_FILE:asst4-headless>"
                                                 ASST4_TEST_SCRIPTS="${CMAKE_CURRENT_SOURCE_DIR}/scripts")
add_dependencies(test_headless asst4-headless)
