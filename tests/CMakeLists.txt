find_package(GTest REQUIRED)
include(GoogleTest)
# Header-only Boost.Multiprecision for the quad-precision eigenvalues of the placement benchmark's
# pole error: support/high_precision.cpp, a library of its own so that Boost's compile definitions
# stay out of the precompiled headers of the other test sources.
find_package(Boost 1.68 REQUIRED)
add_library(ctl_test_high_precision STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/high_precision.cpp)
target_link_libraries(ctl_test_high_precision PRIVATE Boost::headers Eigen3::Eigen ctl_warnings)

# Helpers shared by the test suites: running a program as a child process, reading its JSON.
file(GLOB SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
list(FILTER SUPPORT_SOURCES EXCLUDE REGEX "high_precision\\.cpp$")
# The checkout's and the programs' folders, in one generated file (test_paths.hpp says why).
get_property(CTL_PROGRAM_LIST GLOBAL PROPERTY CTL_PROGRAMS)
configure_file(support/test_paths.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/test_paths.cpp @ONLY)
add_library(ctl_test_support STATIC ${SUPPORT_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/test_paths.cpp)
# Tests also read the models the programs share (chapters/*.hpp), e.g. the capstone's cart-pole.
target_include_directories(ctl_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support ${PROJECT_SOURCE_DIR}/chapters)
target_link_libraries(ctl_test_support PUBLIC ctl ctl_optimize ctl_program GTest::gtest ctl_warnings)
target_link_libraries(ctl_test_support PUBLIC ctl_test_high_precision)
# Test code (and the grader, which shares this precompiled header set) at -O1, after the build
# type's -O3 on the command line: it compiles in about 60 % of the time, and what the tests
# measure is the library's code, which stays at -O3 (docs/BUILD.md has the numbers). At -O1 gcc 12
# warns "may be used uninitialized" inside Eigen's comma initializer (a known false positive).
target_compile_options(ctl_test_support PUBLIC -O1 $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
if(CTL_USE_PCH)
  target_precompile_headers(ctl_test_support PUBLIC <Eigen/Dense> <gtest/gtest.h> <nlohmann/json.hpp> <ctl/ctl.hpp>
                            ${CTL_EIGEN_INSTANCES})
endif()

# A test's time limit (CTest): the sanitized programs run 5-15 times slower (run_program.hpp).
if(CTL_SANITIZE)
  set(CTL_TEST_TIMEOUT 1200)
else()
  set(CTL_TEST_TIMEOUT 300)
endif()
set(CTL_TEST_TIMEOUT ${CTL_TEST_TIMEOUT} PARENT_SCOPE)  # for tests/grading/ (added after grading/)

# ctl_register_suites(<target> <label>): CTest runs each GoogleTest suite of the executable as one
# test, each value-parameterised test as one (cmake/ctl_test_suites.cmake, when ctest starts).
function(ctl_register_suites target label)
  set(include_file ${CMAKE_CURRENT_BINARY_DIR}/${target}_suites.cmake)
  file(GENERATE OUTPUT ${include_file} CONTENT
"set(CTL_SUITE_EXECUTABLE [==[$<TARGET_FILE:${target}>]==])
set(CTL_SUITE_TARGET [==[${target}]==])
set(CTL_SUITE_WORKING_DIR [==[${CMAKE_CURRENT_BINARY_DIR}]==])
set(CTL_SUITE_LABEL [==[${label}]==])
set(CTL_SUITE_TIMEOUT [==[${CTL_TEST_TIMEOUT}]==])
include([==[${PROJECT_SOURCE_DIR}/cmake/ctl_test_suites.cmake]==])
")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${include_file})
endfunction()

# ctl_add_suite(<target> <label> <folder>): every .cpp in the folder is one suite executable.
function(ctl_add_suite target label folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ctl_test_support GTest::gtest_main ctl_warnings)
  if(CTL_USE_PCH)
    target_precompile_headers(${target} REUSE_FROM ctl_test_support)
  endif()
  ctl_register_suites(${target} ${label})
endfunction()

ctl_add_suite(ctl_unit_tests unit lib)
ctl_add_suite(ctl_property_tests property property)
ctl_add_suite(ctl_badinput_tests badinput badinput)
if(CTL_BUILD_PROGRAMS)
  ctl_add_suite(ctl_program_tests program programs)
  if(TARGET ctl_program_tests)
    get_property(programs GLOBAL PROPERTY CTL_PROGRAMS)
    get_property(without_solutions GLOBAL PROPERTY CTL_CHAPTERS_WITHOUT_SOLUTIONS)
    add_dependencies(ctl_program_tests ${programs} ${without_solutions})
    # The case studies' models and controllers are tested as libraries too.
    target_link_libraries(ctl_program_tests PRIVATE wheeled_robot quadcopter_model)
  endif()
endif()

# The exercise programs as a student runs them, and the solutions on the lecture's data.
if(CTL_BUILD_PROGRAMS)
  ctl_add_suite(ctl_exercise_tests exercise exercises)
  if(TARGET ctl_exercise_tests)
    get_property(programs GLOBAL PROPERTY CTL_PROGRAMS)
    add_dependencies(ctl_exercise_tests ${programs})
    # The checks of the reference solutions' answers are compiled only with solutions/.
    if(TARGET ex01_solution)
      target_compile_definitions(ctl_exercise_tests PRIVATE CTL_WITH_SOLUTIONS)
    endif()
  endif()
endif()

# The hints (tests/hints): every skeleton exercises/exNN.cpp with the code of each hint inserted
# before its throw, built as the student's file is (ctl_student_source) into build/hint_check/exNN;
# tests/exercises/test_hints.cpp runs them on the lecture's data (every item must stay "open").
if(CTL_BUILD_PROGRAMS AND TARGET ctl_exercise_tests)
  add_library(ctl_hint_code STATIC hints/hint_code.cpp)
  target_include_directories(ctl_hint_code PUBLIC hints)
  target_link_libraries(ctl_hint_code PRIVATE ctl_warnings)
  add_executable(write_hint_check hints/write_hint_check.cpp)
  target_link_libraries(write_hint_check PRIVATE ctl_hint_code ctl_warnings)
  set_target_properties(write_hint_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  target_link_libraries(ctl_exercise_tests PRIVATE ctl_hint_code)
  foreach(ex ${CTL_EXERCISES})
    set(skeleton ${PROJECT_SOURCE_DIR}/exercises/${ex}.cpp)
    set(checked ${CMAKE_CURRENT_BINARY_DIR}/${ex}_hints.cpp)
    add_custom_command(OUTPUT ${checked} COMMAND write_hint_check ${skeleton} ${checked} exercises/${ex}.cpp
                       DEPENDS write_hint_check ${skeleton} COMMENT "The hints of exercises/${ex}.cpp as code")
    add_executable(${ex}_hint_check ${checked} ${PROJECT_BINARY_DIR}/exercises/${ex}_main.cpp)
    target_link_libraries(${ex}_hint_check PRIVATE ${ex}_items ctl_program)
    ctl_student_source(${checked})
    set_property(SOURCE ${checked} APPEND PROPERTY COMPILE_OPTIONS -Wno-unused-variable -Wno-unused-but-set-variable)
    set_target_properties(${ex}_hint_check PROPERTIES OUTPUT_NAME ${ex} RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/hint_check)
    add_dependencies(ctl_exercise_tests ${ex}_hint_check)
  endforeach()
endif()

# A student's size mistake (tests/exercises/student_mistake/ex08.cpp, built as exercises/exNN.cpp
# are): item 2 stops with "size mismatch", the program runs to the end.
if(CTL_BUILD_PROGRAMS AND TARGET ex08_items)
  add_executable(ex08_student_mistake exercises/student_mistake/ex08.cpp ${PROJECT_BINARY_DIR}/exercises/ex08_main.cpp)
  target_link_libraries(ex08_student_mistake PRIVATE ex08_items ctl_program ctl_warnings)
  ctl_student_source(exercises/student_mistake/ex08.cpp)
  add_test(NAME exercise.student_size_mismatch COMMAND ex08_student_mistake --item 2)
  set_tests_properties(exercise.student_size_mismatch PROPERTIES LABELS exercise
                       PASS_REGULAR_EXPRESSION "error: size mismatch or index out of range: Eigen checked `[^`]*rows")
  # Under the sanitizers UBSan stops the null member access first, and names the line itself.
  if(CTL_SANITIZE)
    set(crash_report "student_mistake/ex08.cpp:[0-9]+:[0-9]+: runtime error: member access within null pointer")
  else()
    set(crash_report "ex08[_a-z]*: item 3 \\(演習8-3\\) crashed: [^\n]*\n  at [^\n]*student_mistake/ex08.cpp:[0-9]+")
  endif()
  add_test(NAME exercise.student_crash COMMAND bash -c "$<TARGET_FILE:ex08_student_mistake> --item 3 2>&1; true")
  set_tests_properties(exercise.student_crash PROPERTIES LABELS exercise PASS_REGULAR_EXPRESSION "${crash_report}")
endif()

# The fuzz targets' corpus and reproducers replayed (the fuzzing itself: ./workbench fuzz, tests/fuzz).
if(CTL_BUILD_PROGRAMS AND TARGET ex01_solution)
  ctl_add_suite(ctl_fuzz_replay fuzz fuzz/replay)
  target_sources(ctl_fuzz_replay PRIVATE fuzz/targets/grader_output_target.cpp fuzz/targets/figure_target.cpp)
  target_include_directories(ctl_fuzz_replay PRIVATE fuzz/targets)
  target_link_libraries(ctl_fuzz_replay PRIVATE ctl_grader_output)  # grading/CMakeLists.txt
  get_property(programs GLOBAL PROPERTY CTL_PROGRAMS)
  add_dependencies(ctl_fuzz_replay ${programs})
endif()

# The front door: ./workbench list shows every program the build makes, in the lecture's order
# (each chapter N followed by its exercise exNN).
get_property(listed_programs GLOBAL PROPERTY CTL_PROGRAMS)
add_test(NAME workbench.list
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/frontdoor/check_list.sh ${PROJECT_SOURCE_DIR}/workbench
                 ${PROJECT_SOURCE_DIR}/scripts/course_map.tsv ${listed_programs})
set_tests_properties(workbench.list PROPERTIES LABELS program)

# The compiler's messages on a MATLAB user's mistakes get one line of advice (scripts/compiler_advice).
get_target_property(eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
add_test(NAME workbench.compiler_advice
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DCXX=${CMAKE_CXX_COMPILER}
                 -DEIGEN_INCLUDE=${eigen_include} -DWORK_DIR=${CMAKE_BINARY_DIR}/compiler-advice-test
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/check_compiler_advice.cmake)
set_tests_properties(workbench.compiler_advice PROPERTIES LABELS program)

# ./workbench run exNN --plot DIR --compare: the reference's curves over the student's.
if(TARGET ex04_solution)
  add_test(NAME workbench.plot_compare
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                   -DWORK_DIR=${CMAKE_BINARY_DIR}/plot-compare-test -P ${CMAKE_CURRENT_SOURCE_DIR}/programs/check_plot_compare.cmake)
  set_tests_properties(workbench.plot_compare PROPERTIES LABELS program)
endif()

# The plot script's label handling (combining marks as accents), colours and y range, and the
# index page's order, tested directly with Debian's Python and matplotlib (./workbench installs them).
add_test(NAME plot.script COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/frontdoor/test_plot_script.py)
set_tests_properties(plot.script PROPERTIES LABELS program)

# The page of the figures (./workbench plot DIR, as after the tour with --plot DIR) loads in headless
# Chromium with every image found.
if(TARGET ch04_time_response AND TARGET ch05_stability)
  add_test(NAME workbench.index_page
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/frontdoor/check_index_page.sh ${PROJECT_SOURCE_DIR}/workbench
                   ${CMAKE_BINARY_DIR}/bin ${CMAKE_CURRENT_BINARY_DIR}/index-page-test)
  set_tests_properties(workbench.index_page PROPERTIES LABELS program TIMEOUT ${CTL_TEST_TIMEOUT})
endif()

# ./workbench run exNN runs under the grader's time limit and says when it stops the program.
if(TARGET ex09_solution)
  add_test(NAME workbench.exercise_time_limit
           COMMAND ${CMAKE_COMMAND} -E env CTL_BUILD_DIR=${CMAKE_BINARY_DIR} CTL_ITEM_SECONDS=0.0005
                   ${PROJECT_SOURCE_DIR}/workbench run ex09_solution)
  set_tests_properties(workbench.exercise_time_limit PROPERTIES LABELS program
                       PASS_REGULAR_EXPRESSION "ex09_solution stopped after [0-9.]+ s, the grader's limit \\(0.0005 s per item\\)")
endif()

# Packaging: install into a scratch prefix and build an outside project with find_package(ctl).
add_test(NAME packaging.find_package
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_BINARY_DIR}/packaging-test
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/packaging/check_find_package.cmake)
set_tests_properties(packaging.find_package PROPERTIES LABELS packaging TIMEOUT 600)

if(CTL_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  if(NOT TARGET wheeled_robot)  # the case studies' libraries come with the programs
    list(FILTER BENCH_SOURCES EXCLUDE REGEX "bench_wheeled_robot|bench_quadcopter")
  endif()
  if(BENCH_SOURCES)
    add_executable(ctl_bench ${BENCH_SOURCES})
    target_link_libraries(ctl_bench PRIVATE ctl ctl_optimize ctl_program benchmark::benchmark_main ctl_warnings)
    if(CTL_USE_PCH)
      target_precompile_headers(ctl_bench REUSE_FROM ctl_program_pch)
    endif()
    target_include_directories(ctl_bench PRIVATE ${PROJECT_SOURCE_DIR}/chapters)
    if(TARGET wheeled_robot)
      target_link_libraries(ctl_bench PRIVATE wheeled_robot quadcopter_model)
    endif()
  endif()
endif()
