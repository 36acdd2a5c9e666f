#pragma once
/// \file lapack_svd.hpp
/// Private to lib/src: the singular value decomposition M = U·diag(s)·Vᴴ from LAPACK's
/// dgesvd / zgesvd (Householder bidiagonalization, then implicit zero-shift QR: Demmel and Kahan
/// 1990), the routine MATLAB's svd and Octave use. Backward stable: each computed σᵢ is within a
/// few eps·σ₁ of the exact one. The library takes its SVDs from here rather than from Eigen's
/// BDCSVD / JacobiSVD templates, which cost more compile time than all the rest of linalg
/// (docs/BUILD.md). A matrix with NaN or Inf must be refused by the caller first.
#include <Eigen/Core>

namespace ctl::detail {

/// Which singular vectors to compute besides the values.
enum class SingularVectors { none, thin_u, full_u, full_v, full_uv };

struct Svd {
  Eigen::VectorXd s;  ///< singular values, decreasing (min(rows, cols) of them)
  Eigen::MatrixXd U;  ///< left singular vectors (thin_u: rows x min; full_u, full_uv: rows x rows), else empty
  Eigen::MatrixXd V;  ///< right singular vectors (full_v, full_uv: cols x cols), else empty
};

/// The SVD of a finite M (any shape, empty included). Throws ConvergenceError (naming
/// `function`) in the rare case that the bidiagonal QR does not converge.
Svd svd(const char* function, const Eigen::MatrixXd& M, SingularVectors vectors = SingularVectors::none);

/// Singular values of a finite complex M, decreasing (zgesvd). Throws as svd.
Eigen::VectorXd singular_values(const char* function, const Eigen::MatrixXcd& M);

}  // namespace ctl::detail
