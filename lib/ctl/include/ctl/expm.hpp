#pragma once
/// \file expm.hpp
/// The matrix exponential e^{At} of (4-2), (4-3).
#include <Eigen/Core>

namespace ctl {

/// e^A by scaling and squaring with Padé approximants, Al-Mohy and Higham, "A new scaling and
/// squaring algorithm for the matrix exponential", SIAM J. Matrix Anal. Appl. 31(3), 2009
/// (Algorithm 5.1, the algorithm of SciPy's and MATLAB's expm). MATLAB `expm`; e^{At} of (4-2),
/// (4-3) is expm(A * t).
/// - Degree m ∈ {3, 5, 7, 9, 13} and scaling s from d_k = ‖A^k‖₁^{1/k} (θ_m of the paper's
///   Table 3.1, θ13 = 4.25), which avoids the over-scaling of norm-based choices, plus the
///   backward-error correction ell(A, m). ‖A^k‖₁ is exact for n ≤ 32 and, above, estimated by
///   the block 1-norm estimator of Higham and Tisseur (SIMAX 21(4), 2000; t = 2) applied to
///   products of the powers already formed, so the choice costs O(n²) per estimate.
/// - q_m(A) r_m = p_m(A) is solved by LU with partial pivoting (divisions by the pivots, so that
///   exact rows such as the zero row of an absorbing Markov state stay exact through squaring).
/// - Upper or lower triangular A: exact exponentials on the diagonal and the closed form of the
///   first superdiagonal (Higham, Functions of Matrices, (10.42), as e^{λmax}·expm1(δ)/δ: no
///   cancellation, no overflow) restored after every squaring (the paper's Code Fragment 2.1).
/// - Exact special cases: diagonal (and zero, 1x1) entrywise; a full 2x2 by its closed form
///   e^τ[cosh μ I + sinh μ/μ (A - τI)] with cancellation- and overflow-free evaluation.
/// - Exact power-of-2 diagonal balancing D⁻¹AD (LAPACK xGEBAL's scaling, no permutations), taken
///   only when it lowers ‖A‖₁ (Higham, Functions of Matrices, 2008, §10.4.3: balancing can raise
///   the norm), then e^A = D e^{D⁻¹AD} D⁻¹ exactly; Moler's badly scaled 3x3 (entries 1e-8 to
///   2e10): relative error 7.8e-13 without it, 6.1e-14 with it.
/// Accuracy: relative error of order cond(expm, A)·u; tests/lib/test_expm.cpp checks the 40
/// benchmark cases of tests/data/expm_cases.json against SciPy's errors.
/// Throws DimensionError for an empty or non-square A, ValueError for NaN/Inf.
Eigen::MatrixXd expm(const Eigen::MatrixXd& A);

/// The truncated Taylor series I + A + A²/2! + ... + Aⁿ/n! of (4-3), for the teaching comparison
/// of 演習4-1 2) (how many terms until the error is below 5 %). Not a way to compute e^A.
/// Throws DimensionError for non-square A, ValueError for NaN/Inf or order < 0.
Eigen::MatrixXd expm_taylor(const Eigen::MatrixXd& A, int order);

}  // namespace ctl
