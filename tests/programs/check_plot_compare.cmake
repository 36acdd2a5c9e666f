# ./workbench run exNN --plot DIR --compare, in two parts:
#  1. scripts/plot --compare on two small figure files (a student's and a reference's of the same
#     name): the merged figure keeps the student's series and adds the reference's, dashed grey and
#     labelled "reference: ...", on the same axes; it is rendered to PNG.
#  2. the front door on the skeleton ex04 (every item open): the reference's figures are written
#     to DIR/reference, and the run says that the student's program drew none.
# -DSOURCE_DIR=<checkout> -DBUILD_DIR=<build folder> -DWORK_DIR=<scratch>
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/mine/reference)
set(axes_mine [=[{"title": "y", "series": [{"label": "y(t)", "x": [0, 1, 2], "y": [0, 0.8, 1.0], "style": "line"}]}]=])
set(axes_ref [=[{"title": "y", "series": [{"label": "y(t)", "x": [0, 1, 2], "y": [0, 0.7, 0.95], "style": "line"}]}]=])
file(WRITE ${WORK_DIR}/mine/ex-fig.json "{\"title\": \"4-3\", \"axes\": [${axes_mine}]}")
file(WRITE ${WORK_DIR}/mine/reference/ex-fig.json "{\"title\": \"4-3\", \"axes\": [${axes_ref}]}")
execute_process(COMMAND ${SOURCE_DIR}/scripts/plot --compare ${WORK_DIR}/mine/reference ${WORK_DIR}/mine
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS ${WORK_DIR}/mine/ex-fig_compare.png)
  message(FATAL_ERROR "plot --compare failed (${rc}): ${out} ${err}")
endif()
file(READ ${WORK_DIR}/mine/ex-fig_compare.json merged)
string(JSON n LENGTH "${merged}" axes 0 series)
string(JSON label GET "${merged}" axes 0 series 1 label)
string(JSON style GET "${merged}" axes 0 series 1 style)
string(JSON first GET "${merged}" axes 0 series 0 label)
string(JSON y1 GET "${merged}" axes 0 series 1 y 1)
if(NOT n EQUAL 2 OR NOT label STREQUAL "reference: y(t)" OR NOT style STREQUAL "reference" OR NOT first STREQUAL "y(t)"
   OR NOT y1 MATCHES "^0\\.(7|69999)")
  message(FATAL_ERROR "merged figure: ${merged}")
endif()

execute_process(COMMAND ${CMAKE_COMMAND} -E env CTL_BUILD_DIR=${BUILD_DIR}
                        ${SOURCE_DIR}/workbench run ex04 --item 5 --plot ${WORK_DIR}/ex04 --compare
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(GLOB reference_figures ${WORK_DIR}/ex04/reference/*.json)
if(NOT rc EQUAL 0 OR NOT reference_figures OR NOT err MATCHES "your program wrote no such figure")
  message(FATAL_ERROR "workbench run ex04 --compare (${rc}): ${out}\n${err}")
endif()
message(STATUS "plot --compare: merged figure checked; ex04 --compare wrote ${reference_figures}")
