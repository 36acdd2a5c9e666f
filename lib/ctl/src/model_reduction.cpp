#include "ctl/model_reduction.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "checks.hpp"
#include "ctl/analysis.hpp"
#include "ctl/errors.hpp"
#include "ctl/lyapunov.hpp"
#include "error_context.hpp"
#include "lapack_svd.hpp"

namespace ctl {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// A model with no states and the feedthrough D of sys.
StateSpace static_part(const StateSpace& sys) {
  return {Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, sys.inputs()), Eigen::MatrixXd(sys.outputs(), 0), sys.D, sys.Ts};
}

/// L with W = L·L' from the symmetric eigendecomposition of a Gramian (rounding-level negative
/// eigenvalues set to 0).
Eigen::MatrixXd gramian_factor(const Eigen::MatrixXd& W) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (W + W.transpose()));
  return es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
}

/// The square-root factors of the Gramians and the SVD of Lo'·Lc (hsvd, balreal, balred).
struct SquareRoot {
  Eigen::MatrixXd Lc, Lo;
  detail::Svd svd;
};
SquareRoot square_root(const char* function, const StateSpace& sys, detail::SingularVectors vectors) {
  check::model(function, sys);
  SquareRoot r;
  detail::in_context(function, [&] {
    r.Lc = gramian_factor(gram(sys, GramType::Controllability));
    r.Lo = gramian_factor(gram(sys, GramType::Observability));
    return 0;
  });
  r.svd = detail::svd(function, r.Lo.transpose() * r.Lc, vectors);
  return r;
}

/// x̃ = T x onto the leading `order` balanced states: T = Σ^(-1/2)·U'·Lo', Tinv = Lc·V·Σ^(-1/2).
struct BalancingTransform {
  Eigen::MatrixXd T, Tinv;
};
BalancingTransform balancing_transform(const SquareRoot& r, Eigen::Index order) {
  const Eigen::VectorXd scale = r.svd.s.head(order).cwiseSqrt().cwiseInverse();
  return {scale.asDiagonal() * r.svd.U.leftCols(order).transpose() * r.Lo.transpose(),
          r.Lc * r.svd.V.leftCols(order) * scale.asDiagonal()};
}

StateSpace transformed(const StateSpace& sys, const BalancingTransform& t) {
  return {t.T * sys.A * t.Tinv, t.T * sys.B, sys.C * t.Tinv, sys.D, sys.Ts};
}

void check_positive_hsv(const char* function, const Eigen::VectorXd& s, Eigen::Index count, const char* what) {
  const Eigen::Index n = s.size();
  if (count == 0 || n == 0) return;
  const double threshold = static_cast<double>(n) * kEps * s(0);
  if (!(s(count - 1) > threshold))
    throw StructureError(std::string(function) + ": sys " + what + " (Hankel singular value " +
                         std::to_string(count) + " is " + std::to_string(s(count - 1)) + " <= n·eps·σ₁ = " +
                         std::to_string(threshold) + "; use minreal first)");
}

}  // namespace

StateSpace minreal(const StateSpace& sys) {
  check::model("minreal", sys);
  if (sys.states() == 0 || sys.inputs() == 0 || sys.outputs() == 0) return static_part(sys);
  // Controllable part: x̃ = T x, Ã = [A_c *; 0 A_u], B̃ = [B_c; 0].
  const ControllabilityStaircase c = controllability_staircase(sys.A, sys.B);
  const Eigen::Index nc = c.ncont;
  if (nc == 0) return static_part(sys);
  const Eigen::MatrixXd Ac = c.A.topLeftCorner(nc, nc), Bc = c.B.topRows(nc), Cc = sys.C * c.Tinv.leftCols(nc);
  // Observable part of (A_c, B_c, C_c) by the staircase of the dual pair (A_c', C_c'): its
  // T·A_c'·Tinv = [A_o' *; 0 *] and T·C_c' = [C_o'; 0], so in the coordinates ξ = Tinv'·x the
  // model is A = [A_o 0; * *], C = [C_o 0], B = Tinv'·B_c, and its leading no states are the
  // observable part.
  const ControllabilityStaircase o = controllability_staircase(Ac.transpose(), Cc.transpose());
  const Eigen::Index no = o.ncont;
  if (no == 0) return static_part(sys);
  StateSpace out;
  out.A = o.A.topLeftCorner(no, no).transpose();
  out.B = o.Tinv.leftCols(no).transpose() * Bc;
  out.C = o.B.topRows(no).transpose();
  out.D = sys.D;
  out.Ts = sys.Ts;
  return out;
}

Eigen::VectorXd hsvd(const StateSpace& sys) {
  return square_root("hsvd", sys, detail::SingularVectors::none).svd.s;
}

BalancedRealization balreal(const StateSpace& sys) {
  const SquareRoot r = square_root("balreal", sys, detail::SingularVectors::full_uv);
  const Eigen::Index n = sys.states();
  check_positive_hsv("balreal", r.svd.s, n, "is not minimal");
  const BalancingTransform t = balancing_transform(r, n);
  return {transformed(sys, t), r.svd.s, t.T, t.Tinv};
}

StateSpace modred(const StateSpace& sys, const std::vector<int>& elim, StateElimination method) {
  check::model("modred", sys);
  const Eigen::Index n = sys.states();
  std::vector<bool> eliminated(static_cast<std::size_t>(n), false);
  for (int i : elim) {
    if (i < 0 || i >= n)
      throw ValueError("modred: elim holds the index " + std::to_string(i) + ", outside the states 0.." +
                       std::to_string(n - 1));
    if (eliminated[static_cast<std::size_t>(i)])
      throw ValueError("modred: elim holds the index " + std::to_string(i) + " twice");
    eliminated[static_cast<std::size_t>(i)] = true;
  }
  std::vector<Eigen::Index> keep, drop;
  for (Eigen::Index i = 0; i < n; ++i) (eliminated[static_cast<std::size_t>(i)] ? drop : keep).push_back(i);
  const Eigen::MatrixXd A11 = sys.A(keep, keep), A12 = sys.A(keep, drop), A21 = sys.A(drop, keep),
                        A22 = sys.A(drop, drop);
  const Eigen::MatrixXd B1 = sys.B(keep, Eigen::all), B2 = sys.B(drop, Eigen::all);
  const Eigen::MatrixXd C1 = sys.C(Eigen::all, keep), C2 = sys.C(Eigen::all, drop);
  if (method == StateElimination::Truncate || drop.empty()) return {A11, B1, C1, sys.D, sys.Ts};
  // MatchDC: 0 = A₂₁x₁ + M x₂ + B₂u with M = A₂₂ (discrete: A₂₂ - I), solved for x₂.
  Eigen::MatrixXd M = A22;
  if (sys.is_discrete()) M -= Eigen::MatrixXd::Identity(M.rows(), M.cols());
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(M);
  const double rcond = lu.rcond();
  if (!(rcond >= kEps))
    throw StructureError(std::string("modred: MatchDC needs the eliminated block ") +
                         (sys.is_discrete() ? "A22 - I" : "A22") + " to be nonsingular (reciprocal condition " +
                         std::to_string(rcond) + ")");
  const Eigen::MatrixXd X = lu.solve(A21), Y = lu.solve(B2);  // M⁻¹A₂₁, M⁻¹B₂
  return {A11 - A12 * X, B1 - A12 * Y, C1 - C2 * X, sys.D - C2 * Y, sys.Ts};
}

StateSpace balred(const StateSpace& sys, int order, StateElimination method) {
  check::model("balred", sys);
  const Eigen::Index n = sys.states();
  if (order < 0 || order > n)
    throw ValueError("balred: order must be in 0.." + std::to_string(n) + " (got " + std::to_string(order) + ")");
  if (method == StateElimination::Truncate) {
    const SquareRoot r = square_root("balred", sys, detail::SingularVectors::full_uv);
    check_positive_hsv("balred", r.svd.s, order, "has a zero Hankel singular value among those kept");
    return transformed(sys, balancing_transform(r, order));
  }
  const BalancedRealization b = detail::in_context("balred", [&] { return balreal(sys); });
  std::vector<int> elim;
  for (int i = order; i < n; ++i) elim.push_back(i);
  return modred(b.sys, elim, StateElimination::MatchDC);
}

}  // namespace ctl
