#include "ctl/linalg.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ctl/checks.hpp"
#include "ctl/errors.hpp"

namespace ctl {

namespace {
double tolerance_from(const Eigen::MatrixXd& M, const Eigen::VectorXd& s) {
  if (s.size() == 0) return 0.0;
  return static_cast<double>(std::max(M.rows(), M.cols())) * std::numeric_limits<double>::epsilon() * s(0);
}

// Singular values of a matrix already checked by the caller (messages name the caller).
Eigen::VectorXd svd_values(const Eigen::MatrixXd& M) {
  if (M.size() == 0) return Eigen::VectorXd();
  return Eigen::BDCSVD<Eigen::MatrixXd>(M).singularValues();
}

// A rank tolerance argument: negative selects the default, NaN is refused.
void check_tolerance(const char* function, double tol) {
  if (std::isnan(tol)) check::finite_scalar(function, "tol", tol);
}
}  // namespace

double default_tolerance(const Eigen::MatrixXd& M) {
  check::finite("default_tolerance", "M", M);
  return tolerance_from(M, svd_values(M));
}

Eigen::VectorXd singular_values(const Eigen::MatrixXd& M) {
  check::finite("singular_values", "M", M);
  return svd_values(M);
}

int rank(const Eigen::MatrixXd& M) { return rank(M, -1.0); }

int rank(const Eigen::MatrixXd& M, double tol) {
  check::finite("rank", "M", M);
  check_tolerance("rank", tol);
  const Eigen::VectorXd s = svd_values(M);
  if (tol < 0) tol = tolerance_from(M, s);
  return static_cast<int>((s.array() > tol).count());
}

Eigen::MatrixXd null_space(const Eigen::MatrixXd& M, double tol) {
  check::finite("null_space", "M", M);
  check_tolerance("null_space", tol);
  if (M.cols() == 0) return Eigen::MatrixXd(0, 0);
  if (M.rows() == 0) return Eigen::MatrixXd::Identity(M.cols(), M.cols());
  Eigen::BDCSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeFullV);
  const Eigen::VectorXd& s = svd.singularValues();
  if (tol < 0) tol = tolerance_from(M, s);
  const Eigen::Index r = (s.array() > tol).count();
  return svd.matrixV().rightCols(M.cols() - r);
}

double cond(const Eigen::MatrixXd& M) {
  check::square("cond", "M", M);
  check::finite("cond", "M", M);
  const Eigen::VectorXd s = svd_values(M);
  const double smin = s(s.size() - 1);
  return smin == 0.0 ? std::numeric_limits<double>::infinity() : s(0) / smin;
}

double norm1(const Eigen::MatrixXd& M) {
  check::finite("norm1", "M", M);
  return M.size() == 0 ? 0.0 : M.cwiseAbs().colwise().sum().maxCoeff();
}

}  // namespace ctl
