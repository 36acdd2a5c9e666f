# The wheeled-robot case study (chapter 12, appendices D and E): the robot, odometry, controllers,
# experiment and lane change as a library shared by case_wheeled_robot, ch12_mobile_robot and the
# tests; main.cpp is the case-study program.
add_library(wheeled_robot STATIC robot.cpp odometry.cpp controllers.cpp experiment.cpp lecture_model.cpp lane_change.cpp
            lecture_sections.cpp)
target_link_libraries(wheeled_robot PUBLIC ctl ctl_optimize ctl_program PRIVATE ctl_warnings)
target_include_directories(wheeled_robot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
if(CTL_USE_PCH)
  target_precompile_headers(wheeled_robot REUSE_FROM ctl_program_pch)
endif()
ctl_add_program(case_wheeled_robot main.cpp)
target_link_libraries(case_wheeled_robot PRIVATE wheeled_robot)
