// The stabilising CARE solution of a small system by the matrix sign function of the Hamiltonian
// (Roberts 1980; Byers 1987): Newton's iteration with determinant scaling on matrices of at
// most 2·kSignMaxStates rows kept on the stack, then X from the stable invariant subspace by a
// least-squares solve.
#include <Eigen/Dense>
#include <cmath>

#include "riccati_detail.hpp"

namespace ctl::detail {
namespace {

using Eigen::Index;
constexpr int kMaxOrder = 2 * kSignMaxStates;
// Fixed capacity, dynamic size: no heap allocation in the iteration.
using SquareMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxOrder, kMaxOrder>;
using TallMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxOrder, kSignMaxStates>;
// Newton's sign iteration converges quadratically once the eigenvalues are clustered near ±1;
// determinant scaling gets there in about ten steps for eigenvalues well off the imaginary axis.
// Eigenvalues close to the axis stall it: the limit is where the Schur method takes over.
constexpr int kMaxIterations = 40;
// Relative change (1-norm) that ends the iteration: the error of the iterate after such a step
// is about its square (quadratic convergence).
constexpr double kStopChange = 1e-8;
// Below this relative change the scaling is switched off (it only disturbs the final steps).
constexpr double kUnscaledChange = 1e-2;

double norm1(const SquareMat& M) { return M.cwiseAbs().colwise().sum().maxCoeff(); }

}  // namespace

SignSolution care_sign(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Bl, const Eigen::MatrixXd& Q) {
  const Index n = A.rows(), N = 2 * n;
  SignSolution out{Eigen::MatrixXd(), 0, false};
  if (n > kSignMaxStates) return out;
  SquareMat Z(N, N);
  Z.topLeftCorner(n, n) = A;
  Z.topRightCorner(n, n).noalias() = -Bl * Bl.transpose();
  Z.bottomLeftCorner(n, n) = -Q;
  Z.bottomRightCorner(n, n) = -A.transpose();
  out.normH = norm1(Z);
  Eigen::PartialPivLU<SquareMat> lu(N);
  SquareMat Zinv(N, N), Znext(N, N);
  bool scaled = true, converged = false;
  for (int it = 0; it < kMaxIterations && !converged; ++it) {
    lu.compute(Z);
    Zinv = lu.inverse();
    if (!Zinv.allFinite()) return out;
    // Determinant scaling c = |det Z|^(-1/N) (Byers 1987), from the diagonal of U in logarithms.
    double c = 1;
    if (scaled) {
      double logdet = 0;
      for (Index i = 0; i < N; ++i) logdet += std::log(std::abs(lu.matrixLU()(i, i)));
      c = std::exp(-logdet / static_cast<double>(N));
    }
    Znext = (0.5 * c) * Z + (0.5 / c) * Zinv;
    const double change = norm1(Znext - Z), size = norm1(Znext);
    Z = Znext;
    scaled = scaled && change > kUnscaledChange * size;
    converged = change <= kStopChange * size;
  }
  if (!converged) return out;
  // W = sign(H): the stable subspace range [I; X] is the null space of W + I, so
  // [W12; W22 + I] X = -[W11 + I; W21], a consistent system of full column rank.
  TallMat M(N, n), Rhs(N, n);
  M << Z.topRightCorner(n, n), Z.bottomRightCorner(n, n) + SquareMat::Identity(n, n);
  Rhs << -(Z.topLeftCorner(n, n) + SquareMat::Identity(n, n)), -Z.bottomLeftCorner(n, n);
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kSignMaxStates, kSignMaxStates> X =
      Eigen::ColPivHouseholderQR<TallMat>(M).solve(Rhs);
  out.Y = 0.5 * (X + X.transpose());
  out.converged = out.Y.allFinite();
  return out;
}

}  // namespace ctl::detail
