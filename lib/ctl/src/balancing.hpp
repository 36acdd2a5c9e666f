#pragma once
/// \file balancing.hpp
/// Private to lib/src: exact diagonal balancing by powers of 2, shared by analysis.cpp (poles,
/// zeros, the staircase) and expm.cpp (the balanced scaling and squaring).
#include <Eigen/Core>

namespace ctl::detail {

/// Exact diagonal balancing of the system matrix [A B; C 0] by powers of 2 acting on the states
/// only: A ← D⁻¹AD, B ← D⁻¹B, C ← CD (Osborne's iteration in the Parlett-Reinsch form of
/// LAPACK xGEBAL, extended to the system matrix as SLICOT TB01ID). Returns diag(D).
/// B or C may have no columns/rows (pure matrix or pair balancing). No rounding: every entry is
/// multiplied by a power of 2.
Eigen::VectorXd balance(Eigen::MatrixXd& A, Eigen::MatrixXd& B, Eigen::MatrixXd& C);

}  // namespace ctl::detail
