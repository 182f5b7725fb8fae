# asst4-bench: Google Benchmark timings of traversal, frames, picks and memory on OSMesa (see
# README.md). Built with the project (ASST4_BENCH), run by `make bench`, never by ctest.
find_package(benchmark REQUIRED)

add_executable(asst4-bench asst4_bench.cpp bench_fixture.cpp flat_scene.cpp memory.cpp summary.cpp)
asst4_link_headless(asst4-bench)
target_link_libraries(asst4-bench PRIVATE benchmark::benchmark)

# asst4-startup: a headless run's start-up cost by phase (process, context, shaders, first frame).
add_executable(asst4-startup startup.cpp)
asst4_link_headless(asst4-startup)
target_include_directories(asst4-startup PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/test_process.h

# asst4-frame-profile: the Drawer's frame or the flat one alone, for callgrind (see its header).
add_executable(asst4-frame-profile frame_profile.cpp bench_fixture.cpp flat_scene.cpp)
asst4_link_headless(asst4-frame-profile)
