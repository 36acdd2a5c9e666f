#pragma once
/// \file norms.hpp
/// System norms and the singular values of the frequency response: the H2 norm (the RMS response
/// to white noise), the H∞ norm (the peak gain over frequency) and MATLAB's `sigma`.
#include <Eigen/Core>

#include "ctl/state_space.hpp"
#include "ctl/transfer_function.hpp"

namespace ctl {

/// H2 norm (MATLAB `norm(sys)`, `norm(sys, 2)`): ‖G‖₂² = trace(C·Wc·C') with Wc the
/// controllability Gramian (ctl::gram, by lyap; the lecture's (7-5) Gramian), plus trace(D·D')
/// for a discrete model (dlyap). Inf for an unstable model (as MATLAB) and for a continuous one
/// with D ≠ 0; 0 for a model with no states and D = 0. Throws as check::model (malformed sys).
double h2norm(const StateSpace& sys);
/// h2norm of tf2ss(G). Throws ValueError for improper G (and as tf() for invalid G).
double h2norm(const TransferFunction& G);

/// H∞ (L∞) norm with the frequency of the peak (MATLAB `[ninf, fpeak] = norm(sys, Inf)`,
/// `hinfnorm`): sup over ω of σ_max(G(jω)) (discrete: G(e^{jωTs}), ω in [0, π/Ts]). For an
/// unstable model without poles on the axis this is the L∞ norm, as in MATLAB; poles on the
/// axis (unit circle) give Inf at that frequency.
struct HinfNorm {
  double value;  ///< the norm, σ_max(G(j·fpeak)): attained, within a relative tol of the supremum
  double fpeak;  ///< rad/s; Inf when the supremum is σ_max(D) approached as ω → ∞
};
/// Method: the two-step (quadratically convergent) algorithm of Bruinsma and Steinbuch (Systems &
/// Control Letters 14, 1990), after Boyd, Balakrishnan and Kabamba (1989): for γ above the lower
/// bound, the imaginary eigenvalues jω of the Hamiltonian
///   H(γ) = [A + B R⁻¹D'C, B R⁻¹B'; -C'(I + D R⁻¹D')C, -(A + B R⁻¹D'C)'], R = γ²I - D'D,
/// are the frequencies where σ(G(jω)) = γ; the lower bound becomes the largest σ_max at the
/// midpoints of the intervals they bound, until H((1 + 2·tol)·γ) has none. The start is the
/// largest σ_max at ω = 0, ∞ and the poles' natural frequencies. Discrete models go through the
/// bilinear map z = (1 + s)/(1 - s), which keeps the norm (z = e^{jθ} ⟺ s = j·tan(θ/2)). An
/// eigenvalue counts as imaginary when |Re λ| <= 1e-8·max(1, |λ|). Throws ValueError for
/// tol <= 0 or not finite (and as check::model for a malformed sys).
HinfNorm hinfnorm(const StateSpace& sys, double tol = 1e-10);
/// hinfnorm of tf2ss(G). Throws ValueError for improper G (and as hinfnorm(sys)).
HinfNorm hinfnorm(const TransferFunction& G, double tol = 1e-10);

/// Singular values of the frequency response (MATLAB `[sv, w] = sigma(sys, w)`): column k of sv
/// holds the min(outputs, inputs) singular values of G(jw(k)) (discrete: G(e^{jw(k)Ts})) in
/// decreasing order, computed by one complex LU solve (jωI - A)X = B and LAPACK zgesvd. At a pole
/// on the axis the column is +Inf. Throws ValueError for NaN/Inf or negative w (and as
/// check::model for a malformed sys).
struct SigmaData {
  Eigen::VectorXd w;
  Eigen::MatrixXd sv;
};
SigmaData sigma(const StateSpace& sys, const Eigen::VectorXd& w);

}  // namespace ctl
