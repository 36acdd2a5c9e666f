# Reference solutions: exNN_solution = the driver of exercises/exNN_main.cpp + solutions/exNN.cpp
# (the same functions as the skeleton exercises/exNN.cpp, declared in exercises/exNN.hpp).
# This folder is optional: a course without published solutions deletes it.
foreach(ex ${CTL_EXERCISES})
  if(TARGET ${ex}_driver AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${ex}.cpp)
    ctl_add_program(${ex}_solution ${ex}.cpp $<TARGET_OBJECTS:${ex}_driver>)
    target_link_libraries(${ex}_solution PRIVATE ${ex}_driver)
  endif()
endforeach()
