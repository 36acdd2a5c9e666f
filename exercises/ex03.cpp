// 演習3「ラプラス変換，逆ラプラス変換をおこなう」: your answers. Replace each `throw` by the
// computation; the program ex03 shows every item (open ones with their hint), `ex03 --item 2` one of
// them, and `./workbench grade ex03` grades them (on the lecture's data and on random variants).
// Declarations and the meaning of every argument and result: ex03.hpp.
#include "ex03.hpp"

#include <ctl/ctl.hpp>
#include <iostream>  // std::cout << x << "\n"; for your own prints: they cost no points

namespace ex03 {

using Eigen::VectorXd;

LaplaceAnswer item1_laplace(const Signal& f, const VectorXd& s) {
  (void)f;
  (void)s;
  throw ctl::NotImplemented(
      "演習3-1: F(s) from the table of 3-1 as a transfer function, e.g. sin wt: w/(s^2 + w^2) is "
      "`ctl::TransferFunction F = ctl::tf({f.w}, {1.0, 0.0, f.w * f.w});` and t e^{-at}: 1/(s + a)^2 is "
      "`ctl::tf({1.0}, {1.0, 2 * f.a, f.a * f.a})` (f.kind says which signal, f.k its factor); the integral of "
      "f(t) e^{-st} over [0, T] by Simpson's rule, T large enough that the tail is negligible");
}

InverseAnswer item2_inverse_laplace(const ctl::TransferFunction& F, const VectorXd& times) {
  (void)F;
  (void)times;
  throw ctl::NotImplemented(
      "演習3-2: the partial fractions (3-2), (3-6) are `ctl::Residue fractions = ctl::residue(F.num, F.den);`; "
      "f(t) at t > 0 follows from them without the direct part (a polynomial in s: impulses at t = 0, not "
      "values of f): `ctl::Residue regular = fractions; regular.direct.resize(0);` and "
      "`ctl::impulse_from_residues(regular, times)`");
}

ctl::StateSpace item3_state_equation(const ctl::TransferFunction& G) {
  (void)G;
  throw ctl::NotImplemented(
      "演習3-3: a state equation of G: the controllable canonical form (3-17), (7-7) with x = (y, y', ...), "
      "`ctl::StateSpace sys = ctl::tf2ss(G);`");
}

BackToG item4_back_to_transfer_function(double a, double b, double c) {
  (void)a;
  (void)b;
  (void)c;
  throw ctl::NotImplemented(
      "演習3-4: build (3-17) with `ctl::StateSpace sys = ctl::ss({{0, 1}, {-b, -a}}, {{0}, {c}}, {{1, 0}}, "
      "{{0}});` and compute C(sI - A)^-1 B (3-20) with `ctl::ss2tf(sys)`; compare with c/(s^2 + as + b) (3-12), "
      "`ctl::tf({c}, {1, a, b})`");
}

}  // namespace ex03
