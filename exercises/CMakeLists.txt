# Exercise programs: one per 演習 N.
#   exNN.hpp        the item functions (shared by the skeleton and the solution)
#   exNN.cpp        the student skeleton (every body throws ctl::NotImplemented with a hint)
#   exNN_main.cpp   the program (items; the driver of lib/program: --item, --input, --json,
#                   --plot), compiled once
#   data/exNN.json  the data: every --input key with its shape, meaning and the lecture's value,
#                   built in as exNN_data.hpp (cmake/exercise_data.cmake)
# exNN = program + skeleton; solutions/CMakeLists.txt adds exNN_solution = program + solution.
set(CTL_EXERCISES ex01 ex02 ex03 ex04 ex05 ex06 ex07 ex08 ex09 ex10)
set(CTL_EXERCISES ${CTL_EXERCISES} PARENT_SCOPE)

foreach(ex ${CTL_EXERCISES})
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${ex}_main.cpp)
    continue()
  endif()
  ctl_exercise_data(${ex})
  add_library(${ex}_driver OBJECT ${ex}_main.cpp)
  target_link_libraries(${ex}_driver PUBLIC ctl_program PRIVATE ctl_warnings)
  target_include_directories(${ex}_driver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CTL_EXERCISE_DATA_DIR})
  if(CTL_USE_PCH)
    target_precompile_headers(${ex}_driver REUSE_FROM ctl_program_pch)
  endif()
  ctl_add_program(${ex} ${ex}.cpp $<TARGET_OBJECTS:${ex}_driver>)
  target_link_libraries(${ex} PRIVATE ${ex}_driver)
endforeach()
