#pragma once
/// \file test_values.hpp
/// Small constructors and measures that many test files use: one definition for all (vectors
/// from lists are ctl::vec).
#include <Eigen/Dense>
#include <random>

#include "ctl/state_space.hpp"

namespace ctl_test {

/// The 1 x 1 matrix [x].
inline Eigen::MatrixXd m1(double x) { return Eigen::MatrixXd::Constant(1, 1, x); }

/// ‖X - ref‖_F / ‖ref‖_F, or ‖X‖_F when ref = 0.
inline double rel_err(const Eigen::MatrixXd& X, const Eigen::MatrixXd& ref) {
  const double den = ref.norm();
  return den == 0.0 ? (X - ref).norm() : (X - ref).norm() / den;
}

/// rows x cols standard normal entries drawn in storage (column-major) order.
inline Eigen::MatrixXd randn(Eigen::Index rows, Eigen::Index cols, std::mt19937& gen) {
  std::normal_distribution<double> nd;
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index i = 0; i < M.size(); ++i) M(i) = nd(gen);
  return M;
}

/// A random stable model: A = randn(n, n) shifted left so that its spectral abscissa is -0.3, then
/// B, C and (with_d) D standard normal, drawn in that order; D = 0 otherwise.
inline ctl::StateSpace random_stable_model(Eigen::Index n, Eigen::Index m, Eigen::Index p, std::mt19937& gen,
                                           bool with_d = true) {
  Eigen::MatrixXd A = randn(n, n, gen);
  A -= (A.eigenvalues().real().maxCoeff() + 0.3) * Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd B = randn(n, m, gen), C = randn(p, n, gen);
  return ctl::ss(A, B, C, with_d ? randn(p, m, gen) : Eigen::MatrixXd(Eigen::MatrixXd::Zero(p, m)));
}

}  // namespace ctl_test
