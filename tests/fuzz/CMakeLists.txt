# libFuzzer targets (a clang build of their own: ./workbench fuzz [SECONDS] configures build-fuzz
# with -DCTL_FUZZ=ON and runs each target on its seed corpus, tests/fuzz/corpus/<target>/).
#   fuzz_exercise_input  the exercise programs' --input file (the ten solutions' main() linked in)
#   fuzz_grader_output   the grader reading a graded program's --json output
#   fuzz_figure_file     the figure-file writer fed arbitrary figures
# The normal build replays the corpus and every reproducer in tests/fuzz/regressions/<target>/
# as the CTest tests of label fuzz (tests/fuzz/replay).
add_library(ctl_fuzz_targets STATIC targets/grader_output_target.cpp targets/figure_target.cpp
            ${PROJECT_SOURCE_DIR}/grading/grader_output.cpp)
target_include_directories(ctl_fuzz_targets PUBLIC targets ${PROJECT_SOURCE_DIR}/grading)
target_link_libraries(ctl_fuzz_targets PUBLIC ctl ctl_program PRIVATE ctl_warnings)

foreach(target fuzz_grader_output fuzz_figure_file)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE ctl_fuzz_targets ctl_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# The exercise programs: each exercises/exNN_items.cpp with the solution solutions/exNN.cpp, and
# its data (exercises/data/exNN.json) built in as in the normal build (cmake/exercise_data.cmake).
set(exercises ${PROJECT_SOURCE_DIR}/exercises)
add_executable(fuzz_exercise_input fuzz_exercise_input.cpp)
target_include_directories(fuzz_exercise_input PRIVATE targets ${exercises})
target_link_libraries(fuzz_exercise_input PRIVATE ctl_program ctl_warnings)
target_link_options(fuzz_exercise_input PRIVATE -fsanitize=fuzzer)
foreach(n 01 02 03 04 05 06 07 08 09 10)
  ctl_exercise_data(ex${n})
  add_library(fuzz_ex${n} OBJECT ${exercises}/ex${n}_items.cpp ${PROJECT_SOURCE_DIR}/solutions/ex${n}.cpp)
  target_include_directories(fuzz_ex${n} PRIVATE ${exercises} ${CTL_EXERCISE_DATA_DIR})
  target_link_libraries(fuzz_ex${n} PRIVATE ctl_program ctl_warnings)
  target_sources(fuzz_exercise_input PRIVATE $<TARGET_OBJECTS:fuzz_ex${n}>)
endforeach()
