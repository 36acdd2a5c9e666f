// 演習10「サーボ系」: your answers. Replace each `throw` by the computation; the program ex10
// shows every item (open ones with their hint), `ex10 --item 2` one of them, and
// `./workbench grade ex10` grades them (on the lecture's data and on random variants).
// Declarations and the meaning of every argument and result: ex10.hpp.
#include "ex10.hpp"

#include <ctl/ctl.hpp>
#include <iostream>  // std::cout << x << "\n"; for your own prints: they cost no points

namespace ex10 {

using Eigen::VectorXcd;
using Eigen::VectorXd;

VectorXd item1_internal_model(const Reference& ref) {
  (void)ref;
  throw ctl::NotImplemented(
      "演習10: the internal model (10-5) holds the unstable modes of R(s): r(s) = s for a step (R = a/s), s² for "
      "a ramp (a/s²), s² + ω² for a sine (aω/(s² + ω²)), chosen by `ref.kind == \"step\"` and so on; as a ctl "
      "polynomial (descending powers), e.g. s² + ω² is `Eigen::VectorXd r = ctl::poly({{0.0, ref.omega}, {0.0, "
      "-ref.omega}});` (the polynomial of its roots ±jω), s is `Eigen::Vector2d(1, 0)`");
}

ServoAnswer item2_servo_design(const VectorXd& num, const VectorXd& den, const Reference& ref, const VectorXcd& poles) {
  (void)num, (void)den, (void)ref, (void)poles;
  throw ctl::NotImplemented(
      "演習10: with the internal model r(s) of item 1 (e.g. s for a step: `Eigen::VectorXd r = Eigen::Vector2d(1, "
      "0);`), `ctl::ServoDesign d = ctl::servo_place(ctl::tf2ss(ctl::tf(num, den)), r, poles);` (10-6), (10-7): "
      "answer `d.K` (u = -Kz) and `d.poles`");
}

Tracking item3_tracking(const VectorXd& num, const VectorXd& den, const Reference& ref, const VectorXcd& poles,
                        const VectorXd& t) {
  (void)num, (void)den, (void)ref, (void)poles, (void)t;
  throw ctl::NotImplemented(
      "演習10: with d of item 2 (for a step: `ctl::ServoDesign d = ctl::servo_place(ctl::tf2ss(ctl::tf(num, "
      "den)), Eigen::Vector2d(1, 0), poles);`), simulate the closed loop from the reference y_d(t) (a step of "
      "height a = `ref.amplitude` at every time) held first-order between samples: `Eigen::VectorXd yd = "
      "Eigen::VectorXd::Constant(t.size(), ref.amplitude);` and `ctl::Response r = ctl::lsim(d.closed_loop, yd, "
      "t, {}, ctl::Hold::FOH);`; its outputs are (y, e = y_d - y) (servo.hpp): y = `r.y.col(0)`, e = "
      "`r.y.col(1)`");
}

CrossAnswer item4_design_against_reference(const VectorXd& num, const VectorXd& den, const Reference& design, const Reference& ref,
                                           const VectorXcd& poles, const VectorXd& t) {
  (void)num, (void)den, (void)design, (void)ref, (void)poles, (void)t;
  throw ctl::NotImplemented(
      "演習10: d of item 2 for `design` (for a step: `ctl::ServoDesign d = "
      "ctl::servo_place(ctl::tf2ss(ctl::tf(num, den)), Eigen::Vector2d(1, 0), poles);`), driven by y_d of `ref` "
      "as in item 3; E(s) from y_d to e is `ctl::TransferFunction E = ctl::ss2tf(d.closed_loop, 0, 1);` and the "
      "loop `ctl::TransferFunction L = (1 - E) / E;`. A step or ramp of height a: the final value of (10-3), "
      "(10-7), `ctl::steady_state_error(L, Eigen::VectorXd::Constant(1, ref.amplitude), Eigen::Vector2d(1, 0))` "
      "(a ramp: the denominator s², `Eigen::Vector3d(1, 0, 0)`); a sine: a·|E(jω)|, `ref.amplitude * "
      "std::abs(E(std::complex<double>(0, ref.omega)))`");
}

}  // namespace ex10
