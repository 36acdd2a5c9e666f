// 演習7「可制御性・可観測性」: your answers. Replace each `throw` by the computation; the program
// ex07 shows every item (open ones with their hint), `ex07 --item 2` one of them, and
// `./workbench grade ex07` grades them (on the lecture's data and on random variants).
// Declarations and the meaning of every argument and result: ex07.hpp.
#include "ex07.hpp"

#include <ctl/ctl.hpp>
#include <iostream>  // std::cout << x << "\n"; for your own prints: they cost no points

namespace ex07 {

using Eigen::MatrixXd;

RankAnswer item1_controllability(const MatrixXd& A, const MatrixXd& b) {
  (void)A, (void)b;
  throw ctl::NotImplemented(
      "演習7-1: the controllability matrix (7-5) [b, Ab, ..., A^(n-1)b] is `Eigen::MatrixXd W = ctl::ctrb(A, b);` "
      "(the answer's matrix); its rank `ctl::rank(W)` (or `ctl::controllable_rank(A, b)`), controllable when it "
      "is n = `A.rows()` (`ctl::is_controllable(A, b)`)");
}

RankAnswer item2_observability(const MatrixXd& A, const MatrixXd& c) {
  (void)A, (void)c;
  throw ctl::NotImplemented(
      "演習7-2: the observability matrix (7-12) [c; cA; ...; cA^(n-1)] is `Eigen::MatrixXd V = ctl::obsv(A, c);` "
      "(the answer's matrix); its rank `ctl::rank(V)` (or `ctl::observable_rank(A, c)`), observable when it is "
      "n = `A.rows()` (`ctl::is_observable(A, c)`)");
}

TransferFunctions item3_transfer_functions(const MatrixXd& A, const MatrixXd& b, const MatrixXd& c) {
  (void)A, (void)b, (void)c;
  throw ctl::NotImplemented(
      "演習7-3: the raw transfer function (3-20), with the denominator |sI - A|, is `ctl::TransferFunction raw = "
      "ctl::ss2tf(ctl::ss(A, b, c, Eigen::MatrixXd::Zero(1, 1)));`; minimal: cancel the common pole-zero pairs "
      "with `ctl::minreal(raw)`, or reduce (A, b, c) to its controllable and observable part (an orthonormal "
      "basis V of the range of ctl::ctrb(A, b): V'AV, V'b, cV; then the same with ctl::obsv on the dual "
      "(7-19)-(7-21)) and take ctl::ss2tf of that part");
}

Poles item4_poles(const MatrixXd& A, const MatrixXd& b, const MatrixXd& c) {
  (void)A, (void)b, (void)c;
  throw ctl::NotImplemented(
      "演習7-4: i) |sI - A| = `Eigen::VectorXd a = ctl::charpoly(A);` and its roots `ctl::roots(a)` (or "
      "`A.eigenvalues()`); ii) the roots of the denominator of the minimal transfer function of item 3 (5-1), "
      "e.g. `ctl::roots(ctl::minreal(ctl::ss2tf(ctl::ss(A, b, c, Eigen::MatrixXd::Zero(1, 1)))).den)`");
}

}  // namespace ex07
