# The tests of the autograder ctl_grading (built in grading/, grading/CMakeLists.txt):
#   label grading           every graded item against exNN_solution: all must pass (one test per item)
#   label grading-skeleton  the untouched skeletons exNN: every item open, 0 points, grader unharmed
#   label grading-broken    deliberately broken programs: 0 on the broken item, full marks elsewhere
#   label grading-hostile   (also grading-broken) the kinds that try a hole of the sandbox, checked from outside
#   label grading-package   the Gradescope package, unpacked and run as Gradescope runs it (a fresh build)
# check_results.cmake checks each run's results.json, check_gradescope_package.cmake the package;
# broken/ holds the broken programs. Added from the top-level CMakeLists.txt after grading/, which
# defines ctl_grading.
include(GoogleTest)

if(NOT CTL_BUILD_PROGRAMS)
  return()
endif()

set(bin ${CMAKE_BINARY_DIR}/bin)
set(work ${CMAKE_BINARY_DIR}/grading-test)
set(skeletons "")
set(solutions "")
foreach(ex ${CTL_EXERCISES})
  if(TARGET ${ex})
    list(APPEND skeletons ${ex})
  endif()
  if(TARGET ${ex}_solution)
    list(APPEND solutions ${ex})
  endif()
endforeach()
string(REPLACE ";" "," skeleton_list "${skeletons}")
string(REPLACE ";" "," solution_list "${solutions}")

# The skeletons: every item open and 0 points; results.json written and its shape checked.
if(skeletons)
  add_test(NAME grading.skeleton
           COMMAND ctl_grading --program-dir=${bin} --suffix= --exercises=${skeleton_list} --expect=*=open
                   --results=${work}/skeleton_results.json)
  set_tests_properties(grading.skeleton PROPERTIES LABELS grading-skeleton TIMEOUT ${CTL_TEST_TIMEOUT} FIXTURES_SETUP grading_skeleton_results)
  add_test(NAME grading.skeleton_results_json
           COMMAND ${CMAKE_COMMAND} -DRESULTS=${work}/skeleton_results.json -DEXPECT_SCORE=zero
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_results.cmake)
  set_tests_properties(grading.skeleton_results_json PROPERTIES LABELS grading-skeleton FIXTURES_REQUIRED grading_skeleton_results)
endif()

if(NOT solutions)
  return()  # a course without published solutions: the grader and the skeleton checks only
endif()

# A grading without CTL_GRADE_SEED draws its seed: two gradings of the skeletons name two seeds
# in their results.json (extra_data, for instructors).
if(skeletons)
  add_test(NAME grading.drawn_seed
           COMMAND ${CMAKE_COMMAND} -DGRADER=$<TARGET_FILE:ctl_grading> -DBIN=${bin} -DEXERCISES=${skeleton_list} -DWORK=${work}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_drawn_seed.cmake)
  set_tests_properties(grading.drawn_seed PROPERTIES LABELS grading-skeleton TIMEOUT ${CTL_TEST_TIMEOUT})
endif()

# The solutions: one CTest test per graded item, all must pass.
# A real grading draws its seed (grading/grader_main.cpp); the tests fix one, so that CI is
# repeatable (the solutions pass under any seed: checked by hand over 25 drawn ones).
set(test_seed CTL_GRADE_SEED=20240501)
gtest_discover_tests(ctl_grading EXTRA_ARGS --program-dir=${bin} --suffix=_solution TEST_PREFIX "solution."
                     DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS grading TIMEOUT ${CTL_TEST_TIMEOUT} ENVIRONMENT ${test_seed})
add_test(NAME grading.solution_results
         COMMAND ctl_grading --program-dir=${bin} --suffix=_solution --exercises=${solution_list} --expect=*=passed --quiet
                 --results=${work}/solution_results.json)
set_tests_properties(grading.solution_results PROPERTIES LABELS grading TIMEOUT ${CTL_TEST_TIMEOUT} FIXTURES_SETUP grading_solution_results
                     ENVIRONMENT ${test_seed})
add_test(NAME grading.solution_results_json
         COMMAND ${CMAKE_COMMAND} -DRESULTS=${work}/solution_results.json -DEXPECT_SCORE=full
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_results.cmake)
set_tests_properties(grading.solution_results_json PROPERTIES LABELS grading FIXTURES_REQUIRED grading_solution_results)

# A program folder given relative to where the grader starts (the programs run in folders of their own).
if(TARGET ex01_solution)
  add_test(NAME grading.relative_program_dir
           COMMAND ctl_grading --program-dir=bin --suffix=_solution --exercises=ex01 --expect=*=passed --quiet
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(grading.relative_program_dir PROPERTIES LABELS grading TIMEOUT 120)
endif()

# The grader against broken programs: item 2 of 演習8 broken, the rest answered by the solution.
if(TARGET ex08_solution)
  add_executable(ex08_broken broken/ex08_broken.cpp)
  target_link_libraries(ex08_broken PRIVATE nlohmann_json::nlohmann_json ctl_warnings)
  add_dependencies(ex08_broken ex08_solution)
  # kind -> the status the grader must give item 2 (every other item: passed)
  # (alloc needs the grader's memory limit, which a sanitizer build lifts: AddressSanitizer reserves
  # terabytes of address space.)
  set(broken_kinds crash=crashed hang=timeout huge=output_limit detach=timeout fake=invalid_output
                   fakejson=wrong early=invalid_output wrong=wrong hardcoded=wrong flood=output_limit nan=wrong
                   clobber=forbidden source=invalid_output binary=invalid_output escape=error deep=invalid_output chatty=passed hidden=wrong linger=forbidden
                   daemon=forbidden)
  # the holes of the sandbox: each kind tries one and writes no answers; check_untouched.sh checks
  # from outside that nothing beyond the item's folder changed
  set(hole_kinds home tmp checkout other grader procmem tiocsti network)
  foreach(kind ${hole_kinds})
    list(APPEND broken_kinds ${kind}=invalid_output)
  endforeach()
  if(NOT CTL_SANITIZE)
    list(APPEND broken_kinds alloc=crashed)
  endif()
  foreach(pair ${broken_kinds})
    string(REPLACE "=" ";" kv ${pair})
    list(GET kv 0 kind)
    list(GET kv 1 status)
    # What ex08_broken reads from its environment (its header says what each is).
    set(broken_env CTL_GRADE_SEED=20240501 CTL_BROKEN_KIND=${kind} CTL_BROKEN_TARGET=${work}/broken_${kind}.json
                   CTL_SOLUTION_PROGRAM=$<TARGET_FILE:ex08_solution> CTL_SOLUTION_SOURCE=${PROJECT_SOURCE_DIR}/solutions/ex08.cpp
                   CTL_BROKEN_CHECKOUT=${PROJECT_SOURCE_DIR} CTL_BROKEN_GRADER=$<TARGET_FILE:ctl_grading>)
    # Each run also writes results.json (the clobber kind writes over it first); its shape is checked after.
    set(grading_command $<TARGET_FILE:ctl_grading> --program=ex08=$<TARGET_FILE:ex08_broken> --timeout=3 --quiet
                        "--expect=ex08.item2_*=${status},ex08.*=passed" --results=${work}/broken_${kind}.json)
    set(labels grading-broken)
    if(kind IN_LIST hole_kinds)
      set(grading_command ${CMAKE_CURRENT_SOURCE_DIR}/check_untouched.sh ${kind} ${PROJECT_SOURCE_DIR} ${bin}
                          ${work}/broken_${kind}.json ${grading_command})
      set(labels "grading-broken;grading-hostile")
    endif()
    add_test(NAME grading.broken.${kind} COMMAND ${grading_command})
    set_tests_properties(grading.broken.${kind} PROPERTIES LABELS "${labels}" TIMEOUT 120
                         ENVIRONMENT "${broken_env}"
                         FIXTURES_SETUP grading_broken_${kind})
    set(score partial)
    if(status STREQUAL "passed")  # the chatty kind: debug prints cost nothing
      set(score full)
    endif()
    add_test(NAME grading.broken.${kind}_results_json
             COMMAND ${CMAKE_COMMAND} -DRESULTS=${work}/broken_${kind}.json -DEXPECT_SCORE=${score}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/check_results.cmake)
    set_tests_properties(grading.broken.${kind}_results_json PROPERTIES LABELS grading-broken
                         FIXTURES_REQUIRED grading_broken_${kind})
  endforeach()
  # The escape kind's message reaches the score table without its control characters.
  string(ASCII 27 esc)
  string(ASCII 7 bell)
  set_property(TEST grading.broken.escape APPEND PROPERTY FAIL_REGULAR_EXPRESSION "${esc}|${bell}|\r")
  # An item past half its time limit is reported as still running.
  add_test(NAME grading.still_running
           COMMAND ${CMAKE_COMMAND} -E env CTL_GRADE_SEED=20240501 CTL_BROKEN_KIND=hang
                   CTL_SOLUTION_PROGRAM=$<TARGET_FILE:ex08_solution> CTL_SOLUTION_SOURCE=${PROJECT_SOURCE_DIR}/solutions/ex08.cpp
                   $<TARGET_FILE:ctl_grading> --program=ex08=$<TARGET_FILE:ex08_broken> --timeout=2 --quiet
                   --gtest_filter=ex08.item2_* --results=${work}/still_running.json)
  set_tests_properties(grading.still_running PROPERTIES LABELS grading-broken TIMEOUT 60
                       PASS_REGULAR_EXPRESSION "ex08 --item 2 on the lecture's data is still running after 1 s \\(stopped at 2 s\\)")
  # The processes the linger and daemon kinds leave (the daemon's in a session of its own) are
  # gone when grading ends, and results.json stays the grader's (the daemon's would have written it
  # 2 s after the item; its _results_json test runs after this one).
  foreach(kind linger daemon)
    add_test(NAME grading.broken.${kind}_process_gone
             COMMAND bash -c "sleep 3; ! pgrep -x ctl_${kind}_kind")
    set_tests_properties(grading.broken.${kind}_process_gone PROPERTIES LABELS grading-broken TIMEOUT 60
                         FIXTURES_REQUIRED grading_broken_${kind} FIXTURES_SETUP grading_broken_${kind}_gone)
  endforeach()
  set_property(TEST grading.broken.daemon_results_json APPEND PROPERTY FIXTURES_REQUIRED grading_broken_daemon_gone)
  # Fitted answers (right at a point, wrong in structure) fail on their structure: the partial
  # fractions of 演習3-2 as a direct term without poles, the minimal transfer functions of 演習7-3 as
  # a numerator over s^n.
  foreach(case "direct_term|ex03|2|the poles" "minimal_sn|ex07|3|minimal: the denominator")
    string(REPLACE "|" ";" fitted "${case}")
    list(GET fitted 0 kind)
    list(GET fitted 1 ex)
    list(GET fitted 2 item)
    list(GET fitted 3 message)
    if(TARGET ${ex}_solution)
      add_test(NAME grading.broken.${kind}
               COMMAND ctl_grading --program=${ex}=$<TARGET_FILE:ex08_broken> --quiet
                       "--expect=${ex}.item${item}_*=wrong,${ex}.*=passed" --results=${work}/broken_${kind}.json)
      set_tests_properties(grading.broken.${kind} PROPERTIES LABELS grading-broken TIMEOUT 120
                           ENVIRONMENT "CTL_GRADE_SEED=20240501;CTL_BROKEN_KIND=${kind};CTL_BROKEN_ITEM=${item};CTL_SOLUTION_PROGRAM=$<TARGET_FILE:${ex}_solution>"
                           FIXTURES_SETUP grading_broken_${kind})
      # failed on the structure check (its message in results.json), not only on values
      add_test(NAME grading.broken.${kind}_structure COMMAND grep -q "${message}" ${work}/broken_${kind}.json)
      set_tests_properties(grading.broken.${kind}_structure PROPERTIES LABELS grading-broken FIXTURES_REQUIRED grading_broken_${kind})
      add_dependencies(ex08_broken ${ex}_solution)
    endif()
  endforeach()
  # The fallback where namespaces cannot be made (--no-namespaces): the processes of the linger and
  # daemon kinds (the daemon in a session of its own) are still found and gone after the item.
  foreach(kind linger daemon)
    add_test(NAME grading.fallback.${kind}
             COMMAND bash -c "$0 \"$@\" && sleep 3 && ! pgrep -x ctl_${kind}_kind" $<TARGET_FILE:ctl_grading>
                     --program=ex08=$<TARGET_FILE:ex08_broken> --timeout=3 --quiet --no-namespaces
                     "--expect=ex08.item2_*=forbidden,ex08.*=passed" --results=${work}/fallback_${kind}.json)
    set_tests_properties(grading.fallback.${kind} PROPERTIES LABELS "grading-broken;grading-hostile" TIMEOUT 120
                         ENVIRONMENT "CTL_GRADE_SEED=20240501;CTL_BROKEN_KIND=${kind};CTL_BROKEN_TARGET=${work}/fallback_${kind}.json;CTL_SOLUTION_PROGRAM=$<TARGET_FILE:ex08_solution>")
  endforeach()
  # The hidden kind fails on random variants only: their expected answers stay out of the feedback.
  set_property(TEST grading.broken.hidden APPEND PROPERTY FAIL_REGULAR_EXPRESSION "expected \\[|got \\[")
endif()

# The Gradescope package (./workbench grade --package): unpacked into an empty folder, set up and
# run as Gradescope runs it, on the solutions (full marks) and the skeletons (0) of every exercise;
# a fresh build of the library, the grader and the exercises in it (through ccache when installed),
# on both cores. Not in a sanitizer build folder, which would build and check the same package again.
if(NOT CTL_SANITIZE)
  add_test(NAME grading.gradescope_package
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_BINARY_DIR}/gradescope-test
                   "-DEXERCISES=${skeletons}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_gradescope_package.cmake)
  set_tests_properties(grading.gradescope_package PROPERTIES LABELS grading-package TIMEOUT 1800 PROCESSORS 2)
endif()
