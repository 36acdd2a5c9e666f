#pragma once
/// \file riccati.hpp
/// Algebraic Riccati equations (the LQR equation (8-18) and its Kalman dual (9-20)),
/// Lyapunov and Sylvester equations, and the Gramians. MATLAB names and signs throughout.
///
/// Accuracy: every Riccati solver returns the stabilising solution and can report its relative
/// residual ‖A'X + XA - XGX + Q‖_F / (‖Q‖_F + 2‖A‖_F‖X‖_F + ‖G‖_F‖X‖_F²), G = BR⁻¹B' (the
/// metric of the CAREX benchmark collection) and a first-order condition estimate: the forward
/// error of X is about condition × residual-level rounding (≈ condition · 1e-16).
#include <Eigen/Core>
#include <string>

#include "ctl/state_space.hpp"

namespace ctl {

/// The stabilising solution of a continuous-time algebraic Riccati equation with its diagnostics.
struct CareResult {
  Eigen::MatrixXd X;        ///< stabilising solution, symmetric
  Eigen::MatrixXd K;        ///< LQR gain K = R⁻¹(B'X + N') for u = -Kx (8-17)
  Eigen::VectorXcd poles;   ///< closed-loop eigenvalues eig(A - BK), sorted by real part
  double residual = 0;      ///< relative residual (see the file comment; with N, of the reduced equation)
  double condition = 0;     ///< Kenney-Hewer first-order relative condition estimate of X
  double axis_margin = 0;   ///< min |Re λ(H)| / ‖H‖_1 of the (balanced) Hamiltonian: near 0 = nearly ill-posed
  int refinement_steps = 0; ///< Newton-Kleinman steps that lowered the residual and were kept
  std::string method;       ///< "hamiltonian-sign", "hamiltonian-schur" or "extended-pencil-qz"
};

/// Continuous-time algebraic Riccati equation A'X + XA - XBR⁻¹B'X + Q = 0 (the LQR equation
/// (8-18), gain (8-17)): returns the stabilising solution X (A - BR⁻¹B'X Hurwitz). MATLAB `care` /
/// `icare` (same signs).
///
/// Method: Laub's (1979) ordered Schur method on the Hamiltonian H = [A -G; -Q -A'] after a
/// symplectic diagonal balancing of H (powers of 2, after Benner 2000; inputs scaled so that
/// diag R = 1); the Schur form is Eigen's Francis QR, reordered by LAPACK dtrsen so that the
/// stable invariant subspace [U11; U21] leads, and X = U21 U11⁻¹ by an LU solve, symmetrised.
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
/// Up to two Newton-Kleinman steps (Kleinman 1968: one Lyapunov solve with the closed loop
/// each) refine X; a step is taken only while the residual exceeds 4x its componentwise rounding
/// level and kept only when it lowers the residual. (A, B) stabilisable is checked by the PBH
/// test (7-6) when the solution fails (a stabilising solution implies stabilisability).
///
/// Throws DimensionError (sizes), ValueError (NaN/Inf, Q not symmetric, R not symmetric
/// positive definite: "care: R must be symmetric positive definite"), StructureError when (A, B)
/// is not stabilisable or the Hamiltonian has eigenvalues on the imaginary axis, to the tolerance
/// 10·eps·‖H‖₁ ("care: no stabilising solution (Hamiltonian has eigenvalues on the imaginary
/// axis: ...)").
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
CareResult care_report(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                       const Eigen::MatrixXd& R);
CareResult care_report(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                       const Eigen::MatrixXd& R, const Eigen::MatrixXd& N);
/// The relative residual of a candidate X for A'X + XA - XBR⁻¹B'X + Q = 0 (file comment),
/// evaluated in double precision. Throws DimensionError, ValueError (R not positive definite).
double care_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& X);

/// The stabilising solution of a discrete-time algebraic Riccati equation with its diagnostics.
struct DareResult {
  Eigen::MatrixXd X;        ///< stabilising solution, symmetric
  Eigen::MatrixXd K;        ///< gain K = (R + B'XB)⁻¹(B'XA + N') for u[k] = -Kx[k]
  Eigen::VectorXcd poles;   ///< closed-loop eigenvalues eig(A - BK), inside the unit circle
  double residual = 0;      ///< ‖residual‖_F / (‖Q‖_F + ‖X‖_F + ‖A‖_F²‖X‖_F) (DAREX metric)
  int refinement_steps = 0; ///< Newton (Hewer) steps kept
};

/// Discrete-time algebraic Riccati equation X = A'XA - A'XB(R + B'XB)⁻¹B'XA + Q (the sampled LQR
/// of the case studies): returns the stabilising solution (A - BK inside the unit circle).
/// MATLAB `dare` / `idare`.
///
/// Method: the compressed extended symplectic pencil [A 0 B; Q -I N; N' 0 R] - λ[I 0 0; 0 -A' 0;
/// 0 -B' 0] (Van Dooren 1981), QZ ordered by LAPACK dgges with the eigenvalues inside the unit
/// circle first, X = Z21 Z11⁻¹ (LU solve), symmetrised, then up to two Newton (Hewer 1971) steps
/// with dlyap kept when they lower the residual. R may be singular (R ⪰ 0) as long as R + B'XB is
/// positive definite. Throws DimensionError, ValueError (NaN/Inf, Q or R not symmetric, R not
/// positive semidefinite), StructureError when (A, B) is not stabilisable or the pencil has
/// eigenvalues on the unit circle ("dare: no stabilising solution (...)").
Eigen::MatrixXd dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R);
/// DARE with cross term N: X = A'XA - (A'XB + N)(R + B'XB)⁻¹(B'XA + N') + Q.
Eigen::MatrixXd dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& N);
/// dare() with gain, closed-loop poles and residual.
DareResult dare_report(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                       const Eigen::MatrixXd& R);
DareResult dare_report(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                       const Eigen::MatrixXd& R, const Eigen::MatrixXd& N);

/// Continuous Lyapunov equation AX + XA' + Q = 0 (MATLAB `lyap(A, Q)`; with Q = BB' the
/// controllability Gramian of a stable A). Method: Bartels-Stewart (1972): real Schur form of A
/// (Eigen), the quasi-triangular equation by LAPACK dtrsyl, overflow scale undone. X is
/// symmetrised when Q is symmetric. Throws DimensionError, ValueError (NaN/Inf), StructureError
/// when λᵢ(A) + λⱼ(A) = 0 for some pair (to 100·eps·‖A‖), i.e. the solution is not unique.
Eigen::MatrixXd lyap(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q);

/// Sylvester equation AX + XB = C (MATLAB `sylvester(A, B, C)`), A n x n, B m x m, C n x m.
/// Method: Bartels-Stewart with real Schur forms of A and B and LAPACK dtrsyl. Throws
/// DimensionError, ValueError (NaN/Inf), StructureError when λᵢ(A) + λⱼ(B) = 0 (to
/// 100·eps·max(‖A‖, ‖B‖)): no unique solution.
Eigen::MatrixXd sylvester(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C);

/// Discrete Lyapunov (Stein) equation AXA' - X + Q = 0 (MATLAB `dlyap(A, Q)`). Method: complex
/// Schur form of A and the column-by-column triangular recursion (Barraud 1977). Throws
/// DimensionError, ValueError (NaN/Inf), StructureError when λᵢ(A)λⱼ(A) = 1 (no unique solution).
Eigen::MatrixXd dlyap(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q);

/// Which Gramian gram() computes.
enum class GramType { Controllability, Observability };

/// Gramians of a stable model (MATLAB `gram(sys, 'c')` / `gram(sys, 'o')`): continuous time
/// AWc + WcA' + BB' = 0 and A'Wo + WoA + C'C = 0 (by lyap); discrete time (Ts > 0)
/// AWcA' - Wc + BB' = 0 and A'WoA - Wo + C'C = 0 (by dlyap). Throws StructureError when A is not
/// stable (Re λ < 0, resp. |λ| < 1, with the margin 1e-10·max(1, |λ|) of is_stable).
Eigen::MatrixXd gram(const StateSpace& sys, GramType type);
/// `type` 'c' or 'o' as in MATLAB (ValueError otherwise).
Eigen::MatrixXd gram(const StateSpace& sys, char type);
/// Continuous-time Gramian from matrices: (A, B) for Controllability, (A, C) for Observability.
Eigen::MatrixXd gram(const Eigen::MatrixXd& A, const Eigen::MatrixXd& BC, GramType type);

}  // namespace ctl
