#include "ctl/expm.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "balancing.hpp"
#include "checks.hpp"
#include "ctl/errors.hpp"
#include "ctl/linalg.hpp"

// e^A of (4-2)/(4-3) by the scaling and squaring algorithm of Al-Mohy and Higham, "A new scaling
// and squaring algorithm for the matrix exponential", SIAM J. Matrix Anal. Appl. 31(3) 970-989,
// 2009 (Algorithm 5.1; referred to below as [AH09]).
//
// Norms of powers ‖A^k‖₁ (the d_k of [AH09] §4): computed exactly for n ≤ kExactNormMaxN, where a
// product of two n×n matrices is cheaper than the estimator's bookkeeping, and estimated above it
// by the block 1-norm estimator of Higham and Tisseur, "A block algorithm for matrix 1-norm
// estimation", SIAM J. Matrix Anal. Appl. 21(4), 2000 (Algorithm 2.4, t = 2 columns), applied to
// the power as a product of the already formed A², A⁴, A⁶, so that it costs O(n²) per step.

namespace ctl {

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr Index kExactNormMaxN = 32;
constexpr double kUnitRoundoff = 0x1p-53;  // u = 2^-53

// θ_m of [AH09] Table 3.1 (θ13 = 4.25 as in its Algorithm 5.1).
constexpr double kTheta3 = 1.495585217958292e-2;
constexpr double kTheta5 = 2.539398330063230e-1;
constexpr double kTheta7 = 9.504178996162932e-1;
constexpr double kTheta9 = 2.097847961257068e0;
constexpr double kTheta13 = 4.25;

// Coefficients b_0..b_m of the numerator p_m(x) = Σ b_j x^j of the [m/m] Padé approximant of
// e^x; the denominator is q_m(x) = p_m(-x) (Higham 2005, eq. (2.1)).
constexpr std::array<double, 4> kB3 = {120., 60., 12., 1.};
constexpr std::array<double, 6> kB5 = {30240., 15120., 3360., 420., 30., 1.};
constexpr std::array<double, 8> kB7 = {17297280., 8648640., 1995840., 277200., 25200., 1512., 56., 1.};
constexpr std::array<double, 10> kB9 = {17643225600., 8821612800., 2075673600., 302702400., 30270240.,
                                        2162160.,     110880.,     3960.,       90.,        1.};
constexpr std::array<double, 14> kB13 = {64764752532480000., 32382376266240000., 7771770303897600.,
                                         1187353796428800.,  129060195264000.,   10559470521600.,
                                         670442572800.,      33522128640.,       1323241920.,
                                         40840800.,          960960.,            16380.,
                                         182.,               1.};

// ---------------------------------------------------------------------------------------------
// 1-norm of a product of matrices F[0]·F[1]·…·F[k-1] (all n×n).

// Y = F[0]·…·F[k-1]·X, applied right to left.
MatrixXd apply_product(const std::vector<const MatrixXd*>& F, const MatrixXd& X) {
  MatrixXd Y = X;
  MatrixXd T(X.rows(), X.cols());
  for (auto it = F.rbegin(); it != F.rend(); ++it) {
    T.noalias() = (**it) * Y;
    Y.swap(T);
  }
  return Y;
}

// Z = (F[0]·…·F[k-1])ᵀ·S = F[k-1]ᵀ·…·F[0]ᵀ·S, applied right to left.
MatrixXd apply_product_transpose(const std::vector<const MatrixXd*>& F, const MatrixXd& S) {
  MatrixXd Z = S;
  MatrixXd T(S.rows(), S.cols());
  for (const MatrixXd* f : F) {
    T.noalias() = f->transpose() * Z;
    Z.swap(T);
  }
  return Z;
}

// Columns u, v of ±1 entries are parallel when |uᵀv| = n.
bool parallel(const VectorXd& u, const VectorXd& v) {
  return std::abs(u.dot(v)) == static_cast<double>(u.size());
}

// Higham-Tisseur block 1-norm estimator (Algorithm 2.4, t = 2, itmax = 5) of ‖F[0]·…·F[k-1]‖₁.
// A lower bound, usually exact; deterministic (fixed seed for the random ±1 columns).
double normest1_product(const std::vector<const MatrixXd*>& F) {
  constexpr int t = 2;
  constexpr int itmax = 5;
  const Index n = F.front()->rows();
  std::mt19937_64 rng(0x5eed);
  auto random_sign = [&rng]() { return (rng() >> 63) ? 1.0 : -1.0; };

  // Starting block: first column all ones, the second random ±1 not parallel to it; scaled by 1/n.
  MatrixXd X = MatrixXd::Ones(n, t);
  for (int attempt = 0; attempt < 100; ++attempt) {
    for (Index i = 0; i < n; ++i) X(i, 1) = random_sign();
    if (!parallel(X.col(0), X.col(1))) break;
  }
  X /= static_cast<double>(n);

  std::vector<char> in_history(static_cast<std::size_t>(n), 0);
  std::vector<Index> ind(static_cast<std::size_t>(n), 0);
  std::vector<Index> ind_col(t, 0);  // X(:, j) = e_{ind_col[j]} from the second iteration on
  Index ind_best = 0;
  double est_old = 0.0;
  MatrixXd S = MatrixXd::Zero(n, t);
  MatrixXd S_old = S;

  for (int k = 1;; ++k) {
    const MatrixXd Y = apply_product(F, X);
    const VectorXd colnorms = Y.cwiseAbs().colwise().sum().transpose();
    Index jbest = 0;
    const double est = colnorms.maxCoeff(&jbest);
    if (k >= 2 && est <= est_old) return est_old;
    if (est > est_old || k == 2) ind_best = ind_col[static_cast<std::size_t>(jbest)];
    est_old = est;
    if (k > itmax) return est;
    S_old = S;
    S = Y.unaryExpr([](double y) { return y >= 0 ? 1.0 : -1.0; });

    // (2) stop when every column of S is parallel to a column of S_old.
    bool all_parallel = true;
    for (int j = 0; j < t && all_parallel; ++j) {
      bool found = false;
      for (int l = 0; l < t && !found; ++l) found = parallel(S.col(j), S_old.col(l));
      all_parallel = found;
    }
    if (k >= 2 && all_parallel) return est;
    // No column of S parallel to another column of S or of S_old: resample it.
    for (int j = 0; j < t; ++j) {
      for (int attempt = 0; attempt < 100; ++attempt) {
        bool clash = false;
        for (int l = 0; l < j && !clash; ++l) clash = parallel(S.col(j), S.col(l));
        for (int l = 0; l < t && !clash && k >= 2; ++l) clash = parallel(S.col(j), S_old.col(l));
        if (!clash) break;
        for (Index i = 0; i < n; ++i) S(i, j) = random_sign();
      }
    }

    // (3) Z = Aᵀ S; h_i = ‖Z(i,:)‖_∞.
    const MatrixXd Z = apply_product_transpose(F, S);
    const VectorXd h = Z.cwiseAbs().rowwise().maxCoeff();
    // (4)
    if (k >= 2 && h.maxCoeff() == h(ind_best)) return est;
    for (Index i = 0; i < n; ++i) ind[static_cast<std::size_t>(i)] = i;
    std::stable_sort(ind.begin(), ind.end(), [&h](Index a, Index b) { return h(a) > h(b); });
    bool all_seen = true;
    for (int j = 0; j < t; ++j) all_seen = all_seen && in_history[static_cast<std::size_t>(ind[j])];
    if (all_seen) return est;
    int filled = 0;
    for (Index i = 0; i < n && filled < t; ++i) {
      const Index idx = ind[static_cast<std::size_t>(i)];
      if (in_history[static_cast<std::size_t>(idx)]) continue;
      ind_col[static_cast<std::size_t>(filled++)] = idx;
    }
    if (filled < t) return est;  // every unit vector has been tried
    X.setZero();
    for (int j = 0; j < t; ++j) {
      X(ind_col[static_cast<std::size_t>(j)], j) = 1.0;
      in_history[static_cast<std::size_t>(ind_col[static_cast<std::size_t>(j)])] = 1;
    }
  }
}

// ‖B^p‖₁ for an entrywise nonnegative B, exactly, by p products with a vector: ‖B^p‖₁ is the
// largest entry of (Bᵀ)^p·1.
double norm1_power_nonnegative(const MatrixXd& B, int p) {
  VectorXd v = VectorXd::Ones(B.rows());
  VectorXd w(B.rows());
  for (int i = 0; i < p; ++i) {
    w.noalias() = B.transpose() * v;
    v.swap(w);
  }
  return v.maxCoeff();
}

// ell(A, m) of [AH09] (eq. (5.1) and Algorithm 5.1): the number of extra squarings that bring the
// a-priori bound of the relative backward error of r_m below u, from
// α = |c_{2m+1}| ‖ |A|^{2m+1} ‖₁ / ‖A‖₁ with 1/|c_{2m+1}| = (2m)!(2m+1)!/(m!)².
int ell(const MatrixXd& A, int m) {
  const double normA = norm1(A);
  if (normA == 0.0) return 0;
  const double power_norm = norm1_power_nonnegative(A.cwiseAbs(), 2 * m + 1);
  if (power_norm == 0.0) return 0;
  double c_recip = 1.0;  // (2m)!(2m+1)!/(m!)^2 = (2m+1)! · binom(2m, m)
  for (int j = 1; j <= 2 * m + 1; ++j) c_recip *= j;
  for (int j = 1; j <= m; ++j) c_recip *= static_cast<double>(m + j) / j;
  const double alpha = power_norm / (normA * c_recip);
  const double value = std::ceil(std::log2(alpha / kUnitRoundoff) / (2.0 * m));
  return value > 0 ? static_cast<int>(value) : 0;
}

// Powers of A and their 1-norms d_k = ‖A^k‖₁^{1/k}, formed on demand ([AH09] Algorithm 5.1 only
// forms the powers it needs for the degree it settles on).
class Powers {
 public:
  explicit Powers(const MatrixXd& A) : A_(A), exact_(A.rows() <= kExactNormMaxN) {
    A2_.noalias() = A_ * A_;
  }
  const MatrixXd& A() const { return A_; }
  const MatrixXd& A2() const { return A2_; }
  const MatrixXd& A4() {
    if (A4_.size() == 0) A4_.noalias() = A2_ * A2_;
    return A4_;
  }
  const MatrixXd& A6() {
    if (A6_.size() == 0) A6_.noalias() = A4() * A2_;
    return A6_;
  }
  const MatrixXd& A8() {
    if (A8_.size() == 0) A8_.noalias() = A4() * A4();
    return A8_;
  }
  // "Tight" values use the formed power, "loose" ones an estimate (or the exact norm when cheap).
  double d4_tight() { return std::pow(norm1(A4()), 1.0 / 4); }
  double d6_tight() { return std::pow(norm1(A6()), 1.0 / 6); }
  double d4_loose() { return (exact_ || A4_.size() != 0) ? d4_tight() : root(estimate({&A2_, &A2_}), 4); }
  double d6_loose() {
    if (exact_ || A6_.size() != 0) return d6_tight();
    if (A4_.size() != 0) return root(estimate({&A4_, &A2_}), 6);
    return root(estimate({&A2_, &A2_, &A2_}), 6);
  }
  double d8_loose() {
    if (exact_ || A8_.size() != 0) return root(norm1(A8()), 8);
    return root(estimate({&A4(), &A4()}), 8);
  }
  double d10_loose() {
    if (exact_) {
      MatrixXd A10;
      A10.noalias() = A4() * A6();
      return std::pow(norm1(A10), 1.0 / 10);
    }
    return root(estimate({&A4(), &A6()}), 10);
  }

 private:
  static double root(double x, int k) { return std::pow(x, 1.0 / k); }
  static double estimate(std::vector<const MatrixXd*> F) { return normest1_product(F); }

  const MatrixXd& A_;
  bool exact_;
  MatrixXd A2_, A4_, A6_, A8_;
};

// U (odd part) and V (even part) of the Padé approximant: p_m(A) = V + U, q_m(A) = V - U.
struct PadeParts {
  MatrixXd U, V;
};

// Degrees 3, 5, 7, 9 (Higham 2005, eq. (2.3)): U = A Σ b_{2j+1} A^{2j}, V = Σ b_{2j} A^{2j}.
template <std::size_t N>
PadeParts pade_low(Powers& P, const std::array<double, N>& b) {
  const Index n = P.A().rows();
  const int m = static_cast<int>(N) - 1;
  MatrixXd odd = b[3] * P.A2();
  MatrixXd even = b[2] * P.A2();
  if (m >= 5) {
    odd += b[5] * P.A4();
    even += b[4] * P.A4();
  }
  if (m >= 7) {
    odd += b[7] * P.A6();
    even += b[6] * P.A6();
  }
  if (m >= 9) {
    odd += b[9] * P.A8();
    even += b[8] * P.A8();
  }
  odd.diagonal().array() += b[1];
  even.diagonal().array() += b[0];
  PadeParts out;
  out.U.resize(n, n);
  out.U.noalias() = P.A() * odd;
  out.V = std::move(even);
  return out;
}

// Degree 13 for 2^-s A (Higham 2005, eq. (2.5)); the scaling 2^-ks of A^k is folded into the
// coefficients, which is exact (powers of two).
PadeParts pade13_scaled(Powers& P, int s) {
  const auto& b = kB13;
  const double c1 = std::ldexp(1.0, -s), c2 = std::ldexp(1.0, -2 * s), c4 = std::ldexp(1.0, -4 * s),
               c6 = std::ldexp(1.0, -6 * s);
  const MatrixXd& A = P.A();
  const MatrixXd& A2 = P.A2();
  const MatrixXd& A4 = P.A4();
  const MatrixXd& A6 = P.A6();
  const Index n = A.rows();
  PadeParts out;
  MatrixXd W(n, n), T(n, n);
  // U = A [A6 (b13 A6 + b11 A4 + b9 A2) + b7 A6 + b5 A4 + b3 A2 + b1 I]   (all scaled)
  W = (c6 * c6 * b[13]) * A6 + (c6 * c4 * b[11]) * A4 + (c6 * c2 * b[9]) * A2;
  T.noalias() = A6 * W;
  T += (c6 * b[7]) * A6 + (c4 * b[5]) * A4 + (c2 * b[3]) * A2;
  T.diagonal().array() += b[1];
  out.U.resize(n, n);
  out.U.noalias() = (c1 * A) * T;
  // V = A6 (b12 A6 + b10 A4 + b8 A2) + b6 A6 + b4 A4 + b2 A2 + b0 I
  W = (c6 * c6 * b[12]) * A6 + (c6 * c4 * b[10]) * A4 + (c6 * c2 * b[8]) * A2;
  out.V.resize(n, n);
  out.V.noalias() = A6 * W;
  out.V += (c6 * b[6]) * A6 + (c4 * b[4]) * A4 + (c2 * b[2]) * A2;
  out.V.diagonal().array() += b[0];
  return out;
}

// Solve U X = Y in place for upper triangular U (the upper part of LU) with Eigen's blocked
// triangular solver, but through U = D Ũ, D = diag(U): the rows of Y and of U are divided by
// u_ii first and the unit triangular Ũ is solved. Eigen's solver multiplies by a rounded 1/u_ii;
// dividing keeps exact rows exact (a zero row of A, an absorbing state of a Markov generator,
// must give a unit row of e^A, which 2^s squarings would otherwise spoil by 2^s·u).
void solve_upper_by_division(MatrixXd& LU, MatrixXd& Y) {
  const Index n = LU.rows();
  for (Index i = 0; i < n; ++i) {
    const double d = LU(i, i);
    Y.row(i) /= d;
    LU.row(i).tail(n - i - 1) /= d;
  }
  LU.triangularView<Eigen::UnitUpper>().solveInPlace(Y);
}

// r_m = q_m^{-1} p_m: solve (V - U) R = V + U by LU with partial pivoting (a triangular solve for
// upper triangular input, where V - U is upper triangular too).
MatrixXd solve_pade(PadeParts& parts, bool upper_triangular) {
  MatrixXd Q = parts.V - parts.U;
  parts.V += parts.U;  // P = V + U, in place
  if (upper_triangular) {
    solve_upper_by_division(Q, parts.V);
    return std::move(parts.V);
  }
  Eigen::PartialPivLU<MatrixXd> lu(Q);
  MatrixXd LU = lu.matrixLU();
  MatrixXd R = lu.permutationP() * parts.V;
  LU.triangularView<Eigen::UnitLower>().solveInPlace(R);
  solve_upper_by_division(LU, R);
  return R;
}

// e^A for a 2x2 A = [a b; c d] in closed form (used by SciPy since 1.9 as well): with
// τ = (a+d)/2, p = (a-d)/2 and μ² = p² + bc, Cayley-Hamilton gives (A - τI)² = μ² I, so
// e^A = e^τ [cosh μ · I + (sinh μ / μ)(A - τI)]. μ² is formed with fma so that the cancellation
// p² ≈ -bc costs no more than the data's own rounding (Kahan's discriminant); for real μ ≥ 1 the
// diagonal is written as ((μ ± p) e^{τ+μ} + (μ ∓ p) e^{τ-μ}) / 2μ with μ - |p| = bc / (μ + |p|),
// free of cancellation and of the overflow of e^τ cosh μ (SciPy issue 19584).
MatrixXd expm_2x2(const MatrixXd& A) {
  const double a = A(0, 0), b = A(0, 1), c = A(1, 0), d = A(1, 1);
  const double tau = 0.5 * a + 0.5 * d, p = 0.5 * a - 0.5 * d;
  const double bc = b * c, pp = p * p;
  const double z = (pp + bc) + (std::fma(p, p, -pp) + std::fma(b, c, -bc));  // μ²
  MatrixXd E(2, 2);
  if (z >= 1.0) {
    const double mu = std::sqrt(z);
    const double big = mu + std::abs(p), small = bc / big;  // μ + |p|, μ - |p|
    const double ep = std::exp(tau + mu), em = std::exp(tau - mu);
    const double plus = p >= 0 ? big : small, minus = p >= 0 ? small : big;  // μ + p, μ - p
    E(0, 0) = (plus * ep + minus * em) / (2 * mu);
    E(1, 1) = (minus * ep + plus * em) / (2 * mu);
    const double sh = (ep - em) / (2 * mu);  // e^τ sinh μ / μ
    E(0, 1) = sh * b;
    E(1, 0) = sh * c;
    return E;
  }
  double ch, sh;  // e^τ cosh μ and e^τ sinh μ / μ (cos and sin ν / ν for μ = iν)
  const double et = std::exp(tau);
  if (z >= 0) {
    const double mu = std::sqrt(z);
    ch = et * std::cosh(mu);
    sh = mu == 0.0 ? et : et * (std::sinh(mu) / mu);
  } else {
    const double nu = std::sqrt(-z);
    ch = et * std::cos(nu);
    sh = et * (std::sin(nu) / nu);
  }
  E(0, 0) = ch + sh * p;
  E(1, 1) = ch - sh * p;
  E(0, 1) = sh * b;
  E(1, 0) = sh * c;
  return E;
}

// (e^{λ2} - e^{λ1}) / (λ2 - λ1) · t12, the (1,2) entry of exp([λ1 t12; 0 λ2]) (Higham, Functions
// of Matrices, 2008, eq. (10.42)), written as e^{λmax} · expm1(δ)/δ with δ = λmin - λmax ≤ 0: no
// cancellation for close eigenvalues (expm1) and no overflow of sinh for distant ones.
double exp_superdiagonal(double lambda1, double lambda2, double t12) {
  const double lmax = std::max(lambda1, lambda2);
  const double delta = std::min(lambda1, lambda2) - lmax;
  const double phi = delta == 0.0 ? 1.0 : std::expm1(delta) / delta;
  return t12 * std::exp(lmax) * phi;
}

// Replace the diagonal and first superdiagonal of X ≈ exp(2^-i T) by their exact values
// ([AH09] Code Fragment 2.1).
void fix_triangular(MatrixXd& X, const MatrixXd& T, int i) {
  const Index n = T.rows();
  const double scale = std::ldexp(1.0, -i);
  for (Index k = 0; k < n; ++k) X(k, k) = std::exp(scale * T(k, k));
  for (Index k = 0; k + 1 < n; ++k)
    X(k, k + 1) = exp_superdiagonal(scale * T(k, k), scale * T(k + 1, k + 1), scale * T(k, k + 1));
}

// [AH09] Algorithm 5.1 for a square, finite A; upper_triangular selects Code Fragment 2.1.
MatrixXd expm_al_mohy_higham(const MatrixXd& A, bool upper_triangular) {
  Powers P(A);
  auto finish = [&](PadeParts parts) {
    MatrixXd X = solve_pade(parts, upper_triangular);
    if (upper_triangular) fix_triangular(X, A, 0);
    return X;
  };

  const double eta1 = std::max(P.d4_loose(), P.d6_loose());
  if (eta1 <= kTheta3 && ell(A, 3) == 0) return finish(pade_low(P, kB3));
  const double eta2 = std::max(P.d4_tight(), P.d6_loose());
  if (eta2 <= kTheta5 && ell(A, 5) == 0) return finish(pade_low(P, kB5));
  const double eta3 = std::max(P.d6_tight(), P.d8_loose());
  if (eta3 <= kTheta7 && ell(A, 7) == 0) return finish(pade_low(P, kB7));
  if (eta3 <= kTheta9 && ell(A, 9) == 0) return finish(pade_low(P, kB9));

  // Degree 13 with the smallest s such that 2^-s η5 ≤ θ13, then the correction ell(2^-s A, 13).
  const double eta4 = std::max(P.d8_loose(), P.d10_loose());
  const double eta5 = std::min(eta3, eta4);
  int s = eta5 == 0.0 ? 0 : std::max(0, static_cast<int>(std::ceil(std::log2(eta5 / kTheta13))));
  s += ell(std::ldexp(1.0, -s) * A, 13);

  PadeParts parts = pade13_scaled(P, s);
  MatrixXd X = solve_pade(parts, upper_triangular);
  MatrixXd T(X.rows(), X.cols());
  if (upper_triangular) fix_triangular(X, A, s);
  // X = r13(2^-s A)^(2^s) by repeated squaring (with the exact diagonal and superdiagonal of
  // exp(2^-i A) restored after each squaring for triangular A).
  for (int i = s - 1; i >= 0; --i) {
    T.noalias() = X * X;
    X.swap(T);
    if (upper_triangular) fix_triangular(X, A, i);
  }
  return X;
}

// e^A = D e^{D⁻¹AD} D⁻¹ with the exact power-of-2 balancing D⁻¹AD of xGEBAL, taken only when it
// reduces ‖A‖₁ (Higham, Functions of Matrices, 2008, §10.4.3: balancing can raise the norm and
// lower the accuracy, so the safeguard keeps the unbalanced A then). On entries of widely
// different scales (Moler's badly scaled 3x3, 1e-8 to 2e10) it lowers the number of squarings
// and the rounding they amplify. Triangular A stays triangular.
MatrixXd expm_balanced(const MatrixXd& A, bool upper_triangular) {
  MatrixXd Ab = A;
  MatrixXd no_inputs(A.rows(), 0), no_outputs(0, A.cols());
  const VectorXd d = detail::balance(Ab, no_inputs, no_outputs);
  if (!(norm1(Ab) < norm1(A))) return expm_al_mohy_higham(A, upper_triangular);
  MatrixXd E = expm_al_mohy_higham(Ab, upper_triangular);
  E = d.asDiagonal() * E * d.cwiseInverse().asDiagonal();  // exact: powers of 2
  return E;
}

template <typename Derived>
bool is_upper_triangular(const Eigen::MatrixBase<Derived>& A) {
  for (Index j = 0; j < A.cols(); ++j)
    for (Index i = j + 1; i < A.rows(); ++i)
      if (A(i, j) != 0.0) return false;
  return true;
}

}  // namespace

MatrixXd expm(const MatrixXd& A) {
  check::square("expm", "A", A);
  check::finite("expm", "A", A);
  const Index n = A.rows();
  // Exact special cases: 1x1, diagonal (includes the zero matrix).
  if (is_upper_triangular(A) && is_upper_triangular(A.transpose())) {
    MatrixXd E = MatrixXd::Zero(n, n);
    E.diagonal() = A.diagonal().array().exp().matrix();
    return E;
  }
  if (is_upper_triangular(A)) return expm_balanced(A, true);
  const MatrixXd At = A.transpose();
  if (is_upper_triangular(At)) return expm_balanced(At, true).transpose();  // e^{L} = (e^{Lᵀ})ᵀ
  if (n == 2) return expm_2x2(A);
  return expm_balanced(A, false);
}

MatrixXd expm_taylor(const MatrixXd& A, int order) {
  check::square("expm_taylor", "A", A);
  check::finite("expm_taylor", "A", A);
  if (order < 0)
    throw ValueError("expm_taylor: order must be >= 0 (got " + std::to_string(order) + ")");
  // (4-3): Σ_{k=0}^{order} A^k / k!, with the running term T_k = T_{k-1} A / k.
  const Index n = A.rows();
  MatrixXd sum = MatrixXd::Identity(n, n);
  MatrixXd term = MatrixXd::Identity(n, n);
  MatrixXd next(n, n);
  for (int k = 1; k <= order; ++k) {
    next.noalias() = term * A;
    term = next / static_cast<double>(k);
    sum += term;
  }
  return sum;
}

}  // namespace ctl
