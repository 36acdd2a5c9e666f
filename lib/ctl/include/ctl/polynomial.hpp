#pragma once
/// \file polynomial.hpp
/// Polynomials as coefficient vectors in descending powers, MATLAB's order:
/// p = [p0 p1 ... pn] means p0·sⁿ + p1·sⁿ⁻¹ + ... + pn.
#include <Eigen/Core>
#include <complex>
#include <vector>

namespace ctl {

/// Roots of p (descending coefficients) as the eigenvalues of its companion matrix
/// (Eigen::EigenSolver after balancing), MATLAB's `roots`, in the order of sort_roots. Leading
/// zeros are dropped; trailing zeros give exact roots at 0. Throws DimensionError for an empty p,
/// ValueError for NaN/Inf or an all-zero p.
Eigen::VectorXcd roots(const Eigen::VectorXd& p);

/// The order of every root set the library returns (roots, pole, zero, closed-loop poles of
/// continuous-time designs): ascending real part, then ascending imaginary part.
Eigen::VectorXcd sort_roots(Eigen::VectorXcd r);

/// Monic polynomial with the given roots, MATLAB's `poly(r)`: ∏(s - rᵢ). Complex roots must come
/// in conjugate pairs (checked to 1e-8 relative); the imaginary rounding residue is dropped.
/// Throws ValueError otherwise.
Eigen::VectorXd poly(const Eigen::VectorXcd& r);

/// Characteristic polynomial det(sI - A) of a square matrix, from its eigenvalues (4-15).
Eigen::VectorXd charpoly(const Eigen::MatrixXd& A);

/// p(s) by Horner's rule, real or complex argument. Throws DimensionError for an empty p,
/// ValueError for NaN/Inf in p or s.
std::complex<double> polyval(const Eigen::VectorXd& p, std::complex<double> s);
double polyval(const Eigen::VectorXd& p, double s);

/// Product of two polynomials (MATLAB `conv`). Throws DimensionError for an empty a or b,
/// ValueError for NaN/Inf (so do deconv, polyder and polyadd).
Eigen::VectorXd conv(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

/// Quotient and remainder of a / b, MATLAB `deconv`: a = conv(b, q) + r. Throws ValueError when b
/// is zero.
struct PolyDivision {
  Eigen::VectorXd quotient;
  Eigen::VectorXd remainder;
};
PolyDivision deconv(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

/// Derivative dp/ds (MATLAB `polyder`).
Eigen::VectorXd polyder(const Eigen::VectorXd& p);

/// Sum a + b, aligned at the constant term.
Eigen::VectorXd polyadd(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

/// p with leading (highest-power) zeros removed; [0] stays [0]. |pᵢ| <= tol counts as zero.
/// Throws ValueError for tol < 0 or not finite.
Eigen::VectorXd trim_leading_zeros(const Eigen::VectorXd& p, double tol = 0.0);

/// Degree of p after trimming exact leading zeros (-1 for the zero polynomial). Throws
/// ValueError for NaN/Inf.
int degree(const Eigen::VectorXd& p);

/// The Routh array of a characteristic polynomial and what it says (5-3).
/// Special cases handled as the textbooks do: a zero first element in a row that is not all zero
/// is replaced by ε → 0⁺ (reported as ε = 1e-9·max|row entries|; sign changes are then counted
/// with that small positive ε, which is the limit for the usual cases); an all-zero row is
/// replaced by the coefficients of the derivative of the auxiliary polynomial A(s) formed from
/// the row above. A(s) divides p and its roots are symmetric about the origin, so with
/// c = sign changes from the auxiliary row downward (the RHP roots of A) the roots of p on the
/// imaginary axis (including s = 0) number deg A - 2c.
/// Entries that cancel to rounding level (|x| <= 1e3·eps·(|t₁| + |t₂|)/|r₀| in the recurrence
/// x = (t₁ - t₂)/r₀) count as exact zeros.
struct RouthTable {
  std::vector<std::vector<double>> rows;  ///< row k holds the s^(n-k) row of the array (after the replacements)
  std::vector<double> first_column;
  int sign_changes = 0;        ///< number of roots with positive real part
  int imaginary_axis_roots = 0; ///< roots on the imaginary axis (from the auxiliary polynomial)
  bool epsilon_used = false;    ///< a zero first element was replaced by ε
  double epsilon = 0.0;         ///< the first ε used (0 when none)
  bool zero_row = false;        ///< an all-zero row was met (auxiliary polynomial used)
  Eigen::VectorXd auxiliary;    ///< the first auxiliary polynomial A(s), descending powers (empty when none)
  bool stable = false;          ///< all roots in the open left half plane (no sign change, no special case)
};

/// One root of multiplicity k, as computed: an eigenvalue solver scatters a k-fold root into k
/// values about eps^(1/k)·scale apart (a Jordan block of size k); their mean is accurate to
/// rounding level (the centroid of a cluster is well conditioned).
struct RootCluster {
  std::complex<double> value;  ///< the mean of the cluster's members
  int multiplicity = 1;        ///< how many computed roots it holds
  double spread = 0.0;         ///< the largest distance of a member from the mean
};

/// Groups computed roots r (e.g. of roots() or pole()) that lie within tol·max(1, |rᵢ|) of each
/// other, transitively (single linkage), each group as its mean, sorted by real then imaginary
/// part. The default tol = 1e-4 separates the distinct roots of the lecture's examples and
/// catches double and triple roots (scatter eps^(1/2) ≈ 1.5e-8, eps^(1/3) ≈ 6e-6 times the
/// scale). Throws ValueError for NaN/Inf in r or a tol that is not finite and > 0.
std::vector<RootCluster> cluster_roots(const Eigen::VectorXcd& r, double tol = 1e-4);

/// Routh-Hurwitz table of p (descending coefficients, p0 != 0 after trimming), with the
/// special cases above. A degree-0 p gives a one-row table and stable = true (no roots).
/// Throws DimensionError for an empty p, ValueError for NaN/Inf or a zero polynomial.
RouthTable routh(const Eigen::VectorXd& p);

}  // namespace ctl
