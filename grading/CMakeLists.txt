# The autograder ctl_grading: the framework (grader.hpp, grader.cpp: running a graded program as an
# untrusted child, scoring, the score table, results.json), what it reads from a graded program
# (grader_output.hpp) and the graded tests of the exercises (grading_tests.cpp). The grader
# computes its references with ctl; it never links the solutions. What CTest runs with it (the
# solutions, the skeletons, the broken programs): tests/grading/CMakeLists.txt. It is a GoogleTest
# program that runs the programs with the test support's child runner
# (tests/support/run_program.hpp), so it is built with the tests (the top-level CMakeLists.txt).
find_package(GTest REQUIRED)

# What the grader reads from a graded program (no GoogleTest: the fuzz build compiles it too).
add_library(ctl_grader_output STATIC grader_output.cpp)
target_include_directories(ctl_grader_output PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ctl_grader_output PUBLIC ctl_program PRIVATE ctl_warnings)

add_executable(ctl_grading grader.cpp grading_tests.cpp)
target_link_libraries(ctl_grading PRIVATE ctl_test_support ctl_grader_output GTest::gtest ctl_warnings)
if(CTL_USE_PCH)
  target_precompile_headers(ctl_grading REUSE_FROM ctl_test_support)
endif()
