// 演習4「システムの時間応答をみる」: your answers. Replace each `throw` by the computation; the
// program ex04 shows every item (open ones with their hint), `ex04 --item 2` one of them, and
// `./workbench grade ex04` grades them (on the lecture's data and on random variants).
// Declarations and the meaning of every argument and result: ex04.hpp.
#include "ex04.hpp"

#include <ctl/ctl.hpp>
#include <iostream>  // std::cout << x << "\n"; for your own prints: they cost no points

namespace ex04 {

using Eigen::MatrixXd;
using Eigen::VectorXd;

std::vector<MatrixXd> item1_exponential(const MatrixXd& A, const VectorXd& times) {
  (void)A;
  (void)times;
  throw ctl::NotImplemented(
      "演習4-1 1): e^{At} (4-3) for each time: `for (double t : times) { Eigen::MatrixXd E = ctl::expm(A * t); "
      "}`; at t = 0 it must be the identity (4-4)");
}

TaylorAnswer item2_taylor(const MatrixXd& A, double t, int max_order, double tolerance) {
  (void)A;
  (void)t;
  (void)max_order;
  (void)tolerance;
  throw ctl::NotImplemented(
      "演習4-1 2): the series (4-3) truncated after (At)^n/n! is `Eigen::MatrixXd T_n = ctl::expm_taylor(A * t, "
      "max_order);`; against `Eigen::MatrixXd E = ctl::expm(A * t);` its relative error (Frobenius) is `(T_n - "
      "E).norm() / E.norm()` and its largest entry error `(T_n - E).cwiseAbs().maxCoeff()`; the answer is the "
      "first n within the tolerance");
}

std::vector<Identities> item3_identities(const MatrixXd& A, const VectorXd& times) {
  (void)A;
  (void)times;
  throw ctl::NotImplemented(
      "演習4-1 3)-5): for t = `times(0)`: (4-5) the inverse `ctl::expm(A * times(0)).inverse()` and `ctl::expm(-A "
      "* times(0))`; (4-7) a central difference with `double h = 1e-5;`, `(ctl::expm(A * (times(0) + h)) - "
      "ctl::expm(A * (times(0) - h))) / (2 * h)` against `A * ctl::expm(A * times(0))`; (4-6) entry (i, j) of "
      "(sI - A)^-1 is the transfer function `ctl::ss2tf(ctl::ss(A, Eigen::MatrixXd::Identity(A.rows(), "
      "A.cols()).col(0), Eigen::MatrixXd::Identity(A.rows(), A.cols()).row(0), Eigen::MatrixXd::Zero(1, 1)))` "
      "(here i = j = 0), inverted by ctl::residue and ctl::impulse_from_residues as in 演習3-2");
}

ThreeWays item4_three_ways(const VectorXd& ode, double u, const VectorXd& t) {
  (void)ode;
  (void)u;
  (void)t;
  throw ctl::NotImplemented(
      "演習4-2: i) y = u/a0 + C1 e^{r1 t} + C2 e^{r2 t} with the roots `Eigen::VectorXcd r = ctl::roots(ode);` "
      "and C1, C2 from y(0) = y'(0) = 0; ii) `ctl::TransferFunction G = ctl::tf(1, ode);`, Y(s) = G(s)u/s by "
      "`ctl::residue(G.num * u, ctl::conv(G.den, Eigen::Vector2d(1, 0)))` and ctl::impulse_from_residues; iii) "
      "the state equation `ctl::StateSpace sys = ctl::tf2ss(G);` driven by the constant input (4-2): "
      "`ctl::lsim(sys, Eigen::VectorXd::Constant(t.size(), u), t)`");
}

SecondOrder item5_second_order(double a, double b, const VectorXd& t) {
  (void)a;
  (void)b;
  (void)t;
  throw ctl::NotImplemented(
      "演習4-3, 4-4: the poles of 1/(s^2 + as + b) are `ctl::roots({1, a, b})`; the sign of `a * a - 4 * b` "
      "decides the kind (real, double, complex); the step response (4-17), (4-18) is `ctl::step(ctl::tf(1, {1, "
      "a, b}), t).y`, and its rise, settling and peak times `ctl::stepinfo(ctl::tf(1, {1, a, b}))`");
}

}  // namespace ex04
