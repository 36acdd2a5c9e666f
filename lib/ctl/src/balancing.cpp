#include "balancing.hpp"

#include <cmath>

namespace ctl::detail {

Eigen::VectorXd balance(Eigen::MatrixXd& A, Eigen::MatrixXd& B, Eigen::MatrixXd& C) {
  const Eigen::Index n = A.rows();
  Eigen::VectorXd d = Eigen::VectorXd::Ones(n);
  constexpr double radix = 2.0;
  constexpr double big = 0x1p400, small = 0x1p-400;  // keep the scaling far from over/underflow
  bool converged = false;
  for (int sweep = 0; sweep < 200 && !converged; ++sweep) {
    converged = true;
    for (Eigen::Index i = 0; i < n; ++i) {
      // Off-diagonal 1-norms of column i (A and C) and of row i (A and B).
      double c = A.col(i).cwiseAbs().sum() - std::abs(A(i, i)) + (C.rows() ? C.col(i).cwiseAbs().sum() : 0.0);
      double r = A.row(i).cwiseAbs().sum() - std::abs(A(i, i)) + (B.cols() ? B.row(i).cwiseAbs().sum() : 0.0);
      if (c == 0.0 || r == 0.0) continue;
      const double s = c + r;
      double f = 1.0;
      double g = r / radix;
      while (c < g && d(i) * f < big) {
        f *= radix;
        c *= radix;
        r /= radix;
        g /= radix;
      }
      g = c / radix;
      while (g >= r && d(i) * f > small) {
        f /= radix;
        c /= radix;
        g /= radix;
        r *= radix;
      }
      if (c + r >= 0.95 * s) continue;  // no worthwhile reduction of the norm
      converged = false;
      d(i) *= f;
      A.row(i) /= f;
      A.col(i) *= f;
      if (B.cols()) B.row(i) /= f;
      if (C.rows()) C.col(i) *= f;
    }
  }
  return d;
}

}  // namespace ctl::detail
