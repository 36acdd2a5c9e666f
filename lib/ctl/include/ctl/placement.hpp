#pragma once
/// \file placement.hpp
/// Pole placement by state feedback (8-1)-(8-11): Ackermann's formula for teaching and a robust
/// eigenstructure-assignment `place` for real use.
///
/// Sign convention (MATLAB's): the gains returned are for u = -Kx, so the closed loop is
/// x' = (A - BK)x. The lecture writes u = Kx (8-2), closed loop A + BK (8-3); its gain is -K.
///
/// Desired poles: a complex vector of length n, closed under complex conjugation (a pole p with
/// Im p != 0 needs a partner within 1e-8·max(1, |p|) of conj(p); the pair is then used as the exact
/// conjugates p, conj(p)). Otherwise ValueError.
///
/// How the result is verified (place_checked): placed poles are compared with the desired ones
/// through the characteristic polynomial, because repeated or clustered closed-loop poles scatter
/// by up to eps^(1/k) in any double-precision eigenvalue solver (a k-fold pole) while the
/// coefficients of det(sI - (A - BK)) stay accurate.
#include <Eigen/Core>
#include <string>

namespace ctl {

/// Ackermann's formula (the lecture's "Ackermann の方法" after (8-11), built on the companion form
/// (8-5)): K = e_nᵀ 𝒞⁻¹ φ(A) with 𝒞 = ctrb(A, b) (7-5) and φ(s) = ∏(s - pᵢ) = poly(poles), φ(A)
/// evaluated by Horner's rule; e_nᵀ𝒞⁻¹ is obtained by solving 𝒞ᵀw = e_n (Householder QR with
/// column pivoting), never by forming the inverse. MATLAB `acker`; u = -Kx, eig(A - bK) = poles.
///
/// Warning: Ackermann's formula is numerically unstable. 𝒞 is built from powers of A, its
/// condition number grows exponentially with n for most systems (powers of A) and φ(A) cancels
/// massively, so for n beyond about 10, or for lightly controllable pairs, the gain can be
/// wrong in every digit even though each step is exact in theory. Use `place` (which handles the
/// single-input case by a stable orthogonal method) for anything but small teaching examples.
///
/// Throws DimensionError (A not square, b not n x 1 — multi-input systems go to `place`, poles
/// not of length n), ValueError (NaN/Inf, poles not closed under conjugation), StructureError
/// "acker: (A, b) is not controllable (rank r < n)" (rank by the staircase of analysis.hpp).
Eigen::MatrixXd acker(const Eigen::MatrixXd& A, const Eigen::MatrixXd& b, const Eigen::VectorXcd& poles);

/// What place_checked found: the gain and how well it places the poles.
struct PlaceResult {
  Eigen::MatrixXd K;               ///< m x n gain, u = -Kx
  Eigen::VectorXcd poles;          ///< eig(A - BK) computed in double (sorted by real, then imaginary part)
  double pole_error = 0.0;         ///< max relative error |p_got - p| / max(|p|, 1) after greedy nearest matching
  double charpoly_error = 0.0;     ///< max_k |ĉ_k - c_k| / c̄_k: ĉ = det(sI - (A - BK)), c = poly(poles), c̄ = poly(-max(|poles|, 1))
  double eigvec_cond = 0.0;        ///< 2-norm condition number of the unit-column eigenvector matrix of A - BK
  double backward_error = 0.0;     ///< max over the desired poles λ of min ‖E‖₂/‖A - BK‖_F with λ ∈ eig(A - BK + E) (inverse iteration)
  int iterations = 0;              ///< sweeps of the eigenvector iteration (0 for single input)
  std::string method;              ///< "single-input Hessenberg deflation", "robust (KNV method 0)", ...
};

/// Robust pole placement, MATLAB `place`: K (m x n) such that eig(A - BK) = poles.
///
/// Multi-input (rank B = r >= 2): the eigenstructure assignment of Kautsky, Nichols and Van
/// Dooren (Int. J. Control 41, 1985), method 0. B = [U₀ U₁][Z; 0] (Householder QR with column
/// pivoting); for each pole λⱼ the admissible eigenvectors form Sⱼ = ker(U₁ᵀ(A - λⱼI)) (orthonormal
/// basis from a QR); the eigenvector matrix X = [x₁ ... xₙ], xⱼ ∈ Sⱼ, is improved column by column
/// (xⱼ ← projection onto Sⱼ of the unit vector orthogonal to the other columns, a rank-one update
/// that increases |det X| for unit columns, i.e. conditions X better) until |det X| changes by less
/// than 1e-5 relative (at most 50 sweeps; the complements come from rows of X⁻¹, kept by
/// Sherman-Morrison updates). A conjugate pair keeps conjugate eigenvectors x, conj(x), updated
/// together (the exact maximiser of |det X| over the pair), and the closed loop is formed in real
/// arithmetic from [Re x, Im x] and the real 2 x 2 block [a b; -b a]: M = X_r Λ_r X_r⁻¹ (LU
/// solve), K = Z⁺U₀ᵀ(A - M). The sweeps climb to a local maximum only, so they run from two
/// starts: KNV's first columns of the Sⱼ, and each column in turn the direction of Sⱼ farthest
/// from the columns before (a pair also farthest from its own conjugate; without it, poles
/// ±1e-6 i reached an eigenvector condition of 7e6 and a pole error of 2e-9). Of the two gains,
/// place returns the one whose closed loop fl(A - BK), formed in double as a user forms it, has
/// the smaller pole error with eigenvalues in long double. A pole may be
/// repeated up to r times (its eigenvectors are independent vectors of the same Sⱼ). A real pole
/// repeated k > r times has only r eigenvectors: it gets r Jordan chains of lengths ⌈k/r⌉ and
/// ⌊k/r⌋ (vᵢ₊₁ with U₁ᵀ((A - λI)vᵢ₊₁ - γvᵢ) = 0, each the direction farthest from the vectors
/// before), the smallest blocks possible, so its rounding error is ~u^(1/⌈k/r⌉) (two 2 x 2 blocks
/// for a 4-fold pole with r = 2: 8.5e-8 on SLICOT's SB01DD example). That gain competes with the
/// single-input method on (A, B g), K = g k, for a few directions g of the range of Bᵀ, which is
/// also how a complex pair repeated more than r times and every single-input problem are solved;
/// the better pole error in long double wins.
///
/// Single input: K is unique and the closed loop has no freedom left. It is computed by an
/// orthogonal deflation in controller-Hessenberg form (in the spirit of Miminis and Paige,
/// Int. J. Control 35, 1982, and Petkov, Christov and Konstantinov, IEEE TAC 29, 1984):
/// (QᵀAQ, Qᵀb) = (H, βe₁) by Householder reflections; for each pole λ an RQ sweep of Givens
/// rotations computes the closed-loop eigenvector for λ without forming powers of A, deflates it,
/// and leaves a controller-Hessenberg problem of size one less; one entry of the gain is found per
/// step. Complex pairs are processed as consecutive complex steps and the real part of the gain is
/// kept (its imaginary part vanishes in exact arithmetic). Ackermann's formula evaluated on the
/// Hessenberg form (where 𝒞 is triangular) is computed too, and the gain with the smaller
/// characteristic-polynomial error is returned: it is exact for chains of integrators, where the
/// orthogonal method loses the small coefficients. Repeated poles (any multiplicity) are allowed.
///
/// Verification: the gain is accepted when charpoly_error <= 1e-6 or, for poles too sensitive for
/// a double-precision eigensolver to confirm (eigenvector condition up to 1e26 in the benchmark
/// collection: Vandermonde pairs, Benner's jet engine), when backward_error <= 1e-12: each desired
/// pole is then an exact eigenvalue of A - BK + E with ‖E‖₂ <= 1e-12·‖A - BK‖_F (inverse
/// iteration; it does not check multiplicities, which the characteristic polynomial does).
///
/// Throws DimensionError (sizes), ValueError (NaN/Inf, poles not closed under conjugation),
/// StructureError "place: (A, B) is not controllable (rank r < n)", and ConvergenceError when the
/// verification fails both ways (no double-precision answer places the poles; e.g. a nearly
/// uncontrollable pair), the message gives both errors and the eigenvector condition number of
/// A - BK. Use place_checked to get the result without the check.
Eigen::MatrixXd place(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::VectorXcd& poles);

/// As place, but returns the gain with its verification (PlaceResult) and never throws
/// ConvergenceError; the other errors are the same (with "place_checked:" in the message).
PlaceResult place_checked(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::VectorXcd& poles);

/// The closed-loop placement errors of a given gain (the verification used by place_checked):
/// fills poles, pole_error, charpoly_error and eigvec_cond for A - BK. Throws DimensionError and
/// ValueError as place.
PlaceResult placement_errors(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& K,
                             const Eigen::VectorXcd& poles);

}  // namespace ctl
