# Reference solutions: solutions/exNN.cpp, the same functions as the skeleton exercises/exNN.cpp
# (declared in exercises/exNN.hpp), compiled once (the object library exNN_reference) into
#   exNN_solution   the exercise program (main + the items of exercises/exNN_items.cpp) with them
#   chapter N       which then walks through its 演習 with them (chapters/chapter_exercise.hpp)
# This folder is optional: a course without published solutions deletes it.
foreach(ex ${CTL_EXERCISES})
  if(TARGET ${ex}_items AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${ex}.cpp)
    add_library(${ex}_reference OBJECT ${ex}.cpp)
    target_link_libraries(${ex}_reference PUBLIC ${ex}_items PRIVATE ctl_warnings)
    if(CTL_USE_PCH)
      target_precompile_headers(${ex}_reference REUSE_FROM ctl_program_pch)
    endif()
    ctl_add_program(${ex}_solution ${PROJECT_BINARY_DIR}/exercises/${ex}_main.cpp)
    target_link_libraries(${ex}_solution PRIVATE ${ex}_items ${ex}_reference)
  endif()
endforeach()
