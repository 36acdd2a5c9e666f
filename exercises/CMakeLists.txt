# Exercise programs: one per 演習 N.
#   exNN.hpp        the item functions (shared by the skeleton and the solution)
#   exNN.cpp        the student skeleton (every body throws ctl::NotImplemented with a hint)
#   exNN_items.cpp  the items, exNN::definition() (exercise_definitions.hpp): each reads its data,
#                   calls its function, writes the answers; compiled once (the object library
#                   exNN_items), run by the programs and, with solutions/, by chapter N
#   data/exNN.json  the data: every --input key with its shape, meaning and the lecture's value,
#                   built in as exNN_data.hpp (cmake/exercise_data.cmake)
# exNN = main (generated from exercise_main.cpp.in) + items + skeleton; solutions/CMakeLists.txt
# adds exNN_solution = main + items + solution.
set(CTL_EXERCISES ex01 ex02 ex03 ex04 ex05 ex06 ex07 ex08 ex09 ex10)

# A student's source: Eigen's size and index checks on, each failure thrown (student_checks.hpp),
# libstdc++'s assertions (std::vector indexes) and debug information; no precompiled header (it
# was built without them). The solutions, the items, the library and the grader are unchanged.
function(ctl_student_source file)
  set_source_files_properties(${file} PROPERTIES SKIP_PRECOMPILE_HEADERS ON
                              COMPILE_OPTIONS "-include;${PROJECT_SOURCE_DIR}/exercises/student_checks.hpp;-UNDEBUG;-D_GLIBCXX_ASSERTIONS;-g;-O1")
endfunction()
set(CTL_EXERCISES ${CTL_EXERCISES} PARENT_SCOPE)

foreach(ex ${CTL_EXERCISES})
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${ex}_items.cpp)
    continue()
  endif()
  ctl_exercise_data(${ex})
  add_library(${ex}_items OBJECT ${ex}_items.cpp)
  target_link_libraries(${ex}_items PUBLIC ctl_program PRIVATE ctl_warnings)
  target_include_directories(${ex}_items PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CTL_EXERCISE_DATA_DIR})
  if(CTL_USE_PCH)
    target_precompile_headers(${ex}_items REUSE_FROM ctl_program_pch)
  endif()
  set(EXERCISE ${ex})
  configure_file(exercise_main.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/${ex}_main.cpp @ONLY)
  ctl_add_program(${ex} ${ex}.cpp ${CMAKE_CURRENT_BINARY_DIR}/${ex}_main.cpp)
  ctl_student_source(${ex}.cpp)
  target_link_libraries(${ex} PRIVATE ${ex}_items)
endforeach()
