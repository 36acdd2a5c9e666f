// 演習10「サーボ系」: your answers. Replace each `throw` by the computation; the program ex10
// shows every item (open ones with their hint), `ex10 --item 2` one of them, and
// `./workbench grade ex10` grades them (on the lecture's data and on random variants).
// Declarations and the meaning of every argument and result: ex10.hpp.
#include "ex10.hpp"

#include <ctl/ctl.hpp>

namespace ex10 {

using Eigen::VectorXcd;
using Eigen::VectorXd;

VectorXd item1_internal_model(const Reference& ref) {
  (void)ref;
  throw ctl::NotImplemented(
      "演習10: the internal model (10-5) holds the unstable modes of R(s): r(s) = s for a step (R = a/s), s² for a ramp "
      "(a/s²), s² + ω² for a sine (aω/(s² + ω²)); as a ctl polynomial (descending powers), compare ctl::poly of its roots");
}

ServoAnswer item2_servo_design(const VectorXd& num, const VectorXd& den, const Reference& ref, const VectorXcd& poles) {
  (void)num, (void)den, (void)ref, (void)poles;
  throw ctl::NotImplemented(
      "演習10: with r from item 1, d = ctl::servo_place(ctl::tf2ss(ctl::tf(num, den)), r, poles) (10-6), (10-7): "
      "answer d.K (u = -Kz) and d.poles");
}

Tracking item3_tracking(const VectorXd& num, const VectorXd& den, const Reference& ref, const VectorXcd& poles,
                        const VectorXd& t) {
  (void)num, (void)den, (void)ref, (void)poles, (void)t;
  throw ctl::NotImplemented(
      "演習10: with d of item 2, simulate the closed loop from r: ctl::lsim(d.closed_loop, yd, t, {}, ctl::Hold::FOH) "
      "with yd(k) = y_d(t(k)); its outputs are (y, e = r - y) (servo.hpp): y = column 0, e = column 1");
}

CrossAnswer item4_design_against_reference(const VectorXd& num, const VectorXd& den, const Reference& design, const Reference& ref,
                                           const VectorXcd& poles, const VectorXd& t) {
  (void)num, (void)den, (void)design, (void)ref, (void)poles, (void)t;
  throw ctl::NotImplemented(
      "演習10: d of item 2 for `design`, driven by y_d of `ref` as in item 3; E(s) = ctl::ss2tf(d.closed_loop, 0, 1) (r to e). "
      "A step or ramp: the final value of (10-3), (10-7), e.g. ctl::steady_state_error(L, {a}, {1, 0} or {1, 0, 0}) with "
      "the loop L = (1 - E)/E; a sine: a·|E(jω)| (ctl::polyval of E.num and E.den at jω)");
}

}  // namespace ex10
