// 演習5「システムの極と時間応答をみる」: the reference solution (the same functions as exercises/ex05.cpp).
#include "ex05.hpp"

#include <ctl/ctl.hpp>

#include <algorithm>
#include <cmath>

namespace ex05 {

using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;

PoleAnswer item1_poles(const VectorXd& den) {
  const VectorXcd p = ctl::roots(den);
  // on the imaginary axis: |Re| within rounding of the root's size
  auto on_axis = [](std::complex<double> z) { return std::abs(z.real()) <= 1e-9 * std::max(1.0, std::abs(z)); };
  bool right = false, axis = false, repeated_axis = false;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    if (on_axis(p(i))) {
      axis = true;
      for (Eigen::Index j = 0; j < i; ++j)
        if (on_axis(p(j)) && std::abs(p(i) - p(j)) <= 1e-6 * std::max(1.0, std::abs(p(i)))) repeated_axis = true;
    } else if (p(i).real() > 0) {
      right = true;
    }
  }
  const std::string verdict = right || repeated_axis ? "unstable" : axis ? "marginal" : "stable";
  return {p, verdict};
}

StabilityAnswer item2_stability(const VectorXd& p) {
  const ctl::RouthTable R = ctl::routh(p);
  return {ctl::roots(p), R.sign_changes, R.stable};
}

MatrixPoles item3_matrix_poles(const MatrixXd& A) {
  const VectorXd p = ctl::charpoly(A);
  return {p, ctl::roots(p)};
}

}  // namespace ex05
