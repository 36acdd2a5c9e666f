# Runs when ctest starts (a TEST_INCLUDE_FILES script written by ctl_register_suites in
# tests/CMakeLists.txt): lists the GoogleTest executable's tests and registers one CTest test per
# GoogleTest suite (all TEST()s of one suite in one process, so that what they share, such as one
# run of a program kept in a static, is computed once), and one per value-parameterised test
# (Prefix/Suite.Test/param: they share nothing, and apart they spread over the cores).
# Input variables: CTL_SUITE_EXECUTABLE, CTL_SUITE_TARGET, CTL_SUITE_WORKING_DIR, CTL_SUITE_LABEL,
# CTL_SUITE_TIMEOUT.
if(NOT EXISTS "${CTL_SUITE_EXECUTABLE}")
  add_test("${CTL_SUITE_TARGET}_NOT_BUILT" "${CTL_SUITE_TARGET}_NOT_BUILT")
  return()
endif()
execute_process(COMMAND "${CTL_SUITE_EXECUTABLE}" --gtest_list_tests
                WORKING_DIRECTORY "${CTL_SUITE_WORKING_DIR}" TIMEOUT 120
                OUTPUT_VARIABLE listing ERROR_VARIABLE listing_error RESULT_VARIABLE listing_status)
if(NOT listing_status EQUAL 0)
  # A listing that fails is a failing test, with the reason, not a silently smaller suite.
  add_test("${CTL_SUITE_TARGET}_LIST_FAILED" "${CMAKE_COMMAND}" -E echo
           "${CTL_SUITE_EXECUTABLE} --gtest_list_tests failed (${listing_status}): ${listing_error}")
  set_tests_properties("${CTL_SUITE_TARGET}_LIST_FAILED" PROPERTIES FAIL_REGULAR_EXPRESSION "failed")
  return()
endif()

function(ctl_suite_test name filter)
  add_test("${name}" "${CTL_SUITE_EXECUTABLE}" "--gtest_filter=${filter}")
  set_tests_properties("${name}" PROPERTIES WORKING_DIRECTORY "${CTL_SUITE_WORKING_DIR}"
                       LABELS "${CTL_SUITE_LABEL}" TIMEOUT "${CTL_SUITE_TIMEOUT}")
endfunction()

string(REPLACE ";" "\\;" listing "${listing}")
string(REPLACE "\n" ";" lines "${listing}")
set(suite "")
set(grouped "")
foreach(line IN LISTS lines)
  if(line MATCHES "^([^ #][^ ]*)\\.( |$)")
    set(suite "${CMAKE_MATCH_1}")
  elseif(suite AND line MATCHES "^  ([^ ]+)")
    set(test "${CMAKE_MATCH_1}")
    if(test MATCHES "/")
      ctl_suite_test("${suite}.${test}" "${suite}.${test}")
    else()
      list(FIND grouped "${suite}" seen)  # (not IN_LIST: ctest reads this without the policy)
      if(seen EQUAL -1)
        list(APPEND grouped "${suite}")
        ctl_suite_test("${suite}" "${suite}.*")
      endif()
    endif()
  endif()
endforeach()
