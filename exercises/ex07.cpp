// 演習7「可制御性・可観測性」: your answers. Replace each `throw` by the computation; the program
// ex07 shows every item (open ones with their hint), `ex07 --item 2` one of them, and
// `./workbench grade ex07` grades them (on the lecture's data and on random variants).
// Declarations and the meaning of every argument and result: ex07.hpp.
#include "ex07.hpp"

#include <ctl/ctl.hpp>

namespace ex07 {

using Eigen::MatrixXd;

RankAnswer item1_controllability(const MatrixXd& A, const MatrixXd& b) {
  (void)A, (void)b;
  throw ctl::NotImplemented(
      "演習7-1: the controllability matrix (7-5) is ctl::ctrb(A, b) = [b, Ab, ..., A^(n-1)b] (the answer's matrix); its rank "
      "ctl::rank(...) (or ctl::controllable_rank(A, b)), controllable when it is n (ctl::is_controllable)");
}

RankAnswer item2_observability(const MatrixXd& A, const MatrixXd& c) {
  (void)A, (void)c;
  throw ctl::NotImplemented(
      "演習7-2: the observability matrix (7-12) is ctl::obsv(A, c) = [c; cA; ...; cA^(n-1)] (the answer's matrix); its rank "
      "ctl::rank(...) (or ctl::observable_rank(A, c)), observable when it is n (ctl::is_observable)");
}

TransferFunctions item3_transfer_functions(const MatrixXd& A, const MatrixXd& b, const MatrixXd& c) {
  (void)A, (void)b, (void)c;
  throw ctl::NotImplemented(
      "演習7-3: raw = ctl::ss2tf(ctl::ss(A, b, c, D)) (3-20) with the denominator |sI - A|; minimal: cancel the common "
      "pole-zero pairs with ctl::minreal(raw), or reduce (A, b, c) to its controllable and observable part (an "
      "orthonormal basis V of the range of ctl::ctrb(A, b): V'AV, V'b, cV; then the same with ctl::obsv on the dual "
      "(7-19)-(7-21)) and take ctl::ss2tf of that part");
}

Poles item4_poles(const MatrixXd& A, const MatrixXd& b, const MatrixXd& c) {
  (void)A, (void)b, (void)c;
  throw ctl::NotImplemented(
      "演習7-4: i) |sI - A| = ctl::charpoly(A) and its roots ctl::roots(...) (or A.eigenvalues()); ii) ctl::roots(G.den) of the minimal transfer "
      "function of item 3 (5-1)");
}

}  // namespace ex07
