#include "high_precision.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/eigen.hpp>
#include <complex>
#include <limits>
#include <stdexcept>
#include <vector>

namespace ctl_test {

namespace {

// 256-bit binary floating point in software, without expression templates (Eigen needs plain
// values).
using Wide =
    boost::multiprecision::number<boost::multiprecision::cpp_bin_float<256, boost::multiprecision::digit_base_2>,
                                  boost::multiprecision::et_off>;
using MatrixQ = Eigen::Matrix<Wide, Eigen::Dynamic, Eigen::Dynamic>;

}  // namespace

Eigen::VectorXcd closed_loop_poles_hp(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& K) {
  const Eigen::Index n = A.rows();
  const Eigen::MatrixXd F = A - B * K;
  // An exactly defective eigenvalue (the 4-fold pole of an exact integer gain) deflates slowly at
  // this precision: up to 1000·n QR sweeps instead of Eigen's default 40·n.
  Eigen::EigenSolver<MatrixQ> es;
  es.setMaxIterations(1000 * static_cast<Eigen::Index>(n));
  es.compute(F.cast<Wide>(), false);
  if (es.info() != Eigen::Success) throw std::runtime_error("closed_loop_poles_hp: the QR iteration did not converge");
  Eigen::VectorXcd out(n);
  for (Eigen::Index i = 0; i < n; ++i)
    out(i) = {static_cast<double>(es.eigenvalues()(i).real()), static_cast<double>(es.eigenvalues()(i).imag())};
  return out;
}

double pole_error_hp(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& K,
                     const Eigen::VectorXcd& poles) {
  const Eigen::VectorXcd got = closed_loop_poles_hp(A, B, K);
  std::vector<bool> used(static_cast<std::size_t>(got.size()), false);
  double err = 0.0;
  for (Eigen::Index i = 0; i < poles.size(); ++i) {
    std::size_t best = 0;
    double dist = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < used.size(); ++j)
      if (!used[j] && std::abs(got(static_cast<Eigen::Index>(j)) - poles(i)) < dist) {
        dist = std::abs(got(static_cast<Eigen::Index>(j)) - poles(i));
        best = j;
      }
    used[best] = true;
    err = std::max(err, dist / std::max(1.0, std::abs(poles(i))));
  }
  return err;
}

}  // namespace ctl_test
