#pragma once
/// \file model_reduction.hpp
/// Minimal realizations and model reduction of state-space models: the Kalman decomposition of
/// chapter 7 used to drop the uncontrollable and unobservable states (minreal), Hankel singular
/// values and balanced realizations (hsvd, balreal), balanced reduction (balred) and state
/// elimination (modred).
#include <Eigen/Core>
#include <vector>

#include "ctl/state_space.hpp"

namespace ctl {

/// Minimal realization (MATLAB `minreal(sys)`): the controllable part of sys by the
/// controllability staircase (analysis.hpp, orthogonal, with its rank tolerance), then the
/// observable part of that by the staircase of the dual pair (7-21). The transfer function is
/// unchanged; the states kept number the dimension of the controllable and observable subspace
/// (Kalman decomposition, (7-5), (7-12)). A model with no controllable and observable state
/// comes back with 0 states and D. Ts is kept. Throws as check::model (malformed sys).
StateSpace minreal(const StateSpace& sys);

/// Hankel singular values σ₁ >= σ₂ >= ... >= 0 of a stable model (MATLAB `hsvd`): the square roots
/// of the eigenvalues of Wc·Wo (ctl::gram, continuous or discrete), computed as the singular
/// values of Lo'·Lc with Wc = Lc·Lc', Wo = Lo·Lo' (square-root method; Laub, Heath, Paige and
/// Ward, IEEE TAC 32, 1987), the factors from the symmetric eigendecompositions (negative
/// rounding eigenvalues set to 0). Throws StructureError for an unstable model (as gram), and as
/// check::model for a malformed sys.
Eigen::VectorXd hsvd(const StateSpace& sys);

/// A balanced realization with its Gramians diag(g) (MATLAB `[sysb, g, T, Ti] = balreal(sys)`):
/// x̃ = T x, Tinv = T⁻¹, both Gramians of sys equal diag(g).
struct BalancedRealization {
  StateSpace sys;
  Eigen::VectorXd g;
  Eigen::MatrixXd T, Tinv;
};
/// Square-root balancing: with Lo'·Lc = U·Σ·V' (as in hsvd), T = Σ^(-1/2)·U'·Lo' and
/// Tinv = Lc·V·Σ^(-1/2) (Laub et al. 1987; Tombs and Postlethwaite 1987). Throws StructureError
/// for an unstable model and for a non-minimal one (σₙ <= n·eps·σ₁: balancing would divide by
/// zero; use minreal first), and as check::model for a malformed sys.
BalancedRealization balreal(const StateSpace& sys);

/// How the discarded states are removed (MATLAB's 'MatchDC' and 'Truncate').
enum class StateElimination {
  MatchDC,  ///< singular perturbation: the discarded states at steady state, DC gain kept
  Truncate  ///< the discarded states and their couplings dropped, high-frequency gain D kept
};

/// The states elim (0-based indices) removed from sys (MATLAB `modred(sys, elim, method)`). With
/// x = (x₁ kept, x₂ eliminated): Truncate gives (A₁₁, B₁, C₁, D); MatchDC sets ẋ₂ = 0
/// (discrete x₂[k+1] = x₂[k]), so with M = A₂₂ (discrete A₂₂ - I):
/// (A₁₁ - A₁₂M⁻¹A₂₁, B₁ - A₁₂M⁻¹B₂, C₁ - C₂M⁻¹A₂₁, D - C₂M⁻¹B₂), which keeps dcgain. The kept states
/// stay in their order. Throws ValueError for an index out of range or repeated, StructureError
/// for MatchDC when M is singular (reciprocal condition below eps), and as check::model.
StateSpace modred(const StateSpace& sys, const std::vector<int>& elim,
                  StateElimination method = StateElimination::MatchDC);

/// Balanced reduction to `order` states (MATLAB `balred(sys, order)`, default 'MatchDC' as
/// MATLAB; python-control's balred defaults to truncation): balreal, then modred of the states
/// order..n-1 of the balanced model. Both methods satisfy the a priori bound
/// ‖G - Gᵣ‖∞ <= 2·(σᵣ₊₁ + ... + σₙ) (Glover 1984; Enns 1984; Liu and Anderson 1989 for MatchDC),
/// and Truncate keeps balancedness. Truncate needs only the leading `order` Hankel singular
/// values to be nonzero (a non-minimal model may be truncated); MatchDC needs balreal. Throws
/// ValueError for order < 0 or > n, and as balreal (StructureError: unstable; MatchDC: not
/// minimal; Truncate: σ_order = 0).
StateSpace balred(const StateSpace& sys, int order, StateElimination method = StateElimination::MatchDC);

}  // namespace ctl
