#pragma once
/// \file servo.hpp
/// Servo systems, chapter 10 (サーボ系): the classical view of the steady-state error through the
/// type of the loop (10-1)-(10-4) and table 10-1, and servo design by the internal model principle
/// (10-5)-(10-7): the reference's unstable modes r(s) are built into the controller as a state-space
/// model driven by the error e = r - y, and the augmented plant is stabilized by state feedback
/// (pole placement or LQR).
///
/// Sign convention (MATLAB's): gains are for u = -Kz, the closed loop is z' = (A_a - B_a K)z + B_r r.
/// The lecture writes u = Kx (8-2); its gain is -K.
#include <Eigen/Core>

#include "ctl/state_space.hpp"
#include "ctl/transfer_function.hpp"

namespace ctl {

/// Relative threshold below which a coefficient counts as zero when the factors s of a polynomial
/// are counted (system_type, steady_state_error): the trailing coefficients p_k of s⁰, s¹, ... are
/// dropped while |p_k| <= kServoZeroTolerance·max|pᵢ|. Rounding in a loop built by conv or ss2tf
/// leaves constant terms of order eps·max|pᵢ|; a genuine pole or zero that close to s = 0 has a
/// time constant beyond anything a simulation of the course can see.
inline constexpr double kServoZeroTolerance = 1e-12;

/// Type of the loop L(s) = P(s)C_b(s) (table 10-1, システムの形): the number of its poles at s = 0,
/// i.e. of factors s in the denominator less those in the numerator (a zero at s = 0 cancels an
/// integrator; a loop with more zeros than poles at 0 has type 0). Factors s are counted as the
/// trailing zero coefficients of num and den with the tolerance kServoZeroTolerance. The zero loop
/// has type 0. Throws as tf() for an invalid num/den (DimensionError empty, ValueError NaN/Inf or a
/// zero denominator) and ValueError for a discrete loop (Ts > 0).
int system_type(const TransferFunction& loop);

/// Steady-state error of the unit-feedback loop of 図 10-1 for the reference R(s) =
/// reference_num/reference_den (10-2), (10-5): the final value (10-1), (10-3)
///   e(∞) = lim_{s→0} s·R(s)/(1 + L(s)) = lim_{s→0} s·r_n(s)·d_L(s) / (r_d(s)·(d_L(s) + n_L(s))),
/// computed exactly from the polynomials: the factors s of s·r_n·d_L and of r_d are counted as
/// trailing zero coefficients (tolerance kServoZeroTolerance) and cancelled symbolically, then the
/// ratio of the remaining constant terms is taken (never an evaluation near s = 0). With R = r_d/s^k
/// (step k = 1, ramp k = 2, parabola k = 3) and a loop of type N this reproduces table 10-1: 0 for
/// N >= k, a nonzero constant for N = k - 1 (1/(1 + K_p), 1/K_v, 1/K_a), +∞ for N < k - 1.
/// Reference modes p ≠ 0 with Re p >= 0 (a sinusoid s² + ω²) are allowed when the loop's denominator
/// contains them (the internal model principle (10-7)): p counts as a root of d_L (or r_n) when
/// |d_L^{(j)}(p)| <= 1e-9·Σ|coefficients of d_L^{(j)}|·|p|^i for j = 0 .. multiplicity - 1, the
/// multiplicity of p in r_d found by clustering its computed roots within 1e-6·max(1, |p|).
/// Returns +∞ when |e(t)| grows without bound (N < k - 1, or a reference mode with Re p > 0 or a
/// repeated imaginary mode that the loop does not contain).
/// Throws StructureError when the closed loop is not asymptotically stable (a root of
/// d_L + n_L with Re >= 0, is_stable's boundary tolerance): the final value theorem does not apply;
/// StructureError when e(t) keeps oscillating with a simple imaginary reference mode ±jω not in the
/// loop (no final value); ValueError for an improper R, a discrete loop, an ill-posed loop
/// (1 + L(∞) = 0, as feedback()) or invalid polynomials (as tf()).
double steady_state_error(const TransferFunction& loop, const Eigen::VectorXd& reference_num,
                          const Eigen::VectorXd& reference_den);

/// The plant augmented by the internal model of the reference (10-5)-(10-7). For a plant
/// x' = Ax + Bu, y = Cx + Du (n states, m inputs, p outputs) and the monic reference polynomial
/// r(s) = s^q + a_{q-1}s^{q-1} + ... + a₀, every output gets a copy of the companion realization
///   A_r = [0 1 ... 0; ...; 0 ... 0 1; -a₀ -a₁ ... -a_{q-1}],  b_r = (0 ... 0 1)ᵀ
/// of 1/r(s), driven by its error e = r - y:
///   ξ' = (I_p ⊗ A_r)ξ + (I_p ⊗ b_r)(r - Cx - Du).
/// With z = (x, ξ) (n + pq states):
///   z' = A_a z + B_a u + B_r r,  A_a = [A 0; -M_b C  M_a],  B_a = [B; -M_b D],  B_r = [0; M_b],
///   y = C_a z + D_a u,  C_a = [C 0],  D_a = D,
/// where M_a = I_p ⊗ A_r, M_b = I_p ⊗ b_r. r(s) = s gives the integrator (type 1), s² a double
/// integrator (type 2), s² + ω² a sinusoid of frequency ω.
struct ServoPlant {
  StateSpace plant;               ///< the plant (A, B, C, D) as given
  Eigen::VectorXd reference_poly; ///< r(s), monic, descending powers (the internal model)
  Eigen::MatrixXd A_a, B_a, B_r, C_a, D_a;
  int plant_order = 0;            ///< n
  int model_degree = 0;           ///< q = deg r(s)
  int model_order = 0;            ///< p·q: states of the internal model (all outputs)
};

/// Builds the augmented plant above. Checks, in this order: the plant is a valid continuous model
/// (DimensionError sizes or no states/inputs/outputs, ValueError NaN/Inf or Ts > 0), reference_den
/// has degree >= 1 and a nonzero leading coefficient (ValueError; it is then made monic), at least
/// as many inputs as outputs (StructureError: p references need p independent inputs), no root λ of
/// r(s) is a zero of the plant — the Rosenbrock matrix [A - λI, B; C, D] keeps full row rank n + p,
/// decided by its smallest singular value against 1e-10·σ₁ (StructureError naming λ: the plant's
/// numerator shares a root with r(s), 10-2's condition, so the augmented pair is not controllable
/// and the mode can never be followed) — and (A_a, B_a) is stabilizable (StructureError otherwise:
/// an unstable mode of the plant that no input reaches). Together with (A, B) controllable the
/// zero condition makes (A_a, B_a) controllable (Davison's condition).
ServoPlant servo_augment(const StateSpace& plant, const Eigen::VectorXd& reference_den);

/// A servo design: the augmented plant, the state-feedback gain u = -Kz = -K_x x - K_ξ ξ and the
/// closed loop from the reference.
struct ServoDesign {
  ServoPlant plant;
  Eigen::MatrixXd K;    ///< m x (n + pq) gain on z = (x, ξ), u = -Kz (the lecture's gain is -K)
  Eigen::MatrixXd Kx;   ///< m x n, the plant-state part (first n columns of K)
  Eigen::MatrixXd Kxi;  ///< m x pq, the internal-model part (last pq columns of K)
  /// z' = (A_a - B_a K)z + B_r r with input r (p) and outputs (y; e) (2p): y = (C_a - D_a K)z,
  /// e = r - y. Zero initial state means plant and internal model at rest.
  StateSpace closed_loop;
  Eigen::VectorXcd poles;  ///< eig(A_a - B_a K), sorted by real part
};

/// Servo design by pole placement: K = place(A_a, B_a, poles) (placement.hpp) on the augmented
/// plant of servo_augment, so that eig(A_a - B_a K) = poles (n + pq of them, closed under
/// conjugation). By (10-7) the error then tends to 0 for every reference with denominator r(s).
/// Throws as servo_augment, DimensionError when poles has not n + pq entries, ValueError for
/// NaN/Inf or poles not closed under conjugation, StructureError when (A_a, B_a) is stabilizable but
/// not controllable (an uncontrollable stable plant mode cannot be moved), ConvergenceError as place.
ServoDesign servo_place(const StateSpace& plant, const Eigen::VectorXd& reference_den, const Eigen::VectorXcd& poles);

/// Servo design by LQR on the augmented plant: K = lqr(A_a, B_a, Q, R) (regulator.hpp), minimizing
/// ∫(zᵀQz + uᵀRu)dt (8-16) for z = (x, ξ); the weight on ξ sets how fast the error is integrated
/// away. Throws as servo_augment, DimensionError when Q is not (n + pq) x (n + pq) or R not m x m,
/// and as lqr (ValueError Q not symmetric positive semidefinite or R not positive definite,
/// StructureError no stabilizing solution, e.g. an internal-model mode unobservable from Q).
ServoDesign servo_lqr(const StateSpace& plant, const Eigen::VectorXd& reference_den, const Eigen::MatrixXd& Q,
                      const Eigen::MatrixXd& R);

}  // namespace ctl
