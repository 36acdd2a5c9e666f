#pragma once
// Rate-loop designs on the plant P(s) = Kq/(s(τs + 1)) (ピッチレート; the roll, yaw and vertical
// loops have the same form): P control (比例制御), PI (角速度制御：比例積分（PI）制御, 図A, 図B, the
// design table for PM = 30..60°), and PID from a phase margin and a crossover (位相余裕とゲイン交差
// 周波数を使ったPID制御系設計), plus the margins of any loop with the number of its 0 dB crossings.
#include <ctl/ctl.hpp>

#include <string>
#include <vector>

namespace quad {

// Crossover, margins and closed-loop stability of a loop L (allmargin); `crossings` counts the
// frequencies where |L(jω)| = 1 (a design with more than one is reported).
struct LoopFigures {
  double wc, pm_deg, gm_db;
  int crossings;
  bool stable;
};
LoopFigures loop_figures(const ctl::TransferFunction& L);

// L(s) = K Kq/(s(τs + 1)) (比例制御の開ループ伝達関数).
ctl::TransferFunction p_loop(double Kq, double tau, double K);
// L(s) = K Kq (Ti s + 1)/(Ti s²(τs + 1)) (PI制御の開ループ伝達関数).
ctl::TransferFunction pi_loop(double Kq, double tau, double K, double Ti);
// L(s) = Kq K (Td s² + s + 1/Ti)/(s²(τs + 1)) (PID制御の一巡伝達関数).
ctl::TransferFunction pid_loop(double Kq, double tau, double K, double Ti, double Td);
// The output's response to a disturbance d added to the controller output, P/(1 + CP) for
// C(s) = K(Td s² + s + 1/Ti)/s (Ti = ∞ without the integral: 1/Ti = 0; Td = 0 without D).
ctl::TransferFunction pid_disturbance(double Kq, double tau, double K, double inv_Ti, double Td);

// P control: the gain with crossover wc, K = wc √(1 + wc²τ²)/Kq; its phase margin 90° - atan(wc τ).
double p_gain_for_crossover(double Kq, double tau, double wc);

// PI: ∠L(jω) = -180° + atan(ωTi) - atan(ωτ) does not depend on K, so the curve of Figure A for a
// fixed Ti peaks at ωc = 1/√(Ti τ) with PM = atan√(Ti/τ) - atan√(τ/Ti); the optimal line through
// the peaks for a given PM has √(Ti/τ) = tan(45° + PM/2).
struct PiDesign {
  double pm_deg, wc, Kp, Ti;
};
PiDesign pi_optimal(double Kq, double tau, double pm_deg);
// K with |L(j wc)| = 1: K = wc² Ti √(1 + wc²τ²)/(Kq √(1 + wc²Ti²)).
double pi_gain_for_crossover(double Kq, double tau, double Ti, double wc);
// The same point found by Ipopt: min Ti over (ω, Ti) subject to tan∠(L(jω)·(-1)) >= tan PM, i.e.
// ω(Ti - τ) - tan(PM)(1 + ω²Ti τ) >= 0: the smallest integral time whose curve reaches PM touches
// PM at its peak. `iterations` and `status` are Ipopt's.
struct PiIpopt {
  PiDesign design;
  int iterations;
  std::string status;
};
PiIpopt pi_optimal_ipopt(double Kq, double tau, double pm_deg);

// One curve of Figure A / B: for a fixed Ti, K over a log grid, with each loop's crossover and PM
// (ctl::margin); the peak is the grid point of largest PM.
struct PiCurve {
  double Ti;
  Eigen::VectorXd K, wc, pm_deg;
  Eigen::Index peak;
};
PiCurve pi_curve(double Kq, double tau, double Ti, const Eigen::VectorXd& K);

// PID from PM and wc (the text's closed forms): α = tan(PM - π),
// Kqp = wc(wc τ + α)/(Kq √(1 + α²)), Td = ((wc τ + α)/Ti + wc² τ α - wc)/(wc²(wc τ + α)).
struct PidDesign {
  double pm_deg, wc, Kqp, Ti, Td;
};
PidDesign pid_closed_form(double Kq, double tau, double pm_deg, double wc, double Ti);
// The general recipe for any plant: C(j wc) = e^{j(PM - π)}/P(j wc) and C(jω) = K(1 + j(ωTd - 1/(ωTi)))
// give K = Re C(j wc) and Td = (Im C(j wc)/K + 1/(wc Ti))/wc.
PidDesign pid_from_plant(const ctl::TransferFunction& P, double pm_deg, double wc, double Ti);
// Hurwitz bound of the PID loop: stable iff Td > (τ - Ti)/(Kq Kqp Ti).
double pid_td_bound(double Kq, double tau, double Kqp, double Ti);

// The phase-margin design of an outer P loop around a closed inner loop (cascade): the frequency
// where ∠(G(jω)/(jω)) = PM - 180° (bisection on a log grid bracket) and the gain that puts the
// crossover there. G is the closed inner loop from its reference to the rate.
struct OuterDesign {
  double wc, K;
};
OuterDesign outer_p_design(const ctl::TransferFunction& inner_closed, double pm_deg);

}  // namespace quad
