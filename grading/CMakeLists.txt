# The grader: asst4-grade (the harness: only its own files, the PNG reader and JSON; never a task
# file) and asst4-probe (the API-level checks' program, built from the task files like the app).
add_executable(asst4-grade grade.cpp checkfile.cpp child.cpp judge.cpp)
target_link_libraries(asst4-grade PRIVATE asst4_files OpenGL::GL nlohmann_json::nlohmann_json CLI11::CLI11)
target_include_directories(asst4-grade PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(asst4-grade PRIVATE ${ASST4_WARNINGS})

add_executable(asst4-probe probe.cpp)
target_link_libraries(asst4-probe PRIVATE asst4_core OpenGL::GL)
