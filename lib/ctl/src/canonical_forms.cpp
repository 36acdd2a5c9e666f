// Canonical forms (7-7) and (7-14) of single-input / single-output models.
#include <Eigen/LU>
#include <string>

#include "ctl/analysis.hpp"
#include "checks.hpp"
#include "ctl/errors.hpp"
#include "ctl/polynomial.hpp"
#include "ctl/state_space.hpp"

namespace ctl {

namespace {

void check_model(const char* function, const StateSpace& sys) {
  check::nonempty(function, "sys.A", sys.A);
  check::model(function, sys);
}

// Companion matrix of (7-7) for the monic a = [1 a_{n-1} ... a_0]: ones on the superdiagonal,
// last row (-a_0, ..., -a_{n-1}).
Eigen::MatrixXd companion(const Eigen::VectorXd& a) {
  const Eigen::Index n = a.size() - 1;
  Eigen::MatrixXd Ac = Eigen::MatrixXd::Zero(n, n);
  Ac.diagonal(1).setOnes();
  for (Eigen::Index j = 0; j < n; ++j) Ac(n - 1, j) = -a(n - j);
  return Ac;
}

// The inverse of the controllability matrix of the companion pair (7-10), (7-11): the upper
// anti-triangular Hankel matrix H with H(i, j) = a_{i+j+1} (a_n = 1, zero beyond), symmetric.
Eigen::MatrixXd companion_ctrb_inverse(const Eigen::VectorXd& a) {
  const Eigen::Index n = a.size() - 1;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; i + j < n; ++j) H(i, j) = a(n - (i + j + 1));  // coefficient of s^(i+j+1)
  return H;
}

}  // namespace

// (7-7): with W = ctrb(A, b) and W̃ = ctrb(Ã, b̃) (7-11), T W = W̃, so T = W̃ W⁻¹ (an LU solve
// with Wᵀ) and T⁻¹ = W W̃⁻¹ = W H (a product); C̃ = C T⁻¹ = (C W) H are the numerator
// coefficients b_0 ... b_{n-1} of (7-9).
CanonicalForm controllable_canonical(const StateSpace& sys) {
  check_model("controllable_canonical", sys);
  check::cols("controllable_canonical", "sys.B", sys.B, 1);
  const Eigen::Index n = sys.states();
  const int r = controllable_rank(sys.A, sys.B);
  if (r < n)
    throw StructureError("controllable_canonical: (A, B) is not controllable (rank " + std::to_string(r) + " < " +
                         std::to_string(n) + ")");
  const Eigen::VectorXd a = charpoly(sys.A);  // (7-8): [1 a_{n-1} ... a_0]
  const Eigen::MatrixXd Ac = companion(a);
  const Eigen::MatrixXd Bc = Eigen::VectorXd::Unit(n, n - 1);
  const Eigen::MatrixXd W = ctrb(sys.A, sys.B);
  const Eigen::MatrixXd Wc = ctrb(Ac, Bc);
  const Eigen::MatrixXd T = W.transpose().partialPivLu().solve(Wc.transpose()).transpose();
  const Eigen::MatrixXd Cc = (sys.C * W) * companion_ctrb_inverse(a);
  return CanonicalForm{StateSpace{Ac, Bc, Cc, sys.D, sys.Ts}, T};
}

// (7-14), the dual of (7-7) through (7-21): with O = obsv(A, c), x̃ = T x for T = H O (a product,
// H as above); B̃ = T B, C̃ = (0 ... 0 1).
CanonicalForm observable_canonical(const StateSpace& sys) {
  check_model("observable_canonical", sys);
  check::rows("observable_canonical", "sys.C", sys.C, 1);
  const Eigen::Index n = sys.states();
  const int r = observable_rank(sys.A, sys.C);
  if (r < n)
    throw StructureError("observable_canonical: (C, A) is not observable (rank " + std::to_string(r) + " < " +
                         std::to_string(n) + ")");
  const Eigen::VectorXd a = charpoly(sys.A);
  const Eigen::MatrixXd Ao = companion(a).transpose();
  const Eigen::MatrixXd Co = Eigen::RowVectorXd::Unit(n, n - 1);
  const Eigen::MatrixXd T = companion_ctrb_inverse(a) * obsv(sys.A, sys.C);
  const Eigen::MatrixXd Bo = T * sys.B;
  return CanonicalForm{StateSpace{Ao, Bo, Co, sys.D, sys.Ts}, T};
}

}  // namespace ctl
