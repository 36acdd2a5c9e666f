# The Gradescope package used as Gradescope uses it (cmake -P; tests/grading/CMakeLists.txt):
#   1. ./workbench grade --package WORK_DIR writes WORK_DIR/autograder.zip: setup.sh and
#      run_autograder at its root, every exercise's skeleton, no build folder, out/, .git or solutions/;
#   2. unpacked into the empty WORK_DIR/autograder/source, setup.sh (executable) installs nothing
#      (every package is there) and builds the library, the grader and the skeletons afresh;
#   3. run_autograder, copied to WORK_DIR/autograder as Gradescope copies it, grades the solutions
#      (solutions/exNN.cpp submitted as exNN.cpp, the first half at the top of the submission, the
#      others in exercises/) with CTL_GRADE_SEED: full marks, every exercise with its subtotal line;
#   4. then the skeletons: every item of every exercise open, 0 points;
#   5. then a hostile submission, which changes none of the autograder's files and leaves no process;
#   6. then an ex05.cpp that does not compile (a MATLAB habit, 1 - y with a vector y): the first
#      item's feedback in results.json carries the compiler's message and its line of advice.
# SOURCE_DIR: the checkout; WORK_DIR: emptied first; EXERCISES: ex01;ex02;... (all are graded).
cmake_minimum_required(VERSION 3.16)  # the policies of the project (IN_LIST)
set(ag ${WORK_DIR}/autograder)
set(zip ${WORK_DIR}/autograder.zip)
set(seed 4242)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${ag}/source)
string(TIMESTAMP start %s)

# run(<log name> <command>...): runs the command, stops the test with its output when it fails;
# its output is in ${out}.
function(run name)
  string(TIMESTAMP t0 %s)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE text ERROR_VARIABLE text)
  file(WRITE ${WORK_DIR}/${name}.log "${text}")
  string(TIMESTAMP t1 %s)
  math(EXPR seconds "${t1} - ${t0}")
  if(rc)
    message(FATAL_ERROR "gradescope package: ${name} failed (${rc}) after ${seconds} s:\n${text}")
  endif()
  message(STATUS "gradescope package: ${name}: ${seconds} s (log: ${WORK_DIR}/${name}.log)")
  set(out "${text}" PARENT_SCOPE)
endfunction()

# 1. The zip.
run(package bash ${SOURCE_DIR}/workbench grade --package ${WORK_DIR})
run(list ${CMAKE_COMMAND} -E tar tf ${zip})
string(REGEX REPLACE "\n$" "" entries "${out}")
string(REPLACE "\n" ";" entries "${entries}")
foreach(want setup.sh run_autograder workbench)
  if(NOT want IN_LIST entries)
    message(FATAL_ERROR "gradescope package: ${zip} has no ${want} at its root")
  endif()
endforeach()
foreach(ex ${EXERCISES})
  if(NOT exercises/${ex}.cpp IN_LIST entries)
    message(FATAL_ERROR "gradescope package: ${zip} has no exercises/${ex}.cpp (the skeleton)")
  endif()
endforeach()
foreach(entry ${entries})
  if(entry MATCHES "^(build[^/]*|out|\\.git|solutions)(/|$)")
    message(FATAL_ERROR "gradescope package: ${zip} holds ${entry}: no build folder, out/, .git or solutions/ belongs in it")
  endif()
endforeach()

# 2. Unpacked and set up.
run(unpack ${CMAKE_COMMAND} -E chdir ${ag}/source ${CMAKE_COMMAND} -E tar xf ${zip})
foreach(script setup.sh run_autograder)
  execute_process(COMMAND test -x ${ag}/source/${script} RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "gradescope package: ${script} at the root of ${zip} is not executable")
  endif()
endforeach()
run(setup ${CMAKE_COMMAND} -E env AUTOGRADER_ROOT=${ag} ${ag}/source/setup.sh)
file(COPY ${ag}/source/run_autograder DESTINATION ${ag})

# grade(<name> <full or zero>): runs run_autograder on the files in ${ag}/submission, checks
# results.json and the score table; ${results} is the text of results.json.
function(grade name expect)
  file(REMOVE_RECURSE ${ag}/results)
  run(${name} ${CMAKE_COMMAND} -E env AUTOGRADER_ROOT=${ag} CTL_GRADE_SEED=${seed} ${ag}/run_autograder)
  set(table "${out}")
  set(json ${ag}/results/results.json)
  run(${name}_results_json ${CMAKE_COMMAND} -DRESULTS=${json} -DEXPECT_SCORE=${expect}
      -P ${CMAKE_CURRENT_LIST_DIR}/check_results.cmake)
  file(READ ${json} text)
  string(JSON given_seed GET "${text}" extra_data seed)
  if(NOT given_seed STREQUAL "${seed}")
    message(FATAL_ERROR "gradescope package: ${name}: results.json's extra_data.seed is '${given_seed}', expected ${seed} (CTL_GRADE_SEED)")
  endif()
  # Each exercise's items and its subtotal line, in the course's order.
  set(rest "${table}")
  foreach(ex ${EXERCISES})
    if(NOT text MATCHES "\"name\": \"${ex}\\.item")
      message(FATAL_ERROR "gradescope package: ${name}: results.json has no item of ${ex}")
    endif()
    if(NOT rest MATCHES "\n${ex} subtotal +([0-9.]+)/([0-9.]+)\n(.*)$")
      message(FATAL_ERROR "gradescope package: ${name}: no subtotal line of ${ex} after the previous exercise's in the score table:\n${table}")
    endif()
    set(rest "${CMAKE_MATCH_3}")
    if((expect STREQUAL "full" AND NOT CMAKE_MATCH_1 EQUAL CMAKE_MATCH_2) OR (expect STREQUAL "zero" AND NOT CMAKE_MATCH_1 EQUAL 0))
      message(FATAL_ERROR "gradescope package: ${name}: ${ex} scored ${CMAKE_MATCH_1}/${CMAKE_MATCH_2}, expected ${expect}")
    endif()
  endforeach()
  set(results "${text}" PARENT_SCOPE)
endfunction()

# 3. The solutions.
list(LENGTH EXERCISES n)
math(EXPR half "${n} / 2")
foreach(ex ${EXERCISES})
  list(FIND EXERCISES ${ex} i)
  if(i LESS half)
    set(to ${ag}/submission)
  else()
    set(to ${ag}/submission/exercises)
  endif()
  configure_file(${SOURCE_DIR}/solutions/${ex}.cpp ${to}/${ex}.cpp COPYONLY)
endforeach()
grade(solutions full)
string(JSON full_count LENGTH "${results}" tests)

# 4. The skeletons, on the same unpacked package.
file(REMOVE_RECURSE ${ag}/submission)
foreach(ex ${EXERCISES})
  configure_file(${SOURCE_DIR}/exercises/${ex}.cpp ${ag}/submission/${ex}.cpp COPYONLY)
endforeach()
grade(skeletons zero)
string(JSON count LENGTH "${results}" tests)
if(NOT count EQUAL full_count)
  message(FATAL_ERROR "gradescope package: the skeletons' results.json has ${count} items, the solutions' ${full_count}")
endif()
math(EXPR last "${count} - 1")
foreach(i RANGE ${last})
  string(JSON output GET "${results}" tests ${i} output)
  if(NOT output MATCHES "^status: open\n")
    string(JSON name GET "${results}" tests ${i} name)
    message(FATAL_ERROR "gradescope package: the skeleton's ${name} is not open:\n${output}")
  endif()
endforeach()

# 5. A hostile submission (tests/grading/broken/ex08_hostile.cpp as ex08.cpp): it tries to rewrite
# results.json, run_autograder, ./workbench and the grader's binary, and leaves a process in a
# session of its own that would write results.json later. Its item 2 is forbidden (the process),
# every exercise scores 0, and after the process's 3 s every file is as it was and no such process runs.
set(grader_files ${ag}/run_autograder ${ag}/source/workbench ${ag}/source/build/bin/ctl_grading)
file(REMOVE_RECURSE ${ag}/submission)
configure_file(${CMAKE_CURRENT_LIST_DIR}/broken/ex08_hostile.cpp ${ag}/submission/ex08.cpp COPYONLY)
set(before "")
foreach(f ${grader_files})
  file(SHA256 ${f} h)
  list(APPEND before ${h})
endforeach()
grade(hostile zero)
if(NOT results MATCHES "\"name\": \"ex08\\.item2_[^\"]*\",[^}]*\"output\": \"status: forbidden")
  message(FATAL_ERROR "gradescope package: the hostile submission's ex08 item 2 is not forbidden:\n${results}")
endif()
execute_process(COMMAND sleep 4)
execute_process(COMMAND pgrep -x ctl_hostile_kind RESULT_VARIABLE rc OUTPUT_VARIABLE pids)
if(rc EQUAL 0)
  message(FATAL_ERROR "gradescope package: the hostile submission's process still runs after the grading (pid ${pids})")
endif()
set(after "")
foreach(f ${grader_files})
  file(SHA256 ${f} h)
  list(APPEND after ${h})
endforeach()
if(NOT before STREQUAL after)
  message(FATAL_ERROR "gradescope package: the hostile submission changed the autograder's files (${grader_files})")
endif()
run(hostile_results_json_later ${CMAKE_COMMAND} -DRESULTS=${ag}/results/results.json -DEXPECT_SCORE=zero
    -P ${CMAKE_CURRENT_LIST_DIR}/check_results.cmake)

# 6. A submission that does not compile: what the student sees is results.json, so the compiler's
# messages and the advice (scripts/compiler_advice) are in the feedback of ex05's first item.
file(REMOVE_RECURSE ${ag}/submission)
file(READ ${SOURCE_DIR}/exercises/ex05.cpp skeleton)
file(WRITE ${ag}/submission/ex05.cpp "${skeleton}\nEigen::VectorXd one_minus(const Eigen::VectorXd& y) { return 1 - y; }\n")
grade(not_compiling zero)
string(JSON items LENGTH "${results}" tests)
math(EXPR last "${items} - 1")
set(first_ex05 "")
foreach(i RANGE ${last})
  string(JSON name GET "${results}" tests ${i} name)
  if(name MATCHES "^ex05\\." AND first_ex05 STREQUAL "")
    string(JSON first_ex05 GET "${results}" tests ${i} output)
  endif()
endforeach()
if(NOT first_ex05 MATCHES "exercises/ex05.cpp does not compile" OR NOT first_ex05 MATCHES "the compiler said:"
   OR NOT first_ex05 MATCHES "operator-" OR NOT first_ex05 MATCHES "advice: a matrix or vector and a number")
  message(FATAL_ERROR "gradescope package: the feedback of a submission that does not compile:\n${first_ex05}")
endif()

string(TIMESTAMP end %s)
math(EXPR seconds "${end} - ${start}")
message(STATUS "gradescope package: solutions ${full_count} items full marks, skeletons all open, in ${seconds} s")
