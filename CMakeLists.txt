cmake_minimum_required(VERSION 3.16)
project(ControlWorkbench VERSION 0.1.0 LANGUAGES CXX)

# Options (docs/BUILD.md): what to build. The library is always built.
option(CTL_BUILD_PROGRAMS   "Build the chapter, exercise and solution programs" ON)
option(CTL_BUILD_TESTS      "Build the GoogleTest suites"                       ON)
option(CTL_BUILD_BENCHMARKS "Build the Google Benchmark programs"               ON)
option(CTL_USE_PCH          "Precompile Eigen (and GoogleTest) headers"         ON)
option(CTL_SANITIZE         "Build everything with AddressSanitizer and UBSan"  OFF)
option(CTL_FUZZ             "Build the libFuzzer targets only (clang; ./workbench fuzz)" OFF)

# A compiler cache (ccache) when it is installed, shared by every clone on this machine: paths
# under the checkout are hashed relative to it (base directory), the precompiled headers are
# cached too (the sloppiness ccache's manual asks for them; a fresh clone's files are all new),
# and a miss costs no extra preprocessor run (depend mode: the compiler's own -MD list). The
# cache lives outside the clone (ccache's default, ~/.cache/ccache). docs/BUILD.md has the numbers.
option(CTL_CCACHE "Compile through ccache when it is installed" ON)
if(CTL_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(CTL_CCACHE_PROGRAM ccache)
  find_program(CTL_ENV_PROGRAM env)
  if(CTL_CCACHE_PROGRAM AND CTL_ENV_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CTL_ENV_PROGRAM} CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=true
        CCACHE_DEPEND=true CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
        ${CTL_CCACHE_PROGRAM})
  endif()
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(LAPACK REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # program support only (lib/program), not ctl::ctl

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Sanitizers (AddressSanitizer and UBSan, the first report ends the program): every target of
# this project, compiled and linked alike. The precompiled headers are compiled with the same
# options, so they stay usable. -O1 (after the build type's -O3 on the command line, so it wins)
# is the level the sanitizer documentation recommends; Eigen code compiles several times faster.
if(CTL_SANITIZE)
  set(CTL_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${CTL_SANITIZE_FLAGS} -O1)
  add_link_options(${CTL_SANITIZE_FLAGS})
endif()

# Fuzzing (tests/fuzz): libFuzzer's coverage instrumentation with AddressSanitizer and UBSan on
# every target, which are only the library and what the fuzz targets link (clang only), with
# assertions on (Eigen's index and size checks among them).
if(CTL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CTL_FUZZ needs clang (configure with CXX=clang++; ./workbench fuzz does)")
  endif()
  set(CTL_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(-fsanitize=fuzzer-no-link ${CTL_SANITIZE_FLAGS} -O1 -gline-tables-only -UNDEBUG)
  add_link_options(${CTL_SANITIZE_FLAGS})
  set(CTL_BUILD_PROGRAMS OFF)
  set(CTL_BUILD_TESTS OFF)
  set(CTL_BUILD_BENCHMARKS OFF)
endif()

# Warnings for every target of ours.
add_library(ctl_warnings INTERFACE)
target_compile_options(ctl_warnings INTERFACE -Wall -Wextra -Wpedantic)

# Every precompiled header set includes this one (the Eigen decompositions compiled once, in libctl;
# lib/ctl/eigen_instances/). Named by <...>, not by its path, so that the generated precompiled header
# has no absolute path in it (ccache then hits from a clone in another folder).
set(CTL_EIGEN_INSTANCES <ctl_eigen_instances.hpp>)
add_subdirectory(lib)

# Programs share one precompiled header set (Eigen, the ctl headers, nlohmann::json) so that
# rebuilding one program after an edit takes seconds.
if(CTL_USE_PCH)
  add_library(ctl_program_pch OBJECT ${PROJECT_SOURCE_DIR}/cmake/pch_anchor.cpp)
  target_link_libraries(ctl_program_pch PUBLIC ctl_program ctl_warnings)
  target_precompile_headers(ctl_program_pch PUBLIC <Eigen/Dense> <nlohmann/json.hpp> <ctl/ctl.hpp> <program/program.hpp>
                            ${CTL_EIGEN_INSTANCES})
endif()
include(cmake/exercise_data.cmake)
function(ctl_add_program name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ctl_program ctl_warnings)
  if(CTL_USE_PCH)
    target_precompile_headers(${name} REUSE_FROM ctl_program_pch)
  endif()
  set_property(GLOBAL APPEND PROPERTY CTL_PROGRAMS ${name})
endfunction()

if(CTL_BUILD_PROGRAMS)
  # Exercises (student skeletons) and, when the folder is there, their reference solutions; then
  # the chapters, which walk through their 演習 with the solutions when those are built.
  add_subdirectory(exercises)
  if(EXISTS ${PROJECT_SOURCE_DIR}/solutions/CMakeLists.txt)
    add_subdirectory(solutions)
  endif()
  add_subdirectory(chapters)
endif()
# The course tour (./workbench run): the programs of scripts/course_map.tsv, in its order.
if(CTL_BUILD_PROGRAMS)
  file(STRINGS ${PROJECT_SOURCE_DIR}/scripts/course_map.tsv course_map ENCODING UTF-8)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scripts/course_map.tsv)
  add_custom_target(ctl_tour)
  foreach(row IN LISTS course_map)
    string(REGEX REPLACE "\t.*" "" program "${row}")
    add_dependencies(ctl_tour ${program})
  endforeach()
endif()
if(CTL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  # The autograder ctl_grading (grading/), built on the test support of tests/ (its child runner
  # and GoogleTest), then its tests (tests/grading/).
  add_subdirectory(grading)
  add_subdirectory(tests/grading)
endif()
if(CTL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
