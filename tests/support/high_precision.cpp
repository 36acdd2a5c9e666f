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

std::complex<double> to_double(const std::complex<Wide>& z) {
  return {static_cast<double>(z.real()), static_cast<double>(z.imag())};
}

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
    out(i) = to_double(es.eigenvalues()(i));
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

CareHp care_hp(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
  const Eigen::Index n = A.rows();
  const MatrixQ a = A.cast<Wide>(), b = B.cast<Wide>();
  const MatrixQ g = b * R.cast<Wide>().partialPivLu().solve(MatrixQ(b.transpose()));
  MatrixQ H(2 * n, 2 * n);
  H << a, -g, -Q.cast<Wide>(), -a.transpose();
  Eigen::EigenSolver<MatrixQ> es;
  es.setMaxIterations(1000 * static_cast<Eigen::Index>(n));
  es.compute(H, true);
  if (es.info() != Eigen::Success) throw std::runtime_error("care_hp: the QR iteration did not converge");
  // Columns of the pseudo-eigenvectors whose eigenvalue has Re λ < 0 (both columns of a complex
  // pair share its real part) span the stable invariant subspace.
  const MatrixQ V = es.pseudoEigenvectors();
  MatrixQ U(2 * n, n);
  CareHp out{Eigen::MatrixXd(), Eigen::VectorXcd(n)};
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < 2 * n; ++i) {
    if (!(es.eigenvalues()(i).real() < 0)) continue;
    if (k == n) throw std::runtime_error("care_hp: more than n stable eigenvalues");
    U.col(k) = V.col(i);
    out.closed_loop(k++) = to_double(es.eigenvalues()(i));
  }
  if (k != n) throw std::runtime_error("care_hp: fewer than n stable eigenvalues");
  const MatrixQ Xt = U.topRows(n).transpose().partialPivLu().solve(MatrixQ(U.bottomRows(n).transpose()));
  out.X = MatrixQ((Xt + Xt.transpose()) / 2).cast<double>();
  return out;
}

}  // namespace ctl_test
