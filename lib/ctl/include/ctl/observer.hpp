#pragma once
/// \file observer.hpp
/// State observers (9-1)-(9-13) and the observer-based regulator (9-14)-(9-16).
///
/// Sign convention (MATLAB's, as place/acker): the full-order observer is
///   x̂' = Ax̂ + Bu + L(y - Cx̂ - Du),   error e = x - x̂,  e' = (A - LC)e,
/// and the regulator uses u = -Kx̂. The lecture writes x̂' = Ax̂ + Bu - L(y - Cx̂) (9-4), error
/// e' = (A + LC)e (9-5), and u = Kx̂ (9-14): its L and K are the negatives of ours. The minimal-order
/// observer follows the lecture's own notation (9-6)-(9-10), whose signs agree with MATLAB's:
/// V(A - LC) = TV (9-8), ẑ' = Tẑ + VLy + VBu (9-10).
#include <Eigen/Core>

#include "ctl/state_space.hpp"

namespace ctl {

/// Full-order observer gain (9-4), (9-5) by duality (7-21): L = place(Aᵀ, Cᵀ, poles)ᵀ, so that
/// eig(A - LC) = poles (robust eigenstructure assignment, placement.hpp). MATLAB
/// `place(A', C', p)'`. Throws DimensionError (A not square, C without n columns, poles not of
/// length n), ValueError (NaN/Inf, poles not closed under conjugation), StructureError
/// "observer_gain: (C, A) is not observable (rank r < n)", ConvergenceError as place.
Eigen::MatrixXd observer_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, const Eigen::VectorXcd& poles);

/// Single-output observer gain by Ackermann's formula on the dual pair: L = acker(Aᵀ, cᵀ, poles)ᵀ
/// (MATLAB `acker(A', c', p)'`). Ill-conditioned for larger n exactly as acker (use
/// observer_gain). Throws DimensionError when c has more than one row, StructureError
/// "observer_gain_acker: (C, A) is not observable (rank r < n)", and as acker.
Eigen::MatrixXd observer_gain_acker(const Eigen::MatrixXd& A, const Eigen::MatrixXd& c,
                                    const Eigen::VectorXcd& poles);

/// The full-order observer (9-4) as a model with inputs [u; y] (m + p), state x̂ and output x̂:
///   x̂' = (A - LC)x̂ + [B - LD, L][u; y],  x̂ = I x̂.
/// Throws DimensionError when L is not n x p, ValueError for NaN/Inf.
StateSpace full_order_observer(const StateSpace& plant, const Eigen::MatrixXd& L);

/// The minimal-order (Gopinath) observer (9-6)-(9-10) of a plant with p independent outputs:
/// z = Vx is estimated by ẑ' = Tẑ + VLy + VBu (9-10) and x̂ = [C; V]⁻¹[y; ẑ] = Psi·y + Theta·ẑ (9-9);
/// the error z - ẑ obeys e' = Te (9-13).
struct MinimalObserver {
  Eigen::MatrixXd T;      ///< (n-p) x (n-p), eigenvalues = the observer poles
  Eigen::MatrixXd V;      ///< (n-p) x n with rank [C; V] = n (9-6)
  Eigen::MatrixXd L;      ///< n x p with V(A - LC) = TV (9-8)
  Eigen::MatrixXd VL;     ///< (n-p) x p, the y-input matrix of (9-10)
  Eigen::MatrixXd VB;     ///< (n-p) x m, the u-input matrix of (9-10)
  Eigen::MatrixXd Psi;    ///< n x p, first block of [C; V]⁻¹ (9-9)
  Eigen::MatrixXd Theta;  ///< n x (n-p), second block of [C; V]⁻¹ (9-9)
  double residual = 0.0;  ///< ‖V(A - LC) - TV‖_F / (‖V‖_F ‖A‖_F + ‖T‖_F ‖V‖_F), the check of (9-8)
  double cond_CV = 0.0;   ///< 2-norm condition number of [C; V]

  /// The observer (9-9), (9-10) as a model with inputs [u; y], state ẑ and output x̂:
  /// ẑ' = Tẑ + [VB, VL][u; y], x̂ = Theta·ẑ + [0, Psi][u; y]. (For a plant with D ≠ 0 feed
  /// y - Du as the measured output.)
  StateSpace system() const;
};

/// Minimal-order observer with the given n - p poles (Gopinath 1971; the lecture's (9-6)-(9-10)).
/// Method: an orthogonal Q with CQ = [Rᵀ 0] (Householder QR of Cᵀ) splits x = Q[w₁; w₂] with
/// y = Rᵀw₁; the reduced gain L_r = place(A₂₂ᵀ, A₁₂ᵀ, poles)ᵀ makes T = A₂₂ - L_r·A₁₂ have the poles,
/// V = [-L_r, I]Qᵀ, VL = (T·L_r + A₂₁ - L_r·A₁₁)R⁻ᵀ, and L = Q[0; VL] (one of the L with the
/// given VL; only VL enters the observer). Throws DimensionError (sizes, p >= n or poles not of
/// length n - p), ValueError (NaN/Inf, C without full row rank, poles not closed under
/// conjugation), StructureError "minimal_observer: (C, A) is not observable (rank r < n)".
MinimalObserver minimal_observer(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                                 const Eigen::VectorXcd& poles);

/// Minimal-order observer for a given stable T ((n-p) x (n-p)) and G = VL ((n-p) x p), Luenberger's
/// form of (9-8): V solves the Sylvester equation VA - TV = GC (Bartels-Stewart, `sylvester` of
/// riccati.hpp), L = [C; V]⁻¹[0; G] (so CL = 0 and VL = G), [C; V]⁻¹ by LU. For the estimate to
/// exist [C; V] must be invertible: (T, G) controllable, (C, A) observable and eig(T) ∩ eig(A)
/// empty are the usual conditions. Throws DimensionError (sizes), ValueError (NaN/Inf, C without
/// full row rank, T not stable — eigenvalues must have Re < 0), the error of `sylvester` when T
/// and A share an eigenvalue (V is then not unique), StructureError "minimal_observer: [C; V] is
/// singular (rcond ...)" when the choice of (T, G) gives no invertible [C; V].
MinimalObserver minimal_observer(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                                 const Eigen::MatrixXd& T, const Eigen::MatrixXd& G);

/// Observer-based regulator (9-14), (9-15) as one model with state [x; x̂], input v (added to the
/// control, u = -Kx̂ + v) and output y:
///   [x'; x̂'] = [A, -BK; LC, A - BK - LC][x; x̂] + [B; B]v,   y = [C, -DK][x; x̂] + Dv.
/// (The lecture's (9-15) is the same matrix with K → -K, L → -L.) Its poles are
/// eig(A - BK) ∪ eig(A - LC), the separation principle (9-16). Throws DimensionError when K is
/// not m x n or L not n x p, ValueError for NaN/Inf.
StateSpace observer_regulator(const StateSpace& plant, const Eigen::MatrixXd& K, const Eigen::MatrixXd& L);

}  // namespace ctl
