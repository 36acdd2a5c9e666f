// 演習9「オブザーバ」: the reference solution (the same functions as exercises/ex09.cpp).
#include "ex09.hpp"

#include <ctl/ctl.hpp>

namespace ex09 {

using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;

MatrixXd item1_observer_gain(const MatrixXd& A, const MatrixXd& c, const VectorXcd& poles) {
  return ctl::observer_gain(A, c, poles);
}

MatrixXd item2_estimation_error(const MatrixXd& A, const MatrixXd& b, const MatrixXd& c, const VectorXcd& poles,
                                const VectorXd& x0, const VectorXd& xhat0, const VectorXd& t) {
  const MatrixXd L = item1_observer_gain(A, c, poles);
  // e' = (A - Lc)e (9-5): the error does not depend on the input.
  return ctl::initial(ctl::ss(A - L * c, b, c, MatrixXd::Zero(c.rows(), b.cols())), x0 - xhat0, t).x;
}

RegulatorAnswer item3_observer_regulator(const MatrixXd& A, const MatrixXd& b, const MatrixXd& c, const VectorXcd& k_poles,
                                         const VectorXcd& l_poles, const VectorXd& x0, const VectorXd& xhat0,
                                         const VectorXd& t) {
  const Eigen::Index n = A.rows();
  const MatrixXd K = ctl::acker(A, b, k_poles);
  const MatrixXd L = item1_observer_gain(A, c, l_poles);
  const ctl::StateSpace loop = ctl::observer_regulator(ctl::ss(A, b, c, MatrixXd::Zero(c.rows(), b.cols())), K, L);
  VectorXd z0(2 * n);
  z0 << x0, xhat0;
  ctl::Response r = ctl::initial(loop, z0, t);
  r.u = -r.x.rightCols(n) * K.transpose();
  return {r, ctl::charpoly(loop.A)};
}

KalmanAnswer item4_kalman_filter(const MatrixXd& A, const MatrixXd& c, double q, double r) {
  const Eigen::Index n = A.rows();
  const ctl::LqeResult k = ctl::lqe(A, MatrixXd::Identity(n, n), c, q * MatrixXd::Identity(n, n), MatrixXd::Constant(1, 1, r));
  return {k.P, k.L, k.poles};
}

}  // namespace ex09
