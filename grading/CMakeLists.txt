# The grader: asst4-grade (the harness: only its own files, the PNG and state-file readers and JSON;
# never a task file), asst4-probe (the API-level checks' program, built from the task files like the app), and
# asst4_sandbox, which runs code the grader did not write with limits, a private file system view,
# no network and an unprivileged user (sandbox.h).
add_library(asst4_sandbox STATIC sandbox.cpp sandbox_namespaces.cpp)
target_include_directories(asst4_sandbox PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(asst4_sandbox PRIVATE ${ASST4_WARNINGS})

add_library(asst4_grading STATIC checkfile.cpp judge.cpp report.cpp)
target_include_directories(asst4_grading PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(asst4_grading PUBLIC asst4_sandbox asst4_imagecompare asst4_statefile asst4_script OpenGL::GL
                      nlohmann_json::nlohmann_json)
target_compile_options(asst4_grading PUBLIC ${ASST4_WARNINGS})

add_executable(asst4-grade grade.cpp)
target_link_libraries(asst4-grade PRIVATE asst4_grading CLI11::CLI11)

add_executable(asst4-probe probe.cpp)
target_link_libraries(asst4-probe PRIVATE asst4_core OpenGL::GL)

