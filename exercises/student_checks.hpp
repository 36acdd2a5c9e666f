#pragma once
// Built into the student's files exercises/exNN.cpp only (exercises/CMakeLists.txt, with
// -UNDEBUG, libstdc++'s assertions and debug information): Eigen checks every size and index
// there, and a failed check is thrown as ctl::DimensionError naming it, so that the item stops
// with "size mismatch ..." (the program's other items still run, the grader says which item)
// instead of computing garbage from A - c * L with a 4 x 4 A and a 1 x 1 c * L.
#include <ctl/errors.hpp>
#include <string>

namespace student_checks {

[[noreturn]] inline void failed(const char* check) {
  throw ctl::DimensionError(std::string("size mismatch or index out of range: Eigen checked `") + check +
                            "` (compare the sizes rows x cols of the matrices and vectors in this item, "
                            "and indexes: 0 .. n-1)");
}

}  // namespace student_checks

#define eigen_assert(x) ((x) ? static_cast<void>(0) : ::student_checks::failed(#x))
