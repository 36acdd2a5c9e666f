// 演習5「システムの極と時間応答をみる」: your answers. Replace each `throw` by the computation; the
// program ex05 shows every item (open ones with their hint), `ex05 --item 2` one of them, and
// `./workbench grade ex05` grades them (on the lecture's data and on random variants).
// Declarations and the meaning of every argument and result: ex05.hpp.
#include "ex05.hpp"

#include <ctl/ctl.hpp>
#include <iostream>  // std::cout << x << "\n"; for your own prints: they cost no points

namespace ex05 {

using Eigen::MatrixXd;
using Eigen::VectorXd;

PoleAnswer item1_poles(const VectorXd& den) {
  (void)den;
  throw ctl::NotImplemented(
      "演習5-1: the poles are the roots of the denominator, `Eigen::VectorXcd p = ctl::roots(den);` (or "
      "`ctl::pole(ctl::tf(1, den))`); the verdict from their real parts `p.real()` (5-1): all Re < 0 stable, "
      "simple poles on the imaginary axis marginal, else unstable (`ctl::is_stable(ctl::tf(1, den))` decides "
      "the first case)");
}

StabilityAnswer item2_stability(const VectorXd& p) {
  (void)p;
  throw ctl::NotImplemented(
      "演習5-2: the roots `ctl::roots(p)` and the signs of their real parts; the Routh array (5-3) gives the "
      "count without them: `ctl::routh(p).sign_changes` is the number of roots with Re > 0 and "
      "`ctl::routh(p).stable` the verdict");
}

MatrixPoles item3_matrix_poles(const MatrixXd& A) {
  (void)A;
  throw ctl::NotImplemented(
      "演習5-3: |sI - A| is `Eigen::VectorXd a = ctl::charpoly(A);` and the poles its roots, `ctl::roots(a)` (or "
      "`A.eigenvalues()`) (5-1)");
}

}  // namespace ex05
