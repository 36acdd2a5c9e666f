#pragma once
/// \file modal_form.hpp
/// The real modal (block-diagonal) form of a state-space model (python-control `modal_form`,
/// MATLAB `canon(sys, 'modal')`): one state per real pole, a 2 x 2 block [σ ω; -ω σ] per complex
/// pair σ ± jω, so that the modes of chapter 4's e^{At} decouple.
#include "ctl/state_space.hpp"

namespace ctl {

/// x̃ = T x with Ã = T A T⁻¹ = diag(λ₁, ..., [σ ω; -ω σ], ...), B̃ = T B, C̃ = C T⁻¹, D, Ts kept.
/// The blocks follow ctl::pole's order (by real part, then imaginary part; a pair once, with
/// ω > 0). Method: the eigenvectors of A (Eigen::EigenSolver, Hessenberg QR); T⁻¹ has columns v
/// for a real λ and (Re v, Im v) for λ = σ + jω, each scaled to unit 2-norm; T is obtained from T⁻¹
/// by an LU solve. A defective A (a Jordan block: repeated poles with too few eigenvectors) has no
/// modal form: StructureError when the reciprocal condition of T⁻¹ falls below 1e-12. Throws as
/// check::model for a malformed sys, ConvergenceError if the QR iteration fails.
CanonicalForm modal_form(const StateSpace& sys);

}  // namespace ctl
