#pragma once
/// \file riccati_detail.hpp
/// Private to lib/src: Schur-form building blocks shared by lyapunov.cpp and riccati.cpp.
#include <Eigen/Core>
#include <complex>
#include <string>

#include "ctl/riccati.hpp"

namespace ctl::detail {

/// M = U T U' with T in LAPACK's Schur canonical form (standardized 2x2 blocks for complex
/// pairs) and the eigenvalues read off T.
struct RealSchurForm {
  Eigen::MatrixXd T, U;
  Eigen::VectorXcd eig;
};

/// Real Schur form by Eigen's Francis double-shift QR (RealSchur), with the 2x2 blocks
/// standardized by LAPACK dlanv2 so that the LAPACK routines dtrsyl / dtrsen accept them.
/// Throws ConvergenceError (naming `function`) when the QR iteration does not converge.
RealSchurForm real_schur(const char* function, const Eigen::MatrixXd& M);

/// Eigenvalues only (Eigen's EigenSolver without vectors: the Schur form without U), for
/// when no Schur vectors are needed. Throws ConvergenceError (naming `function`).
Eigen::VectorXcd eigenvalues(const char* function, const Eigen::MatrixXd& M);

/// Eigenvalues of a quasi-triangular T in Schur canonical form.
Eigen::VectorXcd schur_eigenvalues(const Eigen::MatrixXd& T);

/// Solves op(Ta) Y + isgn·Y op(Tb) = C for quasi-triangular Ta, Tb (LAPACK dtrsyl), with the
/// overflow scale factor undone. Throws StructureError (naming `function`) when scale = 0.
Eigen::MatrixXd trsyl(const char* function, char trana, char tranb, int isgn, const Eigen::MatrixXd& Ta,
                      const Eigen::MatrixXd& Tb, Eigen::MatrixXd C);

/// Continuous Lyapunov solve from a Schur form of M: M'Y + YM = C when `transposed`, otherwise
/// MY + YM' = C.
Eigen::MatrixXd lyap_schur(const char* function, const RealSchurForm& S, const Eigen::MatrixXd& C,
                           bool transposed);

/// Smallest |λᵢ + μⱼ| over eigenvalue pairs of two spectra, with the pair attaining it.
struct ClosestPair {
  double distance;
  std::complex<double> lambda, mu;
};
ClosestPair closest_sum(const Eigen::VectorXcd& lambda, const Eigen::VectorXcd& mu);

/// Largest state dimension solved by the sign function (care_sign): below it the sign iteration
/// on the 2n x 2n Hamiltonian is cheaper than its ordered Schur form (BM_lqr, BM_care).
constexpr int kSignMaxStates = 8;

/// care_sign's result: Y and ‖H‖₁; `converged` is false when the iteration did not settle
/// (eigenvalues of H on or near the imaginary axis, or n > kSignMaxStates).
struct SignSolution {
  Eigen::MatrixXd Y;
  double normH;
  bool converged;
};

/// Stabilising solution of A'Y + YA - Y Bl Bl' Y + Q = 0 from the matrix sign function W of
/// H = [A -Bl Bl'; -Q -A'] (Roberts 1980; Byers 1987): Newton's iteration Z ← (cZ + (cZ)⁻¹)/2
/// with determinant scaling c = |det Z|^(-1/2n), stopped by the relative change 1e-8 (1-norm),
/// then [W12; W22 + I] Y = -[W11 + I; W21] by column-pivoted QR, symmetrized. No checks of the
/// result: the caller verifies stability, the axis margin and the residual.
SignSolution care_sign(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Bl, const Eigen::MatrixXd& Q);

/// care() with the caller's name in every message (lqr, lqe); N may be null. With closed_loop
/// given, it receives the eigenvalues of the closed loop A - B R⁻¹(B'X + N') when the solver's
/// stability check computed them for this X (no Newton step changed X afterwards), else is empty.
Eigen::MatrixXd care_solution(const char* function, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                              const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R, const Eigen::MatrixXd* N,
                              Eigen::VectorXcd* closed_loop = nullptr);

/// dare_checked() with the caller's name in every message (dlqr, dlqe); N may be null.
DareResult dare_solution(const char* function, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                         const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R, const Eigen::MatrixXd* N);

/// The poles sorted by real part (continuous) or modulus (discrete): the order of LqrResult and
/// LqeResult poles.
Eigen::VectorXcd sorted_poles(Eigen::VectorXcd p, bool discrete);
/// eig(F), sorted as sorted_poles.
Eigen::VectorXcd closed_loop_poles(const Eigen::MatrixXd& F, bool discrete);
/// The LQR / Kalman weight Q must describe a non-negative cost (Q ⪰ 0); ValueError naming
/// `function` and `argument` otherwise (regulator.cpp).
void check_weight_psd(const char* function, const char* argument, const Eigen::MatrixXd& Q);

}  // namespace ctl::detail
