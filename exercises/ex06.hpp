#pragma once
// 演習6「古典制御」: the item functions, shared by the skeleton (exercises/ex06.cpp) and the
// reference solution (solutions/ex06.cpp). The program ex06 (or ex06_solution) reads the data
// (the lecture's, or --input FILE.json), calls these functions and prints their answers.
// Responses are given on a uniform time grid t (entry k at time t(k)); the reference input r(t) is
// the unit step.
#include <ctl/frequency.hpp>
#include <ctl/transfer_function.hpp>

#include <Eigen/Core>

namespace ex06 {

// A closed loop from R to Y: T(s), its poles (after cancelling common pole-zero pairs, as
// ctl::minreal does), whether it is stable, the unit-step response y and the error e = r - y on t,
// and the steady-state error lim e(t) = 1 - T(0) by the final-value theorem ((6-4), (6-8)-(6-10);
// NaN when the loop is unstable and there is no final value).
struct Loop {
  ctl::TransferFunction T;
  Eigen::VectorXcd poles;
  bool stable = false;
  Eigen::VectorXd y, e;
  double steady_state_error = 0.0;
};

// 1: example 6-1, the plant G (6-1) with u = r - Ky (6-2): T = G/(1 + KG) (6-3).
Loop item1_static_feedback(const ctl::TransferFunction& G, double K, const Eigen::VectorXd& t);

// 2: example 6-3 (図 6-2): the plant P = G/(1 + K_inner·G) (for the lecture's G and K_inner = 1.5,
// P = 1/(s + 1)) behind the controller C(s) = K_P + K_I/s + K_D s (gains = (K_P, K_I, K_D)), unit
// negative feedback: T = CP/(1 + CP).
Loop item2_pid(const ctl::TransferFunction& G, double inner_gain, const Eigen::VectorXd& gains, const Eigen::VectorXd& t);

// 3: the transfer function R → Y of item 2's loop for the given gains, and gains (K_P, K_I, K_D)
// tuned so that the steady-state error is 0 and the 2 % settling time of the step response is at
// most settling_time, with the poles of that tuned loop. G is of first order.
struct Tuning {
  ctl::TransferFunction T;
  Eigen::VectorXd tuned_gains;
  Eigen::VectorXcd tuned_poles;
};
Tuning item3_pid_design(const ctl::TransferFunction& G, double inner_gain, const Eigen::VectorXd& gains, double settling_time);

// 4: Bode data of L at the frequencies w [rad/s] (6-4): 20 log10 |L(jω)| [dB] and ∠L(jω) [deg];
// for a proper L also the margins of the loop (6-5) as MATLAB's margin reports them, and every
// crossover with the stability of the closed loop 1/(1 + L) as MATLAB's allmargin reports them.
struct BodeAnswer {
  Eigen::VectorXd mag_db, phase_deg;
  bool proper = false;
  ctl::Margins margins{0.0, 0.0, 0.0, 0.0};  // only when proper
  ctl::AllMargins all;                       // only when proper
};
BodeAnswer item4_bode(const ctl::TransferFunction& L, const Eigen::VectorXd& w);

}  // namespace ex06
