// 演習9「オブザーバ」: your answers. Replace each `throw` by the computation; the program ex09
// shows every item (open ones with their hint), `ex09 --item 2` one of them, and
// `./workbench grade ex09` grades them (on the lecture's data and on random variants).
// Declarations and the meaning of every argument and result: ex09.hpp.
#include "ex09.hpp"

#include <ctl/ctl.hpp>
#include <iostream>  // std::cout << x << "\n"; for your own prints: they cost no points

namespace ex09 {

using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;

MatrixXd item1_observer_gain(const MatrixXd& A, const MatrixXd& c, const VectorXcd& poles) {
  (void)A, (void)c, (void)poles;
  throw ctl::NotImplemented(
      "演習9-1: by duality (7-21) L = place(A', c', poles)': `Eigen::MatrixXd L = ctl::observer_gain(A, c, "
      "poles);` (9-4), (9-5); it is the gain of x̂' = Ax̂ + bu + L(y - cx̂), the lecture's -L");
}

MatrixXd item2_estimation_error(const MatrixXd& A, const MatrixXd& b, const MatrixXd& c, const VectorXcd& poles,
                                const VectorXd& x0, const VectorXd& xhat0, const VectorXd& t) {
  (void)A, (void)b, (void)c, (void)poles, (void)x0, (void)xhat0, (void)t;
  throw ctl::NotImplemented(
      "演習9-1: with `Eigen::MatrixXd L = ctl::observer_gain(A, c, poles);` the error obeys e' = (A - Lc)e (9-5) "
      "from e(0) = x0 - xhat0: `ctl::initial(ctl::ss(A - L * c, b, c, Eigen::MatrixXd::Zero(1, 1)), x0 - xhat0, "
      "t).x` (or simulate the plant with ctl::full_order_observer and subtract)");
}

RegulatorAnswer item3_observer_regulator(const MatrixXd& A, const MatrixXd& b, const MatrixXd& c, const VectorXcd& k_poles,
                                         const VectorXcd& l_poles, const VectorXd& x0, const VectorXd& xhat0,
                                         const VectorXd& t) {
  (void)A, (void)b, (void)c, (void)k_poles, (void)l_poles, (void)x0, (void)xhat0, (void)t;
  throw ctl::NotImplemented(
      "演習9-2: `Eigen::MatrixXd K = ctl::acker(A, b, k_poles);` (演習8-2) and `Eigen::MatrixXd L = "
      "ctl::observer_gain(A, c, l_poles);`; the loop (9-15) with state [x; x̂] is `ctl::StateSpace loop = "
      "ctl::observer_regulator(ctl::ss(A, b, c, Eigen::MatrixXd::Zero(1, 1)), K, L);`, from `Eigen::VectorXd "
      "z0(2 * A.rows()); z0 << x0, xhat0;` simulate `ctl::Response r = ctl::initial(loop, z0, t);` and set u = "
      "-Kx̂ from the last n columns: `r.u = -r.x.rightCols(A.rows()) * K.transpose();`; the characteristic "
      "polynomial (9-16) `ctl::charpoly(loop.A)`");
}

KalmanAnswer item4_kalman_filter(const MatrixXd& A, const MatrixXd& c, double q, double r) {
  (void)A, (void)c, (void)q, (void)r;
  throw ctl::NotImplemented(
      "演習9 (9-4): with G = I (the noise enters every state), Q = q I and R = r, `ctl::LqeResult k = ctl::lqe(A, "
      "Eigen::MatrixXd::Identity(A.rows(), A.rows()), c, q * Eigen::MatrixXd::Identity(A.rows(), A.rows()), "
      "Eigen::MatrixXd::Constant(1, 1, r));` gives P of (9-20) `k.P`, L = Pc'/r (9-19) `k.L` and the poles of A "
      "- Lc `k.poles`");
}

}  // namespace ex09
