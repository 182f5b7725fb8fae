# libFuzzer targets (configure with CC=clang CXX=clang++ -DASST4_FUZZ=ON; `make fuzz` runs them).
# Each target checks its input's contract itself; tests/CMakeLists.txt also builds them with
# standalone_main.cpp to replay the corpus and the regressions under CTest.
foreach(target fuzz_script fuzz_pose)
  add_executable(${target} ${target}.cpp)
  asst4_link_headless(${target})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
