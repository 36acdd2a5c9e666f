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

// max over the desired poles p of |p_got - p| / max(|p|, 1), each desired pole in turn taking the
// nearest unused computed one (greedy matching).
template <class Vec>
double matched_pole_error(const Vec& got, const VectorXcd& poles) {
  const Index n = poles.size();
  std::vector<bool> used(static_cast<size_t>(n), false);
  double worst = 0.0;
  for (Index i = 0; i < n; ++i) {
    Index best = 0;
    double dist = std::numeric_limits<double>::infinity();
    for (Index j = 0; j < n; ++j) {
      const double dj = static_cast<double>(std::abs(got(j) - std::complex<typename Vec::Scalar::value_type>(poles(i))));
      if (!used[static_cast<size_t>(j)] && dj < dist) {
        dist = dj;
        best = j;
      }
    }
    used[static_cast<size_t>(best)] = true;
    worst = std::max(worst, dist / std::max(1.0, std::abs(poles(i))));
  }
  return worst;
}

// The pole error of the closed loop as a user forms it, fl(A - BK) in double, with its
// eigenvalues computed in long double (64-bit mantissa, on the exactly balanced matrix): the
// double eigenvalues of verify() carry an error of the size of the rounding of A - BK itself, so
// they cannot tell two gains apart at that level.
double pole_error_extended(const MatrixXd& A, const MatrixXd& B, const MatrixXd& K, const VectorXcd& poles) {
  using MatrixXld = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  MatrixXd F = A - B * K;
  balance_matrix(F);
  const Eigen::EigenSolver<MatrixXld> es(F.cast<long double>(), false);
  if (es.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
  return matched_pole_error(es.eigenvalues(), poles);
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
  res.pole_error = matched_pole_error(got, poles);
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

// Unit vector orthogonal to all columns of X except column j (by a QR of the others).
VectorXcd complement_by_qr(const MatrixXcd& X, Index j) {
  const Index n = X.rows();
  MatrixXcd Y(n, n - 1);
  Y << X.leftCols(j), X.rightCols(n - 1 - j);
  Eigen::HouseholderQR<MatrixXcd> qr(Y);
  const MatrixXcd Q = qr.householderQ();
  return Q.col(n - 1);
}

// The sweeps need, for each column j, the complement of the other columns: row j of X⁻¹ is
// orthogonal to every column but the j-th, so X⁻¹ is kept (inverted once per sweep, then
// Sherman-Morrison updates, O(n²) per changed column instead of a QR of the other columns).
// While X is nearly singular (reciprocal condition below 1e-10, e.g. a start whose columns
// coincide), the complements come from QRs of the other columns instead.
class EigenvectorMatrix {
 public:
  explicit EigenvectorMatrix(MatrixXcd X) : X_(std::move(X)) { refresh(); }
  const MatrixXcd& X() const { return X_; }
  double abs_det() const { return abs_det_; }

  // Unit vector orthogonal to all columns but j.
  VectorXcd complement(Index j) const {
    return singular_ ? complement_by_qr(X_, j) : VectorXcd(Xinv_.row(j).adjoint().normalized());
  }

  // Real basis (n x 2) of the complement of all columns but the pair j, j+1: that span is
  // conjugation invariant, so it is spanned by the real and imaginary parts of a complex basis
  // (rows j and j+1 of X⁻¹ are conjugates, as the columns are: one of them suffices).
  MatrixXd pair_complement(Index j) const {
    const Index n = X_.rows();
    if (!singular_) {
      const VectorXcd y = complement(j);
      MatrixXd Y(n, 2);
      Y << y.real(), y.imag();
      return Y;
    }
    MatrixXcd Y(n, n - 2);
    Y << X_.leftCols(j), X_.rightCols(n - 2 - j);
    Eigen::HouseholderQR<MatrixXcd> qr(Y);
    const MatrixXcd Q = qr.householderQ();
    MatrixXd W(n, 4);
    W << Q.col(n - 2).real(), Q.col(n - 2).imag(), Q.col(n - 1).real(), Q.col(n - 1).imag();
    return detail::svd("place", W, detail::SingularVectors::thin_u).U.leftCols(2);
  }

  void set_column(Index j, const VectorXcd& x) {
    X_.col(j) = x;
    if (singular_) return;
    const VectorXcd v = Xinv_ * x;  // X⁻¹ x_new; (X⁻¹ x_old)_j = 1
    if (!(std::abs(v(j)) > 1e-8)) {  // nearly singular update: invert afresh
      refresh();
      return;
    }
    VectorXcd u = v;
    u(j) -= 1.0;
    const Eigen::RowVectorXcd row = Xinv_.row(j) / v(j);
    Xinv_.noalias() -= u * row;
    if (!Xinv_.allFinite()) refresh();
  }

  // X⁻¹ and |det X| from a fresh LU (once per sweep, to stop the updates from drifting).
  void refresh() {
    const Eigen::PartialPivLU<MatrixXcd> lu(X_);
    abs_det_ = std::abs(lu.determinant());
    singular_ = !(lu.rcond() > 1e-10);
    if (!singular_) Xinv_ = lu.inverse();
    if (!Xinv_.allFinite()) singular_ = true;
  }

 private:
  MatrixXcd X_, Xinv_;
  double abs_det_ = 0.0;
  bool singular_ = true;
};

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

// Square B: any closed loop is reachable, X = I in real form (a pair takes (e_j ± i e_{j+1})/√2).
MatrixXcd square_input_start(const VectorXcd& poles) {
  const Index n = poles.size();
  MatrixXcd X = MatrixXcd::Identity(n, n);
  for (Index j = 0; j < n; ++j)
    if (poles(j).imag() > 0.0) {
      X.col(j) = (VectorXcd::Unit(n, j) + cd(0.0, 1.0) * VectorXcd::Unit(n, j + 1)) / std::sqrt(2.0);
      X.col(j + 1) = X.col(j).conjugate();
      ++j;
    }
  return X;
}

// The unit vector of span(basis) (orthonormal columns) farthest from the columns chosen so far
// (P the projector onto their orthogonal complement: basis·w with w the top eigenvector of
// basisᴴ P basis). For a conjugate pair (pair = true), of w = v₁, v₂, (v₁ ± i v₂)/√2 (v₁, v₂ the
// top two such eigenvectors) the one with the largest area ‖Px‖⁴ − |xᵀPx|² of [Px, Px̄]: x and x̄
// must be independent too, which a nearly real x (the subspace of a pole near the real axis) is
// not. A real vector is returned real.
VectorXcd farthest_vector(const MatrixXcd& basis, const MatrixXcd& chosen, bool pair) {
  const Index n = basis.rows(), d = basis.cols();
  MatrixXcd P = MatrixXcd::Identity(n, n);
  if (chosen.cols() > 0) {
    const Eigen::HouseholderQR<MatrixXcd> qr(chosen);
    const MatrixXcd Q = MatrixXcd(qr.householderQ()).leftCols(chosen.cols());
    P -= Q * Q.adjoint();
  }
  const Eigen::SelfAdjointEigenSolver<MatrixXcd> es(basis.adjoint() * P * basis);
  const VectorXcd v1 = es.eigenvectors().col(d - 1);
  if (!pair) {
    VectorXcd x = basis * v1;
    Index im = 0;
    x.cwiseAbs().maxCoeff(&im);
    return (x * (std::conj(x(im)) / std::abs(x(im)))).real().normalized().cast<cd>();
  }
  std::vector<VectorXcd> candidates{v1};
  if (d >= 2) {
    const VectorXcd v2 = es.eigenvectors().col(d - 2);
    candidates.push_back(v2);
    candidates.push_back((v1 + cd(0.0, 1.0) * v2) / std::sqrt(2.0));
    candidates.push_back((v1 - cd(0.0, 1.0) * v2) / std::sqrt(2.0));
  }
  VectorXcd best_x;
  double best = -1.0;
  for (const VectorXcd& w : candidates) {
    const VectorXcd x = basis * w, px = P * x;
    const double area = std::pow(px.squaredNorm(), 2) - std::norm((x.transpose() * px).value());
    if (area > best) {
      best = area;
      best_x = x;
    }
  }
  return best_x;
}

// Starting eigenvectors for the sweeps, column by column: each the farthest_vector of its Sⱼ from
// the columns before. Starting from the first columns of the Sⱼ instead, many columns can
// coincide (det X = 0) and the sweeps, which only raise |det X|, stall in a poor local maximum
// (seen: cond 7e6 for poles ±1e-6 i, where x must also be far from x̄).
MatrixXcd greedy_start(const std::vector<MatrixXcd>& S, const VectorXcd& poles) {
  const Index n = poles.size();
  MatrixXcd X(n, n);
  for (Index j = 0; j < n; ++j) {
    const bool pair = poles(j).imag() != 0.0;
    X.col(j) = farthest_vector(S[static_cast<size_t>(j)], X.leftCols(j), pair);
    if (pair) {
      X.col(j + 1) = X.col(j).conjugate();
      ++j;
    }
  }
  return X;
}

// KNV's own start: the first columns of the Sⱼ (poles of the same value take different columns).
MatrixXcd first_columns_start(const std::vector<MatrixXcd>& S, const VectorXcd& poles) {
  const Index n = poles.size();
  MatrixXcd X(n, n);
  for (Index j = 0; j < n; ++j) {
    if (poles(j).imag() < 0.0) {
      X.col(j) = X.col(j - 1).conjugate();
      continue;
    }
    const MatrixXcd& Sj = S[static_cast<size_t>(j)];
    const Index rep = (poles.head(j).array() == poles(j)).count();
    X.col(j) = Sj.col(rep % Sj.cols());
  }
  return X;
}

// KNV method 0 sweeps on X (columns xⱼ ∈ Sⱼ, unit, pairs conjugate) until |det X| changes by
// less than 1e-5 relative; returns the number of sweeps.
int knv_sweeps(const std::vector<MatrixXcd>& S, const VectorXcd& poles, MatrixXcd& X) {
  const Index n = poles.size();
  EigenvectorMatrix E(X);
  int sweeps = 0;
  while (sweeps < kMaxSweeps) {
    const double det = E.abs_det();
    for (Index j = 0; j < n; ++j) {
      const cd p = poles(j);
      const MatrixXcd& Sj = S[static_cast<size_t>(j)];
      if (p.imag() < 0.0) continue;  // follows its partner
      if (p.imag() > 0.0) {
        const VectorXcd x = best_pair_vector(Sj, E.pair_complement(j));
        E.set_column(j, x);
        E.set_column(j + 1, x.conjugate());
        continue;
      }
      // Real pole: x ∝ projection onto Sⱼ of the unit vector y orthogonal to the other
      // columns (maximizes |yᴴx| = |det X|/|det of the rest|). The span of the other columns
      // is conjugation invariant, so y is a real vector times a phase: make it real.
      VectorXcd y = E.complement(j);
      Index im = 0;
      y.cwiseAbs().maxCoeff(&im);
      y *= std::conj(y(im)) / std::abs(y(im));
      const VectorXd yr = y.real();
      const VectorXd x = (Sj.real() * (Sj.real().transpose() * yr));
      const double nx = x.norm();
      if (nx <= 10.0 * kEps) continue;  // y ⟂ Sⱼ: keep the current vector
      E.set_column(j, (x / nx).cast<cd>());
    }
    ++sweeps;
    E.refresh();
    if (std::abs(E.abs_det() - det) <= 1e-5 * std::max(E.abs_det(), det)) break;
  }
  X = E.X();
  return sweeps;
}

// The gain for eigenvectors X: the real closed loop M = X_r Λ_r X_r⁻¹ (pairs as [Re x, Im x]
// with the block [a b; -b a]), K = Z⁺U₀ᵀ(A - M).
MatrixXd gain_from_eigenvectors(const MatrixXd& A, const MatrixXd& U0, const MatrixXd& Z, const MatrixXcd& X,
                                const VectorXcd& poles) {
  const Index n = A.rows();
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
  return Z.completeOrthogonalDecomposition().solve(U0.transpose() * (A - M));
}

// KNV method 0 from both starts (greedy_start and first_columns_start; one start for square B,
// where X = I needs no sweeps): the sweeps only climb to a local maximum of |det X|, and which
// one is reached depends on the start.
std::vector<PlaceResult> knv_candidates(const MatrixXd& A, const MatrixXd& U0, const MatrixXd& U1,
                                        const MatrixXd& Z, const VectorXcd& poles) {
  const Index n = A.rows(), r = U0.cols();
  std::vector<MatrixXcd> S(static_cast<size_t>(n));
  for (Index j = 0; j < n; ++j) S[static_cast<size_t>(j)] = admissible_subspace(A, U1, poles(j), r);
  std::vector<MatrixXcd> starts;
  if (r == n) {
    starts.push_back(square_input_start(poles));
  } else {
    starts.push_back(greedy_start(S, poles));
    starts.push_back(first_columns_start(S, poles));
  }
  std::vector<PlaceResult> out;
  for (MatrixXcd& X : starts) {
    PlaceResult res;
    res.method = "robust (KNV method 0)";
    if (r < n) res.iterations = knv_sweeps(S, poles, X);
    res.K = gain_from_eigenvectors(A, U0, Z, X, poles);
    out.push_back(res);
  }
  return out;
}

// Multiplicity of the most repeated pole (exact equality: the caller's repeated poles), of all
// poles or of the complex ones only.
Index max_multiplicity(const VectorXcd& poles, bool complex_only = false) {
  Index best = 0;
  for (Index i = 0; i < poles.size(); ++i)
    if (!complex_only || poles(i).imag() != 0.0)
      best = std::max(best, static_cast<Index>((poles.array() == poles(i)).count()));
  return best;
}

// Multi-input, a real pole λ repeated k > r = rank B times: at most r independent eigenvectors
// exist (Sλ has dimension r), so λ needs Jordan chains. It gets r chains of lengths ⌈k/r⌉ or
// ⌊k/r⌋, the smallest blocks a gain can give: through a single-input direction λ is one k x k
// block, whose rounding moves it by ~u^(1/k) instead of ~u^(1/⌈k/r⌉). A chain v₁, v₂, ... has
// v₁ ∈ Sλ and U₁ᵀ((A − λI)v_{i+1} − γᵢvᵢ) = 0, so that (A − BK − λI)v_{i+1} = γᵢvᵢ: v_{i+1} lies in
// span{T⁺U₁ᵀvᵢ, Sλ} (T = U₁ᵀ(A − λI)), taken as the farthest_vector of that span, and γᵢ ≠ 0 is its
// component along T⁺U₁ᵀvᵢ. The other poles take their Sⱼ, as in greedy_start. With the real block
// matrix J_r (λ on the diagonal, the γᵢ above it, pairs as [a b; -b a]), M = X_r J_r X_r⁻¹ and
// K = Z⁺U₀ᵀ(A − M). Returns an empty K when a chain breaks (γᵢ ≈ 0) or X_r is singular.
PlaceResult jordan_chain_gain(const MatrixXd& A, const MatrixXd& U0, const MatrixXd& U1, const MatrixXd& Z,
                              const VectorXcd& poles) {
  const Index n = A.rows(), r = U0.cols();
  PlaceResult res;
  res.method = "multi-input Jordan chains";
  MatrixXd Xr(n, n), Jr = MatrixXd::Zero(n, n);
  MatrixXcd chosen(n, 0);
  auto choose = [&](const VectorXcd& x) {
    chosen.conservativeResize(Eigen::NoChange, chosen.cols() + 1);
    chosen.col(chosen.cols() - 1) = x;
  };
  Index c = 0;
  std::vector<bool> done(static_cast<size_t>(n), false);
  for (Index j = 0; j < n; ++j) {
    if (done[static_cast<size_t>(j)]) continue;
    const cd p = poles(j);
    const Index k = (poles.array() == p).count();
    for (Index i = j; i < n; ++i)
      if (poles(i) == p) done[static_cast<size_t>(i)] = true;
    const MatrixXcd S = admissible_subspace(A, U1, p, r);
    if (p.imag() > 0.0) {  // a pair, k times (k <= r: the caller checked)
      for (Index t = 0; t < k; ++t) {
        const VectorXcd x = farthest_vector(S, chosen, true);
        choose(x);
        choose(x.conjugate());
        Xr.col(c) = x.real();
        Xr.col(c + 1) = x.imag();
        Jr(c, c) = Jr(c + 1, c + 1) = p.real();
        Jr(c, c + 1) = p.imag();
        Jr(c + 1, c) = -p.imag();
        c += 2;
      }
      continue;
    }
    if (p.imag() < 0.0) continue;  // placed with its partner
    // Real λ: chains of lengths ⌈k/r⌉ (the first k mod r) and ⌊k/r⌋, built level by level.
    const Index chains = std::min(k, r);
    std::vector<Index> length(static_cast<size_t>(chains), k / chains), last(static_cast<size_t>(chains), -1);
    for (Index q = 0; q < k % chains; ++q) ++length[static_cast<size_t>(q)];
    MatrixXd T = A;
    T.diagonal().array() -= p.real();
    T = (U1.transpose() * T).eval();
    const auto tsolve = T.completeOrthogonalDecomposition();
    for (Index level = 0; level < length[0]; ++level) {
      for (Index q = 0; q < chains; ++q) {
        if (level >= length[static_cast<size_t>(q)]) continue;
        const Index prev = last[static_cast<size_t>(q)];
        if (level == 0) {
          Xr.col(c) = farthest_vector(S, chosen, false).real();
        } else {
          const VectorXd rhs = U1.transpose() * Xr.col(prev);
          if (!(rhs.norm() > 1e-12)) return res;  // vᵢ ∈ range B: the chain cannot go on
          const VectorXd w0 = tsolve.solve(rhs);
          MatrixXd span(n, r + 1);
          span << w0, S.real();
          const MatrixXd basis = Eigen::HouseholderQR<MatrixXd>(span).householderQ() * MatrixXd::Identity(n, r + 1);
          const VectorXd v = farthest_vector(basis.cast<cd>(), chosen, false).real();
          const double gamma = rhs.dot(T * v) / rhs.squaredNorm();
          if (!(std::abs(gamma) > 1e-8 * w0.norm())) return res;
          Xr.col(c) = v;
          Jr(prev, c) = gamma;
        }
        Jr(c, c) = p.real();
        choose(Xr.col(c).cast<cd>());
        last[static_cast<size_t>(q)] = c;
        ++c;
      }
    }
  }
  const Eigen::PartialPivLU<MatrixXd> lu(Xr.transpose());
  if (!(lu.rcond() > kEps)) return res;
  const MatrixXd M = lu.solve((Xr * Jr).transpose()).transpose();
  res.K = Z.completeOrthogonalDecomposition().solve(U0.transpose() * (A - M));
  return res;
}

// The candidate gains for a checked, controllable, balanced pair (the dispatch described in
// placement.hpp).
std::vector<PlaceResult> place_balanced(const char* function, const MatrixXd& A, const MatrixXd& B,
                                        const VectorXcd& poles);

PlaceResult place_impl(const char* function, const MatrixXd& A, const MatrixXd& B, const VectorXcd& poles_in) {
  check_system(function, "B", A, B);
  const VectorXcd poles = normalize_poles(function, poles_in, A.rows());
  check_controllable(function, "(A, B)", A, B);
  // Work on the exactly balanced pair (the answer must not depend on the units of the states),
  // verify in the original coordinates; of several candidates, the one whose rounded closed
  // loop places the poles best.
  MatrixXd As = A, Bs = B;
  const VectorXd d = balance_pair(As, Bs);
  std::vector<PlaceResult> candidates = place_balanced(function, As, Bs, poles);
  PlaceResult best;
  double best_error = std::numeric_limits<double>::infinity();
  for (PlaceResult& c : candidates) {
    if (!c.K.allFinite()) continue;  // a start whose eigenvectors stayed dependent
    c.K = c.K * d.cwiseInverse().asDiagonal();
    verify(c, A, B, poles);
    const double e = candidates.size() == 1 ? 0.0 : pole_error_extended(A, B, c.K, poles);
    if (e < best_error || best.K.size() == 0) {
      best = c;
      best_error = e;
    }
  }
  if (best.K.size() == 0)
    throw ConvergenceError(std::string(function) + ": the eigenvector iteration found no independent eigenvectors");
  return best;
}

std::vector<PlaceResult> place_balanced(const char* function, const MatrixXd& A, const MatrixXd& B,
                                        const VectorXcd& poles) {
  const Index n = A.rows();
  // B = Q R Pᵀ: rank r, U₀ = Q(:, 1:r), U₁ = Q(:, r+1:n), B = U₀ Z with Z = R(1:r, :) Pᵀ.
  Eigen::ColPivHouseholderQR<MatrixXd> qr(B);
  const Index r = qr.rank();
  const MatrixXd Q = qr.householderQ();
  const MatrixXd U0 = Q.leftCols(r), U1 = Q.rightCols(n - r);
  MatrixXd R = qr.matrixR().topRows(r);
  for (Index j = 0; j < r; ++j) R.col(j).tail(r - 1 - j).setZero();  // below the diagonal: Householder vectors
  const MatrixXd Z = R * qr.colsPermutation().transpose();
  if (r >= 2 && max_multiplicity(poles) <= r) return knv_candidates(A, U0, U1, Z, poles);
  std::vector<PlaceResult> candidates;
  if (r >= 2 && max_multiplicity(poles, true) <= r) {
    PlaceResult chains = jordan_chain_gain(A, U0, U1, Z, poles);
    if (chains.K.size() > 0 && chains.K.allFinite()) candidates.push_back(chains);
  }
  PlaceResult res;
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
  candidates.push_back(res);
  return candidates;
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
