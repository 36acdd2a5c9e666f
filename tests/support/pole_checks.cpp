#include "pole_checks.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include "ctl/polynomial.hpp"

namespace ctl_test {

double charpoly_distance(const Eigen::MatrixXd& F, const Eigen::VectorXcd& poles) {
  const Eigen::VectorXd got = ctl::charpoly(F), want = ctl::poly(poles);
  const Eigen::VectorXd bar = ctl::poly(-poles.cwiseAbs().cwiseMax(1.0).cast<std::complex<double>>());
  double e = 0.0;
  for (Eigen::Index k = 1; k < want.size(); ++k) e = std::max(e, std::abs(got(k) - want(k)) / bar(k));
  return e;
}

}  // namespace ctl_test
