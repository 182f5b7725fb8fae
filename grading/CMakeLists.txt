# The grader: asst4-grade (the harness: only its own files, the PNG and state-file readers and JSON;
# never a task file) and asst4-probe (the API-level checks' program, built from the task files like
# the app). asst4-grade runs the programs under test through run.h, which two libraries implement:
# asst4_sandbox (sandbox/: limits, a private file system view, no network and an unprivileged user,
# with asst4-sandbox-init, its supervisor inside bubblewrap, and asst4-sandbox, the same as a command
# for grade.sh's confined builds), or, where the tree has no sandbox/ (a student's starter, which
# grading/audiences.txt gives none) or ASST4_SANDBOX is OFF, asst4_unconfined: limits only, so that
# asst4-grade grades --unconfined only (make check) and refuses a confined grade, saying why.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sandbox/sandbox.cpp)
  set(ASST4_SANDBOX_DEFAULT ON)
else()
  set(ASST4_SANDBOX_DEFAULT OFF)
endif()
option(ASST4_SANDBOX "Build the sandbox (grading/sandbox/) that confines the programs under test; OFF: asst4-grade grades --unconfined only"
       ${ASST4_SANDBOX_DEFAULT})
if(ASST4_SANDBOX AND NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sandbox/sandbox.cpp)
  message(FATAL_ERROR "ASST4_SANDBOX is ON, but this tree has no grading/sandbox/ (a starter tree has none): "
                      "configure with -DASST4_SANDBOX=OFF, where asst4-grade grades --unconfined only.")
endif()

# The limits, the reasons a run ends and the levels' names: the same in both.
add_library(asst4_run STATIC grader/run.cpp grader/runchild.cpp)
target_include_directories(asst4_run PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(asst4_run PRIVATE ${ASST4_WARNINGS})

if(ASST4_SANDBOX)
  add_executable(asst4-sandbox-init sandbox/sandbox_init.cpp sandbox/sandbox_supervise.cpp grader/runchild.cpp)
  target_include_directories(asst4-sandbox-init PRIVATE ${PROJECT_SOURCE_DIR})
  # It runs inside the child's view, as PID 1: no sanitizer runtime, whatever the build.
  set_property(TARGET asst4-sandbox-init PROPERTY COMPILE_OPTIONS "")
  set_property(TARGET asst4-sandbox-init PROPERTY LINK_OPTIONS "")
  target_compile_options(asst4-sandbox-init PRIVATE ${ASST4_WARNINGS})

  add_library(asst4_sandbox STATIC sandbox/sandbox.cpp sandbox/sandbox_bwrap.cpp sandbox/sandbox_identity.cpp sandbox/sandbox_supervise.cpp)
  target_include_directories(asst4_sandbox PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(asst4_sandbox PUBLIC asst4_run)
  target_compile_options(asst4_sandbox PRIVATE ${ASST4_WARNINGS})
  target_compile_definitions(asst4_sandbox PRIVATE ASST4_SANDBOX_INIT="$<TARGET_FILE:asst4-sandbox-init>")
  add_dependencies(asst4_sandbox asst4-sandbox-init)

  add_executable(asst4-sandbox sandbox/sandbox_command.cpp)
  target_link_libraries(asst4-sandbox PRIVATE asst4_sandbox asst4_files CLI11::CLI11 nlohmann_json::nlohmann_json)
  target_compile_options(asst4-sandbox PRIVATE ${ASST4_WARNINGS})

  set(ASST4_RUN_BACKEND asst4_sandbox)
else()
  add_library(asst4_unconfined STATIC grader/unconfined.cpp)
  target_link_libraries(asst4_unconfined PUBLIC asst4_run)
  target_compile_options(asst4_unconfined PRIVATE ${ASST4_WARNINGS})
  set(ASST4_RUN_BACKEND asst4_unconfined)
endif()

add_library(asst4_grading STATIC grader/checkfile.cpp grader/diagnose.cpp grader/judge.cpp grader/report.cpp grader/rubric.cpp)
target_include_directories(asst4_grading PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(asst4_grading PUBLIC ${ASST4_RUN_BACKEND} asst4_imagecompare asst4_statefile asst4_script
                      nlohmann_json::nlohmann_json)
target_compile_options(asst4_grading PUBLIC ${ASST4_WARNINGS})

# asst4-grade runs the checks of two builds at once (--jobs), a thread each.
find_package(Threads REQUIRED)
add_executable(asst4-grade grader/grade.cpp)
target_link_libraries(asst4-grade PRIVATE asst4_grading asst4_batchsummary CLI11::CLI11 Threads::Threads)

add_executable(asst4-probe probe/probe.cpp)
target_link_libraries(asst4-probe PRIVATE asst4_core OpenGL::GL)


# The test suite tests the sandbox too (tests/test_sandbox.cpp, the hostile grades).
if(BUILD_TESTING AND NOT ASST4_SANDBOX AND EXISTS ${PROJECT_SOURCE_DIR}/tests/CMakeLists.txt)
  message(FATAL_ERROR "BUILD_TESTING needs the sandbox: configure with -DASST4_SANDBOX=ON (or -DBUILD_TESTING=OFF).")
endif()
