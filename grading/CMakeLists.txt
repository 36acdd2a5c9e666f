# The autograder ctl_grading: the framework (grader.hpp, grader.cpp: running a graded program as an
# untrusted child on each variant's data, the comparisons; grader_main.cpp: the command line, the
# score table, results.json), what it reads from a graded program (grader_output.hpp) and the
# graders of the exercises, one file each (exNN.cpp, sharing shared.hpp). The grader computes its
# references with ctl; it never links the solutions. What CTest runs with it (the solutions, the
# skeletons, the broken programs): tests/grading/CMakeLists.txt. It is a GoogleTest program that
# runs the programs with the test support's child runner (tests/support/run_program.hpp), so it is
# built with the tests (the top-level CMakeLists.txt).
find_package(GTest REQUIRED)

# What the grader reads from a graded program (no GoogleTest: the fuzz build compiles it too).
add_library(ctl_grader_output STATIC grader_output.cpp)
target_include_directories(ctl_grader_output PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ctl_grader_output PUBLIC ctl_program PRIVATE ctl_warnings)

# The exercises' graders, one file each (the score table and results.json list them ex01 … ex10,
# whatever order they are linked in: grader_main.cpp sorts them).
set(graded ex01 ex02 ex03 ex04 ex05 ex06 ex07 ex08 ex09 ex10)
list(TRANSFORM graded APPEND .cpp)
add_executable(ctl_grading grader.cpp grader_main.cpp sandbox.cpp shared.cpp ${graded})
target_link_libraries(ctl_grading PRIVATE ctl_test_support ctl_grader_output GTest::gtest ctl_warnings)
if(CTL_USE_PCH)
  target_precompile_headers(ctl_grading REUSE_FROM ctl_test_support)
endif()
