// 演習6「古典制御」: the reference solution (the same functions as exercises/ex06.cpp).
#include "ex06.hpp"

#include <ctl/ctl.hpp>
#include <program/program.hpp>

#include <cmath>

namespace ex06 {

using Eigen::VectorXd;

namespace {

using ctl::vec;

Loop loop_of(const ctl::TransferFunction& T, const VectorXd& t) {
  Loop L;
  L.T = T;
  L.poles = ctl::pole(ctl::minreal(T));
  L.stable = ctl::is_stable(ctl::minreal(T));
  L.y = ctl::step(T, t).y.col(0);
  L.e = VectorXd::Ones(t.size()) - L.y;
  L.steady_state_error = L.stable ? 1.0 - ctl::dcgain(T) : NAN;
  return L;
}

// T = CP/(1 + CP) with P = G/(1 + K_inner G) and C = K_P + K_I/s + K_D s (no factor s when K_I = 0).
ctl::TransferFunction pid_loop(const ctl::TransferFunction& G, double inner_gain, const VectorXd& gains) {
  const ctl::TransferFunction P = ctl::feedback(G, ctl::tf(vec({inner_gain}), vec({1})));
  const ctl::TransferFunction C =
      gains(1) != 0.0 ? ctl::tf(vec({gains(2), gains(0), gains(1)}), vec({1, 0})) : ctl::tf(vec({gains(2), gains(0)}), vec({1}));
  return ctl::feedback(ctl::series(C, P), ctl::tf(vec({1}), vec({1})));
}

}  // namespace

Loop item1_static_feedback(const ctl::TransferFunction& G, double K, const VectorXd& t) {
  return loop_of(ctl::feedback(G, ctl::tf(vec({K}), vec({1}))), t);
}

Loop item2_pid(const ctl::TransferFunction& G, double inner_gain, const VectorXd& gains, const VectorXd& t) {
  return loop_of(pid_loop(G, inner_gain, gains), t);
}

Tuning item3_pid_design(const ctl::TransferFunction& G, double inner_gain, const VectorXd& gains, double settling_time) {
  // P = b/(s + a): K_I/K_P = a cancels the plant pole, T = bK_P/(s + bK_P), settling 2 % after 3.91/(bK_P).
  const ctl::TransferFunction P = ctl::feedback(G, ctl::tf(vec({inner_gain}), vec({1})));
  if (P.order() != 1 || P.num.size() != 1)
    throw ctl::ValueError("item3_pid_design: G must be of first order without zero, got G = (" + program::format_polynomial(G.num) +
                          ")/(" + program::format_polynomial(G.den) + ")");
  const double a = P.den(1), b = P.num(0);
  if (!(a > 0.0))
    throw ctl::ValueError("item3_pid_design: the plant G/(1 + K_inner G) must be stable to cancel its pole (pole " +
                          program::format_number(-a) + ")");
  const double lambda = 8.0 / settling_time;  // settling 3.91/λ ≈ half the target
  const VectorXd tuned = vec({lambda / b, a * lambda / b, 0.0});
  return {pid_loop(G, inner_gain, gains), tuned, ctl::pole(ctl::minreal(pid_loop(G, inner_gain, tuned)))};
}

BodeAnswer item4_bode(const ctl::TransferFunction& L, const VectorXd& w) {
  const ctl::BodeData B = ctl::bode(L, w);
  BodeAnswer a;
  a.mag_db = B.mag_db;
  a.phase_deg = B.phase_deg;
  a.proper = L.is_proper();
  if (a.proper) {
    a.margins = ctl::margin(L);
    a.all = ctl::allmargin(L);
  }
  return a;
}

}  // namespace ex06
