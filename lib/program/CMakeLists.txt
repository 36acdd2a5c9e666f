# Program support (docs/ARCHITECTURE.md): what every program prints and reads, used by the
# chapters, case studies, exercises, solutions and the grader. Not installed with ctl.
file(GLOB CTL_PROGRAM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ctl_program STATIC ${CTL_PROGRAM_SOURCES})
target_include_directories(ctl_program PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ctl_program PUBLIC ctl nlohmann_json::nlohmann_json PRIVATE ctl_warnings)
if(CTL_USE_PCH)
  target_precompile_headers(ctl_program PRIVATE <Eigen/Dense> <nlohmann/json.hpp> <ctl/ctl.hpp> ${CTL_EIGEN_INSTANCES})
endif()

# --plot renders figure files with bin/ctl-plot, a two-line script written here that runs
# scripts/plot of this checkout (the programs look for it beside themselves; the environment
# variable CTL_PLOT_SCRIPT overrides it). No path is compiled into any object file.
configure_file(${PROJECT_SOURCE_DIR}/cmake/ctl-plot.in ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/ctl-plot @ONLY
               FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
