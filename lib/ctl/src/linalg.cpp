#include "ctl/linalg.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "checks.hpp"
#include "ctl/errors.hpp"
#include "lapack_svd.hpp"

namespace ctl {

namespace {
double tolerance_from(const Eigen::MatrixXd& M, const Eigen::VectorXd& s) {
  if (s.size() == 0) return 0.0;
  return static_cast<double>(std::max(M.rows(), M.cols())) * std::numeric_limits<double>::epsilon() * s(0);
}


// A rank tolerance argument: negative selects the default, NaN is refused.
void check_tolerance(const char* function, double tol) {
  if (std::isnan(tol)) check::finite_scalar(function, "tol", tol);
}
}  // namespace

Eigen::VectorXd vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (const double x : values) v(i++) = x;
  return v;
}

double default_tolerance(const Eigen::MatrixXd& M) {
  check::finite("default_tolerance", "M", M);
  return tolerance_from(M, detail::svd("default_tolerance", M).s);
}

Eigen::VectorXd singular_values(const Eigen::MatrixXd& M) {
  check::finite("singular_values", "M", M);
  return detail::svd("singular_values", M).s;
}


int rank(const Eigen::MatrixXd& M) { return rank(M, -1.0); }

int rank(const Eigen::MatrixXd& M, double tol) {
  check::finite("rank", "M", M);
  check_tolerance("rank", tol);
  const Eigen::VectorXd s = detail::svd("rank", M).s;
  if (tol < 0) tol = tolerance_from(M, s);
  return static_cast<int>((s.array() > tol).count());
}

Eigen::MatrixXd null_space(const Eigen::MatrixXd& M, double tol) {
  check::finite("null_space", "M", M);
  check_tolerance("null_space", tol);
  if (M.cols() == 0) return Eigen::MatrixXd(0, 0);
  if (M.rows() == 0) return Eigen::MatrixXd::Identity(M.cols(), M.cols());
  const detail::Svd svd = detail::svd("null_space", M, detail::SingularVectors::full_v);
  if (tol < 0) tol = tolerance_from(M, svd.s);
  const Eigen::Index r = (svd.s.array() > tol).count();
  return svd.V.rightCols(M.cols() - r);
}

Eigen::MatrixXd orth(const Eigen::MatrixXd& M, double tol) {
  check::finite("orth", "M", M);
  check_tolerance("orth", tol);
  const detail::Svd svd = detail::svd("orth", M, detail::SingularVectors::thin_u);
  if (tol < 0) tol = tolerance_from(M, svd.s);
  return svd.U.leftCols((svd.s.array() > tol).count());
}

double cond(const Eigen::MatrixXd& M) {
  check::square("cond", "M", M);
  check::finite("cond", "M", M);
  const Eigen::VectorXd s = detail::svd("cond", M).s;
  const double smin = s(s.size() - 1);
  return smin == 0.0 ? std::numeric_limits<double>::infinity() : s(0) / smin;
}

double norm1(const Eigen::MatrixXd& M) {
  check::finite("norm1", "M", M);
  return M.size() == 0 ? 0.0 : M.cwiseAbs().colwise().sum().maxCoeff();
}

}  // namespace ctl
