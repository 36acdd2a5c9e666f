#pragma once
/// \file expect_error.hpp
/// The one check of a thrown exception in the tests: its class and its message.
#include <gtest/gtest.h>

#include <exception>
#include <string>
#include <vector>

/// EXPECT_THROW_MESSAGE(statement, E, "part", ...): statement throws E (or a class derived from
/// it, e.g. ctl::ValueError for ctl::Error) whose what() contains every part. A part may be
/// anchored as in a regular expression: "^lqr:" must start the message, "^...$" must be all of
/// it. A failure shows the statement, what was expected and what was thrown (class and message);
/// more context can be streamed: EXPECT_THROW_MESSAGE(f(), ctl::ValueError, "f: x") << case_name.
/// The parts may also be one std::vector<std::string>. (Built as gtest builds EXPECT_PRED_FORMAT.)
#define EXPECT_THROW_MESSAGE(statement, E, ...)                                                   \
  GTEST_ASSERT_(::ctl_test::throws_message<E>([&] { statement; }, #statement, #E, {__VA_ARGS__}), \
                GTEST_NONFATAL_FAILURE_)

namespace ctl_test {

/// What the statement did: returned, threw the expected class, another std::exception, or else.
enum class Thrown { Nothing, Expected, Other, NotStd };

/// The verdict of EXPECT_THROW_MESSAGE on what was thrown (`e` is null for Nothing and NotStd).
::testing::AssertionResult check_thrown(const char* statement, const char* type, const std::vector<std::string>& parts,
                                        Thrown thrown, const std::exception* e);

/// Runs f and judges what it throws (the function behind EXPECT_THROW_MESSAGE).
template <class E, class F>
::testing::AssertionResult throws_message(F&& f, const char* statement, const char* type,
                                          const std::vector<std::string>& parts) {
  try {
    f();
  } catch (const E& e) {
    return check_thrown(statement, type, parts, Thrown::Expected, &e);
  } catch (const std::exception& e) {
    return check_thrown(statement, type, parts, Thrown::Other, &e);
  } catch (...) {
    return check_thrown(statement, type, parts, Thrown::NotStd, nullptr);
  }
  return check_thrown(statement, type, parts, Thrown::Nothing, nullptr);
}

}  // namespace ctl_test
