// 演習6「古典制御」: your answers. Replace each `throw` by the computation; the program ex06 shows
// every item (open ones with their hint), `ex06 --item 2` one of them, and `./workbench grade ex06`
// grades them (on the lecture's data and on random variants).
// Declarations and the meaning of every argument and result: ex06.hpp.
#include "ex06.hpp"

#include <ctl/ctl.hpp>

namespace ex06 {

using Eigen::VectorXd;

Loop item1_static_feedback(const ctl::TransferFunction& G, double K, const VectorXd& t) {
  (void)G;
  (void)K;
  (void)t;
  throw ctl::NotImplemented(
      "演習6-1: T = ctl::feedback(G, ctl::tf(K, 1)) (6-3); its poles ctl::pole(T) (stable when all Re < 0); "
      "y = ctl::step(T, t).y, e = 1 - y; the steady-state error 1 - ctl::dcgain(T) (6-4) when stable");
}

Loop item2_pid(const ctl::TransferFunction& G, double inner_gain, const VectorXd& gains, const VectorXd& t) {
  (void)G;
  (void)inner_gain;
  (void)gains;
  (void)t;
  throw ctl::NotImplemented(
      "演習6-2: P = ctl::feedback(G, K_inner); C = ctl::tf({K_D, K_P, K_I}, {1, 0}) (or K_P + K_D s when K_I = 0); "
      "T = ctl::feedback(ctl::series(C, P), 1), poles of ctl::minreal(T); the errors (6-8)-(6-10) are 1 - ctl::dcgain(T)");
}

Tuning item3_pid_design(const ctl::TransferFunction& G, double inner_gain, const VectorXd& gains, double settling_time) {
  (void)G;
  (void)inner_gain;
  (void)gains;
  (void)settling_time;
  throw ctl::NotImplemented(
      "演習6-3: T = ctl::feedback(ctl::series(C, P), 1) with C = K_P + K_I/s + K_D s (6-5)-(6-7); for the tuning, K_I > 0 "
      "gives zero steady-state error (6-9), and K_I/K_P equal to the plant's pole cancels it: T = bK_P/(s + bK_P); "
      "check with ctl::stepinfo(T).settling_time and ctl::pole");
}

BodeAnswer item4_bode(const ctl::TransferFunction& L, const VectorXd& w) {
  (void)L;
  (void)w;
  throw ctl::NotImplemented(
      "演習6-4: ctl::bode(L, w) gives mag_db and phase_deg (6-4); for proper L (L.is_proper()) ctl::margin(L) the gain and "
      "phase margins with their frequencies (6-5), and ctl::allmargin(L) every crossover and the closed loop's stability");
}

}  // namespace ex06
