# Installs the built ctl into a scratch prefix, then checks what an outside project gets:
#   1. the exported ctl::ctl and the installed headers name neither Ipopt nor nlohmann-json, and
#      program support (lib/program) is not installed;
#   2. a project that wants only ctl::ctl configures, builds and runs with Ipopt hidden from
#      pkg-config (as on a machine without Ipopt), and gets no ctl::optimize;
#   3. a project that asks for find_package(ctl COMPONENTS optimize) gets ctl::optimize and
#      solves a small program with it.
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "packaging: cmake --install failed (${rc})")
endif()

# 1. What ctl::ctl carries.
file(GLOB_RECURSE exported ${WORK_DIR}/prefix/lib*/cmake/ctl/ctlTargets*.cmake)
if(NOT exported)
  message(FATAL_ERROR "packaging: no ctlTargets.cmake installed")
endif()
foreach(f ${exported})
  file(READ ${f} text)
  string(TOLOWER "${text}" text)
  if(text MATCHES "ipopt|nlohmann")
    message(FATAL_ERROR "packaging: ${f} names Ipopt or nlohmann-json: ctl::ctl must need neither")
  endif()
endforeach()
file(GLOB_RECURSE headers ${WORK_DIR}/prefix/include/*)
foreach(h ${headers})
  file(STRINGS ${h} includes REGEX "^#include")
  if(includes MATCHES "nlohmann|<Ip[A-Z]")
    message(FATAL_ERROR "packaging: the installed header ${h} includes nlohmann-json or Ipopt")
  endif()
  if(h MATCHES "/include/program/")
    message(FATAL_ERROR "packaging: program support is installed (${h}); it is not part of ctl")
  endif()
endforeach()

# Configures, builds and runs tests/packaging/consumer into ${WORK_DIR}/<name>.
function(consumer name)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env ${ARGN} -- ${CMAKE_COMMAND}
                          -S ${SOURCE_DIR}/tests/packaging/consumer -B ${WORK_DIR}/${name}
                          -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release ${CONSUMER_ARGS}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc)
    message(FATAL_ERROR "packaging: configuring the consumer (${name}) failed (${rc}):\n${out}\n${err}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/${name} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(rc)
    message(FATAL_ERROR "packaging: building the consumer (${name}) failed (${rc}):\n${out}\n${err}")
  endif()
  execute_process(COMMAND ${WORK_DIR}/${name}/consumer RESULT_VARIABLE rc OUTPUT_VARIABLE out)
  message(STATUS "${out}")
  if(rc)
    message(FATAL_ERROR "packaging: the consumer program (${name}) failed (${rc})")
  endif()
endfunction()

# 2. Without Ipopt: pkg-config searches an empty folder only.
file(MAKE_DIRECTORY ${WORK_DIR}/no-pkgconfig)
set(CONSUMER_ARGS -DCONSUMER_OPTIMIZE=OFF)
consumer(ctl-only PKG_CONFIG_LIBDIR=${WORK_DIR}/no-pkgconfig PKG_CONFIG_PATH=)
# 3. With the component optimize.
set(CONSUMER_ARGS -DCONSUMER_OPTIMIZE=ON)
consumer(with-optimize)
