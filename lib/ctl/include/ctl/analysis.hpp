#pragma once
/// \file analysis.hpp
/// Poles, zeros, stability (5-1), (5-2), controllability and observability (7-5), (7-12), and the
/// tests of stabilizability and detectability (7-6), (7-13).
///
/// Structural decisions (controllable, observable, stabilizable, detectable, zeros) follow the
/// tolerance policy of linalg.hpp: the model is first balanced by an exact diagonal similarity
/// (powers of 2, Osborne/Parlett-Reinsch on the system matrix [A B; C 0], as SLICOT TB01ID), so
/// that the answer does not depend on the units of the states. Rank decisions then compare
/// singular values with a threshold relative to the balanced compound matrix: for zeros
/// max(rows, cols)·eps·σ₁([A B; C D]) (the linalg.hpp policy, ≈ SLICOT AB08ND's); for the
/// staircase, which makes up to n successive decisions on blocks carrying the rounding of the
/// previous steps (and of whatever computation produced the pair), 200·n·eps·‖[B A]‖_F.
/// SLICOT AB01ND's default n²·eps·‖[B A]‖_F is too tight for small n: on a 2 x 2 pair that an
/// earlier staircase had reduced (a Kalman decomposition) it counted a rounding residue 1.3e-15
/// as rank, where rank(obsv) said 1; on the reduced pairs of 演習7's random variants the residues
/// reach 250·eps·‖[B A]‖_F (none of 15877 variants is misjudged with 200·n), while a genuine
/// coupling of 1e-12 in diag(1, 2) with b = (1, 1e-12)' (≈ 1800·eps·‖[B A]‖_F) still counts.
///
/// Limits (inherent to any staircase method, and shared with SLICOT and MATLAB's ctrbf): the
/// residual that should vanish for an uncontrollable mode grows like eps·‖A‖·∏(‖A‖/hₖ) over
/// the subdiagonal blocks hₖ of the controllable part, so an uncontrollable mode behind a
/// badly conditioned controllable part (tiny hₖ, or a dominant uncontrollable eigenvalue that
/// the Krylov sequence amplifies) can be reported controllable; observed on random 8-state
/// examples: residuals up to ~1e-12 against thresholds ~1e-13.
#include <Eigen/Core>
#include <vector>

#include "ctl/state_space.hpp"
#include "ctl/transfer_function.hpp"

namespace ctl {

/// Poles: the eigenvalues of A (5-2), sorted by real part then imaginary part. A is balanced
/// first (exact power-of-2 diagonal similarity), then Eigen::EigenSolver (Hessenberg QR).
/// MATLAB `pole`. Repeated eigenvalues are ill-conditioned: a Jordan block of size k scatters
/// its eigenvalue by about eps^(1/k)·‖A‖ (use charpoly to compare such poles). Throws
/// ValueError for NaN/Inf, ConvergenceError if the QR iteration fails.
Eigen::VectorXcd pole(const StateSpace& sys);
/// Poles of G: roots of the denominator (4-15), sorted as above. Throws DimensionError for an
/// empty den, ValueError for NaN/Inf or a zero den.
Eigen::VectorXcd pole(const TransferFunction& G);

/// Invariant zeros (transmission zeros of a minimal model), MATLAB `tzero`/`zero`: the values s
/// at which the Rosenbrock system matrix [A - sI, B; C, D] loses rank below its normal rank.
/// Algorithm: Emami-Naeini and Van Dooren (Automatica 18, 1982): the model is balanced, then
/// reduced by orthogonal row/column compressions until D is square and invertible (this handles
/// non-square and degenerate models and removes the infinite zeros exactly); the columns of
/// [C D] are compressed by a Householder QR and the finite zeros are the generalized
/// eigenvalues α/β of the remaining n_f x n_f pencil (Eigen::GeneralizedEigenSolver, RealQZ);
/// any with |β| <= n_f·eps·‖E‖_F is infinite and dropped. For SISO models these are the roots
/// of c·adj(sI - A)·b + d·det(sI - A), i.e. including the pole-zero pairs that cancel in the
/// transfer function. Sorted by real then imaginary part. Throws ValueError for NaN/Inf.
Eigen::VectorXcd zero(const StateSpace& sys);
/// Zeros of G: roots of the numerator (empty when the numerator is constant or zero), sorted.
Eigen::VectorXcd zero(const TransferFunction& G);

/// Asymptotic stability (5-1): every pole has Re < 0 (continuous) or |z| < 1 (discrete, Ts > 0).
/// Boundary tolerance: a pole p with Re p >= -1e-10·max(1,|p|) (continuous) or
/// |p| >= 1 - 1e-10 (discrete) counts as not stable, so eigenvalues that are on the imaginary
/// axis (unit circle) up to rounding are reported as not asymptotically stable.
bool is_stable(const StateSpace& sys);
bool is_stable(const TransferFunction& G);

/// Controllability matrix (B, AB, ..., Aⁿ⁻¹B) of (7-5), n x nm. MATLAB `ctrb`. For display and
/// teaching: its rank is ill-conditioned (powers of A); the decisions below do not use it.
/// Throws DimensionError (A not square, B rows != n or no columns), ValueError for NaN/Inf.
Eigen::MatrixXd ctrb(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);
/// Observability matrix (C; CA; ...; CAⁿ⁻¹) of (7-12), pn x n. MATLAB `obsv`. Throws as ctrb.
Eigen::MatrixXd obsv(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C);

/// Orthogonal controllability staircase form (Van Dooren 1981; Varga 1981; MATLAB `ctrbf` has
/// the blocks in the opposite order): x̃ = T x gives
///   Ã = T A T⁻¹ = [A_c  A_cu; 0  A_u],   B̃ = T B = [B_c; 0],
/// with (A_c, B_c) controllable and in block upper-Hessenberg form: the subdiagonal blocks of
/// A_c, and B_c itself, have full row rank (sizes `blocks`, summing to `ncont`). Each step is a
/// rank-revealing SVD of the current subdiagonal block (LAPACK dgesvd), so the powers of A are
/// never formed. T = Qᵀ·D⁻¹ with Q orthogonal and D the exact power-of-2 balancing of (A, B),
/// Tinv = D·Q. `tol` is the singular-value threshold used, 200·n·eps·‖[B A]‖_F of the balanced
/// pair (the file comment says why). The eigenvalues of A_u are the uncontrollable modes.
struct ControllabilityStaircase {
  Eigen::MatrixXd A, B;      ///< Ã and B̃
  Eigen::MatrixXd T, Tinv;   ///< x̃ = T x and its inverse
  int ncont = 0;             ///< dimension of the controllable subspace
  std::vector<int> blocks;   ///< staircase block sizes (controllability indices structure)
  double tol = 0.0;          ///< rank threshold applied to the balanced pair
};
/// Throws DimensionError (A not square, B rows != n or no columns), ValueError for NaN/Inf.
ControllabilityStaircase controllability_staircase(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);

/// (A, B) controllable (7-5): the staircase reduction above reaches ncont = n, which is the rank
/// of ctrb(A,B) computed without forming the powers of A. Throws as ctrb.
bool is_controllable(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);
/// (C, A) observable (7-12), by duality (7-21): (Aᵀ, Cᵀ) controllable. Throws as obsv.
bool is_observable(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C);
/// Dimension of the controllable subspace (rank of (7-5) by the staircase reduction).
int controllable_rank(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);
/// Dimension of the observable subspace (staircase of the dual pair (Aᵀ, Cᵀ)).
int observable_rank(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C);

/// Stabilizable (7-6) restricted to the closed unstable region: rank(λI - A | B) = n for every
/// eigenvalue λ of A with Re λ >= 0 (continuous time). Computed, better conditioned than the
/// PBH rank at each λ, from the staircase form: every eigenvalue of the uncontrollable block A_u
/// must be stable in the sense of is_stable (same boundary tolerance 1e-10, so an uncontrollable
/// mode on the imaginary axis is not stabilizable). Throws as ctrb.
bool is_stabilizable(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);
/// is_stabilizable of (sys.A, sys.B) in the model's time: |λ| >= 1 is unstable when sys.Ts > 0.
bool is_stabilizable(const StateSpace& sys);
/// Detectable (7-13): every unobservable mode (staircase of (Aᵀ, Cᵀ)) is stable (continuous
/// time). Throws as obsv.
bool is_detectable(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C);
/// is_detectable of (sys.A, sys.C) in the model's time (discrete when sys.Ts > 0).
bool is_detectable(const StateSpace& sys);

}  // namespace ctl
