#include "ctl/regulator.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <complex>
#include <limits>
#include <string>

#include "checks.hpp"
#include "ctl/errors.hpp"
#include "riccati_detail.hpp"

namespace ctl {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXcd;

namespace detail {

// The poles sorted by real part (continuous) or modulus (discrete).
VectorXcd sorted_poles(VectorXcd p, bool discrete) {
  std::sort(p.data(), p.data() + p.size(), [discrete](const std::complex<double>& a, const std::complex<double>& b) {
    const double ka = discrete ? std::abs(a) : a.real(), kb = discrete ? std::abs(b) : b.real();
    return ka != kb ? ka < kb : a.imag() < b.imag();
  });
  return p;
}

VectorXcd closed_loop_poles(const MatrixXd& F, bool discrete) {
  return sorted_poles(Eigen::EigenSolver<MatrixXd>(F, false).eigenvalues(), discrete);
}

// The LQR weights must describe a non-negative cost: Q ⪰ 0 (without N; with N the Riccati
// solvers check [Q N; N' R] ⪰ 0 themselves). Shapes and finiteness are checked by the solvers.
void check_weight_psd(const char* fn, const char* name, const MatrixXd& Q) {
  if (Q.rows() != Q.cols() || !Q.allFinite() || !Q.isApprox(Q.transpose(), 1e-12)) return;  // solver reports it
  if (Q.size() == 0) return;
  // A diagonal Q (the usual weight) has its diagonal as eigenvalues: no eigensolver needed.
  const bool diagonal = (Q - MatrixXd(Q.diagonal().asDiagonal())).cwiseAbs().maxCoeff() == 0;
  const double lmin = diagonal ? Q.diagonal().minCoeff()
                               : Eigen::SelfAdjointEigenSolver<MatrixXd>(MatrixXd(0.5 * (Q + Q.transpose())),
                                                                         Eigen::EigenvaluesOnly)
                                     .eigenvalues()(0);
  const double tol = 1e3 * std::numeric_limits<double>::epsilon() * std::max(1.0, Q.cwiseAbs().maxCoeff());
  if (lmin < -tol)
    throw ValueError(std::string(fn) + ": " + name + " must be symmetric positive semidefinite (smallest eigenvalue " +
                     std::to_string(lmin) + ")");
}

}  // namespace detail

namespace {

using detail::check_weight_psd;
using detail::closed_loop_poles;
using detail::sorted_poles;

LqrResult lqr_impl(const char* fn, const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                   const MatrixXd* N) {
  if (!N) check_weight_psd(fn, "Q", Q);
  LqrResult out;
  VectorXcd closed_loop;  // from the solver's stability check when it has them for this S
  out.S = detail::care_solution(fn, A, B, Q, R, N, &closed_loop);
  MatrixXd BtS = B.transpose() * out.S;
  if (N) BtS += N->transpose();
  out.K = R.llt().solve(BtS);
  out.poles = closed_loop.size() == A.rows() ? sorted_poles(std::move(closed_loop), false)
                                             : closed_loop_poles(A - B * out.K, false);
  return out;
}

LqrResult dlqr_impl(const char* fn, const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                    const MatrixXd* N) {
  if (!N) check_weight_psd(fn, "Q", Q);
  const DareResult d = detail::dare_solution(fn, A, B, Q, R, N);
  return LqrResult{d.K, d.X, closed_loop_poles(A - B * d.K, true)};
}

}  // namespace

LqrResult lqr(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R) {
  return lqr_impl("lqr", A, B, Q, R, nullptr);
}
LqrResult lqr(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R, const MatrixXd& N) {
  return lqr_impl("lqr", A, B, Q, R, &N);
}
LqrResult lqr(const StateSpace& sys, const MatrixXd& Q, const MatrixXd& R) {
  return sys.Ts > 0 ? dlqr_impl("lqr", sys.A, sys.B, Q, R, nullptr) : lqr_impl("lqr", sys.A, sys.B, Q, R, nullptr);
}

LqrResult dlqr(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R) {
  return dlqr_impl("dlqr", A, B, Q, R, nullptr);
}
LqrResult dlqr(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R, const MatrixXd& N) {
  return dlqr_impl("dlqr", A, B, Q, R, &N);
}
LqrResult dlqr(const StateSpace& sys, const MatrixXd& Q, const MatrixXd& R) {
  if (!sys.is_discrete())
    throw ValueError("dlqr: sys must be discrete (Ts > 0; got Ts = " + std::to_string(sys.Ts) +
                     "): lqr(sys, Q, R) designs for a continuous sys");
  return dlqr_impl("dlqr", sys.A, sys.B, Q, R, nullptr);
}

}  // namespace ctl
