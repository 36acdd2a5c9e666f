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
  if (A.rows() != A.cols()) throw DimensionError("ss: A must be square (got " + check::shape(A) + ")");
  const Eigen::Index n = A.rows();
  // A static gain ss([], [], [], D): B and C given 0x0 take their sizes from D (MATLAB).
  const bool static_gain = n == 0 && D.size() > 0;
  const Eigen::MatrixXd Bfull = static_gain && B.rows() == 0 && B.cols() == 0 ? Eigen::MatrixXd(0, D.cols()) : B;
  const Eigen::MatrixXd Cfull = static_gain && C.rows() == 0 && C.cols() == 0 ? Eigen::MatrixXd(D.rows(), 0) : C;
  check::rows("ss", "B", Bfull, n);
  check::cols("ss", "C", Cfull, n);
  check::finite("ss", "A", A);
  check::finite("ss", "B", Bfull);
  check::finite("ss", "C", Cfull);
  check::finite("ss", "D", D);
  if (!(Ts >= 0.0) || !std::isfinite(Ts)) throw ValueError("ss: Ts must be 0 (continuous) or positive");
  Eigen::MatrixXd Dfull = D;
  if ((D.size() == 1 && D(0, 0) == 0.0) || D.size() == 0) Dfull = Eigen::MatrixXd::Zero(Cfull.rows(), Bfull.cols());
  check::size("ss", "D", Dfull, Cfull.rows(), Bfull.cols());
  return StateSpace{A, Bfull, Cfull, Dfull, Ts};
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
