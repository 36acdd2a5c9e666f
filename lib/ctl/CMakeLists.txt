# The numerics (docs/ARCHITECTURE.md): no console, no files, no JSON, no process.
#   ctl::ctl       every source in src/ (one concept per file), with the Eigen instances
#                  (build speed only, eigen_instances/ctl_eigen_instances.hpp); Eigen and LAPACK
#   ctl::optimize  the Ipopt-backed parts, src/optimize/ (optimize.hpp, collocation.hpp)
file(GLOB CTL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/eigen_instances/*.cpp)
add_library(ctl STATIC ${CTL_SOURCES})
add_library(ctl::ctl ALIAS ctl)
target_include_directories(ctl PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/eigen_instances>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(ctl PUBLIC Eigen3::Eigen PRIVATE ${LAPACK_LIBRARIES} $<BUILD_INTERFACE:ctl_warnings>)
set_target_properties(ctl PROPERTIES POSITION_INDEPENDENT_CODE ON)

file(GLOB CTL_OPTIMIZE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/optimize/*.cpp)
add_library(ctl_optimize STATIC ${CTL_OPTIMIZE_SOURCES})
add_library(ctl::optimize ALIAS ctl_optimize)
set_target_properties(ctl_optimize PROPERTIES EXPORT_NAME optimize POSITION_INDEPENDENT_CODE ON)
target_link_libraries(ctl_optimize PUBLIC ctl PRIVATE PkgConfig::IPOPT $<BUILD_INTERFACE:ctl_warnings>)
# A sanitized libctl.a needs the sanitizer runtimes wherever it is linked, also in a project that
# finds the installed package (the flags travel with the exported ctl::ctl). The compile flags
# travel too: Eigen allocates differently under AddressSanitizer (its own aligned malloc instead
# of malloc, EIGEN_MALLOC_ALREADY_ALIGNED depends on __SANITIZE_ADDRESS__), so a matrix made in
# the library and freed in an unsanitized caller is a bad free (the packaging test found it).
# (Inside this project every target is compiled with the flags already.)
if(CTL_SANITIZE)
  string(REPLACE "," "$<COMMA>" sanitize_flags "${CTL_SANITIZE_FLAGS}")
  target_compile_options(ctl INTERFACE "$<INSTALL_INTERFACE:${sanitize_flags}>")
  target_link_options(ctl INTERFACE ${CTL_SANITIZE_FLAGS})
endif()
# The precompiled headers carry eigen_instances/ctl_eigen_instances.hpp: the Eigen decompositions
# are compiled once, in eigen_instances/*.cpp.
if(CTL_USE_PCH)
  target_precompile_headers(ctl PRIVATE <Eigen/Dense> <Eigen/Eigenvalues> <vector> <string> ${CTL_EIGEN_INSTANCES})
  target_precompile_headers(ctl_optimize REUSE_FROM ctl)
endif()

# Installation: headers, the static libraries and the exported ctl::ctl and ctl::optimize for
# find_package(ctl). ctl::optimize is in an export set of its own, loaded by ctlConfig.cmake
# only when Ipopt is found (or the component optimize is asked for): a project that wants only
# ctl::ctl needs neither Ipopt nor nlohmann-json.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/ctl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS ctl EXPORT ctlTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT ctlTargets NAMESPACE ctl:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ctl)
install(TARGETS ctl_optimize EXPORT ctlOptimizeTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT ctlOptimizeTargets NAMESPACE ctl:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ctl)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ctlConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/ctlConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ctl)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ctlConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ctlConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/ctlConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ctl)
