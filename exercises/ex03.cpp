// 演習3「ラプラス変換，逆ラプラス変換をおこなう」: your answers. Replace each `throw` by the
// computation; the program ex03 shows every item (open ones with their hint), `ex03 --item 2` one of
// them, and `./workbench grade ex03` grades them (on the lecture's data and on random variants).
// Declarations and the meaning of every argument and result: ex03.hpp.
#include "ex03.hpp"

#include <ctl/ctl.hpp>

namespace ex03 {

using Eigen::VectorXd;

LaplaceAnswer item1_laplace(const Signal& f, const VectorXd& s) {
  (void)f;
  (void)s;
  throw ctl::NotImplemented(
      "演習3-1: F(s) from the table of 3-1 as ctl::tf(num, den) (e.g. sin wt: w/(s^2 + w^2), t e^{-at}: 1/(s + a)^2); the "
      "integral of f(t) std::exp(-s t) over [0, T] by Simpson's rule, T large enough that the tail is negligible");
}

InverseAnswer item2_inverse_laplace(const ctl::TransferFunction& F, const VectorXd& times) {
  (void)F;
  (void)times;
  throw ctl::NotImplemented(
      "演習3-2: the partial fractions are ctl::residue(F.num, F.den) (3-2, (3-6)); f(t) from them by "
      "ctl::impulse_from_residues (without the direct part, the impulse)");
}

ctl::StateSpace item3_state_equation(const ctl::TransferFunction& G) {
  (void)G;
  throw ctl::NotImplemented(
      "演習3-3: a state equation of G: the controllable canonical form (3-17), (7-7) with x = (y, y', ...), ctl::tf2ss(G)");
}

BackToG item4_back_to_transfer_function(double a, double b, double c) {
  (void)a;
  (void)b;
  (void)c;
  throw ctl::NotImplemented(
      "演習3-4: build (3-17) with ctl::ss(A, B, C, D) and compute C(sI - A)^-1 B (3-20) with ctl::ss2tf; compare with "
      "c/(s^2 + as + b) (3-12)");
}

}  // namespace ex03
