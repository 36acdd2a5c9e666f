# One program per lecture chapter: chapters/chNN_name.cpp -> bin/chNN_name; the capstone
# (capstone_inverted_pendulum.cpp) likewise.
# Case studies with several files live in their own folders (added by their issues).
file(GLOB CHAPTER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ch*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/capstone_*.cpp)
foreach(source ${CHAPTER_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  ctl_add_program(${name} ${source})
endforeach()
add_subdirectory(quadcopter)
