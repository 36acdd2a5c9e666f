// 演習3「ラプラス変換，逆ラプラス変換をおこなう」: the reference solution (the same functions as
// exercises/ex03.cpp).
#include "ex03.hpp"

#include <ctl/ctl.hpp>
#include <program/program.hpp>

#include <cmath>

namespace ex03 {

using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

using ctl::vec;

double value(const Signal& f, double t) {
  if (f.kind == "step") return f.k;
  if (f.kind == "ramp") return f.k * t;
  if (f.kind == "sin") return std::sin(f.w * t);
  if (f.kind == "cos") return std::cos(f.w * t);
  if (f.kind == "exp") return std::exp(-f.a * t);
  if (f.kind == "t_exp") return t * std::exp(-f.a * t);
  return std::exp(-f.a * t) * std::sin(f.w * t);  // exp_sin
}

ctl::TransferFunction table(const Signal& f) {
  const double a = f.a, w = f.w;
  if (f.kind == "step") return ctl::tf(vec({f.k}), vec({1, 0}));
  if (f.kind == "ramp") return ctl::tf(vec({f.k}), vec({1, 0, 0}));
  if (f.kind == "sin") return ctl::tf(vec({w}), vec({1, 0, w * w}));
  if (f.kind == "cos") return ctl::tf(vec({1, 0}), vec({1, 0, w * w}));
  if (f.kind == "exp") return ctl::tf(vec({1}), vec({1, a}));
  if (f.kind == "t_exp") return ctl::tf(vec({1}), vec({1, 2 * a, a * a}));
  if (f.kind == "exp_sin") return ctl::tf(vec({w}), vec({1, 2 * a, a * a + w * w}));
  throw ctl::ValueError("item1_laplace: unknown kind '" + f.kind + "' of f");
}

// ∫₀^T f(t)e^{-st}dt by Simpson's rule, T = 40/(s - σ) with σ the growth rate of f (tail below e^{-40}).
double laplace_integral(const Signal& f, double s) {
  const bool decays = f.kind == "exp" || f.kind == "t_exp" || f.kind == "exp_sin";
  const double sigma = decays ? -f.a : 0.0;
  if (!(s > sigma))
    throw ctl::ValueError("item1_laplace: s = " + program::format_number(s) + " must exceed the growth rate " + program::format_number(sigma));
  const double T = 40.0 / (s - sigma);
  const int n = 200000;  // even
  const double h = T / n;
  double sum = value(f, 0.0) + value(f, T) * std::exp(-s * T);
  for (int i = 1; i < n; ++i) {
    const double t = i * h;
    sum += (i % 2 ? 4.0 : 2.0) * value(f, t) * std::exp(-s * t);
  }
  return sum * h / 3.0;
}

}  // namespace

LaplaceAnswer item1_laplace(const Signal& f, const VectorXd& s) {
  LaplaceAnswer a{table(f), VectorXd(s.size())};
  for (Eigen::Index k = 0; k < s.size(); ++k) a.numerical(k) = laplace_integral(f, s(k));
  return a;
}

InverseAnswer item2_inverse_laplace(const ctl::TransferFunction& F, const VectorXd& times) {
  InverseAnswer a{ctl::residue(F.num, F.den), {}};
  ctl::Residue regular = a.fractions;
  regular.direct.resize(0);  // the impulse direct·δ(t) is not a value of f at t > 0
  a.f = ctl::impulse_from_residues(regular, times);
  return a;
}

ctl::StateSpace item3_state_equation(const ctl::TransferFunction& G) { return ctl::tf2ss(G); }

BackToG item4_back_to_transfer_function(double a, double b, double c) {
  MatrixXd A(2, 2), B(2, 1), C(1, 2);
  A << 0, 1, -b, -a;
  B << 0, c;
  C << 1, 0;
  const ctl::StateSpace sys = ctl::ss(A, B, C, MatrixXd::Zero(1, 1));
  return {sys, ctl::ss2tf(sys)};
}

}  // namespace ex03
