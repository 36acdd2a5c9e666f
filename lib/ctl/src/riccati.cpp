// Algebraic Riccati equations: CARE by the ordered Schur method on the balanced Hamiltonian
// (Laub 1979) or on the extended pencil (Arnold and Laub 1984), DARE on the extended symplectic
// pencil (Van Dooren 1981), each refined by Newton steps (Kleinman 1968, Hewer 1971).
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "checks.hpp"
#include "ctl/errors.hpp"
#include "ctl/polynomial.hpp"
#include "ctl/lyapunov.hpp"
#include "ctl/riccati.hpp"
#include "lapack_svd.hpp"
#include "number_text.hpp"
#include "riccati_detail.hpp"
#include "riccati_lapack.hpp"

namespace ctl {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;
constexpr double kEps = std::numeric_limits<double>::epsilon();
// Above this condition number of the (diagonally scaled) R, forming G = BR⁻¹B' would lose
// digits that the extended pencil keeps.
constexpr double kPencilConditionR = 1e4;
// Below this reciprocal condition of X11 the CARE is solved again in the scaling of X itself.
constexpr double kRetryRcond = 1e-8;
// Newton-Kleinman steps at most: quadratic convergence takes a residual of 1e-2 to rounding level
// in about four (CAREX 2.6 at eps = 1e7 starts there: the Schur solution of its badly scaled
// Hamiltonian has a relative error of 1e-3).
constexpr int kNewtonSteps = 6;

double pow2_near(double x) { return std::ldexp(1.0, static_cast<int>(std::lround(std::log2(x)))); }

// PBH test (7-6) on the eigenvalues of A outside the stability region: returns the first
// uncontrollable one, if any (rank of [A - λI, B] below n with the rank tolerance of linalg.hpp).
bool find_uncontrollable_unstable(const MatrixXd& A, const MatrixXd& B, bool discrete, std::complex<double>& bad) {
  const Index n = A.rows();
  const VectorXcd lam = Eigen::EigenSolver<MatrixXd>(A, false).eigenvalues();
  for (Index i = 0; i < n; ++i) {
    const double margin = 1e-10 * std::max(1.0, std::abs(lam(i)));
    const bool stable = discrete ? std::abs(lam(i)) < 1.0 - margin : lam(i).real() < -margin;
    if (stable) continue;
    Eigen::MatrixXcd M(n, n + B.cols());
    M << A.cast<std::complex<double>>() - lam(i) * Eigen::MatrixXcd::Identity(n, n), B.cast<std::complex<double>>();
    const VectorXd s = detail::singular_values("the PBH test", M);
    if (s(n - 1) <= static_cast<double>(n + B.cols()) * kEps * s(0)) {
      bad = lam(i);
      return true;
    }
  }
  return false;
}

[[noreturn]] void fail_structure(const char* fn, const MatrixXd& A, const MatrixXd& B, bool discrete,
                                 const std::string& reason) {
  std::complex<double> bad;
  if (find_uncontrollable_unstable(A, B, discrete, bad))
    throw StructureError(std::string(fn) + ": (A, B) is not stabilizable (uncontrollable eigenvalue " +
                         detail::complex_str(bad) + (discrete ? " with |λ| >= 1)" : " with Re λ >= 0)"));
  throw StructureError(std::string(fn) + ": no stabilizing solution (" + reason + ")");
}

std::string eig_list(std::vector<std::complex<double>> v) {
  std::string s;
  const std::size_t shown = std::min<std::size_t>(v.size(), 4);
  for (std::size_t i = 0; i < shown; ++i) s += (i ? ", " : "") + detail::complex_str(v[i]);
  if (v.size() > shown) s += ", ...";
  return s;
}

// X = X21 X11⁻¹ from a basis [X11; X21] of the stable subspace, by an LU solve, symmetrized;
// `rcond` receives the reciprocal condition estimate of X11.
MatrixXd subspace_solution(const char* fn, const MatrixXd& A, const MatrixXd& B, bool discrete, const MatrixXd& U,
                           Index n, double* rcond = nullptr) {
  const Eigen::PartialPivLU<MatrixXd> lu(U.topLeftCorner(n, n).transpose());
  const double rc = lu.rcond();
  if (rcond) *rcond = rc;
  if (!(rc > 0))
    fail_structure(fn, A, B, discrete, "the stable subspace has a singular upper block");
  const MatrixXd Xt = lu.solve(U.bottomLeftCorner(n, n).transpose());
  MatrixXd X = 0.5 * (Xt + Xt.transpose());
  if (!X.allFinite()) fail_structure(fn, A, B, discrete, "the solution overflows");
  return X;
}

// ---------------------------------------------------------------- CARE ----------------------------

// The data of one CARE, after the exact (power-of-2) scalings: inputs u = Du·ũ, states x = D·x̃,
// solution X = σ·D⁻¹ Y D⁻¹. G = Bl Bl' with Bl = B R⁻¹ᐟ² (Cholesky), so XGX = (XBl)(XBl)'.
struct CareData {
  MatrixXd A, Bl, Q;       // reduced (N-free) equation A'Y + YA - YBlBl'Y + Q = 0
  MatrixXd Ap, Bp, Qp, Np, Rp;  // pencil data (unreduced, scaled the same way)
};

MatrixXd care_residual_matrix(const MatrixXd& A, const MatrixXd& Bl, const MatrixXd& Q, const MatrixXd& X) {
  const MatrixXd W = X * Bl;
  const MatrixXd AX = A.transpose() * X;
  return AX + AX.transpose() - W * W.transpose() + Q;
}

// ‖Res‖_F / (‖Q‖_F + 2‖A‖_F‖X‖_F + ‖G‖_F‖X‖²_F), the relative residual of the file comment.
double relative_to(double res_norm, const MatrixXd& A, const MatrixXd& Q, const MatrixXd& X, double normG) {
  const double xn = X.norm();
  const double den = Q.norm() + 2 * A.norm() * xn + normG * xn * xn;
  return den > 0 ? res_norm / den : res_norm;
}

double rel_residual(const MatrixXd& A, const MatrixXd& Bl, const MatrixXd& Q, const MatrixXd& X, double normG) {
  return relative_to(care_residual_matrix(A, Bl, Q, X).norm(), A, Q, X, normG);
}

// Frobenius norm of the componentwise rounding bound of the computed residual,
// eps·(|A'||Y| + |Y||A| + (|Y||Bl|)(|Y||Bl|)' + |Q|).
double residual_noise(const MatrixXd& A, const MatrixXd& Bl, const MatrixXd& Q, const MatrixXd& Y) {
  const MatrixXd aY = Y.cwiseAbs();
  const MatrixXd aW = aY * Bl.cwiseAbs();
  const MatrixXd aAY = A.cwiseAbs().transpose() * aY;
  return kEps * (aAY + aAY.transpose() + aW * aW.transpose() + Q.cwiseAbs()).norm();
}

// Symplectic balancing of H = [A -G; -Q -A'] by x = D x̃ (Benner 2000, in the spirit of LAPACK
// dgebal): state i scales column i of A and Q by dᵢ and row i of A and G by 1/dᵢ, which balances
// the norms of row i and column n+i of H against those of column i and row n+i.
VectorXd symplectic_balance(MatrixXd A, MatrixXd G, MatrixXd Q) {
  const Index n = A.rows();
  VectorXd d = VectorXd::Ones(n);
  for (int sweep = 0; sweep < 40; ++sweep) {
    bool changed = false;
    for (Index i = 0; i < n; ++i) {
      const double c = A.col(i).cwiseAbs().sum() - std::abs(A(i, i)) + Q.col(i).cwiseAbs().sum();
      const double r = A.row(i).cwiseAbs().sum() - std::abs(A(i, i)) + G.row(i).cwiseAbs().sum();
      if (c == 0.0 || r == 0.0) continue;
      const double f = pow2_near(std::sqrt(r / c));
      if (f == 1.0 || c * f + r / f >= 0.95 * (c + r)) continue;
      A.col(i) *= f;
      A.row(i) /= f;
      Q.col(i) *= f;
      Q.row(i) *= f;
      G.col(i) /= f;
      G.row(i) /= f;
      d(i) *= f;
      changed = true;
    }
    if (!changed) break;
  }
  return d;
}

struct CareCore {
  MatrixXd Y;          // solution in scaled coordinates
  double axis_margin;  // min |Re λ| / ‖H‖₁
  std::string method;
  double rcond;        // of the upper block of the stable subspace basis
};

// Why an eigenvalue within 10·eps·‖H‖₁ of the axis is refused even when the exact data have a
// stabilizing solution (CAREX 2.8 at eps <= 1e-7; riccati.hpp): the double Schur form resolves
// real parts only to about eps·‖H‖, and the stabilizing X of such data is not determined by
// double-precision arithmetic at all. In CAREX 2.8 the difference of the two blocks is an
// undamped mode that input and output reach only through the O(ε) coupling; the closed loop
// damps it at Re λ = -ε²/2 and X ≈ I, but the derivative of X with respect to (A, Q, G) has
// one singular value √7/ε² and all others below 6.4 (256-bit, ε = 1e-9 and 1e-12): X depends
// with gain 1/ε² on one combination of the data, essentially the mode's net damping
// tr(Ã_zz) + (tr Q̃_zz - tr G̃_zz)/2 (z = the blocks' difference; exactly 0 in the data). A backward error of
// eps·‖H‖ (any backward-stable method: Schur, QZ, sign, Newton with a double residual) moves X
// by up to O(eps/ε²) (2e2 at ε = 1e-9, 2e8 at 1e-12), and even a componentwise one, each entry
// rounded relatively, by O(eps/ε) (1e-7, 1e-4). A solve in p-digit arithmetic (mpmath) errs by
// about 0.05·10^-p/ε²: ε = 1e-12 needs about 40 digits for 1e-16. And no check can licence
// accepting the split: the exact solution for the mode's damping moved by ±1e-16 has, on the
// original data, a relative residual of 2e-25 to 4e-17 and a closed loop that is stable in
// double, and differs from X by 0.7 (ε = 1e-9) to 7e7 (ε = 1e-12).
const char* const kAxisUndetermined =
    "; if the exact data have a stabilizing solution, its closed loop is that near the axis and X is not determined "
    "in double precision";

CareCore solve_hamiltonian(const char* fn, const MatrixXd& A0, const MatrixXd& B0, const CareData& s) {
  const Index n = s.A.rows();
  MatrixXd H(2 * n, 2 * n);
  H << s.A, -(s.Bl * s.Bl.transpose()), -s.Q, -s.A.transpose();
  detail::RealSchurForm S = detail::real_schur(fn, H);
  const double normH = H.cwiseAbs().colwise().sum().maxCoeff();
  const double tol = 10 * kEps * normH;
  int stable = 0;
  double margin = std::numeric_limits<double>::infinity();
  std::vector<std::complex<double>> near_axis;
  for (Index k = 0; k < 2 * n; ++k) {
    const double re = S.eig(k).real();
    margin = std::min(margin, std::abs(re) / normH);
    if (std::abs(re) <= tol)
      near_axis.push_back(S.eig(k));
    else if (re < 0)
      ++stable;
  }
  if (!near_axis.empty())
    fail_structure(fn, A0, B0, false,
                   "Hamiltonian has eigenvalues on the imaginary axis: " + eig_list(near_axis) +
                       ", to the tolerance 10·eps·‖H‖ = " + detail::complex_str(tol) + kAxisUndetermined);
  if (stable != n)
    fail_structure(fn, A0, B0, false,
                   "Hamiltonian has " + std::to_string(stable) + " stable eigenvalues, not " + std::to_string(n));
  // Reorder the Schur form: stable eigenvalues first (LAPACK dtrsen), U(:, 1:n) spans the stable subspace.
  std::vector<int> select(2 * n);
  for (Index k = 0; k < 2 * n; ++k) select[k] = S.eig(k).real() < 0 ? 1 : 0;
  const int N = static_cast<int>(2 * n);
  VectorXd wr(N), wi(N);
  int m = 0, info = 0, lwork = std::max(1, N), liwork = 1, iwork = 0;
  double cond_s = 0, sep = 0;
  std::vector<double> work(lwork);
  dtrsen_("N", "V", select.data(), &N, S.T.data(), &N, S.U.data(), &N, wr.data(), wi.data(), &m, &cond_s, &sep,
          work.data(), &lwork, &iwork, &liwork, &info, 1, 1);
  if (info != 0 || m != n)
    throw ConvergenceError(std::string(fn) + ": reordering the Schur form failed (dtrsen info " +
                           std::to_string(info) + ")");
  CareCore core{MatrixXd(), margin, "hamiltonian-schur", 0};
  core.Y = subspace_solution(fn, A0, B0, false, S.U, n, &core.rcond);
  return core;
}

int select_open_left(const double* ar, const double*, const double* b) { return (*b > 0 && *ar < 0) ? 1 : 0; }

// Compressed extended pencil: the orthogonal complement W of range [B; -N; R] applied to
// [A 0; -Q -A'; N' B'] - λ[I 0; 0 I; 0 0] gives a 2n x 2n pencil with the same finite spectrum.
void compress_pencil(const MatrixXd& M, const MatrixXd& L, Index n, Index m, MatrixXd& M2, MatrixXd& L2) {
  const Eigen::HouseholderQR<MatrixXd> qr(M.rightCols(m));
  const MatrixXd Qf = qr.householderQ();
  const MatrixXd W = Qf.rightCols(2 * n).transpose();
  M2 = W * M.leftCols(2 * n);
  L2 = W * L.leftCols(2 * n);
}

struct QzResult {
  MatrixXd Z;
  VectorXd ar, ai, beta;
  int sdim;
};

QzResult ordered_qz(const char* fn, MatrixXd S, MatrixXd T, ctl_lapack_select3 sel) {
  const int N = static_cast<int>(S.rows());
  QzResult r{MatrixXd(N, N), VectorXd(N), VectorXd(N), VectorXd(N), 0};
  MatrixXd Ql(N, N);
  std::vector<int> bwork(N);
  int info = 0, lwork = -1;
  double wq = 0;
  dgges_("V", "V", "S", sel, &N, S.data(), &N, T.data(), &N, &r.sdim, r.ar.data(), r.ai.data(), r.beta.data(),
         Ql.data(), &N, r.Z.data(), &N, &wq, &lwork, bwork.data(), &info, 1, 1, 1);
  lwork = std::max(static_cast<int>(wq), 8 * N + 16);
  std::vector<double> work(lwork);
  dgges_("V", "V", "S", sel, &N, S.data(), &N, T.data(), &N, &r.sdim, r.ar.data(), r.ai.data(), r.beta.data(),
         Ql.data(), &N, r.Z.data(), &N, work.data(), &lwork, bwork.data(), &info, 1, 1, 1);
  if (info != 0 && info != N + 2)
    throw ConvergenceError(std::string(fn) + ": the QZ iteration failed (dgges info " + std::to_string(info) + ")");
  return r;
}

CareCore solve_pencil(const char* fn, const MatrixXd& A0, const MatrixXd& B0, const CareData& s) {
  const Index n = s.A.rows(), m = s.Bp.cols();
  MatrixXd M = MatrixXd::Zero(2 * n + m, 2 * n + m), L = MatrixXd::Zero(2 * n + m, 2 * n + m);
  const MatrixXd& Ap = s.Ap;
  const MatrixXd& Qp = s.Qp;
  M.topLeftCorner(n, n) = Ap;
  M.block(0, 2 * n, n, m) = s.Bp;
  M.block(n, 0, n, n) = -Qp;
  M.block(n, n, n, n) = -Ap.transpose();
  M.block(n, 2 * n, n, m) = -s.Np;
  M.block(2 * n, 0, m, n) = s.Np.transpose();
  M.block(2 * n, n, m, n) = s.Bp.transpose();
  M.bottomRightCorner(m, m) = s.Rp;
  L.topLeftCorner(2 * n, 2 * n).setIdentity();
  MatrixXd M2, L2;
  compress_pencil(M, L, n, m, M2, L2);
  const double normM = M2.cwiseAbs().colwise().sum().maxCoeff();
  const double normL = L2.cwiseAbs().colwise().sum().maxCoeff();
  const QzResult qz = ordered_qz(fn, M2, L2, select_open_left);
  double margin = std::numeric_limits<double>::infinity();
  std::vector<std::complex<double>> near_axis;
  for (Index k = 0; k < 2 * n; ++k) {
    const std::complex<double> alpha(qz.ar(k), qz.ai(k));
    const double mag = qz.beta(k) > 0 ? std::abs(alpha) / qz.beta(k) : std::numeric_limits<double>::infinity();
    if (std::abs(qz.ar(k)) <= 10 * kEps * (normM + mag * normL) || qz.beta(k) <= 0)
      near_axis.push_back(qz.beta(k) > 0 ? alpha / qz.beta(k) : std::complex<double>(mag));
    if (qz.beta(k) > 0) margin = std::min(margin, std::abs(qz.ar(k)) / qz.beta(k) / normM);
  }
  if (!near_axis.empty())
    fail_structure(fn, A0, B0, false,
                   "Hamiltonian has eigenvalues on the imaginary axis: " + eig_list(near_axis) + ", to 10·eps·‖H‖" +
                       kAxisUndetermined);
  if (qz.sdim != n)
    fail_structure(fn, A0, B0, false,
                   "Hamiltonian has " + std::to_string(qz.sdim) + " stable eigenvalues, not " + std::to_string(n));
  CareCore core{MatrixXd(), margin, "extended-pencil-qz", 0};
  core.Y = subspace_solution(fn, A0, B0, false, qz.Z, n, &core.rcond);
  return core;
}

struct CareSetup {
  MatrixXd A, Bl, Q;         // reduced data in original coordinates (residual, condition)
  MatrixXd Bs, Ns, Rs;       // input-scaled B, N, R (pencil)
  double normG = 0;
  Eigen::LLT<MatrixXd> llt;  // of Rs = Du R Du
  VectorXd du;               // input scaling u = Du ũ
  double condR = 1;
  VectorXd d;                // state scaling x = D x̃
  CareData s;                // data in the scaled coordinates, X̃ = D X D
};

// Fills c.s for the state scaling d: A → D⁻¹AD, B → D⁻¹B, Q → DQD, N → DN.
void apply_scaling(CareSetup& c, const MatrixXd& A0, const MatrixXd& Q0, const VectorXd& d) {
  c.d = d;
  const VectorXd dinv = d.cwiseInverse();
  CareData& s = c.s;
  s.A = dinv.asDiagonal() * c.A * d.asDiagonal();
  s.Bl = dinv.asDiagonal() * c.Bl;
  s.Q = d.asDiagonal() * c.Q * d.asDiagonal();
  if (c.condR > kPencilConditionR) {
    s.Ap = dinv.asDiagonal() * A0 * d.asDiagonal();
    s.Qp = d.asDiagonal() * Q0 * d.asDiagonal();
    s.Bp = dinv.asDiagonal() * c.Bs;
    s.Np = d.asDiagonal() * c.Ns;
    s.Rp = c.Rs;
  }
}

// The argument checks shared by the continuous and discrete Riccati solvers: sizes, finiteness,
// Q symmetric.
void check_riccati_inputs(const char* fn, const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q,
                          const MatrixXd& R, const MatrixXd* N) {
  check::square(fn, "A", A);
  const Index n = A.rows();
  check::rows(fn, "B", B, n);
  check::nonempty(fn, "B", B);
  const Index m = B.cols();
  check::size(fn, "Q", Q, n, n);
  check::size(fn, "R", R, m, m);
  if (N) check::size(fn, "N", *N, n, m);
  check::finite(fn, "A", A);
  check::finite(fn, "B", B);
  check::finite(fn, "Q", Q);
  check::finite(fn, "R", R);
  if (N) check::finite(fn, "N", *N);
  check::symmetric(fn, "Q", Q);
}

CareSetup care_setup(const char* fn, const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                     const MatrixXd* N) {
  check_riccati_inputs(fn, A, B, Q, R, N);
  const Index n = A.rows(), m = B.cols();
  CareSetup c;
  // Input scaling u = Du ũ with Du = diag(Rᵢᵢ)^(-1/2) rounded to powers of 2: exact, X unchanged.
  c.du = VectorXd::Ones(m);
  for (Index i = 0; i < m; ++i) {
    if (!(R(i, i) > 0))
      throw ValueError(std::string(fn) + ": R must be symmetric positive definite (R(" + std::to_string(i + 1) + "," +
                       std::to_string(i + 1) + ") = " + detail::complex_str(R(i, i)) + ")");
    c.du(i) = pow2_near(1.0 / std::sqrt(R(i, i)));
  }
  if ((R - R.transpose()).cwiseAbs().maxCoeff() > 100 * kEps * std::max(1.0, R.cwiseAbs().maxCoeff()))
    throw ValueError(std::string(fn) + ": R must be symmetric positive definite (R is not symmetric)");
  c.Rs = c.du.asDiagonal() * R * c.du.asDiagonal();
  c.Bs = B * c.du.asDiagonal();
  c.llt.compute(c.Rs);
  const Eigen::SelfAdjointEigenSolver<MatrixXd> reig(c.Rs, Eigen::EigenvaluesOnly);
  if (c.llt.info() != Eigen::Success || !(reig.eigenvalues()(0) > 0))
    throw ValueError(std::string(fn) + ": R must be symmetric positive definite (R is not; Cholesky failed)");
  c.condR = reig.eigenvalues()(m - 1) / reig.eigenvalues()(0);
  // Bl = Bs L⁻ᵀ so that G = B R⁻¹ B' = Bl Bl'; the cross term folds into A and Q (reduced equation).
  const MatrixXd L = c.llt.matrixL();
  c.Bl = L.triangularView<Eigen::Lower>().solve(c.Bs.transpose()).transpose();
  c.A = A;
  c.Q = Q;
  c.Ns = MatrixXd::Zero(n, m);
  if (N) {
    c.Ns = *N * c.du.asDiagonal();
    const MatrixXd Nl = L.triangularView<Eigen::Lower>().solve(c.Ns.transpose()).transpose();
    c.A = A - c.Bl * Nl.transpose();
    c.Q = Q - Nl * Nl.transpose();
    c.Q = (0.5 * (c.Q + c.Q.transpose())).eval();
    // [Q N; N' R] ⪰ 0  <=>  Q - N R⁻¹ N' ⪰ 0 (Schur complement, R ≻ 0).
    const double qmin = Eigen::SelfAdjointEigenSolver<MatrixXd>(c.Q, Eigen::EigenvaluesOnly).eigenvalues()(0);
    const double scale = std::max(Q.norm(), Nl.squaredNorm());
    if (qmin < -100 * static_cast<double>(n) * kEps * scale)
      throw ValueError(std::string(fn) + ": [Q N; N' R] must be positive semidefinite (Q - N R⁻¹ N' has eigenvalue " +
                       detail::complex_str(qmin) + ")");
  }
  c.normG = (c.Bl * c.Bl.transpose()).norm();
  apply_scaling(c, A, Q, symplectic_balance(c.A, c.Bl * c.Bl.transpose(), c.Q));
  return c;
}

MatrixXd unscale(const CareSetup& c, const MatrixXd& Y) {
  const VectorXd dinv = c.d.cwiseInverse();
  return dinv.asDiagonal() * Y * dinv.asDiagonal();
}

// rel_residual(c.A, c.Bl, c.Q, X, c.normG) of X = unscale(c, Y) from the residual Res of Y in
// the scaled coordinates: D holds powers of 2, so Res of X is exactly D⁻¹ Res D⁻¹ (every term
// of entry (i, j) carries the same factor dᵢdⱼ), with no second evaluation of the products.
double unscaled_rel_residual(const CareSetup& c, const MatrixXd& Res, const MatrixXd& X) {
  return relative_to(unscale(c, Res).norm(), c.A, c.Q, X, c.normG);
}

struct CareSolved {
  MatrixXd X;
  double residual;
  double axis_margin;
  int steps;
  std::string method;
  VectorXcd closed_loop = VectorXcd();  // eigenvalues of the closed loop of X, when computed for this X
};

// What refine() saw: the closed loop of the unrefined solution and the final residual level.
struct RefineInfo {
  double abscissa = 0;            // max Re λ(A - GY) of the unrefined Y
  double closed_loop_margin = 0;  // min |Re λ(A - GY)|: the Hamiltonian's eigenvalues are ±λ(A - GY)
  bool at_rounding_level = false; // final residual within 4x its componentwise rounding level
};

// Newton-Kleinman refinement of a solution in the scaled coordinates: Ac'Δ + ΔAc = -Res(Y),
// Ac = A - GY (one Schur form and one dtrsyl per step), at most kNewtonSteps steps, each kept
// only when it lowers the residual, continued while it converges (the residual drops by 4x).
CareSolved refine(const char* fn, const CareSetup& c, const CareCore& core, RefineInfo& info) {
  const CareData& s = c.s;
  MatrixXd Y = core.Y;
  MatrixXd Res = care_residual_matrix(s.A, s.Bl, s.Q, Y);  // of Y, scaled coordinates
  CareSolved out{unscale(c, Y), 0, core.axis_margin, 0, core.method};
  out.residual = unscaled_rel_residual(c, Res, out.X);
  bool converging = true;
  for (int step = 0;; ++step) {
    // A residual within (a small multiple of) its own componentwise rounding level carries no
    // information: a Newton step would solve for noise amplified by ‖Ω⁻¹‖ (CAREX 2.4: the
    // residual still drops while X degrades).
    info.at_rounding_level = Res.norm() <= 4 * residual_noise(s.A, s.Bl, s.Q, Y);
    const bool stop = info.at_rounding_level || !converging || step == kNewtonSteps;
    if (step > 0 && stop) break;
    // Here stop means step 0: no Newton step follows, so the eigenvalues suffice.
    const MatrixXd Ac = s.A - s.Bl * (s.Bl.transpose() * Y);
    detail::RealSchurForm closed_loop;
    if (stop)
      closed_loop.eig = detail::eigenvalues(fn, Ac);
    else
      closed_loop = detail::real_schur(fn, Ac);
    out.closed_loop = closed_loop.eig;  // of Y = the current out.X (the scaling is a similarity)
    if (step == 0) {
      info.abscissa = closed_loop.eig.real().maxCoeff();
      info.closed_loop_margin = closed_loop.eig.real().cwiseAbs().minCoeff();
      if (!(info.abscissa < 0) || stop) break;
    }
    MatrixXd Yn = Y + detail::lyap_schur(fn, closed_loop, -Res, true);
    Yn = (0.5 * (Yn + Yn.transpose())).eval();
    const MatrixXd Xn = unscale(c, Yn);
    MatrixXd Resn = care_residual_matrix(s.A, s.Bl, s.Q, Yn);
    const double rn = unscaled_rel_residual(c, Resn, Xn);
    if (!(rn < out.residual)) break;
    converging = rn < 0.25 * out.residual;
    Y = Yn;
    Res = std::move(Resn);
    out.X = Xn;
    out.residual = rn;
    out.closed_loop = VectorXcd();  // not known for the new X until the next step's Schur form
    ++out.steps;
  }
  return out;
}

// Largest n for the refinement with an extended-precision residual (below): its long double
// products and the extra Schur form of the closed loop cost O(n³) beside the 2n x 2n Schur form
// of the solve; above this size it is not taken, so that BM_care/100 does not pay for it.
constexpr Index kExtendedRefineMaxStates = 32;

// Residual A'X + XA - (XBs + Ns) Rs⁻¹ (Bs'X + Ns') + Q of the unreduced equation (original states,
// inputs scaled by the exact Du) evaluated in long double (64-bit significand on x86-64): its
// rounding is 2^-11 of that of the double residual, and R enters without the rounded R^(-1/2).
MatrixXd care_residual_extended(const CareSetup& c, const MatrixXd& A0, const MatrixXd& Q0, const MatrixXd& X) {
  using MatrixXld = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  const MatrixXld x = X.cast<long double>(), a = A0.cast<long double>();
  const MatrixXld w = x * c.Bs.cast<long double>() + c.Ns.cast<long double>();  // XB + N
  const MatrixXld z = c.Rs.cast<long double>().llt().solve(MatrixXld(w.transpose()));
  const MatrixXld ax = a.transpose() * x;
  const MatrixXld res = ax + ax.transpose() - w * z + Q0.cast<long double>();
  return res.cast<double>();
}

// Newton refinement with the residual in extended precision (mixed-precision iterative
// refinement, Higham, Accuracy and Stability of Numerical Algorithms, 2002, §12.1, applied to
// the Newton-Kleinman correction Ac'Δ + ΔAc = -Res(X)): a double residual at its rounding level
// says nothing more, a long double one still sees the forward error of X, which the double
// Newton steps of refine() cannot reduce (CAREX 2.8 at eps = 1e-3: 2.9e-10 → 3e-15; CAREX 2.2
// with its ill-conditioned R: 1.7e-12 → 3e-15). One step X1 = X + Δ1 is kept only when the next
// correction, computed with the same Schur form of the closed loop, is at least 8x smaller
// (‖Δ2‖ ≤ ‖Δ1‖/8: the iteration contracts); near the imaginary axis the correction is
// rounding noise amplified by the Lyapunov operator (CAREX 2.4, 2.5) and X is left as it was.
void refine_extended(const char* fn, const CareSetup& c, const MatrixXd& A0, const MatrixXd& Q0, CareSolved& sol) {
  const CareData& s = c.s;
  const auto scaled = [&c](const MatrixXd& M) { return MatrixXd(c.d.asDiagonal() * M * c.d.asDiagonal()); };
  const MatrixXd Y0 = scaled(sol.X);
  const detail::RealSchurForm closed_loop = detail::real_schur(fn, MatrixXd(s.A - s.Bl * (s.Bl.transpose() * Y0)));
  if (!(closed_loop.eig.real().maxCoeff() < 0)) return;
  const auto correction = [&](const MatrixXd& X) {
    return unscale(c, detail::lyap_schur(fn, closed_loop, -scaled(care_residual_extended(c, A0, Q0, X)), true));
  };
  const MatrixXd D1 = correction(sol.X);
  const MatrixXd X1 = 0.5 * (sol.X + D1 + (sol.X + D1).transpose());
  const MatrixXd D2 = correction(X1);
  if (!(D1.allFinite() && D2.norm() <= D1.norm() / 8)) return;
  const MatrixXd Y1 = scaled(X1);
  sol.X = X1;
  sol.residual = unscaled_rel_residual(c, care_residual_matrix(s.A, s.Bl, s.Q, Y1), X1);
  sol.closed_loop = VectorXcd();  // not known for X1
  ++sol.steps;
}

// A sign-function solution is kept only when its closed loop keeps this relative distance
// (to ‖H‖₁) from the imaginary axis: the forward error of the sign function grows like
// eps / margin (CAREX 2.4: margin 5e-8 leaves 2e-10, the Schur method 5e-11), the iteration
// stalls nearer still, and the Schur path decides (it throws for eigenvalues on the axis).
constexpr double kSignAxisMargin = 1e-2;

// One solve in the current scaling, refined. Small systems (n <= kSignMaxStates, R well
// conditioned) try the sign function first and keep it when the closed loop is stable, clear of
// the imaginary axis, X is not badly scaled (the 2-norm reciprocal condition of the subspace
// basis' upper block, at least 1/(1 + ‖Y‖_F), above kRetryRcond) and the refined residual is
// at its rounding level; otherwise the ordered Schur form (or the pencil) solves.
CareSolved care_attempt(const char* fn, const MatrixXd& A, const MatrixXd& B, const CareSetup& c, double& rcond,
                        double& abscissa) {
  const CareData& s = c.s;
  RefineInfo info;
  const bool pencil = c.condR > kPencilConditionR;
  if (!pencil && s.A.rows() <= detail::kSignMaxStates) {
    const detail::SignSolution sign = detail::care_sign(s.A, s.Bl, s.Q);
    const double basis_rcond = sign.converged ? 1 / (1 + sign.Y.norm()) : 0;
    if (basis_rcond > kRetryRcond) {
      CareSolved out = refine(fn, c, CareCore{sign.Y, 0, "hamiltonian-sign", basis_rcond}, info);
      if (info.abscissa < 0 && info.closed_loop_margin > kSignAxisMargin * sign.normH && info.at_rounding_level) {
        out.axis_margin = info.closed_loop_margin / sign.normH;
        rcond = basis_rcond;
        abscissa = info.abscissa;
        return out;
      }
    }
  }
  const CareCore core = pencil ? solve_pencil(fn, A, B, s) : solve_hamiltonian(fn, A, B, s);
  CareSolved out = refine(fn, c, core, info);
  rcond = core.rcond;
  abscissa = info.abscissa;
  return out;
}

CareSolved care_solve(const char* fn, const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, CareSetup& c) {
  double rcond = 0, abscissa = 0;
  CareSolved first = care_attempt(fn, A, B, c, rcond, abscissa);
  if (abscissa < 0 && rcond > kRetryRcond) return first;
  // An ill-conditioned X11 means X itself is badly scaled (CAREX 4.1: entries growing
  // combinatorially): rescale the states so that the diagonal of the first X becomes about 1
  // and solve once more; keep the better stabilizing result.
  VectorXd d = c.d;
  const MatrixXd Y = c.d.asDiagonal() * first.X * c.d.asDiagonal();
  for (Index i = 0; i < d.size(); ++i)
    if (std::isfinite(Y(i, i)) && Y(i, i) != 0.0) d(i) *= pow2_near(1.0 / std::sqrt(std::abs(Y(i, i))));
  const bool first_ok = abscissa < 0;
  try {
    apply_scaling(c, A, Q, d);
    double rcond2 = 0, abscissa2 = 0;
    CareSolved second = care_attempt(fn, A, B, c, rcond2, abscissa2);
    if (abscissa2 < 0 && (!first_ok || second.residual <= first.residual)) return second;
  } catch (const StructureError&) {
    if (!first_ok) throw;
  }
  if (!first_ok)
    fail_structure(fn, A, B, false,
                   "the computed closed loop A - BK is not stable: eigenvalue with real part " +
                       detail::complex_str(abscissa));
  return first;
}

// The solve of care_solve with the extended-precision refinement for n <= kExtendedRefineMaxStates.
CareSolved care_solve_refined(const char* fn, const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, CareSetup& c) {
  CareSolved sol = care_solve(fn, A, B, Q, c);
  if (A.rows() <= kExtendedRefineMaxStates) refine_extended(fn, c, A, Q, sol);
  return sol;
}


// Frobenius operator norm of a linear map T on n x n matrices by power iteration on T*T.
template <typename Op, typename Adj>
double operator_norm(Index n, Op&& T, Adj&& Tadj) {
  MatrixXd Z = MatrixXd::Ones(n, n) / static_cast<double>(n);
  double est = 0;
  for (int it = 0; it < 10; ++it) {
    const MatrixXd V = Tadj(T(Z));
    const double nv = V.norm();
    if (!(nv > 0)) return 0;
    const double prev = est;
    est = std::sqrt(nv);
    Z = V / nv;
    if (std::abs(est - prev) <= 1e-2 * est) break;
  }
  return est;
}

// Kenney-Hewer first-order relative condition number of the CARE (Frobenius norms):
// (‖Ω⁻¹‖‖Q‖ + ‖Θ‖‖A‖ + ‖Π‖‖G‖) / ‖X‖ with Ω(Z) = Ac'Z + ZAc, Θ(Z) = Ω⁻¹(Z'X + XZ),
// Π(Z) = Ω⁻¹(XZX); each norm by power iteration on Lyapunov solves with one Schur form of Ac.
double care_condition(const char* fn, const CareSetup& c, const MatrixXd& X) {
  const Index n = X.rows();
  const double xn = X.norm();
  if (!(xn > 0)) return std::numeric_limits<double>::infinity();
  const detail::RealSchurForm S = detail::real_schur(fn, c.A - c.Bl * (c.Bl.transpose() * X));
  auto inv = [&](const MatrixXd& Z) { return detail::lyap_schur(fn, S, Z, true); };       // Ω⁻¹
  auto inv_adj = [&](const MatrixXd& W) { return detail::lyap_schur(fn, S, W, false); };  // Ω⁻*
  const double n_omega = operator_norm(n, inv, inv_adj);
  const double n_theta = operator_norm(
      n, [&](const MatrixXd& Z) { return inv(Z.transpose() * X + X * Z); },
      [&](const MatrixXd& W) {
        const MatrixXd V = inv_adj(W);
        return MatrixXd(X * (V + V.transpose()));
      });
  const double n_pi = operator_norm(
      n, [&](const MatrixXd& Z) { return inv(X * Z * X); }, [&](const MatrixXd& W) { return MatrixXd(X * inv_adj(W) * X); });
  return (n_omega * c.Q.norm() + n_theta * c.A.norm() + n_pi * c.normG) / xn;
}

CareResult care_full(const char* fn, const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                     const MatrixXd* N) {
  CareSetup c = care_setup(fn, A, B, Q, R, N);
  const CareSolved sol = care_solve_refined(fn, A, B, Q, c);
  CareResult r;
  r.X = sol.X;
  // K = R⁻¹(B'X + N') = Du Rs⁻¹ Du (B'X + N').
  MatrixXd BXN = B.transpose() * sol.X;
  if (N) BXN += N->transpose();
  r.K = c.du.asDiagonal() * c.llt.solve(c.du.asDiagonal() * BXN);
  r.poles = sort_roots(sol.closed_loop.size() == A.rows()
                               ? sol.closed_loop
                               : VectorXcd(Eigen::EigenSolver<MatrixXd>(MatrixXd(A - B * r.K), false).eigenvalues()));
  r.residual = sol.residual;
  r.axis_margin = sol.axis_margin;
  r.refinement_steps = sol.steps;
  r.method = sol.method;
  r.condition = care_condition(fn, c, sol.X);
  return r;
}

}  // namespace

namespace detail {
Eigen::MatrixXd care_solution(const char* fn, const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q,
                              const MatrixXd& R, const MatrixXd* N, VectorXcd* closed_loop) {
  CareSetup c = care_setup(fn, A, B, Q, R, N);
  CareSolved sol = care_solve_refined(fn, A, B, Q, c);
  if (closed_loop) *closed_loop = std::move(sol.closed_loop);
  return std::move(sol.X);
}
}  // namespace detail

Eigen::MatrixXd care(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R) {
  return detail::care_solution("care", A, B, Q, R, nullptr);
}

Eigen::MatrixXd care(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R, const MatrixXd& N) {
  return detail::care_solution("care", A, B, Q, R, &N);
}

CareResult care_checked(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R) {
  return care_full("care_checked", A, B, Q, R, nullptr);
}

CareResult care_checked(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                       const MatrixXd& N) {
  return care_full("care_checked", A, B, Q, R, &N);
}

double care_residual(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R, const MatrixXd& X) {
  check::square("care_residual", "A", A);
  check::size("care_residual", "X", X, A.rows(), A.rows());
  check::finite("care_residual", "X", X);
  const CareSetup c = care_setup("care_residual", A, B, Q, R, nullptr);
  return rel_residual(c.A, c.Bl, c.Q, X, c.normG);
}

// ---------------------------------------------------------------- DARE ----------------------------
namespace {

int select_inside_unit(const double* ar, const double* ai, const double* b) {
  return (*ar) * (*ar) + (*ai) * (*ai) < (*b) * (*b) ? 1 : 0;
}

struct DareResidual {
  MatrixXd Res, K;
  double rel;
};

// X = A'XA - (A'XB + N)(R + B'XB)⁻¹(B'XA + N') + Q: residual, gain, DAREX relative residual.
DareResidual dare_residual(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                           const MatrixXd& N, const MatrixXd& X) {
  const MatrixXd XB = X * B;
  const MatrixXd S = R + B.transpose() * XB;
  const MatrixXd F = XB.transpose() * A + N.transpose();  // B'XA + N'
  DareResidual r;
  r.K = S.ldlt().solve(F);
  if (!r.K.allFinite()) r.K = S.fullPivLu().solve(F);
  r.Res = A.transpose() * X * A - X - F.transpose() * r.K + Q;
  r.Res = (0.5 * (r.Res + r.Res.transpose())).eval();
  const double den = Q.norm() + X.norm() + A.squaredNorm() * X.norm();
  r.rel = den > 0 ? r.Res.norm() / den : r.Res.norm();
  return r;
}

// Residual A'XA - X - F'(R + B'XB)⁻¹F + Q, F = B'XA + N', evaluated in long double (as
// care_residual_extended).
MatrixXd dare_residual_extended(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                                const MatrixXd& N, const MatrixXd& X) {
  using MatrixXld = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  const MatrixXld a = A.cast<long double>(), b = B.cast<long double>(), x = X.cast<long double>();
  const MatrixXld xb = x * b;
  const MatrixXld f = xb.transpose() * a + N.transpose().cast<long double>();
  const MatrixXld S = R.cast<long double>() + b.transpose() * xb;
  const MatrixXld res = a.transpose() * x * a - x - f.transpose() * S.ldlt().solve(f) + Q.cast<long double>();
  return res.cast<double>();
}

// The extended-precision Newton (Hewer) step of refine_extended for the DARE: Ac'ΔAc - Δ + Res = 0
// with Res in long double, kept only when the next correction is 8x smaller (DAREX-style
// scipy_dare_11_lu_lin: 2.6e-12 → 6.5e-16).
void refine_extended_dare(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                          const MatrixXd& N, const MatrixXd& K, MatrixXd& X, int& steps) {
  const MatrixXd Ac_t = (A - B * K).transpose();
  MatrixXd D1, D2, X1;
  try {
    D1 = dlyap(Ac_t, dare_residual_extended(A, B, Q, R, N, X));
    X1 = 0.5 * (X + D1 + (X + D1).transpose());
    D2 = dlyap(Ac_t, dare_residual_extended(A, B, Q, R, N, X1));
  } catch (const StructureError&) {
    return;
  }
  if (!(D1.allFinite() && D2.norm() <= D1.norm() / 8)) return;
  X = X1;
  ++steps;
}

// Stabilising DARE solution from the ordered QZ form of the compressed extended symplectic
// pencil (z = [x; p; u], p = Xx) in the state scaling x = D x̃ (Ã = D⁻¹AD, B̃ = D⁻¹B, Q̃ = DQD,
// Ñ = DN, X̃ = DXD):
//   [A 0 B; Q -I N; N' 0 R] z = λ [I 0 0; 0 -A' 0; 0 -B' 0] z.
MatrixXd dare_subspace(const char* fn, const MatrixXd& A0, const MatrixXd& B0, const MatrixXd& Q0, const MatrixXd& R,
                       const MatrixXd& N0, const VectorXd& d, double& rcond) {
  const Index n = A0.rows(), m = B0.cols();
  const VectorXd dinv = d.cwiseInverse();
  const MatrixXd A = dinv.asDiagonal() * A0 * d.asDiagonal();
  const MatrixXd B = dinv.asDiagonal() * B0;
  const MatrixXd Q = d.asDiagonal() * Q0 * d.asDiagonal();
  const MatrixXd N = d.asDiagonal() * N0;
  MatrixXd M = MatrixXd::Zero(2 * n + m, 2 * n + m), L = MatrixXd::Zero(2 * n + m, 2 * n + m);
  M.topLeftCorner(n, n) = A;
  M.block(0, 2 * n, n, m) = B;
  M.block(n, 0, n, n) = Q;
  M.block(n, n, n, n) = -MatrixXd::Identity(n, n);
  M.block(n, 2 * n, n, m) = N;
  M.block(2 * n, 0, m, n) = N.transpose();
  M.bottomRightCorner(m, m) = R;
  L.topLeftCorner(n, n).setIdentity();
  L.block(n, n, n, n) = -A.transpose();
  L.block(2 * n, n, m, n) = -B.transpose();
  MatrixXd M2, L2;
  compress_pencil(M, L, n, m, M2, L2);
  const double normM = M2.cwiseAbs().colwise().sum().maxCoeff();
  const double normL = L2.cwiseAbs().colwise().sum().maxCoeff();
  const QzResult qz = ordered_qz(fn, M2, L2, select_inside_unit);
  std::vector<std::complex<double>> on_circle;
  for (Index k = 0; k < 2 * n; ++k) {
    const double a = std::hypot(qz.ar(k), qz.ai(k));
    if (std::abs(a - qz.beta(k)) <= 10 * kEps * (normM + normL) * std::max(a, qz.beta(k)) / std::max(1.0, normL))
      on_circle.push_back(std::complex<double>(qz.ar(k), qz.ai(k)) / qz.beta(k));
  }
  if (!on_circle.empty())
    fail_structure(fn, A0, B0, true, "the symplectic pencil has eigenvalues on the unit circle: " + eig_list(on_circle));
  if (qz.sdim != n)
    fail_structure(fn, A0, B0, true,
                   "the symplectic pencil has " + std::to_string(qz.sdim) + " eigenvalues inside the unit circle, not " +
                       std::to_string(n));
  const MatrixXd Xs = subspace_solution(fn, A0, B0, true, qz.Z, n, &rcond);
  return dinv.asDiagonal() * Xs * dinv.asDiagonal();
}

DareResult dare_full(const char* fn, const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                     const MatrixXd* Np) {
  check_riccati_inputs(fn, A, B, Q, R, Np);
  const Index n = A.rows(), m = B.cols();
  check::symmetric(fn, "R", R);
  const double rmin = Eigen::SelfAdjointEigenSolver<MatrixXd>(R, Eigen::EigenvaluesOnly).eigenvalues()(0);
  if (rmin < -100 * static_cast<double>(m) * kEps * std::max(1.0, R.norm()))
    throw ValueError(std::string(fn) + ": R must be symmetric positive semidefinite (smallest eigenvalue " +
                     detail::complex_str(rmin) + ")");
  const MatrixXd N = Np ? *Np : MatrixXd::Zero(n, m);
  DareResult out;
  double rcond = 0;
  out.X = dare_subspace(fn, A, B, Q, R, N, VectorXd::Ones(n), rcond);
  if (!(rcond > kRetryRcond)) {
    // X badly scaled (DAREX 2.3: X = diag(1, 1 + eps²)): solve again with x = D x̃,
    // D = diag(X)^(-1/2) in powers of 2, where X̃ = DXD has a unit diagonal.
    VectorXd d = VectorXd::Ones(n);
    for (Index i = 0; i < n; ++i)
      if (std::isfinite(out.X(i, i)) && out.X(i, i) != 0.0) d(i) = pow2_near(1.0 / std::sqrt(std::abs(out.X(i, i))));
    out.X = dare_subspace(fn, A, B, Q, R, N, d, rcond);
  }
  DareResidual res = dare_residual(A, B, Q, R, N, out.X);
  // Newton (Hewer) refinement: Ac'ΔAc - Δ + Res = 0 with Ac = A - BK.
  for (int step = 0; step < 2; ++step) {
    // As for the CARE: no step on a residual within 4x its componentwise rounding level.
    const MatrixXd aX = out.X.cwiseAbs();
    const MatrixXd aF = (B.transpose() * out.X * A + N.transpose()).cwiseAbs();
    const double noise = kEps * (A.cwiseAbs().transpose() * aX * A.cwiseAbs() + aX +
                                 aF.transpose() * res.K.cwiseAbs() + Q.cwiseAbs())
                                    .norm();
    if (res.Res.norm() <= 4 * noise) break;
    const MatrixXd Ac = A - B * res.K;
    MatrixXd Xn;
    try {
      Xn = out.X + dlyap(Ac.transpose(), res.Res);
    } catch (const StructureError&) {
      break;
    }
    Xn = (0.5 * (Xn + Xn.transpose())).eval();
    DareResidual rn = dare_residual(A, B, Q, R, N, Xn);
    if (!(rn.rel < res.rel)) break;
    const bool converging = rn.rel < 0.25 * res.rel;
    out.X = Xn;
    res = rn;
    ++out.refinement_steps;
    if (!converging) break;
  }
  if (n <= kExtendedRefineMaxStates) {
    const int before = out.refinement_steps;
    refine_extended_dare(A, B, Q, R, N, res.K, out.X, out.refinement_steps);
    if (out.refinement_steps != before) res = dare_residual(A, B, Q, R, N, out.X);
  }
  out.K = res.K;
  out.residual = res.rel;
  out.poles = sort_roots(Eigen::EigenSolver<MatrixXd>(MatrixXd(A - B * out.K), false).eigenvalues());
  if (!(out.poles.cwiseAbs().maxCoeff() < 1))
    fail_structure(fn, A, B, true, "the computed closed loop A - BK is not stable");
  return out;
}

}  // namespace

namespace detail {
DareResult dare_solution(const char* fn, const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                         const MatrixXd* N) {
  return dare_full(fn, A, B, Q, R, N);
}
}  // namespace detail

Eigen::MatrixXd dare(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R) {
  return dare_full("dare", A, B, Q, R, nullptr).X;
}
Eigen::MatrixXd dare(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R, const MatrixXd& N) {
  return dare_full("dare", A, B, Q, R, &N).X;
}
DareResult dare_checked(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R) {
  return dare_full("dare_checked", A, B, Q, R, nullptr);
}
DareResult dare_checked(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                       const MatrixXd& N) {
  return dare_full("dare_checked", A, B, Q, R, &N);
}

}  // namespace ctl
