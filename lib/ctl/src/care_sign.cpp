// The stabilizing CARE solution of a small system by the matrix sign function of the Hamiltonian
// (Roberts 1980; Byers 1987): Newton's iteration with determinant scaling, then X from the
// stable invariant subspace by a least-squares solve. The iteration's matrices are fixed-size
// Eigen objects (one instance per n = 1..kSignMaxStates): on the stack, unrolled SIMD
// operations, no set-up cost per operation, which is what an 8 x 8 iteration is made of
// (BM_lqr/4: 86k → 80k instructions; this file then compiles in 34 s instead of 22 s).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "riccati_detail.hpp"

namespace ctl::detail {
namespace {

using Eigen::Index;
// The least-squares solve at the end: one dynamic-size instance of fixed capacity for every n
// (fixed-size QR instances for each n would multiply the compile time of this file).
using TallMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 2 * kSignMaxStates, kSignMaxStates>;
using SmallMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kSignMaxStates, kSignMaxStates>;
// Newton's sign iteration converges quadratically once the eigenvalues are clustered near ±1;
// determinant scaling gets there in about ten steps for eigenvalues well off the imaginary axis.
// Eigenvalues close to the axis stall it: the limit is where the Schur method takes over.
constexpr int kMaxIterations = 40;
// Relative change (1-norm) that ends the iteration: the error of the iterate after such a step
// is about its square (quadratic convergence).
constexpr double kStopChange = 1e-8;
// Below this relative change the scaling is switched off (it only disturbs the final steps).
constexpr double kUnscaledChange = 1e-2;

// 1-norm, NaN when M has a NaN (an Inf or NaN inverse shows up here).
template <typename Matrix>
double norm1(const Matrix& M) {
  double out = 0;
  for (Index j = 0; j < M.cols(); ++j) {
    const double s = M.col(j).cwiseAbs().sum();
    if (std::isnan(s)) return s;
    out = std::max(out, s);
  }
  return out;
}

// a := a⁻¹ in place for the N x N column-major array a, by Gauss-Jordan elimination with
// partial pivoting (Higham 2002, §14.4: its computed inverse has residuals like those of the
// LU-based inverse). N is a compile-time constant, so the column updates are fixed-size Eigen
// vectors: Eigen's PartialPivLU plus inverse() runs blocked kernels whose set-up costs more than
// the arithmetic at these sizes. Returns log|det a| from the pivots, or NaN when a pivot is zero.
template <int N>
double invert_fixed(double* a) {
  using Column = Eigen::Matrix<double, N, 1>;
  int perm[N];
  Column f;
  double logdet = 0;
  for (int k = 0; k < N; ++k) {
    double* ak = a + k * N;  // column k
    int p = k;
    for (int i = k + 1; i < N; ++i)
      if (std::abs(ak[i]) > std::abs(ak[p])) p = i;
    perm[k] = p;
    if (p != k)
      for (int j = 0; j < N; ++j) std::swap(a[j * N + k], a[j * N + p]);
    const double pivot = ak[k];
    if (pivot == 0) return std::numeric_limits<double>::quiet_NaN();
    logdet += std::log(std::abs(pivot));
    const double inv = 1 / pivot;
    // Multipliers f_i = a_ik (f_k = 0); column k becomes e_k before the update, which turns it
    // into e_k/pivot - f/pivot.
    Eigen::Map<Column> column_k(ak);
    f = column_k;
    f(k) = 0;
    column_k = Column::Unit(k);
    // Row k scaled by 1/pivot, then row_i -= f_i · row_k for every other row, column by column.
    for (int j = 0; j < N; ++j) {
      double* aj = a + j * N;
      const double t = (aj[k] *= inv);
      Eigen::Map<Column>(aj) -= t * f;
    }
  }
  // Row interchanges of a are column interchanges of a⁻¹, undone in reverse order.
  for (int k = N - 1; k >= 0; --k)
    if (perm[k] != k)
      for (int i = 0; i < N; ++i) std::swap(a[k * N + i], a[perm[k] * N + i]);
  return logdet;
}

template <int n>
SignSolution care_sign_fixed(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Bl, const Eigen::MatrixXd& Q) {
  constexpr int N = 2 * n;
  using Square = Eigen::Matrix<double, N, N>;
  using Block = Eigen::Matrix<double, n, n>;
  SignSolution out{Eigen::MatrixXd(), 0, false};
  Square Z;
  Z.template topLeftCorner<n, n>() = A;
  Z.template topRightCorner<n, n>().noalias() = -Bl * Bl.transpose();
  Z.template bottomLeftCorner<n, n>() = -Q;
  Z.template bottomRightCorner<n, n>() = -A.transpose();
  out.normH = norm1(Z);
  bool scaled = true, converged = false;
  for (int it = 0; it < kMaxIterations && !converged; ++it) {
    Square Zinv = Z;
    const double logdet = invert_fixed<N>(Zinv.data());
    if (!std::isfinite(logdet)) return out;
    // Determinant scaling c = |det Z|^(-1/N) (Byers 1987), from the pivots in logarithms.
    const double c = scaled ? std::exp(-logdet / static_cast<double>(N)) : 1.0;
    const Square Znext = (0.5 * c) * Z + (0.5 / c) * Zinv;
    const double change = norm1(Znext - Z), size = norm1(Znext);
    if (!std::isfinite(change) || !std::isfinite(size)) return out;
    Z = Znext;
    scaled = scaled && change > kUnscaledChange * size;
    converged = change <= kStopChange * size;
  }
  if (!converged) return out;
  // W = sign(H): the stable subspace range [I; X] is the null space of W + I, so
  // [W12; W22 + I] X = -[W11 + I; W21], a consistent system of full column rank.
  TallMat M(N, n), Rhs(N, n);
  M << Z.template topRightCorner<n, n>(), Z.template bottomRightCorner<n, n>() + Block::Identity();
  Rhs << -(Z.template topLeftCorner<n, n>() + Block::Identity()), -Z.template bottomLeftCorner<n, n>();
  const SmallMat X = Eigen::ColPivHouseholderQR<TallMat>(M).solve(Rhs);
  out.Y = 0.5 * (X + X.transpose());
  out.converged = out.Y.allFinite();
  return out;
}

// care_sign_fixed for n = A.rows(), or not converged above kSignMaxStates (and for n = 0).
template <int n = 1>
SignSolution care_sign_dispatch(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Bl, const Eigen::MatrixXd& Q) {
  if constexpr (n > kSignMaxStates) {
    return SignSolution{Eigen::MatrixXd(), 0, false};
  } else {
    return A.rows() == n ? care_sign_fixed<n>(A, Bl, Q) : care_sign_dispatch<n + 1>(A, Bl, Q);
  }
}

}  // namespace

SignSolution care_sign(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Bl, const Eigen::MatrixXd& Q) {
  return care_sign_dispatch(A, Bl, Q);
}

}  // namespace ctl::detail
