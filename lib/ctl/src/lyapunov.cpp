// Lyapunov and Sylvester equations by the Bartels-Stewart method, and the Gramians built on them.
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "checks.hpp"
#include "ctl/errors.hpp"
#include "ctl/lyapunov.hpp"
#include "number_text.hpp"
#include "riccati_detail.hpp"
#include "riccati_lapack.hpp"

namespace ctl {
namespace detail {

namespace {

// Applies the rotation [c s; -s c] to the pairs (x[k], y[k]) (LAPACK drot).
template <typename X, typename Y>
void rot(X&& x, Y&& y, double c, double s) {
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    const double xk = x(k), yk = y(k);
    x(k) = c * xk + s * yk;
    y(k) = c * yk - s * xk;
  }
}
}  // namespace

Eigen::VectorXcd schur_eigenvalues(const Eigen::MatrixXd& T) {
  const Eigen::Index n = T.rows();
  Eigen::VectorXcd eig(n);
  for (Eigen::Index k = 0; k < n;) {
    if (k + 1 < n && T(k + 1, k) != 0.0) {
      // Standardised block [a b; c a] with b·c < 0: a ± i·sqrt(|b|)·sqrt(|c|).
      const double im = std::sqrt(std::abs(T(k, k + 1))) * std::sqrt(std::abs(T(k + 1, k)));
      eig(k) = {T(k, k), im};
      eig(k + 1) = {T(k + 1, k + 1), -im};
      k += 2;
    } else {
      eig(k) = T(k, k);
      k += 1;
    }
  }
  return eig;
}

Eigen::VectorXcd eigenvalues(const char* function, const Eigen::MatrixXd& M) {
  if (M.rows() == 0) return Eigen::VectorXcd();
  // One solver per thread, reused: its work arrays keep their size between calls of the same
  // order (a dozen heap allocations less per call; lqr on small systems calls this every time).
  thread_local Eigen::EigenSolver<Eigen::MatrixXd> es;
  es.compute(M, false);
  if (es.info() != Eigen::Success)
    throw ConvergenceError(std::string(function) + ": the eigenvalue (QR) iteration did not converge");
  return es.eigenvalues();
}

RealSchurForm real_schur(const char* function, const Eigen::MatrixXd& M) {
  Eigen::RealSchur<Eigen::MatrixXd> schur(M, true);
  if (schur.info() != Eigen::Success)
    throw ConvergenceError(std::string(function) + ": the real Schur (QR) iteration did not converge");
  RealSchurForm S{schur.matrixT(), schur.matrixU(), {}};
  Eigen::MatrixXd& T = S.T;
  const Eigen::Index n = T.rows();
  // Put every 2x2 block in LAPACK's standard form [a b; c a], bc < 0 (or split a real pair),
  // as dlahqr does: rotate the block with dlanv2 and apply the rotation to T and U.
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    if (T(k + 1, k) == 0.0) continue;
    double a = T(k, k), b = T(k, k + 1), c = T(k + 1, k), d = T(k + 1, k + 1);
    double rt1r, rt1i, rt2r, rt2i, cs, sn;
    dlanv2_(&a, &b, &c, &d, &rt1r, &rt1i, &rt2r, &rt2i, &cs, &sn);
    T(k, k) = a;
    T(k, k + 1) = b;
    T(k + 1, k) = c;
    T(k + 1, k + 1) = d;
    if (k + 2 < n) rot(T.row(k).tail(n - k - 2), T.row(k + 1).tail(n - k - 2), cs, sn);
    if (k > 0) rot(T.col(k).head(k), T.col(k + 1).head(k), cs, sn);
    rot(S.U.col(k), S.U.col(k + 1), cs, sn);
    if (T(k + 1, k) != 0.0) ++k;  // a complex pair occupies two rows
  }
  // Below the quasi-diagonal T is zero by construction; clear the rounding left by RealSchur.
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j + 2; i < n; ++i) T(i, j) = 0.0;
  S.eig = schur_eigenvalues(T);
  return S;
}

Eigen::MatrixXd trsyl(const char* function, char trana, char tranb, int isgn, const Eigen::MatrixXd& Ta,
                      const Eigen::MatrixXd& Tb, Eigen::MatrixXd C) {
  const int m = static_cast<int>(Ta.rows()), n = static_cast<int>(Tb.rows());
  const int lda = std::max(1, m), ldb = std::max(1, n), ldc = std::max(1, m);
  double scale = 1.0;
  int info = 0;
  dtrsyl_(&trana, &tranb, &isgn, &m, &n, Ta.data(), &lda, Tb.data(), &ldb, C.data(), &ldc, &scale, &info, 1, 1);
  if (info < 0 || scale == 0.0)
    throw StructureError(std::string(function) + ": the Sylvester equation is singular (dtrsyl scale 0)");
  // info = 1 means LAPACK perturbed nearly common eigenvalues; callers check solvability first.
  if (scale != 1.0) C /= scale;
  return C;
}

Eigen::MatrixXd lyap_schur(const char* function, const RealSchurForm& S, const Eigen::MatrixXd& C,
                           bool transposed) {
  // M = U T U': M'Y + YM = C  <=>  T'Z + ZT = U'CU with Y = UZU'; likewise MY + YM' = C.
  const Eigen::MatrixXd Ct = S.U.transpose() * C * S.U;
  const Eigen::MatrixXd Z =
      transposed ? trsyl(function, 'T', 'N', 1, S.T, S.T, Ct) : trsyl(function, 'N', 'T', 1, S.T, S.T, Ct);
  return S.U * Z * S.U.transpose();
}

ClosestPair closest_sum(const Eigen::VectorXcd& lambda, const Eigen::VectorXcd& mu) {
  ClosestPair best{std::numeric_limits<double>::infinity(), 0.0, 0.0};
  for (Eigen::Index i = 0; i < lambda.size(); ++i)
    for (Eigen::Index j = 0; j < mu.size(); ++j) {
      const double d = std::abs(lambda(i) + mu(j));
      if (d < best.distance) best = {d, lambda(i), mu(j)};
    }
  return best;
}

}  // namespace detail

namespace {
constexpr double kEps = std::numeric_limits<double>::epsilon();

// Unique solvability of op(A)X ± X op(B) = C: λᵢ(A) + μⱼ(B) must stay away from 0 relative to
// the size of the data (a relative gap of 100·eps, as dtrsyl's own perturbation threshold).
void require_unique(const char* function, const char* what, const Eigen::VectorXcd& la, const Eigen::VectorXcd& lb,
                    double scale) {
  const detail::ClosestPair p = detail::closest_sum(la, lb);
  if (p.distance <= 100 * kEps * std::max(scale, std::numeric_limits<double>::min()))
    throw StructureError(std::string(function) + ": " + what + " (λ = " + detail::complex_str(p.lambda) +
                         ", μ = " + detail::complex_str(p.mu) + ", |λ + μ| = " + detail::complex_str(p.distance) +
                         "): the solution is not unique");
}

// Symmetric data give a symmetric solution; the solvers then symmetrize away the rounding.
bool is_symmetric(const Eigen::MatrixXd& M) {
  return (M - M.transpose()).cwiseAbs().maxCoeff() <= 100 * kEps * std::max(1.0, M.cwiseAbs().maxCoeff());
}

}  // namespace

Eigen::MatrixXd sylvester(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C) {
  check::square("sylvester", "A", A);
  check::square("sylvester", "B", B);
  check::size("sylvester", "C", C, A.rows(), B.rows());
  check::finite("sylvester", "A", A);
  check::finite("sylvester", "B", B);
  check::finite("sylvester", "C", C);
  // Bartels-Stewart: A = U S U', B = V T V', then S Y + Y T = U'CV by dtrsyl, X = U Y V'.
  const detail::RealSchurForm Sa = detail::real_schur("sylvester", A);
  const detail::RealSchurForm Sb = detail::real_schur("sylvester", B);
  require_unique("sylvester", "A and -B have a common eigenvalue", Sa.eig, Sb.eig,
                 std::max(Sa.T.norm(), Sb.T.norm()));
  const Eigen::MatrixXd Y = detail::trsyl("sylvester", 'N', 'N', 1, Sa.T, Sb.T, Sa.U.transpose() * C * Sb.U);
  return Sa.U * Y * Sb.U.transpose();
}

Eigen::MatrixXd lyap(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q) {
  check::square("lyap", "A", A);
  check::size("lyap", "Q", Q, A.rows(), A.rows());
  check::finite("lyap", "A", A);
  check::finite("lyap", "Q", Q);
  // AX + XA' = -Q with A = U T U': T Y + Y T' = -U'QU (dtrsyl), X = U Y U'.
  const detail::RealSchurForm S = detail::real_schur("lyap", A);
  require_unique("lyap", "A has eigenvalues λ, μ with λ + μ = 0", S.eig, S.eig, S.T.norm());
  Eigen::MatrixXd X = detail::lyap_schur("lyap", S, -Q, false);
  if (is_symmetric(Q)) X = (0.5 * (X + X.transpose())).eval();
  return X;
}

Eigen::MatrixXd dlyap(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q) {
  check::square("dlyap", "A", A);
  check::size("dlyap", "Q", Q, A.rows(), A.rows());
  check::finite("dlyap", "A", A);
  check::finite("dlyap", "Q", Q);
  const Eigen::Index n = A.rows();
  // Complex Schur A = U T U* (T upper triangular); A X A' - X + Q = 0 becomes
  // T Y T* - Y + C = 0 with C = U* Q U, solved column by column from the last one (Barraud 1977):
  // (t̄ⱼⱼ T - I) yⱼ = -cⱼ - T Σ_{l>j} t̄ⱼₗ yₗ, an upper-triangular solve per column.
  Eigen::ComplexSchur<Eigen::MatrixXd> schur(A, true);
  if (schur.info() != Eigen::Success)
    throw ConvergenceError("dlyap: the complex Schur (QR) iteration did not converge");
  const Eigen::MatrixXcd& T = schur.matrixT();
  const Eigen::MatrixXcd& U = schur.matrixU();
  const Eigen::VectorXcd lam = T.diagonal();
  // Unique solvability: λᵢ λⱼ ≠ 1, within what rounding leaves of the product: each computed
  // eigenvalue is off by about eps·‖T‖, so λᵢλⱼ by eps·‖T‖·(|λᵢ| + |λⱼ|) (a tolerance of
  // eps·‖T‖² for every pair refused a tiny pair, λμ ≈ 0, of a large A).
  double worst = 0.0;  // the largest |λᵢλⱼ - 1|⁻¹·tolerance
  Eigen::Index gi = 0, gj = 0;
  const double tnorm = T.norm();
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      const double tol = 100 * kEps * std::max(1.0, tnorm * (std::abs(lam(i)) + std::abs(lam(j))));
      const double ratio = tol / std::abs(lam(i) * lam(j) - 1.0);
      if (ratio > worst) worst = ratio, gi = i, gj = j;
    }
  if (worst >= 1.0)
    throw StructureError("dlyap: A has eigenvalues λ, μ with λμ = 1 (λ = " + detail::complex_str(lam(gi)) +
                         ", μ = " + detail::complex_str(lam(gj)) + "): the solution is not unique");
  const Eigen::MatrixXcd C = U.adjoint() * Q.cast<std::complex<double>>() * U;
  Eigen::MatrixXcd Y = Eigen::MatrixXcd::Zero(n, n);
  for (Eigen::Index j = n - 1; j >= 0; --j) {
    Eigen::VectorXcd acc = Eigen::VectorXcd::Zero(n);
    for (Eigen::Index l = j + 1; l < n; ++l) acc += std::conj(T(j, l)) * Y.col(l);
    Eigen::VectorXcd rhs = -C.col(j) - T * acc;
    Eigen::MatrixXcd M = std::conj(T(j, j)) * T;
    M.diagonal().array() -= 1.0;
    Y.col(j) = M.triangularView<Eigen::Upper>().solve(rhs);
  }
  Eigen::MatrixXd X = (U * Y * U.adjoint()).real();
  if (is_symmetric(Q)) X = (0.5 * (X + X.transpose())).eval();
  return X;
}

namespace {
// Stability margin of is_stable: Re λ < -1e-10·max(1, |λ|), or |λ| < 1 - 1e-10·max(1, |λ|).
void require_stable(const char* function, const Eigen::MatrixXd& A, bool discrete) {
  const Eigen::VectorXcd lam = detail::eigenvalues(function, A);
  for (Eigen::Index i = 0; i < lam.size(); ++i) {
    const double margin = 1e-10 * std::max(1.0, std::abs(lam(i)));
    const bool ok = discrete ? std::abs(lam(i)) < 1.0 - margin : lam(i).real() < -margin;
    if (!ok)
      throw StructureError(std::string(function) + ": A must be stable (eigenvalue " + detail::complex_str(lam(i)) +
                           (discrete ? " is not inside the unit circle)" : " is not in the open left half plane)"));
  }
}
}  // namespace

Eigen::MatrixXd gram(const Eigen::MatrixXd& A, const Eigen::MatrixXd& BC, GramType type) {
  check::square("gram", "A", A);
  check::finite("gram", "A", A);
  if (type == GramType::Controllability) {
    check::rows("gram", "B", BC, A.rows());
    check::finite("gram", "B", BC);
  } else {
    check::cols("gram", "C", BC, A.rows());
    check::finite("gram", "C", BC);
  }
  require_stable("gram", A, false);
  // Wc: AWc + WcA' + BB' = 0;  Wo: A'Wo + WoA + C'C = 0.
  return type == GramType::Controllability ? lyap(A, BC * BC.transpose())
                                           : lyap(A.transpose(), BC.transpose() * BC);
}

Eigen::MatrixXd gram(const StateSpace& sys, GramType type) {
  if (!sys.is_discrete())
    return gram(sys.A, type == GramType::Controllability ? sys.B : sys.C, type);
  check::square("gram", "A", sys.A);
  check::finite("gram", "A", sys.A);
  const Eigen::MatrixXd& BC = type == GramType::Controllability ? sys.B : sys.C;
  if (type == GramType::Controllability)
    check::rows("gram", "B", BC, sys.A.rows());
  else
    check::cols("gram", "C", BC, sys.A.rows());
  check::finite("gram", type == GramType::Controllability ? "B" : "C", BC);
  require_stable("gram", sys.A, true);
  // Wc: AWcA' - Wc + BB' = 0;  Wo: A'WoA - Wo + C'C = 0.
  return type == GramType::Controllability ? dlyap(sys.A, BC * BC.transpose())
                                           : dlyap(sys.A.transpose(), BC.transpose() * BC);
}

Eigen::MatrixXd gram(const StateSpace& sys, char type) {
  if (type == 'c' || type == 'C') return gram(sys, GramType::Controllability);
  if (type == 'o' || type == 'O') return gram(sys, GramType::Observability);
  throw ValueError(std::string("gram: type must be 'c' or 'o' (got '") + type + "')");
}

}  // namespace ctl
