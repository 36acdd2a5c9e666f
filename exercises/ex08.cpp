// 演習8「極と応答／レギュレータ」: your answers. Replace each `throw` by the computation; the
// program ex08 shows every item (open ones with their hint), `ex08 --item 2` one of them, and
// `./workbench grade ex08` grades them (on the lecture's data and on random variants).
// Declarations and the meaning of every argument and result: ex08.hpp.
#include "ex08.hpp"

#include <ctl/ctl.hpp>
#include <iostream>  // std::cout << x << "\n"; for your own prints: they cost no points

namespace ex08 {

using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;

Item1Answer item1_responses(const MatrixXd& A, const MatrixXd& b, const MatrixXd& c, const std::vector<VectorXd>& x0s,
                            double amplitude, double omega, const VectorXd& t) {
  (void)A, (void)b, (void)c, (void)x0s, (void)amplitude, (void)omega, (void)t;
  throw ctl::NotImplemented(
      "演習8-1: build `ctl::StateSpace sys = ctl::ss(A, b, c, Eigen::MatrixXd::Zero(1, 1));` (D = 0, 1 x 1); |sI "
      "- A| is `ctl::charpoly(A)` and the poles `ctl::pole(sys)` (5-1); i) `ctl::initial(sys, x0s[0], t)` for "
      "each x0 of x0s; ii) `ctl::step(sys, t)` and, with the input u(k) = amplitude sin(omega t(k)) (4-2) "
      "element by element, `Eigen::VectorXd u = amplitude * (omega * t.array()).sin().matrix();` then "
      "`ctl::lsim(sys, u, t)`");
}

MatrixXd item2_pole_placement(const MatrixXd& A, const MatrixXd& b, const VectorXcd& poles) {
  (void)A, (void)b, (void)poles;
  throw ctl::NotImplemented(
      "演習8-2: `Eigen::MatrixXd K = ctl::acker(A, b, poles);` (Ackermann, 8-1 (8-5)); it is the gain for u = -Kx");
}

ctl::Response item3_closed_loop_response(const MatrixXd& A, const MatrixXd& b, const MatrixXd& c, const VectorXcd& poles,
                                         const VectorXd& x0, const VectorXd& t) {
  (void)A, (void)b, (void)c, (void)poles, (void)x0, (void)t;
  throw ctl::NotImplemented(
      "演習8-3: with K from item 2 (`Eigen::MatrixXd K = ctl::acker(A, b, poles);`), simulate x' = (A - bK)x "
      "(8-3): `ctl::Response r = ctl::initial(ctl::ss(A - b * K, b, c, Eigen::MatrixXd::Zero(1, 1)), x0, t);`, "
      "then set the input u = -Kx at every time (one row per time): `r.u = -r.x * K.transpose();`");
}

LqrAnswer item4_lqr(const MatrixXd& A, const MatrixXd& b, const MatrixXd& Q, const MatrixXd& R) {
  (void)A, (void)b, (void)Q, (void)R;
  throw ctl::NotImplemented(
      "演習8-4: `ctl::LqrResult d = ctl::lqr(A, b, Q, R);` returns K, S and the poles (8-2 (8-16)-(8-18)); answer "
      "`d.K` and P = `d.S`");
}

VectorXcd item5_closed_loop_poles(const MatrixXd& A, const MatrixXd& b, const MatrixXd& Q, const MatrixXd& R) {
  (void)A, (void)b, (void)Q, (void)R;
  throw ctl::NotImplemented(
      "演習8-5: the eigenvalues of A - bK with `Eigen::MatrixXd K = ctl::lqr(A, b, Q, R).K;`: `(A - b * "
      "K).eigenvalues()` (5-1)");
}

ctl::Response item6_lqr_initial_response(const MatrixXd& A, const MatrixXd& b, const MatrixXd& c, const MatrixXd& Q,
                                         const MatrixXd& R, const VectorXd& x0, const VectorXd& t) {
  (void)A, (void)b, (void)c, (void)Q, (void)R, (void)x0, (void)t;
  throw ctl::NotImplemented(
      "演習8-6: `Eigen::MatrixXd K = ctl::lqr(A, b, Q, R).K;`, then `ctl::Response r = ctl::initial(ctl::ss(A - b "
      "* K, b, c, Eigen::MatrixXd::Zero(1, 1)), x0, t);` (8-2) and `r.u = -r.x * K.transpose();` as in item 3");
}

}  // namespace ex08
