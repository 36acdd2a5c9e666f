#pragma once
/// \file riccati.hpp
/// Algebraic Riccati equations: the LQR equation (8-18) and its Kalman dual (9-20), continuous
/// (care) and discrete (dare). MATLAB names and signs throughout. (Lyapunov and Sylvester
/// equations and the Gramians: lyapunov.hpp.)
///
/// Accuracy: every Riccati solver returns the stabilizing solution and can report its relative
/// residual ‖A'X + XA - XGX + Q‖_F / (‖Q‖_F + 2‖A‖_F‖X‖_F + ‖G‖_F‖X‖_F²), G = BR⁻¹B' (the
/// metric of the CAREX benchmark collection) and a first-order condition estimate: the forward
/// error of X is about condition × residual-level rounding (≈ condition · 1e-16).
#include <Eigen/Core>
#include <string>

#include "ctl/state_space.hpp"

namespace ctl {

/// The stabilizing solution of a continuous-time algebraic Riccati equation with its diagnostics.
struct CareResult {
  Eigen::MatrixXd X;        ///< stabilizing solution, symmetric
  Eigen::MatrixXd K;        ///< LQR gain K = R⁻¹(B'X + N') for u = -Kx (8-17)
  Eigen::VectorXcd poles;   ///< closed-loop eigenvalues eig(A - BK), sorted by real part
  double residual = 0;      ///< relative residual (see the file comment; with N, of the reduced equation)
  double condition = 0;     ///< Kenney-Hewer first-order relative condition estimate of X
  double axis_margin = 0;   ///< min |Re λ(H)| / ‖H‖_1 of the (balanced) Hamiltonian: near 0 = nearly ill-posed
  int refinement_steps = 0; ///< Newton-Kleinman steps that lowered the residual and were kept
  std::string method;       ///< "hamiltonian-sign", "hamiltonian-schur" or "extended-pencil-qz"
};

/// Continuous-time algebraic Riccati equation A'X + XA - XBR⁻¹B'X + Q = 0 (the LQR equation
/// (8-18), gain (8-17)): returns the stabilizing solution X (A - BR⁻¹B'X Hurwitz). MATLAB `care` /
/// `icare` (same signs).
///
/// Method: Laub's (1979) ordered Schur method on the Hamiltonian H = [A -G; -Q -A'] after a
/// symplectic diagonal balancing of H (powers of 2, after Benner 2000; inputs scaled so that
/// diag R = 1); the Schur form is Eigen's Francis QR, reordered by LAPACK dtrsen so that the
/// stable invariant subspace [U11; U21] leads, and X = U21 U11⁻¹ by an LU solve, symmetrized.
/// Small systems (n <= 8) first try the matrix sign function of the same balanced H (Roberts
/// 1980; Byers 1987: scaled Newton iteration, X from the stable subspace by least squares),
/// cheaper than the Schur form there (BM_lqr/4: 20 µs → 13 µs); its X is kept only when A - GX
/// is stable and clear of the imaginary axis (min |Re λ| > 1e-2·‖H‖₁: nearer, the sign function
/// loses digits the Schur method keeps, CAREX 2.4), X is not badly scaled (‖X̃‖_F < 1e8 in the
/// balanced coordinates) and the refined residual is at its rounding level; otherwise the Schur
/// method solves (and reports the errors below).
/// When R is ill conditioned (κ(R) > 1e4 after scaling its diagonal to one) the compressed
/// extended pencil [A 0 B; -Q -A' -N; N' B' R] - λ diag(I, I, 0) is used instead, ordered by
/// LAPACK dgges (Arnold and Laub 1984), so that R is never inverted. When the upper block of the
/// subspace basis is ill conditioned (rcond < 1e-8: X itself badly scaled, e.g. long chains of
/// integrators) the equation is solved once more with the states scaled by diag(X)^(-1/2).
/// Up to six Newton-Kleinman steps (Kleinman 1968: one Lyapunov solve with the closed loop
/// each) refine X; a step is taken only while the residual exceeds 4x its componentwise rounding
/// level, kept only when it lowers the residual, and followed by another only while the residual
/// drops at least 4x (the Schur solution of CAREX 2.6 at eps = 1e7, error 1e-3, takes four).
/// For n <= 32, one more Newton step with the residual of the unreduced equation evaluated in
/// long double (mixed-precision iterative refinement, Higham, Accuracy and Stability of
/// Numerical Algorithms, 2002, §12.1), kept only when the correction after it is 8x smaller:
/// it removes the forward error that a residual at double rounding level no longer shows
/// (CAREX 2.8 at eps = 1e-3: 2.9e-10 → 3.4e-15; CAREX 2.2, κ(R) = 4e8: 1.7e-12 → 2.6e-15). (A, B) stabilizable is checked by the PBH
/// test (7-6) when the solution fails (a stabilizing solution implies stabilizability).
///
/// Near the imaginary axis: a solution is returned when every eigenvalue of the balanced
/// Hamiltonian is farther than 10·eps·‖H‖₁ from the axis (the double Schur form's resolution);
/// the relative distance is CareResult::axis_margin, and the closed loop's distance is in
/// CareResult::poles; the condition estimate tells how ill-posed the equation is there. Nearer,
/// care refuses, also when the exact data have a stabilizing solution whose closed loop lies
/// that near the axis: such an X is not determined in double precision. CAREX 2.8 at eps <= 1e-7
/// (closed-loop abscissa -eps²/2, X ≈ I) is the example: X depends on one combination of the
/// data (the net damping of the weakly coupled undamped mode) with gain 1/eps², so a backward
/// error of eps_mach·‖H‖ moves X by O(eps_mach/eps²), and even a componentwise one, rounding each
/// entry relatively, by O(eps_mach/eps); SciPy refuses, Octave (SLICOT SB02OD) returns an error
/// of 2e2 at eps = 1e-9 and refuses at 1e-12. A returned X has passed the split n/n, a stable
/// closed loop and a residual at rounding level, but near the axis these checks cannot vouch for
/// its digits: read the condition estimate.
///
/// Throws DimensionError (sizes), ValueError (NaN/Inf, Q not symmetric, R not symmetric
/// positive definite: "care: R must be symmetric positive definite"), StructureError when (A, B)
/// is not stabilizable or the Hamiltonian has eigenvalues on the imaginary axis, to the tolerance
/// 10·eps·‖H‖₁ ("care: no stabilizing solution (Hamiltonian has eigenvalues on the imaginary
/// axis: ...)", with those eigenvalues and the tolerance).
Eigen::MatrixXd care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R);
/// CARE with cross term N (LQR cost x'Qx + 2x'Nu + u'Ru):
/// A'X + XA - (XB + N)R⁻¹(B'X + N') + Q = 0. Additionally requires [Q N; N' R] ⪰ 0
/// (ValueError otherwise). Reduced to the N-free equation with A - BR⁻¹N', Q - NR⁻¹N'.
Eigen::MatrixXd care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& N);
/// care() with the diagnostics of CareResult: gain, closed-loop poles, relative residual and the
/// Kenney-Hewer (1990) first-order relative condition number (‖Ω⁻¹‖‖Q‖ + ‖Θ‖‖A‖ + ‖Π‖‖G‖)/‖X‖
/// in Frobenius norms, Ω(Z) = Ac'Z + ZAc, Θ(Z) = Ω⁻¹(Z'X + XZ), Π(Z) = Ω⁻¹(XZX), each norm
/// estimated by power iteration on Lyapunov solves (about 60 of them: O(n³), several times care()).
CareResult care_checked(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                       const Eigen::MatrixXd& R);
CareResult care_checked(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                       const Eigen::MatrixXd& R, const Eigen::MatrixXd& N);
/// The relative residual of a candidate X for A'X + XA - XBR⁻¹B'X + Q = 0 (file comment),
/// evaluated in double precision. Throws DimensionError, ValueError (R not positive definite).
double care_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& X);

/// The stabilizing solution of a discrete-time algebraic Riccati equation with its diagnostics.
struct DareResult {
  Eigen::MatrixXd X;        ///< stabilizing solution, symmetric
  Eigen::MatrixXd K;        ///< gain K = (R + B'XB)⁻¹(B'XA + N') for u[k] = -Kx[k]
  Eigen::VectorXcd poles;   ///< closed-loop eigenvalues eig(A - BK), inside the unit circle
  double residual = 0;      ///< ‖residual‖_F / (‖Q‖_F + ‖X‖_F + ‖A‖_F²‖X‖_F) (DAREX metric)
  int refinement_steps = 0; ///< Newton (Hewer) steps kept
};

/// Discrete-time algebraic Riccati equation X = A'XA - A'XB(R + B'XB)⁻¹B'XA + Q (the sampled LQR
/// of the case studies): returns the stabilizing solution (A - BK inside the unit circle).
/// MATLAB `dare` / `idare`.
///
/// Method: the compressed extended symplectic pencil [A 0 B; Q -I N; N' 0 R] - λ[I 0 0; 0 -A' 0;
/// 0 -B' 0] (Van Dooren 1981), QZ ordered by LAPACK dgges with the eigenvalues inside the unit
/// circle first, X = Z21 Z11⁻¹ (LU solve), symmetrized, then up to two Newton (Hewer 1971) steps
/// with dlyap kept when they lower the residual, and for n <= 32 one with the residual in long
/// double, kept when the correction after it is 8x smaller (as care; scipy_dare_11_lu_lin:
/// 2.6e-12 → 6.5e-16). R may be singular (R ⪰ 0) as long as R + B'XB is
/// positive definite. Throws DimensionError, ValueError (NaN/Inf, Q or R not symmetric, R not
/// positive semidefinite), StructureError when (A, B) is not stabilizable or the pencil has
/// eigenvalues on the unit circle ("dare: no stabilizing solution (...)").
Eigen::MatrixXd dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R);
/// DARE with cross term N: X = A'XA - (A'XB + N)(R + B'XB)⁻¹(B'XA + N') + Q.
Eigen::MatrixXd dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& N);
/// dare() with gain, closed-loop poles and residual.
DareResult dare_checked(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                       const Eigen::MatrixXd& R);
DareResult dare_checked(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                       const Eigen::MatrixXd& R, const Eigen::MatrixXd& N);

}  // namespace ctl
