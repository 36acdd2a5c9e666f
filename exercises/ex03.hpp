#pragma once
// 演習3「ラプラス変換，逆ラプラス変換をおこなう」: the item functions, shared by the skeleton
// (exercises/ex03.cpp) and the reference solution (solutions/ex03.cpp). The program ex03 (or
// ex03_solution) reads the data (the lecture's, or --input FILE.json), calls these functions and
// prints their answers.
#include <ctl/state_space.hpp>
#include <ctl/transfer_function.hpp>

#include <Eigen/Core>
#include <string>

namespace ex03 {

// 3-1: a time function f(t), t >= 0, of the lecture's list, by its kind and constants:
//   "step"     f = k            "ramp"   f = k t
//   "sin"      f = sin wt       "cos"    f = cos wt
//   "exp"      f = e^{-at}      (e^t is a = -1)
//   "t_exp"    f = t e^{-at}    "exp_sin"  f = e^{-at} sin wt
struct Signal {
  std::string kind;
  double k = 1.0, a = 0.0, w = 1.0;
};
// Its Laplace transform F(s) = ∫₀^∞ f(t)e^{-st}dt (3-5) from the table of transform pairs, and
// the integral computed numerically at each real s of `s` (every s larger than the growth rate of f).
struct LaplaceAnswer {
  ctl::TransferFunction F;
  Eigen::VectorXd numerical;
};
LaplaceAnswer item1_laplace(const Signal& f, const Eigen::VectorXd& s);

// 3-2: the inverse Laplace transform of a proper F(s): its partial fractions (ctl::Residue:
// F = Σ rᵢ/(s - pᵢ)^kᵢ + direct(s), direct a constant for biproper F, the Dirac impulse part of f)
// and f(t) = Σ rᵢ t^(kᵢ-1) e^{pᵢt}/(kᵢ-1)! at each time (the impulse part left out).
struct InverseAnswer {
  ctl::Residue fractions;
  Eigen::VectorXd f;
};
InverseAnswer item2_inverse_laplace(const ctl::TransferFunction& F, const Eigen::VectorXd& times);

// 3-3: a state equation x' = Ax + Bu, y = Cx + Du of G(s) with deg den(G) states (any realization).
ctl::StateSpace item3_state_equation(const ctl::TransferFunction& G);

// 3-4: the state equation (3-17) of c/(s² + as + b) (3-12): x = (y, ẏ), A = [0 1; -b -a],
// B = (0, c)ᵀ, C = (1 0), and G(s) = C(sI - A)⁻¹B computed from it.
struct BackToG {
  ctl::StateSpace sys;
  ctl::TransferFunction G;
};
BackToG item4_back_to_transfer_function(double a, double b, double c);

}  // namespace ex03
