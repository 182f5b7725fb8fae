# Tests: one GoogleTest executable per area, all headless (OSMesa where GL is needed).
find_package(GTest REQUIRED)
include(GoogleTest)

function(asst4_test name)
  add_executable(${name} ${ARGN})
  asst4_link_headless(${name})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # support/
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main)
  # Run from the build tree so that the shaders next to the executables are found.
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

asst4_test(test_math test_math.cpp)
asst4_test(test_offscreen test_offscreen.cpp)
asst4_test(test_scenegraph test_scenegraph.cpp)
asst4_test(test_render test_render.cpp)
asst4_test(test_pick test_pick.cpp)
asst4_test(test_pick_cull test_pick_cull.cpp)
asst4_test(test_shell test_shell.cpp)  # the front ends' one shell
asst4_test(test_views test_views.cpp)  # the teaching views: the ID view and the triads
target_compile_definitions(test_views PRIVATE ASST4_DOCS="${PROJECT_SOURCE_DIR}/docs")
asst4_test(test_manipulation test_manipulation.cpp)
asst4_test(test_keys test_keys.cpp)  # the key table: the help, the keys App answers, README.md and docs/course.md
target_compile_definitions(test_keys PRIVATE ASST4_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The X servers the window tests start (window/xvfb.sh): four at once get four displays, each is
# stopped by its own pid, and a program connecting as the last client leaves is kept (-noreset).
add_test(NAME window_xvfb_servers_are_private COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/window/xvfb_test.sh)
set_tests_properties(window_xvfb_servers_are_private PROPERTIES TIMEOUT 120)
# The real window program under Xvfb, driven by X events (xdotool).
add_test(NAME window_under_xvfb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/window/window_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(window_under_xvfb PROPERTIES TIMEOUT 120)
# Every public check replayed by the window program (asst4 --script, on Xvfb) and by asst4-headless,
# through the grader: the same verdicts, states and frames within the compare tolerances. Not in
# the sanitizer build: the grader runs the programs under an address-space limit, where ASan cannot
# map its shadow memory.
if(NOT ASST4_SANITIZE)
  add_test(NAME window_replays_like_headless
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/window/replay_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  set_tests_properties(window_replays_like_headless PROPERTIES TIMEOUT 300)
endif()
# The browser build (make web) in Debian's headless Chromium, driven through the DevTools protocol
# (playwright-core), against asst4-headless for the same events (tests/web/web_test.mjs). Skipped
# only where Chromium cannot start. Not in the sanitizer build: it tests the page, not this build.
if(NOT ASST4_SANITIZE)
  set(ASST4_WEB_BUILD "${PROJECT_SOURCE_DIR}/build-web" CACHE PATH "the browser build web_in_chromium opens (make web)")
  add_test(NAME web_in_chromium
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/web/web_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${ASST4_WEB_BUILD})
  set_tests_properties(web_in_chromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
asst4_test(test_pose test_pose.cpp)
asst4_test(test_robotrule test_robotrule.cpp)  # Task 4 by the handout's rule
asst4_test(test_partpixel test_partpixel.cpp)  # where click-part clicks: where the part is visible
asst4_test(test_history test_history.cpp)

# The headless runner: the script parser, and the real asst4-headless run as a child process.
asst4_test(test_script test_script.cpp)
asst4_test(test_headless test_headless.cpp)
target_compile_definitions(test_headless PRIVATE ASST4_HEADLESS="$<TARGET_FILE:asst4-headless>"
                                                 ASST4_PROJECT_VERSION="${PROJECT_VERSION}"
                                                 ASST4_TEST_SCRIPTS="${CMAKE_CURRENT_SOURCE_DIR}/scripts")
add_dependencies(test_headless asst4-headless)
asst4_test(test_signals test_signals.cpp)
target_compile_definitions(test_signals PRIVATE ASST4_HEADLESS="$<TARGET_FILE:asst4-headless>")
add_dependencies(test_signals asst4-headless)

# Comparing states and frames: the library, asst4-compare, expectations in scripts, --strict,
# --out-dir and batch runs.
asst4_test(test_compare test_compare.cpp)
target_link_libraries(test_compare PRIVATE asst4_compare)
target_compile_definitions(test_compare PRIVATE ASST4_COMPARE="$<TARGET_FILE:asst4-compare>"
                                                ASST4_HEADLESS="$<TARGET_FILE:asst4-headless>")
add_dependencies(test_compare asst4-compare asst4-headless)
asst4_test(test_expect test_expect.cpp)
target_compile_definitions(test_expect PRIVATE ASST4_HEADLESS="$<TARGET_FILE:asst4-headless>")
add_dependencies(test_expect asst4-headless)
asst4_test(test_batch test_batch.cpp)
target_compile_definitions(test_batch PRIVATE ASST4_HEADLESS="$<TARGET_FILE:asst4-headless>")
add_dependencies(test_batch asst4-headless)

# Reliability. The fuzz targets' own checks replayed without libFuzzer on their seed
# corpus and on every input a fuzzer crashed with (tests/fuzz/regressions/TARGET).
foreach(target fuzz_script fuzz_pose)
  add_executable(${target}_replay fuzz/${target}.cpp fuzz/standalone_main.cpp)
  asst4_link_headless(${target}_replay)
  add_test(NAME ${target}_regressions COMMAND ${target}_replay ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target}
                                                ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/${target})
endforeach()
# The short soaks (make soak runs 10^6 events).
add_executable(asst4-soak soak/soak.cpp)
asst4_link_headless(asst4-soak)
target_include_directories(asst4-soak PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME soak_short COMMAND asst4-soak --events 10000 --frame-every 20)
add_test(NAME soak_short_gl2 COMMAND asst4-soak --events 3000 --frame-every 20 --shaders gl2 --seed 7)
set_tests_properties(soak_short soak_short_gl2 PROPERTIES TIMEOUT 600)
# Ownership and flat memory; valgrind over a headless session (not in a sanitizer build, which
# valgrind cannot run); bad inputs to both programs.
asst4_test(test_memory sanitizers/test_memory.cpp)
if(NOT ASST4_SANITIZE)
  add_test(NAME valgrind_headless_session
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/valgrind_headless.sh $<TARGET_FILE:asst4-headless>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(valgrind_headless_session PROPERTIES TIMEOUT 600)
endif()
asst4_test(test_bad_inputs test_bad_inputs.cpp)
target_compile_definitions(test_bad_inputs PRIVATE ASST4_HEADLESS="$<TARGET_FILE:asst4-headless>"
                           ASST4_WINDOW="$<TARGET_FILE:asst4>" ASST4_SHADER_DIR="${CMAKE_BINARY_DIR}/shaders")
add_dependencies(test_bad_inputs asst4-headless asst4)
add_test(NAME window_bad_gl_version COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/window/bad_gl_version.sh ${CMAKE_BINARY_DIR})
set_tests_properties(window_bad_gl_version PROPERTIES TIMEOUT 120)

# The grader (grading/): the reference passes every check, each seeded mistake fails the check it
# names and costs points only in its task, submissions with some tasks done score their weights, a
# compile error fails only its task's checks, two grades at once agree with one at a time; the
# starter (make starter) holds no reference code, builds, and fails the Task 2 and Task 3 checks.
# Each builds a tree of its own once (kept in the build folder), so they run one at a time.
# The documents' pictures are made by the code: drawn again, they equal the committed ones.
add_test(NAME docs_pictures_are_current
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/docs_pictures_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
# The docs: the map of docs/code.md names every top-level file and folder, and no link leads nowhere.
add_test(NAME docs_map_names_every_top_level_entry
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/docs_map_test.sh ${PROJECT_SOURCE_DIR})
add_test(NAME docs_links_resolve COMMAND sh ${PROJECT_SOURCE_DIR}/scripts/check-links.sh ${PROJECT_SOURCE_DIR})
# Every C++ source follows .clang-format (scripts/check-format.sh --fix formats them).
add_test(NAME format_follows_clang_format COMMAND sh ${PROJECT_SOURCE_DIR}/scripts/check-format.sh ${PROJECT_SOURCE_DIR})
# No folder includes one above it (the app, session/, front/, grading/: docs/code.md).
add_test(NAME layers_include_only_below
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/layers-test)

# The starter teaches without answering: no region's starter text writes a statement of its
# reference code; and the starter README's map of the handout's names resolves in this tree.
add_test(NAME grading_starter_texts_answer_nothing
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/grading/starter_answers_test.sh ${PROJECT_SOURCE_DIR})
add_test(NAME grading_handout_map_resolves
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/grading/handout_map_test.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_SOURCE_DIR}/grading/instructor/STARTER-README.md)
asst4_test(test_grading test_grading.cpp)
target_link_libraries(test_grading PRIVATE asst4_grading)

if(NOT ASST4_SANITIZE)  # full builds of their own; the sanitizer build runs the suite above only
  add_test(NAME grading_reference_and_mistakes
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/grading/grader_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   ${CMAKE_BINARY_DIR}/grading-test)
  add_test(NAME grading_starter
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/grading/starter_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   ${CMAKE_BINARY_DIR}/starter-test)
  # Right answers written differently from the reference's grade 100 (tests/grading/right-answers/).
  add_test(NAME grading_right_answers
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/grading/right_answers_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   ${CMAKE_BINARY_DIR}/right-answers-test ${CMAKE_BINARY_DIR}/grading-test/cache)
  set_tests_properties(grading_reference_and_mistakes grading_starter grading_right_answers
                       PROPERTIES TIMEOUT 2400 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
  # Submissions whose build reaches for the reference, a private check or /dev/zero do not compile.
  add_test(NAME grading_hostile_builds
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/grading/hostile_build_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   ${CMAKE_BINARY_DIR}/hostile-build-test ${CMAKE_BINARY_DIR}/grading-test/cache)
  set_tests_properties(grading_hostile_builds PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
  # The check files are the runner's own scripts: its expect lines pass on the reference too.
  add_test(NAME grading_checks_pass_the_runners_expectations
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/grading/runner_agrees_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   ${CMAKE_BINARY_DIR}/runner-agrees-test)
  set_tests_properties(grading_checks_pass_the_runners_expectations PROPERTIES TIMEOUT 300)
  # The shader cache the reference makes: copied into each run, never changed by one, and a grade
  # that does not depend on it.
  add_test(NAME grading_shader_cache
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/grading/shader_cache_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   ${CMAKE_BINARY_DIR}/shader-cache-test)
  set_tests_properties(grading_shader_cache PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()

# The grader's confinement layer against small hostile programs. The hostile program is built
# without sanitizers, so that its crashes and its allocations are its own.
add_executable(sandbox_hostile sandbox/hostile.cpp)
set_property(TARGET sandbox_hostile PROPERTY COMPILE_OPTIONS "")
set_property(TARGET sandbox_hostile PROPERTY LINK_OPTIONS "")
asst4_test(test_sandbox test_sandbox.cpp)
target_link_libraries(test_sandbox PRIVATE asst4_sandbox)
target_compile_definitions(test_sandbox PRIVATE ASST4_HOSTILE="$<TARGET_FILE:sandbox_hostile>"
                                                ASST4_HEADLESS="$<TARGET_FILE:asst4-headless>"
                                                ASST4_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_sandbox sandbox_hostile asst4-headless)
# No namespace can be made under it (as in Docker): the sandbox's tests of the uid level.
add_executable(deny_namespaces sandbox/deny_namespaces.cpp)
set_property(TARGET deny_namespaces PROPERTY COMPILE_OPTIONS "")
set_property(TARGET deny_namespaces PROPERTY LINK_OPTIONS "")
target_compile_options(deny_namespaces PRIVATE ${ASST4_WARNINGS})
add_dependencies(test_sandbox deny_namespaces)
# The same tests at the other levels (ctest names sandbox_at_rootless, sandbox_at_rootless_refused,
# sandbox_at_uid; about 20 s each, the refused one about 6 s): as an ordinary user, and as root where no namespace can be made. Where the kernel refuses
# an ordinary user a user namespace, sandbox_at_rootless tests instead that the sandbox refuses every
# run and says why; sandbox_at_rootless_refused makes that happen (deny_namespaces), so the refusal
# is tested on every machine. Need root, else skipped.
foreach(level rootless rootless-refused uid)
  set(deny "")
  if(NOT level STREQUAL "rootless")
    set(deny $<TARGET_FILE:deny_namespaces>)
  endif()
  string(REPLACE "-" "_" name ${level})
  add_test(NAME sandbox_at_${name}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sandbox/levels_test.sh ${level} ${deny} $<TARGET_FILE:test_sandbox>)
  set_tests_properties(sandbox_at_${name} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()
# Hostile builds (g++ through asst4-sandbox), at the strongest level and at uid (about 10 s each).
add_test(NAME sandbox_hostile_builds
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sandbox/compile_test.sh $<TARGET_FILE:asst4-sandbox>
                 ${CMAKE_BINARY_DIR}/sandbox-builds)
add_test(NAME sandbox_hostile_builds_at_uid
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sandbox/compile_test.sh $<TARGET_FILE:asst4-sandbox>
                 ${CMAKE_BINARY_DIR}/sandbox-builds-uid $<TARGET_FILE:deny_namespaces>)
set_tests_properties(sandbox_hostile_builds sandbox_hostile_builds_at_uid PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
add_dependencies(test_sandbox asst4-sandbox)
# In a chroot whose / is not a mount point, namespaces fail and the sandbox falls back (< 1 s).
add_test(NAME sandbox_falls_back_in_a_chroot
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sandbox/chroot_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/sandbox-chroot)
set_tests_properties(sandbox_falls_back_in_a_chroot PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77)

# Hostile submissions against make grade (needs root, else skipped); shares the grader test's
# harness cache, so it rebuilds only picker.cpp.
if(NOT ASST4_SANITIZE)
  add_test(NAME grading_hostile_submissions
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/grading/hostile_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   ${CMAKE_BINARY_DIR}/hostile-test ${CMAKE_BINARY_DIR}/grading-test/cache $<TARGET_FILE:deny_namespaces>)
  set_tests_properties(grading_hostile_submissions PROPERTIES TIMEOUT 1200 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
  # The report arrives whatever a submission prints or holds (not UTF-8, binary), and replaces the
  # previous one whole; shares the grader test's harness cache too.
  add_test(NAME grading_report_always_arrives
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/grading/report_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   ${CMAKE_BINARY_DIR}/report-test ${CMAKE_BINARY_DIR}/grading-test/cache)
  set_tests_properties(grading_report_always_arrives PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
  # A submission that hangs in every check costs the grade's timeout budget, not a timeout a check.
  add_test(NAME grading_hang_budget
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/grading/hang_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   ${CMAKE_BINARY_DIR}/hang-test ${CMAKE_BINARY_DIR}/grading-test/cache)
  set_tests_properties(grading_hang_budget PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
  # Grading in a simulated container (root, namespaces denied): make grade and make grade-all refuse
  # while others can read the tree; once it is locked as they say, four one-line #includes of the
  # reference do not compile and no run reads a private check (needs root, else skipped).
  add_test(NAME grading_in_a_container
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/grading/container_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   ${CMAKE_BINARY_DIR}/container-test ${CMAKE_BINARY_DIR}/grading-test/cache $<TARGET_FILE:deny_namespaces>)
  set_tests_properties(grading_in_a_container PROPERTIES TIMEOUT 1200 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
endif()
# scripts/cpus.sh: the CPUs a container's cgroup quota gives (setup.sh builds with them).
add_test(NAME scripts_cpus_from_cgroup
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/grading/cpus_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/cpus-test)

# Every source of the window program compiled as a Windows compiler (MinGW-w64, against freeglut)
# and a macOS one (__APPLE__, macOS's classic GLUT only) see it, syntax only, warnings as errors.
set(window_sources)
foreach(target asst4 asst4_replay asst4_session asst4_core asst4_keys asst4_files)
  get_target_property(sources ${target} SOURCES)
  list(APPEND window_sources ${sources})
endforeach()
add_test(NAME cross_windows_compile
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cross/compile_check.sh windows ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/cross-windows ${window_sources} app/platform/windows.cpp grading/probe/probe.cpp)
add_test(NAME cross_macos_compile
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cross/compile_check.sh macos ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/cross-macos ${window_sources} app/platform/posix.cpp grading/probe/probe.cpp)
set_tests_properties(cross_windows_compile cross_macos_compile PROPERTIES SKIP_RETURN_CODE 77 LABELS cross)

# The grading services' autograders played in a private root (needs root, else skipped): the
# Gradescope and PrairieLearn zips, setup.sh once, then run_autograder with namespace creation
# denied by deny_namespaces where that program is built; and make grade-all on a class of 20.
if(NOT ASST4_SANITIZE)
  if(TARGET deny_namespaces)
    set(asst4_deny_namespaces $<TARGET_FILE:deny_namespaces>)
  else()
    set(asst4_deny_namespaces none)
  endif()
  add_test(NAME grading_autograder_services
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/grading/autograder_test.sh ${PROJECT_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR}/autograder-test ${asst4_deny_namespaces})
  add_test(NAME grading_grade_all
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/grading/grade_all_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   ${CMAKE_BINARY_DIR}/grade-all-test ${CMAKE_BINARY_DIR}/grading-test/cache)
  set_tests_properties(grading_autograder_services grading_grade_all PROPERTIES TIMEOUT 1800 RUN_SERIAL TRUE
                       SKIP_RETURN_CODE 77)
endif()
