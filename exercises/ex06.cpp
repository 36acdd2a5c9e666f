// 演習6「古典制御」: your answers. Replace each `throw` by the computation; the program ex06 shows
// every item (open ones with their hint), `ex06 --item 2` one of them, and `./workbench grade ex06`
// grades them (on the lecture's data and on random variants).
// Declarations and the meaning of every argument and result: ex06.hpp.
#include "ex06.hpp"

#include <ctl/ctl.hpp>
#include <iostream>  // std::cout << x << "\n"; for your own prints: they cost no points

namespace ex06 {

using Eigen::VectorXd;

Loop item1_static_feedback(const ctl::TransferFunction& G, double K, const VectorXd& t) {
  (void)G;
  (void)K;
  (void)t;
  throw ctl::NotImplemented(
      "演習6-1: the closed loop (6-3) `ctl::TransferFunction T = ctl::feedback(G, ctl::tf(K, 1));`; its poles "
      "`ctl::pole(T)` (stable when all Re < 0, `ctl::is_stable(T)`); the step response `Eigen::VectorXd y = "
      "ctl::step(T, t).y.col(0);` and the error e = 1 - y, element by element: `Eigen::VectorXd e = (1.0 - "
      "y.array()).matrix();`; the steady-state error (6-4) when stable `1 - ctl::dcgain(T)`");
}

Loop item2_pid(const ctl::TransferFunction& G, double inner_gain, const VectorXd& gains, const VectorXd& t) {
  (void)G;
  (void)inner_gain;
  (void)gains;
  (void)t;
  throw ctl::NotImplemented(
      "演習6-2: the plant with its inner loop `ctl::TransferFunction P = ctl::feedback(G, inner_gain);`; with K_P "
      "= `gains(0)`, K_I = `gains(1)`, K_D = `gains(2)` the controller K_P + K_I/s + K_D s is "
      "`ctl::TransferFunction C = ctl::tf({gains(2), gains(0), gains(1)}, {1, 0});` (or K_P + K_D s "
      "`ctl::tf({gains(2), gains(0)}, {1})` when K_I = 0); the loop `ctl::TransferFunction T = ctl::feedback(C "
      "* P);` (H = 1), its poles `ctl::pole(ctl::minreal(T))`; the errors (6-8)-(6-10) are `1 - ctl::dcgain(T)`");
}

Tuning item3_pid_design(const ctl::TransferFunction& G, double inner_gain, const VectorXd& gains, double settling_time) {
  (void)G;
  (void)inner_gain;
  (void)gains;
  (void)settling_time;
  throw ctl::NotImplemented(
      "演習6-3: with the Laplace variable `auto s = ctl::tf_s();` the controller (6-5)-(6-7) is written as its "
      "formula, `auto C = gains(0) + gains(1) / s + gains(2) * s;` and the loop `ctl::TransferFunction T = "
      "ctl::feedback(C * ctl::feedback(G, inner_gain));`; for the tuning, K_I > 0 gives zero steady-state error "
      "(6-9), and K_I/K_P equal to the plant's pole cancels it: T = bK_P/(s + bK_P); check with "
      "`ctl::stepinfo(T).settling_time` and `ctl::pole(T)`");
}

BodeAnswer item4_bode(const ctl::TransferFunction& L, const VectorXd& w) {
  (void)L;
  (void)w;
  throw ctl::NotImplemented(
      "演習6-4: `ctl::BodeData b = ctl::bode(L, w);` gives `b.mag_db` and `b.phase_deg` (6-4); for proper L "
      "(`L.is_proper()`) `ctl::margin(L)` the gain and phase margins with their frequencies (6-5), and "
      "`ctl::allmargin(L)` every crossover and the closed loop's stability");
}

}  // namespace ex06
