// 演習10「サーボ系」: the reference solution (the same functions as exercises/ex10.cpp).
#include "ex10.hpp"

#include <ctl/ctl.hpp>

#include <cmath>

namespace ex10 {

using Eigen::VectorXcd;
using Eigen::VectorXd;

VectorXd item1_internal_model(const Reference& ref) {
  VectorXd r;
  if (ref.kind == "step") {
    r.resize(2);
    r << 1, 0;
  } else if (ref.kind == "ramp") {
    r.resize(3);
    r << 1, 0, 0;
  } else if (ref.kind == "sine") {
    r.resize(3);
    r << 1, 0, ref.omega * ref.omega;
  } else {
    throw ctl::ValueError("unknown reference kind '" + ref.kind + "' (step, ramp, sine)");
  }
  return r;
}

namespace {
ctl::ServoDesign design(const VectorXd& num, const VectorXd& den, const Reference& ref, const VectorXcd& poles) {
  return ctl::servo_place(ctl::tf2ss(ctl::tf(num, den)), item1_internal_model(ref), poles);
}

double yd(const Reference& ref, double t) {
  if (ref.kind == "step") return ref.amplitude;
  if (ref.kind == "ramp") return ref.amplitude * t;
  return ref.amplitude * std::sin(ref.omega * t);
}

// The servo d driven by y_d of ref from rest: (y, e).
Tracking track(const ctl::ServoDesign& d, const Reference& ref, const VectorXd& t) {
  VectorXd r(t.size());
  for (Eigen::Index k = 0; k < t.size(); ++k) r(k) = yd(ref, t(k));
  // first-order hold: exact for the step and the ramp, second order in dt for the sine
  const ctl::Response res = ctl::lsim(d.closed_loop, r, t, VectorXd(), ctl::Hold::FOH);
  return {res.y.col(0), res.y.col(1)};
}
}  // namespace

ServoAnswer item2_servo_design(const VectorXd& num, const VectorXd& den, const Reference& ref, const VectorXcd& poles) {
  const ctl::ServoDesign d = design(num, den, ref, poles);
  return {d.K, d.poles};
}

Tracking item3_tracking(const VectorXd& num, const VectorXd& den, const Reference& ref, const VectorXcd& poles,
                        const VectorXd& t) {
  return track(design(num, den, ref, poles), ref, t);
}

CrossAnswer item4_design_against_reference(const VectorXd& num, const VectorXd& den, const Reference& model, const Reference& ref,
                                           const VectorXcd& poles, const VectorXd& t) {
  const ctl::ServoDesign d = design(num, den, model, poles);
  const ctl::TransferFunction E = ctl::ss2tf(d.closed_loop, 0, 1);  // r → e
  double error = 0.0;
  if (ref.kind == "sine") {
    error = ref.amplitude * std::abs(ctl::polyval(E.num, {0.0, ref.omega}) / ctl::polyval(E.den, {0.0, ref.omega}));
  } else {
    // e = R/(1 + L) with the unit-feedback loop L = (1 - E)/E of the same error (10-3)
    const ctl::TransferFunction L = ctl::tf(ctl::polyadd(E.den, -E.num), E.num);
    const VectorXd reference_den = ref.kind == "step" ? (VectorXd(2) << 1, 0).finished() : (VectorXd(3) << 1, 0, 0).finished();
    error = ctl::steady_state_error(L, VectorXd::Constant(1, ref.amplitude), reference_den);
  }
  return {track(d, ref, t), error};
}

}  // namespace ex10
