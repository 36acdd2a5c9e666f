#include "ctl/regulator.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <complex>
#include <limits>
#include <string>

#include "ctl/checks.hpp"
#include "ctl/errors.hpp"
#include "riccati_detail.hpp"

namespace ctl {

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXcd;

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

// Shapes of the Kalman problem: A n x n, G n x q, C p x n, Q q x q, R p x p, N q x p.
void check_kalman_shapes(const char* fn, const MatrixXd& A, const MatrixXd& G, const MatrixXd& C, const MatrixXd& Q,
                         const MatrixXd& R, const MatrixXd* N) {
  check::square(fn, "A", A);
  const Index n = A.rows();
  check::rows(fn, "G", G, n);
  check::nonempty(fn, "G", G);
  check::cols(fn, "C", C, n);
  check::nonempty(fn, "C", C);
  check::size(fn, "Q", Q, G.cols(), G.cols());
  check::size(fn, "R", R, C.rows(), C.rows());
  if (N) check::size(fn, "N", *N, G.cols(), C.rows());
  check::finite(fn, "G", G);
  check::finite(fn, "Q", Q);
  check::symmetric(fn, "Q", Q);
  check_weight_psd(fn, "Q", Q);
}

// A Riccati failure of the dual problem (A', C') named in the filter's terms: an uncontrollable
// mode of (A', C') is an unobservable mode of (C, A).
[[noreturn]] void rethrow_dual(const StructureError& e) {
  std::string msg = e.what();
  const std::string from = "(A, B) is not stabilisable (uncontrollable", to = "(C, A) is not detectable (unobservable";
  const auto at = msg.find(from);
  if (at != std::string::npos) msg.replace(at, from.size(), to);
  throw StructureError(msg);
}

MatrixXd dual_care(const char* fn, const MatrixXd& A, const MatrixXd& C, const MatrixXd& W, const MatrixXd& R,
                   const MatrixXd* GN) {
  try {
    return detail::care_solution(fn, A.transpose(), C.transpose(), W, R, GN);
  } catch (const StructureError& e) {
    rethrow_dual(e);
  }
}

LqeResult lqe_impl(const char* fn, const MatrixXd& A, const MatrixXd& G, const MatrixXd& C, const MatrixXd& Q,
                   const MatrixXd& R, const MatrixXd* N) {
  check_kalman_shapes(fn, A, G, C, Q, R, N);
  // Duality (7-21): the filter Riccati equation (9-20) is the regulator equation of (A', C').
  const MatrixXd W = G * Q * G.transpose();
  LqeResult out;
  if (N) {
    const MatrixXd GN = G * *N;
    out.P = dual_care(fn, A, C, 0.5 * (W + W.transpose()), R, &GN);
    out.L = R.llt().solve(C * out.P + GN.transpose()).transpose();
  } else {
    out.P = dual_care(fn, A, C, 0.5 * (W + W.transpose()), R, nullptr);
    out.L = R.llt().solve(C * out.P).transpose();
  }
  out.poles = closed_loop_poles(A - out.L * C, false);
  return out;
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

LqeResult lqe(const MatrixXd& A, const MatrixXd& G, const MatrixXd& C, const MatrixXd& Q, const MatrixXd& R) {
  return lqe_impl("lqe", A, G, C, Q, R, nullptr);
}
LqeResult lqe(const MatrixXd& A, const MatrixXd& G, const MatrixXd& C, const MatrixXd& Q, const MatrixXd& R,
              const MatrixXd& N) {
  return lqe_impl("lqe", A, G, C, Q, R, &N);
}

DlqeResult dlqe(const MatrixXd& A, const MatrixXd& G, const MatrixXd& C, const MatrixXd& Q, const MatrixXd& R) {
  const char* fn = "dlqe";
  check_kalman_shapes(fn, A, G, C, Q, R, nullptr);
  const MatrixXd W = G * Q * G.transpose();
  DareResult d;
  try {
    d = detail::dare_solution(fn, A.transpose(), C.transpose(), 0.5 * (W + W.transpose()), R, nullptr);
  } catch (const StructureError& e) {
    rethrow_dual(e);
  }
  DlqeResult out;
  out.P = d.X;
  const MatrixXd S = C * out.P * C.transpose() + R;  // innovation covariance
  out.M = S.ldlt().solve(C * out.P).transpose();
  out.L = A * out.M;
  const MatrixXd Z = out.P - out.M * C * out.P;
  out.Z = 0.5 * (Z + Z.transpose());
  out.poles = closed_loop_poles(A - out.L * C, true);
  return out;
}

}  // namespace ctl
