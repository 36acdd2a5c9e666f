# The quadcopter case study (the multicopter lecture): the model, designs and simulation form a
# small library that the model tests and the benchmarks link too; main.cpp is the report.
add_library(quadcopter_model STATIC parameters.cpp attitude.cpp model.cpp linearization.cpp design.cpp simulation.cpp)
target_include_directories(quadcopter_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quadcopter_model PUBLIC ctl ctl_optimize ctl_program PRIVATE ctl_warnings)
if(CTL_USE_PCH)
  target_precompile_headers(quadcopter_model REUSE_FROM ctl_program_pch)
endif()
ctl_add_program(case_quadcopter main.cpp)
target_link_libraries(case_quadcopter PRIVATE quadcopter_model)
target_include_directories(case_quadcopter PRIVATE ${PROJECT_SOURCE_DIR}/chapters)  # chapter_tools.hpp
