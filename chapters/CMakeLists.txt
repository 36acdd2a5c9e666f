# One program per lecture chapter: chapters/chNN_name.cpp -> bin/chNN_name; the capstone
# (capstone_inverted_pendulum.cpp) likewise.
# Case studies with several files live in their own folders.
add_subdirectory(wheeled_robot)
#
# Chapter N (N = 1 .. 10) has the 演習 exNN (chapter_exercise.hpp). Its code is the object library
# chNN_name_code; the program links it with chNN_name_reference.cpp, generated from
# chapter_reference.cpp.in: with solutions/ built, that names the definition of exNN with the
# reference solution linked (the object libraries exNN_items and exNN_reference), otherwise none.
# With the tests, the same code is also linked without the reference, as
# <build>/without_solutions/chNN_name: what a build without solutions/ prints (tests/programs).
add_library(chapter_exercise OBJECT chapter_exercise.cpp)
target_link_libraries(chapter_exercise PUBLIC ctl_program PRIVATE ctl_warnings)
target_include_directories(chapter_exercise PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# Writes <build>/chapters/<file>: the chapter's exercise `ex`, with its reference when `with_reference`.
function(ctl_chapter_reference file chapter ex with_reference)
  set(CHAPTER ${chapter})
  set(EXERCISE ${ex})
  if(with_reference)
    set(REFERENCE_STATE "linked")
    set(REFERENCE_INCLUDE "#include \"exercise_definitions.hpp\"")
    set(REFERENCE "${ex}::definition()")
  else()
    set(REFERENCE_STATE "not")
    set(REFERENCE_INCLUDE "")
    set(REFERENCE "std::nullopt")
  endif()
  configure_file(chapter_reference.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/${file} @ONLY)
endfunction()

file(GLOB CHAPTER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ch[0-9][0-9]_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/capstone_*.cpp)
foreach(source ${CHAPTER_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  string(REGEX MATCH "^ch([0-9][0-9])_" chapter_number ${name})
  set(ex ex${CMAKE_MATCH_1})
  if(NOT chapter_number OR NOT TARGET ${ex}_items)
    ctl_add_program(${name} ${source})
    continue()
  endif()
  add_library(${name}_code OBJECT ${source})
  target_link_libraries(${name}_code PUBLIC ctl_program PRIVATE ctl_warnings)
  if(CTL_USE_PCH)
    target_precompile_headers(${name}_code REUSE_FROM ctl_program_pch)
  endif()
  set(with_reference OFF)
  if(TARGET ${ex}_reference)
    set(with_reference ON)
  endif()
  ctl_chapter_reference(${name}_reference.cpp ${name} ${ex} ${with_reference})
  ctl_add_program(${name} ${CMAKE_CURRENT_BINARY_DIR}/${name}_reference.cpp)
  target_link_libraries(${name} PRIVATE ${name}_code chapter_exercise)
  if(with_reference)
    target_link_libraries(${name} PRIVATE ${ex}_items ${ex}_reference)
    if(CTL_BUILD_TESTS)
      ctl_chapter_reference(${name}_no_reference.cpp ${name} ${ex} OFF)
      add_executable(${name}_without_solutions ${CMAKE_CURRENT_BINARY_DIR}/${name}_no_reference.cpp)
      target_link_libraries(${name}_without_solutions PRIVATE ${name}_code chapter_exercise ctl_program ctl_warnings)
      set_target_properties(${name}_without_solutions PROPERTIES OUTPUT_NAME ${name}
                            RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/without_solutions)
      set_property(GLOBAL APPEND PROPERTY CTL_CHAPTERS_WITHOUT_SOLUTIONS ${name}_without_solutions)
    endif()
  endif()
endforeach()
# Chapter 12 shares the robot's model and the lecture's analysis with the case study.
target_link_libraries(ch12_mobile_robot PRIVATE wheeled_robot)
# The optimal-control examples solve their programs with Ipopt.
target_link_libraries(capstone_inverted_pendulum PRIVATE ctl_optimize)
target_link_libraries(ch08_regulator_code PUBLIC ctl_optimize)
add_subdirectory(quadcopter)
