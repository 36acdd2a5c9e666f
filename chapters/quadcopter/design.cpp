#include "design.hpp"

#include <ctl/optimize.hpp>

#include <cmath>
#include <type_traits>
#include <complex>
#include <limits>

namespace quad {

namespace {

const double kPi = std::acos(-1.0);
double rad(double deg) { return deg * kPi / 180; }
using ctl::vec;

}  // namespace

LoopFigures loop_figures(const ctl::TransferFunction& L) {
  const ctl::Margins m = ctl::margin(L);
  const ctl::AllMargins all = ctl::allmargin(L);
  return {m.wcp, m.pm, m.gm_db(), static_cast<int>(all.pm_frequencies.size()), all.stable};
}

ctl::TransferFunction p_loop(double Kq, double tau, double K) { return ctl::tf(vec({K * Kq}), vec({tau, 1, 0})); }

ctl::TransferFunction pi_loop(double Kq, double tau, double K, double Ti) {
  return ctl::tf(vec({K * Kq * Ti, K * Kq}), vec({Ti * tau, Ti, 0, 0}));
}

ctl::TransferFunction pid_loop(double Kq, double tau, double K, double Ti, double Td) {
  return ctl::tf(vec({Kq * K * Td, Kq * K, Kq * K / Ti}), vec({tau, 1, 0, 0}));
}

ctl::TransferFunction pid_disturbance(double Kq, double tau, double K, double inv_Ti, double Td) {
  // P/(1 + CP) = Kq s/(s²(τs + 1) + Kq K (Td s² + s + 1/Ti)).
  return ctl::tf(vec({Kq, 0}), vec({tau, 1 + Kq * K * Td, Kq * K, Kq * K * inv_Ti}));
}

double p_gain_for_crossover(double Kq, double tau, double wc) { return wc * std::sqrt(1 + wc * wc * tau * tau) / Kq; }

double pi_gain_for_crossover(double Kq, double tau, double Ti, double wc) {
  return wc * wc * Ti * std::sqrt(1 + wc * wc * tau * tau) / (Kq * std::sqrt(1 + wc * wc * Ti * Ti));
}

PiDesign pi_optimal(double Kq, double tau, double pm_deg) {
  const double r = std::tan(rad(45 + pm_deg / 2));  // √(Ti/τ)
  const double Ti = r * r * tau, wc = 1 / std::sqrt(Ti * tau);
  return {pm_deg, wc, pi_gain_for_crossover(Kq, tau, Ti, wc), Ti};
}

PiIpopt pi_optimal_ipopt(double Kq, double tau, double pm_deg) {
  const double t = std::tan(rad(pm_deg));
  auto f = [](const auto& x) { return x[1]; };
  auto g = [tau, t](const auto& x) {
    using S = typename std::decay_t<decltype(x)>::Scalar;
    Eigen::Matrix<S, Eigen::Dynamic, 1> c(1);
    c << x[0] * (x[1] - tau) - t * (1.0 + x[0] * x[0] * x[1] * tau);
    return c;
  };
  const double inf = std::numeric_limits<double>::infinity();
  // Start from the P-control crossover with a generous integral time (feasible).
  ctl::Nlp nlp = ctl::autodiff_nlp(f, g, vec({0.5 / tau, 100 * tau}), vec({0.0}), vec({inf}));
  nlp.x_lower = vec({1e-3 / tau, tau});
  nlp.x_upper = vec({1e3 / tau, 1e4 * tau});
  const ctl::NlpResult res = ctl::solve_nlp(nlp);
  const double wc = res.x[0], Ti = res.x[1];
  return {{pm_deg, wc, pi_gain_for_crossover(Kq, tau, Ti, wc), Ti}, res.iterations, ctl::status_name(res.status)};
}

PiCurve pi_curve(double Kq, double tau, double Ti, const Eigen::VectorXd& K) {
  PiCurve c{Ti, K, Eigen::VectorXd(K.size()), Eigen::VectorXd(K.size()), 0};
  for (Eigen::Index i = 0; i < K.size(); ++i) {
    const ctl::Margins m = ctl::margin(pi_loop(Kq, tau, K(i), Ti));
    c.wc(i) = m.wcp;
    c.pm_deg(i) = m.pm;
  }
  c.pm_deg.maxCoeff(&c.peak);
  return c;
}

PidDesign pid_closed_form(double Kq, double tau, double pm_deg, double wc, double Ti) {
  const double a = std::tan(rad(pm_deg) - kPi), b = wc * tau + a;
  const double Kqp = wc * b / (Kq * std::sqrt(1 + a * a));
  const double Td = (b / Ti + wc * wc * tau * a - wc) / (wc * wc * b);
  return {pm_deg, wc, Kqp, Ti, Td};
}

PidDesign pid_from_plant(const ctl::TransferFunction& P, double pm_deg, double wc, double Ti) {
  const std::complex<double> C = std::polar(1.0, rad(pm_deg) - kPi) / P({0.0, wc});
  const double K = C.real();
  return {pm_deg, wc, K, Ti, (C.imag() / K + 1 / (wc * Ti)) / wc};
}

double pid_td_bound(double Kq, double tau, double Kqp, double Ti) { return (tau - Ti) / (Kq * Kqp * Ti); }

OuterDesign outer_p_design(const ctl::TransferFunction& inner_closed, double pm_deg) {
  // ∠(G(jω)/(jω)) + 180° - PM, decreasing from +90° - PM near ω = 0.
  auto excess = [&](double w) {
    const std::complex<double> v = inner_closed({0.0, w}) / std::complex<double>(0.0, w);
    double ph = std::arg(v);
    if (ph > 0) ph -= 2 * kPi;
    return ph + kPi - rad(pm_deg);
  };
  double lo = 1e-3, hi = 1e-3;
  while (excess(hi) > 0 && hi < 1e6) hi *= 1.5;
  lo = hi / 1.5;
  for (int k = 0; k < 100; ++k) {
    const double mid = std::sqrt(lo * hi);
    (excess(mid) > 0 ? lo : hi) = mid;
  }
  const double wc = std::sqrt(lo * hi);
  return {wc, wc / std::abs(inner_closed({0.0, wc}))};
}

}  // namespace quad
