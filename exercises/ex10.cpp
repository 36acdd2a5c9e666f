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

}  // namespace ex10
