# Exercise programs: one per 演習 N.
#   exNN.hpp        the item functions (shared by the skeleton and the solution)
#   exNN.cpp        the student skeleton (every body throws ctl::NotImplemented with a hint)
#   exNN_main.cpp   the driver (data, --item, --input, --json, --plot), compiled once
# exNN = driver + skeleton; solutions/CMakeLists.txt adds exNN_solution = driver + solution.
set(CTL_EXERCISES ex01 ex02 ex03 ex04 ex05 ex06 ex07 ex08 ex09 ex10)
set(CTL_EXERCISES ${CTL_EXERCISES} PARENT_SCOPE)

add_library(ctl_exercise_driver STATIC exercise_driver.cpp)
target_link_libraries(ctl_exercise_driver PUBLIC ctl nlohmann_json::nlohmann_json PRIVATE ctl_warnings)
target_include_directories(ctl_exercise_driver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
if(CTL_USE_PCH)
  target_precompile_headers(ctl_exercise_driver REUSE_FROM ctl_program_pch)
endif()

foreach(ex ${CTL_EXERCISES})
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${ex}_main.cpp)
    continue()
  endif()
  add_library(${ex}_driver OBJECT ${ex}_main.cpp)
  target_link_libraries(${ex}_driver PUBLIC ctl_exercise_driver PRIVATE ctl_warnings)
  if(CTL_USE_PCH)
    target_precompile_headers(${ex}_driver REUSE_FROM ctl_program_pch)
  endif()
  ctl_add_program(${ex} ${ex}.cpp $<TARGET_OBJECTS:${ex}_driver>)
  target_link_libraries(${ex} PRIVATE ctl_exercise_driver)
endforeach()
