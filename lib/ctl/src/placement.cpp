#include "ctl/placement.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "ctl/analysis.hpp"
#include "checks.hpp"
#include "ctl/errors.hpp"
#include "ctl/polynomial.hpp"
#include "lapack_svd.hpp"
#include "number_text.hpp"

namespace ctl {

namespace {

using cd = std::complex<double>;
using Eigen::Index;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kConjTol = 1e-8;         // conjugate-pair matching, as poly() (polynomial.hpp)
constexpr double kPlaceTolerance = 1e-6;      // charpoly_error above which place() throws ...
constexpr double kBackwardTolerance = 1e-12;  // ... unless backward_error is below this
constexpr int kMaxSweeps = 50;            // KNV sweeps (each raises |det X|, stops at 1e-5 relative change)

// Desired poles sorted into real poles and conjugate pairs (p, conj p) with Im p > 0, the
// pairs adjacent; each pair is made exactly conjugate. Throws ValueError otherwise.
VectorXcd normalize_poles(const char* function, const VectorXcd& poles, Index n) {
  if (poles.size() != n)
    throw DimensionError(std::string(function) + ": poles must have " + std::to_string(n) + " entries (got " +
                         std::to_string(poles.size()) + ")");
  check::finite_complex(function, "poles", poles);
  std::vector<bool> used(static_cast<size_t>(n), false);
  VectorXcd out(n);
  Index k = 0;
  for (Index i = 0; i < n; ++i) {
    if (used[static_cast<size_t>(i)]) continue;
    used[static_cast<size_t>(i)] = true;
    const cd p = poles(i);
    if (p.imag() == 0.0) {
      out(k++) = p;
      continue;
    }
    Index best = -1;
    double dist = kConjTol * std::max(1.0, std::abs(p));
    for (Index j = 0; j < n; ++j) {
      if (used[static_cast<size_t>(j)]) continue;
      const double d = std::abs(poles(j) - std::conj(p));
      if (d <= dist && poles(j).imag() != 0.0) {
        dist = d;
        best = j;
      }
    }
    if (best < 0)
      throw ValueError(std::string(function) + ": poles must be closed under complex conjugation (no partner for " +
                       std::to_string(p.real()) + (p.imag() < 0 ? " - " : " + ") + std::to_string(std::abs(p.imag())) +
                       "i)");
    used[static_cast<size_t>(best)] = true;
    const cd q(p.real(), std::abs(p.imag()));
    out(k++) = q;
    out(k++) = std::conj(q);
  }
  return out;
}

void check_system(const char* function, const char* bname, const MatrixXd& A, const MatrixXd& B) {
  check::square(function, "A", A);
  check::finite(function, "A", A);
  check::rows(function, bname, B, A.rows());
  if (B.cols() == 0)
    throw DimensionError(std::string(function) + ": " + bname + " must have at least one column (got " +
                         check::shape(B) + ")");
  check::finite(function, bname, B);
}

void check_controllable(const char* function, const char* pair, const MatrixXd& A, const MatrixXd& B) {
  const int r = controllable_rank(A, B);
  if (r < A.rows())
    throw StructureError(std::string(function) + ": " + pair + " is not controllable (rank " + std::to_string(r) +
                         " < " + std::to_string(A.rows()) + ")");
}

// Exact power-of-2 state scaling for the pair: A ← D⁻¹AD, B ← D⁻¹B with the row norms of
// [A B] balanced against the column norms of A (Osborne's iteration, as SLICOT TB01ID with no
// outputs). Returns diag(D). Gains computed for the scaled pair map back as K = K_s D⁻¹.
VectorXd balance_pair(MatrixXd& A, MatrixXd& B) {
  const Index n = A.rows();
  VectorXd d = VectorXd::Ones(n);
  bool converged = false;
  for (int sweep = 0; sweep < 100 && !converged; ++sweep) {
    converged = true;
    for (Index i = 0; i < n; ++i) {
      const double c = A.col(i).cwiseAbs().sum() - std::abs(A(i, i));
      // (B.row(i) of a matrix without columns would offset its null data pointer: undefined)
      const double rb = B.cols() > 0 ? B.row(i).cwiseAbs().sum() : 0.0;
      const double r = A.row(i).cwiseAbs().sum() - std::abs(A(i, i)) + rb;
      if (c == 0.0 || r == 0.0) continue;
      double f = 1.0, cc = c, rr = r;
      while (cc < rr / 2.0) { cc *= 2.0; rr /= 2.0; f *= 2.0; }
      while (cc >= rr * 2.0) { cc /= 2.0; rr *= 2.0; f /= 2.0; }
      if ((cc + rr) < 0.95 * (c + r)) {
        converged = false;
        d(i) *= f;
        A.col(i) *= f;
        A.row(i) /= f;
        if (B.cols() > 0) B.row(i) /= f;
      }
    }
  }
  return d;
}

// Exact power-of-2 diagonal balancing D⁻¹FD (Parlett-Reinsch, as LAPACK xGEBAL without
// permutations): balance_pair with no inputs. Returns diag(D). Used only for the verification
// eigenvalue problem.
VectorXd balance_matrix(MatrixXd& F) {
  MatrixXd no_inputs(F.rows(), 0);
  return balance_pair(F, no_inputs);
}

// ---------------------------------------------------------------------------------------------
// Single input.

// Controller-Hessenberg form: Zᵀ A Z = H upper Hessenberg, Zᵀ b = β e₁ (Householder reflections:
// one that maps b to βe₁, then Eigen's Hessenberg reduction, whose reflections leave e₁ fixed).
struct ControllerHessenberg {
  MatrixXd H, Z;
  double beta = 0.0;
};

ControllerHessenberg controller_hessenberg(const MatrixXd& A, const VectorXd& b) {
  const Index n = A.rows();
  ControllerHessenberg ch;
  MatrixXd P = MatrixXd::Identity(n, n);
  if (n > 1) {
    VectorXd essential(n - 1);
    double tau = 0.0;
    b.makeHouseholder(essential, tau, ch.beta);
    VectorXd work(n);
    P.applyHouseholderOnTheLeft(essential, tau, work.data());
  } else {
    ch.beta = b(0);
  }
  const MatrixXd A1 = P * A * P.transpose();
  Eigen::HessenbergDecomposition<MatrixXd> hd(A1);
  ch.H = hd.matrixH();
  const MatrixXd Q = hd.matrixQ();
  ch.Z = P.transpose() * Q;
  return ch;
}

// A 2 x 2 unitary rotation G acting on coordinates (j, j+1).
struct Rotation {
  cd g11 = 1.0, g12 = 0.0, g21 = 0.0, g22 = 1.0;
};

// G with [a b] G = [0 ρ], ρ = ‖(a, b)‖: G = [b ā; -a b̄]/ρ.
Rotation zeroing_first(cd a, cd b) {
  const double rho = std::hypot(std::abs(a), std::abs(b));
  Rotation G;
  if (rho == 0.0) return G;
  G.g11 = b / rho;
  G.g12 = std::conj(a) / rho;
  G.g21 = -a / rho;
  G.g22 = std::conj(b) / rho;
  return G;
}

// M(:, j:j+1) ← M(:, j:j+1) G.
template <class Mat>
void rotate_columns(Mat& M, Index j, const Rotation& G) {
  for (Index r = 0; r < M.rows(); ++r) {
    const cd x = M(r, j), y = M(r, j + 1);
    M(r, j) = x * G.g11 + y * G.g21;
    M(r, j + 1) = x * G.g12 + y * G.g22;
  }
}

// M(j:j+1, :) ← Gᴴ M(j:j+1, :).
template <class Mat>
void rotate_rows(Mat& M, Index j, const Rotation& G) {
  for (Index c = 0; c < M.cols(); ++c) {
    const cd x = M(j, c), y = M(j + 1, c);
    M(j, c) = std::conj(G.g11) * x + std::conj(G.g21) * y;
    M(j + 1, c) = std::conj(G.g12) * x + std::conj(G.g22) * y;
  }
}

// Orthogonal deflation (Miminis-Paige / Petkov-Christov-Konstantinov type) in complex arithmetic
// on the controller-Hessenberg form. Returns the gain row in the Hessenberg coordinates.
Eigen::RowVectorXd deflation_gain(const ControllerHessenberg& ch, const VectorXcd& poles) {
  const Index n = ch.H.rows();
  MatrixXcd H = ch.H.cast<cd>();
  MatrixXcd Z = MatrixXcd::Identity(n, n);
  VectorXcd b = VectorXcd::Zero(n);
  b(0) = ch.beta;
  Eigen::RowVectorXcd k(n);
  std::vector<Rotation> rot(static_cast<size_t>(n));
  for (Index i = 0; i + 1 < n; ++i) {
    const cd lambda = poles(i);
    // Rows i+1..n-1 of H - λI (active columns i..n-1): their null vector is the closed-loop
    // eigenvector for λ (the feedback only changes row i of the active block). Right rotations
    // (j, j+1), j = n-2..i, reduce them to [0 R]; the first rotated coordinate is that vector.
    MatrixXcd W = H.block(i + 1, i, n - i - 1, n - i);
    for (Index r = 0; r < n - i - 1; ++r) W(r, r + 1) -= lambda;
    for (Index j = n - 2; j >= i; --j) {
      const Index wr = j - i, wc = j - i;  // W(wr, wc) is entry (j+1, j) of H - λI
      rot[static_cast<size_t>(j)] = zeroing_first(W(wr, wc), W(wr, wc + 1));
      rotate_columns(W, wc, rot[static_cast<size_t>(j)]);
    }
    // Similarity with all the rotations (right, then left), also on Z and b.
    for (Index j = n - 2; j >= i; --j) {
      rotate_columns(H, j, rot[static_cast<size_t>(j)]);
      rotate_columns(Z, j, rot[static_cast<size_t>(j)]);
    }
    for (Index j = n - 2; j >= i; --j) {
      rotate_rows(H, j, rot[static_cast<size_t>(j)]);
      rotate_rows(b, j, rot[static_cast<size_t>(j)]);
    }
    // Column i of the closed loop H - b k must be λ e_i from row i down: least squares for k_i
    // from its two equations (rows i and i+1; b has no entries below row i+1).
    const double nb = std::norm(b(i)) + std::norm(b(i + 1));
    k(i) = (std::conj(b(i)) * (H(i, i) - lambda) + std::conj(b(i + 1)) * H(i + 1, i)) / nb;
  }
  k(n - 1) = (H(n - 1, n - 1) - poles(n - 1)) / b(n - 1);
  // k is the gain in the rotated coordinates: back to the Hessenberg coordinates.
  const Eigen::RowVectorXcd kh = k * Z.adjoint();
  return kh.real();
}

// Ackermann's formula in controller-Hessenberg coordinates: 𝒞 is upper triangular with last
// diagonal entry β∏h_{i+1,i}, so k = e_nᵀφ(H)/(β∏h_{i+1,i}); e_nᵀφ(H) by products of the row
// vector with the factors (H - λI) (real) and (H² - 2aH + |λ|²I) (pairs).
Eigen::RowVectorXd hessenberg_ackermann_gain(const ControllerHessenberg& ch, const VectorXcd& poles) {
  const Index n = ch.H.rows();
  Eigen::RowVectorXd v = Eigen::RowVectorXd::Zero(n);
  v(n - 1) = 1.0;
  for (Index i = 0; i < n; ++i) {
    const cd p = poles(i);
    if (p.imag() == 0.0) {
      v = (v * ch.H - p.real() * v).eval();
    } else {
      const Eigen::RowVectorXd vh = v * ch.H;
      v = (vh * ch.H - 2.0 * p.real() * vh + std::norm(p) * v).eval();
      ++i;
    }
  }
  double scale = ch.beta;
  for (Index i = 0; i + 1 < n; ++i) scale *= ch.H(i + 1, i);
  return v / scale;
}

// ---------------------------------------------------------------------------------------------
// Verification.

// Backward error of the desired poles as eigenvalues of F (placement.hpp, PlaceResult): for each
// distinct pole λ, inverse iteration on F - λI (LU with partial pivoting; as in LAPACK's dlaein,
// pivots below eps·‖F‖ raised to it and the first step U x = (1, ..., 1)ᵀ; at most 4 steps) gives x and
// r = (F - λI)x; λ is an exact eigenvalue of F - r xᴴ/‖x‖², a perturbation of 2-norm ‖r‖/‖x‖.
double pole_backward_error(const MatrixXd& F, const VectorXcd& poles) {
  const Index n = F.rows();
  const double normF = F.norm();
  if (normF == 0.0) return 0.0;
  double worst = 0.0;
  for (Index i = 0; i < n; ++i) {
    if (poles(i).imag() < 0.0 || (i > 0 && poles(i) == poles(i - 1))) continue;  // conjugate or repeat: same η
    MatrixXcd M = F.cast<cd>();
    M.diagonal().array() -= poles(i);
    const Eigen::PartialPivLU<MatrixXcd> lu(M);
    MatrixXcd LU = lu.matrixLU();
    for (Index k = 0; k < n; ++k)
      if (std::abs(LU(k, k)) < kEps * normF) LU(k, k) = kEps * normF;
    VectorXcd x = VectorXcd::Ones(n);
    double eta = std::numeric_limits<double>::infinity();
    for (int step = 0; step < 4; ++step) {
      VectorXcd y = x / x.norm();
      if (step > 0) {
        y = (lu.permutationP() * y).eval();
        LU.triangularView<Eigen::UnitLower>().solveInPlace(y);
      }
      LU.triangularView<Eigen::Upper>().solveInPlace(y);
      x = y;
      const double e = (M * x).norm() / (x.norm() * normF);
      if (!(e < 0.5 * eta)) {
        eta = std::min(eta, e);
        break;
      }
      eta = e;
    }
    worst = std::max(worst, eta);
  }
  return worst;
}

void verify(PlaceResult& res, const MatrixXd& A, const MatrixXd& B, const VectorXcd& poles) {
  const Index n = A.rows();
  MatrixXd F = A - B * res.K;
  res.backward_error = pole_backward_error(F, poles);
  const VectorXd d = balance_matrix(F);
  Eigen::EigenSolver<MatrixXd> es(F, true);
  if (es.info() != Eigen::Success) throw ConvergenceError("place: the verification eigenvalue iteration failed");
  const VectorXcd got = es.eigenvalues();
  res.poles = sort_roots(got);
  // Greedy nearest matching of the desired poles to the computed ones.
  std::vector<bool> used(static_cast<size_t>(n), false);
  res.pole_error = 0.0;
  for (Index i = 0; i < n; ++i) {
    Index best = 0;
    double dist = std::numeric_limits<double>::infinity();
    for (Index j = 0; j < n; ++j)
      if (!used[static_cast<size_t>(j)] && std::abs(got(j) - poles(i)) < dist) {
        dist = std::abs(got(j) - poles(i));
        best = j;
      }
    used[static_cast<size_t>(best)] = true;
    res.pole_error = std::max(res.pole_error, dist / std::max(1.0, std::abs(poles(i))));
  }
  // Characteristic polynomial of A - BK against the desired one, coefficient by coefficient,
  // relative to the coefficients of ∏(s + max(|pᵢ|, 1)) (positive, they bound |c_k|; the floor 1
  // matches the relative pole error and keeps poles near 0 from dividing by ~0).
  const VectorXd c_got = poly(got), c_want = poly(poles);
  const VectorXd c_bar = poly(-poles.cwiseAbs().cwiseMax(1.0).cast<cd>());
  res.charpoly_error = 0.0;
  for (Index k = 1; k <= n; ++k)
    res.charpoly_error = std::max(res.charpoly_error, std::abs(c_got(k) - c_want(k)) / c_bar(k));
  // Eigenvector matrix of A - BK = D (D⁻¹FD) D⁻¹, unit columns.
  MatrixXcd X = d.cast<cd>().asDiagonal() * es.eigenvectors();
  for (Index j = 0; j < n; ++j) X.col(j).normalize();
  const VectorXd s = detail::singular_values("place", X);
  res.eigvec_cond = s(n - 1) > 0.0 ? s(0) / s(n - 1) : std::numeric_limits<double>::infinity();
}

// Single-input gain for (A, b), the better (smaller charpoly_error) of the deflation and the
// Hessenberg-Ackermann gains.
PlaceResult single_input(const MatrixXd& A, const VectorXd& b, const VectorXcd& poles) {
  const ControllerHessenberg ch = controller_hessenberg(A, b);
  const MatrixXd bm = b;
  PlaceResult best;
  best.K = deflation_gain(ch, poles) * ch.Z.transpose();
  best.method = "single-input Hessenberg deflation";
  verify(best, A, bm, poles);
  PlaceResult alt;
  alt.K = hessenberg_ackermann_gain(ch, poles) * ch.Z.transpose();
  alt.method = "single-input Ackermann on the Hessenberg form";
  if (alt.K.allFinite()) {
    verify(alt, A, bm, poles);
    if (alt.charpoly_error < best.charpoly_error) best = alt;
  }
  return best;
}

// ---------------------------------------------------------------------------------------------
// Multi-input: Kautsky-Nichols-Van Dooren method 0.

// Orthonormal basis of ker(U₁ᴴ(A - λI)) (n x r): the last r columns of the unitary factor of
// a QR of its adjoint (n x (n-r), full column rank for a controllable pair).
MatrixXcd admissible_subspace(const MatrixXd& A, const MatrixXd& U1, cd lambda, Index r) {
  const Index n = A.rows();
  if (U1.cols() == 0) return MatrixXcd::Identity(n, n);
  if (lambda.imag() == 0.0) {  // real pole: real arithmetic, a real basis
    MatrixXd M = A;
    M.diagonal().array() -= lambda.real();
    Eigen::HouseholderQR<MatrixXd> qr((U1.transpose() * M).transpose());
    const MatrixXd Q = qr.householderQ();
    return Q.rightCols(r).cast<cd>();
  }
  MatrixXcd M = A.cast<cd>();
  M.diagonal().array() -= lambda;
  const MatrixXcd N = (U1.transpose().cast<cd>() * M).adjoint();  // n x (n-r)
  Eigen::HouseholderQR<MatrixXcd> qr(N);
  const MatrixXcd Q = qr.householderQ();
  return Q.rightCols(r);
}

// Unit vector orthogonal to all columns of X except column j.
VectorXcd complement_vector(const MatrixXcd& X, Index j) {
  const Index n = X.rows();
  MatrixXcd Y(n, n - 1);
  Y << X.leftCols(j), X.rightCols(n - 1 - j);
  Eigen::HouseholderQR<MatrixXcd> qr(Y);
  const MatrixXcd Q = qr.householderQ();
  return Q.col(n - 1);
}

// Real orthonormal basis (n x 2) of the orthogonal complement of all columns of X except j and
// j+1 (a conjugate pair): that span is conjugation invariant, so its complement is spanned by
// the real and imaginary parts of any complex basis of it.
MatrixXd real_complement_pair(const MatrixXcd& X, Index j) {
  const Index n = X.rows();
  MatrixXcd Y(n, n - 2);
  Y << X.leftCols(j), X.rightCols(n - 2 - j);
  Eigen::HouseholderQR<MatrixXcd> qr(Y);
  const MatrixXcd Q = qr.householderQ();
  MatrixXd W(n, 4);
  W << Q.col(n - 2).real(), Q.col(n - 2).imag(), Q.col(n - 1).real(), Q.col(n - 1).imag();
  return detail::svd("place", W, detail::SingularVectors::thin_u).U.leftCols(2);
}

// Best eigenvector x = Sw (unit w) for a conjugate pair given the other columns: with Y the real
// basis above and a = YᵀSw, |det X| is proportional to |det[a, ā]| = 2|Im(a₁ā₂)| = 2|wᴴHw| with
// the Hermitian H = (m₂ᴴm₁ - m₁ᴴm₂)/(2i) (mₖ the rows of YᵀS): the eigenvector of H of largest
// |eigenvalue| maximizes it (the exact rank-two update for the pair).
VectorXcd best_pair_vector(const MatrixXcd& S, const MatrixXd& Y) {
  const MatrixXcd M = Y.transpose().cast<cd>() * S;  // 2 x r
  const MatrixXcd P = M.row(1).adjoint() * M.row(0);
  const MatrixXcd H = (P - P.adjoint()) / cd(0.0, 2.0);
  Eigen::SelfAdjointEigenSolver<MatrixXcd> es(H);
  const VectorXd ev = es.eigenvalues();
  const Index k = std::abs(ev(0)) > std::abs(ev(ev.size() - 1)) ? 0 : ev.size() - 1;
  return S * es.eigenvectors().col(k);
}

double abs_det(const MatrixXcd& X) { return std::abs(X.partialPivLu().determinant()); }

PlaceResult knv(const MatrixXd& A, const MatrixXd& U0, const MatrixXd& U1, const MatrixXd& Z,
                const VectorXcd& poles) {
  const Index n = A.rows(), r = U0.cols();
  PlaceResult res;
  res.method = "robust (KNV method 0)";
  // Poles of the same value share Sⱼ and take different starting columns of it.
  std::vector<MatrixXcd> S(static_cast<size_t>(n));
  MatrixXcd X(n, n);
  for (Index j = 0; j < n; ++j) {
    Index rep = 0;
    for (Index i = 0; i < j; ++i)
      if (poles(i) == poles(j)) ++rep;
    if (rep > 0 && poles(j).imag() < 0) rep = 0;  // the conjugate of a pair is not a repetition
    S[static_cast<size_t>(j)] = admissible_subspace(A, U1, poles(j), r);
    if (poles(j).imag() < 0.0) {
      X.col(j) = X.col(j - 1).conjugate();
    } else if (r == n) {
      // Square B: any closed loop is reachable, take X = I (real form).
      X.col(j) = VectorXcd::Unit(n, j);
      if (poles(j).imag() > 0.0) X.col(j) = (X.col(j) + cd(0.0, 1.0) * VectorXcd::Unit(n, j + 1)) / std::sqrt(2.0);
    } else {
      X.col(j) = S[static_cast<size_t>(j)].col(rep % r);
    }
  }
  if (r < n) {
    double det = abs_det(X);
    for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
      for (Index j = 0; j < n; ++j) {
        const cd p = poles(j);
        const MatrixXcd& Sj = S[static_cast<size_t>(j)];
        if (p.imag() < 0.0) continue;  // follows its partner
        if (p.imag() > 0.0) {
          const VectorXcd x = best_pair_vector(Sj, real_complement_pair(X, j));
          X.col(j) = x;
          X.col(j + 1) = x.conjugate();
          continue;
        }
        // Real pole: x ∝ projection onto Sⱼ of the unit vector y orthogonal to the other
        // columns (maximizes |yᴴx| = |det X|/|det of the rest|). The span of the other columns
        // is conjugation invariant, so y is a real vector times a phase: make it real.
        VectorXcd y = complement_vector(X, j);
        Index im = 0;
        y.cwiseAbs().maxCoeff(&im);
        y *= std::conj(y(im)) / std::abs(y(im));
        const VectorXd yr = y.real();
        const VectorXd x = (Sj.real() * (Sj.real().transpose() * yr));
        const double nx = x.norm();
        if (nx <= 10.0 * kEps) continue;  // y ⟂ Sⱼ: keep the current vector
        X.col(j) = (x / nx).cast<cd>();
      }
      ++res.iterations;
      const double det_new = abs_det(X);
      const bool done = std::abs(det_new - det) <= 1e-5 * std::max(det_new, det);
      det = det_new;
      if (done) break;
    }
  }
  // Real closed loop M = X_r Λ_r X_r⁻¹ (pairs as [Re x, Im x] with the block [a b; -b a]).
  MatrixXd Xr(n, n), XL = MatrixXd::Zero(n, n);
  for (Index j = 0; j < n; ++j) {
    const cd p = poles(j);
    if (p.imag() == 0.0) {
      Xr.col(j) = X.col(j).real();
      XL.col(j) = p.real() * Xr.col(j);
    } else {
      Xr.col(j) = X.col(j).real();
      Xr.col(j + 1) = X.col(j).imag();
      XL.col(j) = p.real() * Xr.col(j) - p.imag() * Xr.col(j + 1);
      XL.col(j + 1) = p.imag() * Xr.col(j) + p.real() * Xr.col(j + 1);
      ++j;
    }
  }
  // M = XL Xr⁻¹ via Mᵀ = Xr⁻ᵀ XLᵀ.
  const MatrixXd M = Xr.transpose().partialPivLu().solve(XL.transpose()).transpose();
  res.K = Z.completeOrthogonalDecomposition().solve(U0.transpose() * (A - M));
  return res;
}

// Multiplicity of the most repeated pole (exact equality: the caller's repeated poles).
Index max_multiplicity(const VectorXcd& poles) {
  Index best = 0;
  for (Index i = 0; i < poles.size(); ++i) best = std::max(best, static_cast<Index>((poles.array() == poles(i)).count()));
  return best;
}

// The gain for a checked, controllable, balanced pair (the dispatch described in placement.hpp).
PlaceResult place_balanced(const char* function, const MatrixXd& A, const MatrixXd& B, const VectorXcd& poles);

PlaceResult place_impl(const char* function, const MatrixXd& A, const MatrixXd& B, const VectorXcd& poles_in) {
  check_system(function, "B", A, B);
  const VectorXcd poles = normalize_poles(function, poles_in, A.rows());
  check_controllable(function, "(A, B)", A, B);
  // Work on the exactly balanced pair (the answer must not depend on the units of the states),
  // verify in the original coordinates.
  MatrixXd As = A, Bs = B;
  const VectorXd d = balance_pair(As, Bs);
  PlaceResult res = place_balanced(function, As, Bs, poles);
  res.K = res.K * d.cwiseInverse().asDiagonal();
  verify(res, A, B, poles);
  return res;
}

PlaceResult place_balanced(const char* function, const MatrixXd& A, const MatrixXd& B, const VectorXcd& poles) {
  const Index n = A.rows();
  // B = Q R Pᵀ: rank r, U₀ = Q(:, 1:r), U₁ = Q(:, r+1:n), B = U₀ Z with Z = R(1:r, :) Pᵀ.
  Eigen::ColPivHouseholderQR<MatrixXd> qr(B);
  const Index r = qr.rank();
  const MatrixXd Q = qr.householderQ();
  const MatrixXd U0 = Q.leftCols(r), U1 = Q.rightCols(n - r);
  MatrixXd R = qr.matrixR().topRows(r);
  for (Index j = 0; j < r; ++j) R.col(j).tail(r - 1 - j).setZero();  // below the diagonal: Householder vectors
  const MatrixXd Z = R * qr.colsPermutation().transpose();
  PlaceResult res;
  if (r >= 2 && max_multiplicity(poles) <= r) {
    res = knv(A, U0, U1, Z, poles);
    verify(res, A, B, poles);
    return res;
  }
  // Single-input problems on (A, U₀g) for a few unit directions g of the range: the basis
  // columns and their normalized sum (generic); the controllable ones are tried, best kept.
  std::vector<VectorXd> dirs;
  for (Index i = 0; i < r; ++i) dirs.push_back(VectorXd::Unit(r, i));
  if (r > 1) dirs.push_back(VectorXd::Ones(r) / std::sqrt(static_cast<double>(r)));
  bool found = false;
  for (const VectorXd& g : dirs) {
    const VectorXd b = U0 * g;
    if (controllable_rank(A, b) < n) continue;
    PlaceResult cand = single_input(A, b, poles);
    // u = -g kx through B: B K = U₀ Z K = U₀ g k, K = Z⁺ g k.
    const MatrixXd gk = g * cand.K;
    cand.K = Z.completeOrthogonalDecomposition().solve(gk);
    verify(cand, A, B, poles);
    if (!found || cand.charpoly_error < res.charpoly_error) res = cand;
    found = true;
  }
  if (!found)
    throw ValueError(std::string(function) + ": poles repeated more than rank(B) = " + std::to_string(r) +
                     " times need a single-input direction, and no tried direction of B gives a controllable pair");
  return res;
}

}  // namespace

Eigen::MatrixXd acker(const Eigen::MatrixXd& A, const Eigen::MatrixXd& b, const Eigen::VectorXcd& poles) {
  check::square("acker", "A", A);
  check::finite("acker", "A", A);
  const Index n = A.rows();
  check::rows("acker", "b", b, n);
  if (b.cols() != 1)
    throw DimensionError("acker: b must have 1 column, use place for multi-input systems (got " + check::shape(b) +
                         ")");
  check::finite("acker", "b", b);
  const VectorXcd p = normalize_poles("acker", poles, n);
  check_controllable("acker", "(A, b)", A, b);
  // φ(A) by Horner's rule on the coefficients of ∏(s - pᵢ).
  const VectorXd phi = poly(p);
  MatrixXd P = phi(0) * MatrixXd::Identity(n, n);
  for (Index k = 1; k <= n; ++k) {
    P = (P * A).eval();
    P.diagonal().array() += phi(k);
  }
  // (8-5) in Ackermann's form: K = e_nᵀ𝒞⁻¹φ(A), with 𝒞ᵀw = e_n solved by QR.
  const MatrixXd C = ctrb(A, b);
  const VectorXd w = C.transpose().colPivHouseholderQr().solve(VectorXd::Unit(n, n - 1));
  return w.transpose() * P;
}

PlaceResult placement_errors(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& K,
                             const Eigen::VectorXcd& poles) {
  check_system("placement_errors", "B", A, B);
  check::size("placement_errors", "K", K, B.cols(), A.rows());
  check::finite("placement_errors", "K", K);
  PlaceResult res;
  res.K = K;
  res.method = "given";
  verify(res, A, B, normalize_poles("placement_errors", poles, A.rows()));
  return res;
}

PlaceResult place_checked(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::VectorXcd& poles) {
  return place_impl("place_checked", A, B, poles);
}

Eigen::MatrixXd place(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::VectorXcd& poles) {
  PlaceResult res = place_impl("place", A, B, poles);
  if (!(res.charpoly_error <= kPlaceTolerance) && !(res.backward_error <= kBackwardTolerance))
    throw ConvergenceError("place: the poles are not placed to working accuracy (characteristic polynomial error " +
                           detail::num(res.charpoly_error) + " > 1e-6 and backward error " +
                           detail::num(res.backward_error) +
                           " > 1e-12; eigenvector condition number of A - BK " + detail::num(res.eigvec_cond) +
                           "); the pair is too close to uncontrollable");
  return res.K;
}

}  // namespace ctl
