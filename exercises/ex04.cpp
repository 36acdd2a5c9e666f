// 演習4「システムの時間応答をみる」: your answers. Replace each `throw` by the computation; the
// program ex04 shows every item (open ones with their hint), `ex04 --item 2` one of them, and
// `./workbench grade ex04` grades them (on the lecture's data and on random variants).
// Declarations and the meaning of every argument and result: ex04.hpp.
#include "ex04.hpp"

#include <ctl/ctl.hpp>

namespace ex04 {

using Eigen::MatrixXd;
using Eigen::VectorXd;

std::vector<MatrixXd> item1_exponential(const MatrixXd& A, const VectorXd& times) {
  (void)A;
  (void)times;
  throw ctl::NotImplemented("演習4-1 1): e^{At} (4-3) is ctl::expm(A * t) for each t; at t = 0 it must be I (4-4)");
}

TaylorAnswer item2_taylor(const MatrixXd& A, double t, int max_order, double tolerance) {
  (void)A;
  (void)t;
  (void)max_order;
  (void)tolerance;
  throw ctl::NotImplemented(
      "演習4-1 2): the series (4-3) truncated after (At)^n/n! is ctl::expm_taylor(A * t, n); its relative error "
      "(T_n - E).norm() / E.norm() (Frobenius) and its largest entry error (T_n - E).cwiseAbs().maxCoeff() against "
      "E = ctl::expm(A * t), and the first n within the tolerance");
}

std::vector<Identities> item3_identities(const MatrixXd& A, const VectorXd& times) {
  (void)A;
  (void)times;
  throw ctl::NotImplemented(
      "演習4-1 3)-5): (4-5) the inverse of ctl::expm(A * t) and ctl::expm(-A * t); (4-7) a central difference "
      "(expm(A(t+h)) - expm(A(t-h)))/2h and A expm(At); (4-6) each entry of (sI - A)^-1 is ctl::ss2tf(ctl::ss(A, "
      "e_j, e_i^T, 0)), inverted by ctl::residue and ctl::impulse_from_residues");
}

ThreeWays item4_three_ways(const VectorXd& ode, double u, const VectorXd& t) {
  (void)ode;
  (void)u;
  (void)t;
  throw ctl::NotImplemented(
      "演習4-2: i) y = u/a0 + C1 e^{r1 t} + C2 e^{r2 t} with r1, r2 = ctl::roots(ode), C1, C2 from y(0) = y'(0) = 0; "
      "ii) G = ctl::tf(1, ode), Y(s) = G(s)u/s by ctl::residue and ctl::impulse_from_residues; iii) ctl::tf2ss(G) "
      "and ctl::lsim with the constant input (4-2)");
}

SecondOrder item5_second_order(double a, double b, const VectorXd& t) {
  (void)a;
  (void)b;
  (void)t;
  throw ctl::NotImplemented(
      "演習4-3, 4-4: the poles of 1/(s^2 + as + b) are ctl::roots({1, a, b}); the sign of a^2 - 4b decides the kind "
      "(real, double, complex); the step response is ctl::step(ctl::tf(1, {1, a, b}), t).y (4-17), (4-18), and "
      "its rise, settling and peak times ctl::stepinfo(ctl::tf(1, {1, a, b}))");
}

}  // namespace ex04
