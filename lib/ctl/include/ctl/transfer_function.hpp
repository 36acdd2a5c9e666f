#pragma once
/// \file transfer_function.hpp
/// Single-input single-output transfer functions G(s) = num(s)/den(s) (3-8), block-diagram
/// algebra (3-11), realizations (3-17), (3-20) and partial fractions (the inverse Laplace
/// transform of 演習3-2).
#include <Eigen/Core>
#include <complex>
#include <vector>

#include "ctl/state_space.hpp"

namespace ctl {

/// G(s) = num(s)/den(s), coefficients in descending powers (MATLAB order). Ts = 0: continuous;
/// Ts > 0: discrete G(z). The constructor function tf() normalizes so that den is monic and
/// neither has leading zeros.
struct TransferFunction {
  Eigen::VectorXd num, den;
  double Ts = 0.0;

  /// G evaluated at a complex point s (MATLAB `evalfr`), num(s)/den(s) by Horner's rule; at a
  /// pole the IEEE quotient (Inf or NaN) is returned, nothing is thrown.
  std::complex<double> operator()(std::complex<double> s) const;
  /// Degree of the denominator (the order of the system).
  int order() const;
  /// deg num <= deg den.
  bool is_proper() const;
  /// deg num < deg den.
  bool is_strictly_proper() const;
};

/// Builds G = num/den, MATLAB's `tf(num, den)`: drops leading zeros, makes den monic.
/// Throws DimensionError for empty vectors, ValueError for NaN/Inf, a zero denominator or Ts < 0.
/// Improper G (deg num > deg den) is allowed here (s, a differentiator, is in 演習6-4) but is
/// rejected by the functions that need properness (tf2ss, step, margin...).
TransferFunction tf(const Eigen::VectorXd& num, const Eigen::VectorXd& den);
TransferFunction tf(const Eigen::VectorXd& num, const Eigen::VectorXd& den, double Ts);

/// Series connection G2·G1 (MATLAB `series`): (n2·n1)/(d2·d1) by conv, no cancellation (use
/// minreal). Every TransferFunction argument of this and the following functions is validated
/// as by tf() (messages name e.g. "G1.den"); throws ValueError when the sample times differ.
TransferFunction series(const TransferFunction& G1, const TransferFunction& G2);
/// Parallel connection G1 + G2 (MATLAB `parallel`): (n1·d2 + n2·d1)/(d1·d2). Leading numerator
/// coefficients that cancel to rounding level (|c| <= 64·eps·(|a| + |b|) for c = a + b) are
/// dropped, so G - G is exactly 0. Throws ValueError when the sample times differ.
TransferFunction parallel(const TransferFunction& G1, const TransferFunction& G2);
/// Closed loop of (3-11): G/(1 + HG) for sign = -1 (negative feedback, the default),
/// G/(1 - HG) for sign = +1, computed as nG·dH/(dG·dH - sign·nG·nH). Improper factors are
/// allowed (a PID controller times a strictly proper plant, 演習6-3). Throws ValueError for
/// another sign, different sample times, or an algebraic (ill-posed) loop with 1 ± HG(∞) = 0,
/// detected as the leading denominator terms cancelling to rounding level.
TransferFunction feedback(const TransferFunction& G, const TransferFunction& H, int sign = -1);

/// Cancels common pole-zero pairs (|zᵢ - pⱼ| <= tol·max(1,|pⱼ|)), MATLAB's `minreal`.
/// Zeros and poles come from roots(); candidate pairs are accepted greedily by increasing
/// distance (a conjugate pair has equal distances and cancels as a pair, so the coefficients stay
/// real; roots at 0 cancel too), and G is rebuilt as k·∏(s - zᵢ)/∏(s - pⱼ) over the survivors with
/// the same leading gain k. When nothing cancels G is returned unchanged. Throws ValueError for
/// tol < 0 or NaN.
TransferFunction minreal(const TransferFunction& G, double tol = 1e-6);

/// Steady-state gain G(0) (G(1) for discrete), used with the final-value theorem in (6-4),
/// (6-8)-(6-10). Exact common factors s (or z - 1) are divided out first; ±Inf when G still has a
/// pole at s = 0 (z = 1).
double dcgain(const TransferFunction& G);

/// Partial fractions of num/den, MATLAB's `residue`:
///   num/den = Σᵢ residues[i] / (s - poles[i])^powers[i] + direct(s).
/// Algorithm: direct = quotient of num by den (deconv), then the roots of den (roots()) are
/// clustered by single linkage within 1e-3·max(1,|p|) (MATLAB's mpoles tolerance: a root of
/// multiplicity m is perturbed by about eps^(1/m)) and each cluster is replaced by its mean (the
/// sum of a root cluster is well conditioned). For a cluster p of multiplicity m,
/// den = (s-p)^m q(s); the Taylor coefficients of q at p are formed from its linear factors
/// (the deflated polynomial, never expanded), those of num by repeated Horner, and the series
/// quotient num/q = Σ cⱼ(s-p)ʲ gives the residue of power k as c_{m-k} (the derivative formula
/// r_k = (num/q)^{(m-k)}(p)/(m-k)!). Poles are listed by decreasing |p| (then decreasing Im p),
/// each cluster once per power 1..m; a cluster within 1e-3 of the real axis is reported exactly
/// real with real residues. Poles closer than the cluster tolerance are merged, as in MATLAB.
/// The inverse Laplace transform follows term by term:
///   r/(s-p)^k  ⟷  r·t^(k-1)·e^(pt)/(k-1)!.
/// Throws as tf() does for num and den (DimensionError empty, ValueError NaN/Inf or den = 0).
struct Residue {
  Eigen::VectorXcd residues;
  Eigen::VectorXcd poles;
  std::vector<int> powers;
  Eigen::VectorXd direct;  ///< polynomial part (empty when strictly proper)
};
Residue residue(const Eigen::VectorXd& num, const Eigen::VectorXd& den);

/// Inverse Laplace transform of a (strictly) proper G at times t, through residue():
/// g(t) = Re Σ rᵢ t^(kᵢ-1) e^(pᵢt)/(kᵢ-1)! (演習3-2). Throws ValueError for a nonzero direct part
/// (a Dirac impulse, not representable), t < 0, NaN/Inf or a power < 1; DimensionError when
/// residues, poles and powers differ in length.
Eigen::VectorXd impulse_from_residues(const Residue& r, const Eigen::VectorXd& t);

/// Realisation of a proper G in the controllable canonical form (7-7), (3-17): the companion A
/// with last row -a₀ ... -aₙ₋₁, B = eₙ, C = (b₀ - a₀d ... bₙ₋₁ - aₙ₋₁d), D = d = G(∞), where
/// G = (bₙsⁿ + ... + b₀)/(sⁿ + aₙ₋₁sⁿ⁻¹ + ... + a₀) after normalization. For c/(s² + as + b) this
/// is A = [0 1; -b -a], B = [0; 1], C = [c 0]; the lecture's (3-17) puts c into B instead (same G).
/// A constant G gives a model with no states (A 0x0, B 0x1, C 1x0, D = G). Ts is carried over.
/// Throws ValueError for improper G (and as tf() for invalid num/den).
StateSpace tf2ss(const TransferFunction& G);

/// Transfer function from input `input` to output `output` of sys (3-20):
/// G(s) = C(sI - A)⁻¹B + D = [det(sI - A + α·bc) - det(sI - A)]/(α·det(sI - A)) + d, with
/// b = B(:, input), c = C(output, :), d = D(output, input): the rank-one determinant identity
/// (MATLAB's ss2tf uses it with α = 1). Both characteristic polynomials come from eigenvalues
/// (balanced QR); α = ‖A‖₁/‖bc‖₁ balances the two terms so that the numerator does not drown in
/// the rounding of the larger one when B or C is badly scaled. Leading numerator coefficients
/// below 100·n·eps times their natural size (from ∏(s + |λᵢ|)) are set to zero, so (3-17) gives
/// c/(s² + as + b) exactly (演習3-4). Not minimal: uncontrollable/unobservable modes stay as
/// common factors (use minreal). A model with no states (a static gain) gives the constant
/// D(output, input). Throws DimensionError for an index out of range (a model with no inputs or
/// no outputs has no channel) or inconsistent sizes, ValueError for NaN/Inf.
TransferFunction ss2tf(const StateSpace& sys, int input = 0, int output = 0);

}  // namespace ctl
