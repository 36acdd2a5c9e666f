// 演習7「可制御性・可観測性」: the reference solution (the same functions as exercises/ex07.cpp).
#include "ex07.hpp"

#include <ctl/ctl.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <optional>

namespace ex07 {

using Eigen::MatrixXd;

namespace {
MatrixXd zero_d(const MatrixXd& b, const MatrixXd& c) { return MatrixXd::Zero(c.rows(), b.cols()); }

// An orthonormal basis of the range of M: its left singular vectors for the singular values
// above 1e-10·scale (scale: the size of the unreduced matrix M comes from, so that rounding left
// in a reduced block is not mistaken for a direction).
MatrixXd range_basis(const MatrixXd& M, double scale) {
  return ctl::orth(M, 1e-10 * std::max(scale, 1e-300));
}

// The controllable and observable part of (A, b, c) (Kalman decomposition, 7-1, 7-2): with an
// orthonormal basis V of the controllable subspace range ctrb(A, b) (A-invariant), the
// uncontrollable rest never moves from rest, so G = cV(sI - VᵀAV)⁻¹Vᵀb; then the same on the
// dual (7-21) keeps the part seen from c (the range of obsv(Ac, cc)ᵀ). nullopt when G = 0.
std::optional<ctl::StateSpace> minimal_part(const MatrixXd& A, const MatrixXd& b, const MatrixXd& c) {
  const MatrixXd C = ctl::ctrb(A, b), Vc = range_basis(C, C.norm());
  if (Vc.cols() == 0) return std::nullopt;
  const MatrixXd Ac = Vc.transpose() * A * Vc, bc = Vc.transpose() * b, cc = c * Vc;
  const MatrixXd Vo = range_basis(ctl::obsv(Ac, cc).transpose(), ctl::obsv(A, c).norm());
  if (Vo.cols() == 0) return std::nullopt;
  return ctl::ss(Vo.transpose() * Ac * Vo, Vo.transpose() * bc, cc * Vo, zero_d(b, c));
}
}  // namespace

RankAnswer item1_controllability(const MatrixXd& A, const MatrixXd& b) {
  const MatrixXd M = ctl::ctrb(A, b);
  const int r = ctl::rank(M);  // MATLAB rank(ctrb(A, b)), the SVD
  return {M, r, r == A.rows()};
}

RankAnswer item2_observability(const MatrixXd& A, const MatrixXd& c) {
  const MatrixXd M = ctl::obsv(A, c);
  const int r = ctl::rank(M);  // MATLAB rank(obsv(A, c))
  return {M, r, r == A.rows()};
}

TransferFunctions item3_transfer_functions(const MatrixXd& A, const MatrixXd& b, const MatrixXd& c) {
  const std::optional<ctl::StateSpace> m = minimal_part(A, b, c);
  const ctl::TransferFunction minimal = m ? ctl::ss2tf(*m) : ctl::tf(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1));
  return {ctl::ss2tf(ctl::ss(A, b, c, zero_d(b, c))), minimal};
}

Poles item4_poles(const MatrixXd& A, const MatrixXd& b, const MatrixXd& c) {
  const std::optional<ctl::StateSpace> m = minimal_part(A, b, c);
  const Eigen::VectorXd p = ctl::charpoly(A);
  return {p, ctl::roots(p), m ? ctl::pole(*m) : Eigen::VectorXcd()};
}

}  // namespace ex07
