#pragma once
/// \file error_context.hpp
/// Private to lib/src: a public function that hands its arguments on to another public function
/// (servo_lqr to lqr, simulate_kalman to dlqe, observer_gain to place, step(G) to tf2ss) reports
/// that function's argument errors under its own name, "servo_lqr: lqr: R must be ...", so the
/// message names the call the user made and the argument that was wrong.
#include <string>

#include "ctl/errors.hpp"

namespace ctl::detail {

/// f(), with a ctl::Error of any kind re-thrown as the same kind with "<function>: " in front.
template <class F>
auto in_context(const char* function, F&& f) -> decltype(f()) {
  const auto named = [function](const Error& e) { return std::string(function) + ": " + e.what(); };
  try {
    return f();
  } catch (const DimensionError& e) {
    throw DimensionError(named(e));
  } catch (const ValueError& e) {
    throw ValueError(named(e));
  } catch (const StructureError& e) {
    throw StructureError(named(e));
  } catch (const ConvergenceError& e) {
    throw ConvergenceError(named(e));
  }
}

}  // namespace ctl::detail
