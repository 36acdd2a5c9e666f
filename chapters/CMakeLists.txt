# One program per lecture chapter: chapters/chNN_name.cpp -> bin/chNN_name; the capstone
# (capstone_inverted_pendulum.cpp) likewise.
# Case studies with several files live in their own folders.
add_subdirectory(wheeled_robot)
file(GLOB CHAPTER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ch*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/capstone_*.cpp)
foreach(source ${CHAPTER_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  ctl_add_program(${name} ${source})
endforeach()
# Chapter 12 shares the robot's model and the lecture's analysis with the case study.
target_link_libraries(ch12_mobile_robot PRIVATE wheeled_robot)
# The optimal-control examples solve their programs with Ipopt.
target_link_libraries(capstone_inverted_pendulum PRIVATE ctl_optimize)
target_link_libraries(ch08_regulator PRIVATE ctl_optimize)
add_subdirectory(quadcopter)
