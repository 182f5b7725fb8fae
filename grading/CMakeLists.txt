# The grader: asst4-grade (the harness: only its own files, the PNG and state-file readers and JSON;
# never a task file), asst4-probe (the API-level checks' program, built from the task files like the app), and
# asst4_sandbox, which runs code the grader did not write with limits, a private file system view,
# no network and an unprivileged user (sandbox.h), with asst4-sandbox-init (its supervisor inside
# bubblewrap) and asst4-sandbox (the same as a command, for grade.sh's confined builds).
add_executable(asst4-sandbox-init sandbox/sandbox_init.cpp sandbox/sandbox_supervise.cpp)
target_include_directories(asst4-sandbox-init PRIVATE ${PROJECT_SOURCE_DIR})
# It runs inside the child's view, as PID 1: no sanitizer runtime, whatever the build.
set_property(TARGET asst4-sandbox-init PROPERTY COMPILE_OPTIONS "")
set_property(TARGET asst4-sandbox-init PROPERTY LINK_OPTIONS "")
target_compile_options(asst4-sandbox-init PRIVATE ${ASST4_WARNINGS})

add_library(asst4_sandbox STATIC sandbox/sandbox.cpp sandbox/sandbox_bwrap.cpp sandbox/sandbox_identity.cpp sandbox/sandbox_supervise.cpp)
target_include_directories(asst4_sandbox PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(asst4_sandbox PRIVATE ${ASST4_WARNINGS})
target_compile_definitions(asst4_sandbox PRIVATE ASST4_SANDBOX_INIT="$<TARGET_FILE:asst4-sandbox-init>")
add_dependencies(asst4_sandbox asst4-sandbox-init)

add_executable(asst4-sandbox sandbox/sandbox_command.cpp)
target_link_libraries(asst4-sandbox PRIVATE asst4_sandbox asst4_files CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(asst4-sandbox PRIVATE ${ASST4_WARNINGS})

add_library(asst4_grading STATIC grader/checkfile.cpp grader/diagnose.cpp grader/judge.cpp grader/report.cpp grader/rubric.cpp)
target_include_directories(asst4_grading PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(asst4_grading PUBLIC asst4_sandbox asst4_imagecompare asst4_statefile asst4_script
                      nlohmann_json::nlohmann_json)
target_compile_options(asst4_grading PUBLIC ${ASST4_WARNINGS})

# asst4-grade runs the checks of two builds at once (--jobs), a thread each.
find_package(Threads REQUIRED)
add_executable(asst4-grade grader/grade.cpp)
target_link_libraries(asst4-grade PRIVATE asst4_grading asst4_batchsummary CLI11::CLI11 Threads::Threads)

add_executable(asst4-probe probe/probe.cpp)
target_link_libraries(asst4-probe PRIVATE asst4_core OpenGL::GL)

