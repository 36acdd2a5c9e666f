#include "ctl/state_space.hpp"

#include <Eigen/LU>
#include <limits>

#include "checks.hpp"
#include "ctl/errors.hpp"

namespace ctl {

StateSpace ss(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
              const Eigen::MatrixXd& D) {
  return ss(A, B, C, D, 0.0);
}

StateSpace ss(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
              const Eigen::MatrixXd& D, double Ts) {
  check::square("ss", "A", A);
  const Eigen::Index n = A.rows();
  check::rows("ss", "B", B, n);
  check::cols("ss", "C", C, n);
  if (B.cols() == 0) throw DimensionError("ss: B must have at least one column (got " + check::shape(B) + ")");
  if (C.rows() == 0) throw DimensionError("ss: C must have at least one row (got " + check::shape(C) + ")");
  check::finite("ss", "A", A);
  check::finite("ss", "B", B);
  check::finite("ss", "C", C);
  check::finite("ss", "D", D);
  if (!(Ts >= 0.0) || !std::isfinite(Ts)) throw ValueError("ss: Ts must be 0 (continuous) or positive");
  Eigen::MatrixXd Dfull = D;
  if (D.size() == 1 && D(0, 0) == 0.0) Dfull = Eigen::MatrixXd::Zero(C.rows(), B.cols());
  if (D.size() == 0) Dfull = Eigen::MatrixXd::Zero(C.rows(), B.cols());
  check::size("ss", "D", Dfull, C.rows(), B.cols());
  return StateSpace{A, B, C, Dfull, Ts};
}

StateSpace ss2ss(const StateSpace& sys, const Eigen::MatrixXd& T) {
  check::model("ss2ss", sys);
  check::size("ss2ss", "T", T, sys.states(), sys.states());
  check::finite("ss2ss", "T", T);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(T.transpose());  // of Tᵀ: X T = M  ⟺  Tᵀ Xᵀ = Mᵀ
  if (!(lu.rcond() > std::numeric_limits<double>::epsilon()))
    throw ValueError("ss2ss: T must be nonsingular (reciprocal condition estimate " + std::to_string(lu.rcond()) + ")");
  // Ã = T A T⁻¹ and C̃ = C T⁻¹ as solves with Tᵀ.
  const Eigen::MatrixXd TA = T * sys.A;
  StateSpace out = sys;
  out.A = lu.solve(TA.transpose()).transpose();
  out.B = T * sys.B;
  out.C = lu.solve(sys.C.transpose()).transpose();
  return out;
}

StateSpace dual(const StateSpace& sys) {
  check::model("dual", sys);
  return StateSpace{sys.A.transpose(), sys.C.transpose(), sys.B.transpose(), sys.D.transpose(), sys.Ts};
}

}  // namespace ctl
