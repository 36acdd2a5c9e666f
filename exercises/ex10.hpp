#pragma once
// 演習10「サーボ系」: the item functions, shared by the skeleton (exercises/ex10.cpp) and the
// reference solution (solutions/ex10.cpp). The program ex10 (or ex10_solution) reads the data (the
// lecture's plants 2/(s² + s + 1) and 2/(s² - s + 1), or --input FILE.json), calls these
// functions for every plant and reference and prints their answers.
//
// The plant y = num(s)/den(s) u is realized by ctl::tf2ss (the controllable canonical form) and
// augmented by the internal model of the reference as ctl::servo_augment does (10-5)-(10-7):
// z = (x, ξ), ξ' = A_r ξ + b_r (r - y). Gains are for u = -Kz (MATLAB's sign; the lecture's gain
// is -K).
#include <Eigen/Core>
#include <string>

namespace ex10 {

// A reference y_d(t): "step" a (constant position), "ramp" a·t (constant velocity) or
// "sine" a·sin(omega·t) (periodic motion).
struct Reference {
  std::string kind;
  double amplitude = 1.0;
  double omega = 1.0;  // only for "sine"
};

// 10 (internal model (10-5)): the unstable modes r(s) of the reference, monic in descending
// powers: s for a step, s² for a ramp, s² + ω² for a sine.
Eigen::VectorXd item1_internal_model(const Reference& ref);

// 10 (design): the gain K (1 x (n + q), q = deg r) for u = -Kz that places the poles of the
// augmented closed loop A_a - B_a K at `poles` (n + q of them), and those closed-loop poles.
struct ServoAnswer {
  Eigen::MatrixXd K;
  Eigen::VectorXcd poles;
};
ServoAnswer item2_servo_design(const Eigen::VectorXd& num, const Eigen::VectorXd& den, const Reference& ref,
                               const Eigen::VectorXcd& poles);

// 10 (tracking): the servo of item 2 driven by r(t) = y_d(t) from rest on the grid t: the output
// y(t) and the tracking error e(t) = y_d(t) - y(t), one entry per time of t.
struct Tracking {
  Eigen::VectorXd y, e;
};
Tracking item3_tracking(const Eigen::VectorXd& num, const Eigen::VectorXd& den, const Reference& ref,
                        const Eigen::VectorXcd& poles, const Eigen::VectorXd& t);

// 10 (each design against each reference): the servo of item 2 designed with the internal model of
// `design` (its first n + q poles placed), driven by y_d of `ref` from rest on the grid t: y and
// e = y_d - y as in item 3, and the steady-state error of that pairing, from E(s) = e(s)/y_d(s) of
// the closed loop: for a step or a ramp the final value lim e(t) (10-3), (10-7) (0 when the model
// contains the reference's r(s), +∞ when |e(t)| grows without bound); for a sine a·sin(ωt) the
// amplitude a·|E(jω)| of the error that stays (0 when the model contains s² + ω²).
struct CrossAnswer {
  Tracking tracking;
  double steady_state_error = 0.0;
};
CrossAnswer item4_design_against_reference(const Eigen::VectorXd& num, const Eigen::VectorXd& den, const Reference& design,
                                           const Reference& ref, const Eigen::VectorXcd& poles, const Eigen::VectorXd& t);

}  // namespace ex10
