#pragma once
/// \file state_space.hpp
/// The state-space model x' = Ax + Bu, y = Cx + Du (3-18) and its transformations.
#include <Eigen/Core>

namespace ctl {

/// A linear time-invariant model in state-space form (3-18). Ts = 0 means continuous time;
/// Ts > 0 is the sample time of a discrete model x[k+1] = Ax[k] + Bu[k] (from c2d).
struct StateSpace {
  Eigen::MatrixXd A, B, C, D;
  double Ts = 0.0;

  Eigen::Index states() const { return A.rows(); }
  Eigen::Index inputs() const { return B.cols(); }
  Eigen::Index outputs() const { return C.rows(); }
  bool is_discrete() const { return Ts > 0.0; }
};

/// Builds and validates a model, MATLAB's `ss(A, B, C, D)` (3-18). D may be given as a 1x1 zero
/// (MATLAB's `ss(A,b,c,0)`) or empty and is then widened to outputs x inputs. Every size may be
/// zero: a static gain y = Du has no states (MATLAB's `ss([], [], [], D)`: A 0x0, and B, C given
/// empty take their sizes 0 x m, p x 0 from D), a model may have no inputs (B n x 0, D p x 0) or
/// no outputs (C 0 x n, D 0 x m). Throws DimensionError when the sizes do not fit (A n x n,
/// B n x m, C p x n, D p x m), ValueError for NaN/Inf or Ts < 0.
StateSpace ss(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
              const Eigen::MatrixXd& D);
StateSpace ss(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
              const Eigen::MatrixXd& D, double Ts);

/// Similarity transform (3-26) with x̃ = Tx: Ã = TAT⁻¹, B̃ = TB, C̃ = CT⁻¹, D̃ = D. T⁻¹ is applied
/// through an LU solve (never formed). Throws DimensionError for a wrong-sized T, ValueError when
/// T is singular to working precision (reciprocal condition below eps).
StateSpace ss2ss(const StateSpace& sys, const Eigen::MatrixXd& T);

/// A model in a canonical form together with the transform that produced it: x̃ = T x.
struct CanonicalForm {
  StateSpace sys;
  Eigen::MatrixXd T;
};

/// Controllable canonical form (7-7) of a single-input model: companion A with ones on the
/// superdiagonal and the last row -a₀ ... -aₙ₋₁ (aᵢ from charpoly(A), (7-8)), B = eₙ,
/// C = (b₀ ... bₙ₋₁) the numerator of (7-9), D unchanged, Ts kept. With W = ctrb(A, B) and
/// W̃ = ctrb(Ã, B̃) (7-11): T W = W̃, so T is obtained by one LU solve with Wᵀ (no inverse is
/// formed) and C̃ = C T⁻¹ = (C W)·W̃⁻¹, where W̃⁻¹ is the Hankel matrix of the aᵢ (exact).
/// The form is intrinsically ill-conditioned for large n (T inherits cond(W)). Controllability
/// is decided by the staircase form (analysis.hpp). Throws StructureError when (A, B) is not
/// controllable, DimensionError when B has more than one column or sizes do not fit.
CanonicalForm controllable_canonical(const StateSpace& sys);

/// Observable canonical form (7-14) of a single-output model: A with ones on the subdiagonal
/// and the last column -a₀ ... -aₙ₋₁, C = (0 ... 0 1), B = (b₀ ... bₙ₋₁)ᵀ, D unchanged: the dual
/// of (7-7) through (7-21). T = W̃⁻¹·obsv(A, C) (a product, no solve), B̃ = T B. Throws
/// StructureError when (C, A) is not observable, DimensionError when C has more than one row.
CanonicalForm observable_canonical(const StateSpace& sys);

/// Dual system (7-21): (A', C', B', D'). Controllability of one is observability of the other.
StateSpace dual(const StateSpace& sys);

}  // namespace ctl
