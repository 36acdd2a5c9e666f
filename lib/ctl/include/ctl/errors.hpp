#pragma once
/// \file errors.hpp
/// The one exception family of ctl. Every public function checks its arguments and throws a
/// class derived from ctl::Error whose message names the function, the argument and what was
/// expected, e.g. "acker: (A, b) is not controllable (rank 3 < 4)".
#include <stdexcept>
#include <string>

namespace ctl {

/// Base of every exception thrown by ctl (catch this one to catch them all).
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Matrix or vector sizes that do not fit together, or an empty argument.
class DimensionError : public Error {
 public:
  using Error::Error;
};

/// A value outside the domain: NaN/Inf, zero leading coefficient, improper transfer function,
/// a weight that is not (semi)definite, a negative time step...
class ValueError : public Error {
 public:
  using Error::Error;
};

/// A structural property the method needs does not hold: not controllable, not observable,
/// not stabilizable, not detectable, no stabilizing solution.
class StructureError : public Error {
 public:
  using Error::Error;
};

/// An iterative method or a factorization did not deliver an answer to working accuracy.
class ConvergenceError : public Error {
 public:
  using Error::Error;
};

/// Raised by the student skeletons in exercises/: the item is still to be written.
class NotImplemented : public Error {
 public:
  using Error::Error;
};

}  // namespace ctl
