# The data of each 演習 is defined once, in exercises/data/exNN.json (its keys with their shapes,
# meanings and the lecture's values; lib/program/include/program/exercise_data.hpp says the form).
# ctl_exercise_data(exNN) builds it into the programs: it writes
# ${CTL_EXERCISE_DATA_DIR}/exNN_data.hpp, holding the file's text as exNN::data_json (a raw string
# literal), so that exNN and exNN_solution need no source tree at run time. Editing the data file
# re-runs cmake and rebuilds the two programs.
set(CTL_EXERCISE_DATA_DIR ${CMAKE_BINARY_DIR}/exercise_data)

function(ctl_exercise_data ex)
  set(file ${PROJECT_SOURCE_DIR}/exercises/data/${ex}.json)
  set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  file(READ ${file} CTL_EXERCISE_DATA)
  string(JSON keys ERROR_VARIABLE error GET "${CTL_EXERCISE_DATA}" keys)
  if(error)
    message(FATAL_ERROR "exercises/data/${ex}.json: ${error}")
  endif()
  string(FIND "${CTL_EXERCISE_DATA}" ")ctl_data\"" delimiter)
  if(NOT delimiter EQUAL -1)
    message(FATAL_ERROR "exercises/data/${ex}.json must not contain )ctl_data\" (the end of the raw string literal)")
  endif()
  set(CTL_EXERCISE ${ex})
  configure_file(${PROJECT_SOURCE_DIR}/cmake/exercise_data.hpp.in ${CTL_EXERCISE_DATA_DIR}/${ex}_data.hpp @ONLY)
endfunction()
