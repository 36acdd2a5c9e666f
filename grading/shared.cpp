// What the exercises' graders share (shared.hpp).
#include "shared.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <ctl/ctl.hpp>

namespace grade {

using Eigen::MatrixXd;
using Eigen::VectorXd;

MatrixXd random_matrix(std::mt19937_64& g, Eigen::Index n, Eigen::Index m, double lo, double hi) {
  MatrixXd M(n, m);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < m; ++j) M(i, j) = std::round(grade::uniform(g, lo, hi) * 100.0) / 100.0;
  return M;
}

void random_controllable(std::mt19937_64& g, Eigen::Index n, MatrixXd& A, MatrixXd& b) {
  for (;;) {
    A = random_matrix(g, n, n);
    b = random_matrix(g, n, 1);
    if (ctl::cond(ctl::ctrb(A, b)) < 1e3 && A.cwiseAbs().maxCoeff() > 0.5) return;
  }
}

MatrixXd real_modes(const std::vector<double>& real, double sigma, double omega) {
  const Eigen::Index n = static_cast<Eigen::Index>(real.size());
  MatrixXd J = MatrixXd::Zero(n + 2, n + 2);
  for (Eigen::Index i = 0; i < n; ++i) J(i, i) = real[static_cast<std::size_t>(i)];
  J(n, n) = J(n + 1, n + 1) = sigma;
  J(n, n + 1) = omega;
  J(n + 1, n) = -omega;
  return J;
}

double round_to(double x, double step) { return std::round(x / step) * step; }

VectorXd x_at(const MatrixXd& A, const VectorXd& x0, double t) { return ctl::expm(A * t) * x0; }

VectorXd step_state(const MatrixXd& A, const MatrixXd& b, double t) {
  const Eigen::Index n = A.rows();
  MatrixXd M = MatrixXd::Zero(n + 1, n + 1);
  M.topLeftCorner(n, n) = A;
  M.topRightCorner(n, 1) = b;
  VectorXd z = VectorXd::Zero(n + 1);
  z(n) = 1.0;
  return (ctl::expm(M * t) * z).head(n);
}

MatrixXd free_states(const MatrixXd& F, const VectorXd& x0, const VectorXd& times) {
  MatrixXd X(times.size(), F.rows());
  for (Eigen::Index k = 0; k < times.size(); ++k) X.row(k) = x_at(F, x0, times(k)).transpose();
  return X;
}

std::complex<double> ss_value(const MatrixXd& A, const MatrixXd& b, const MatrixXd& c, double d, std::complex<double> s) {
  const Eigen::Index n = A.rows();
  if (n == 0) return d;
  const Eigen::MatrixXcd M = s * Eigen::MatrixXcd::Identity(n, n) - A.cast<std::complex<double>>();
  return (c.cast<std::complex<double>>() * M.partialPivLu().solve(b.cast<std::complex<double>>()))(0, 0) + d;
}

Tf tf_of(const json& tf, const std::string& what) {
  const VectorXd num = grade::vector(grade::get(tf, "num"), what + ": num"), den = grade::vector(grade::get(tf, "den"), what + ": den");
  return [num, den](std::complex<double> s) { return ctl::polyval(num, s) / ctl::polyval(den, s); };
}

bool same_values(const std::string& what, const Tf& got, const Tf& want) {
  // at points drawn from the grading's seed (not fixed ones, at which a fitted answer could agree)
  std::mt19937_64 points = grade::rng("same_values." + what);
  for (int k = 0; k < 4; ++k) {
    const std::complex<double> s(grade::uniform(points, -3.0, 3.0), grade::uniform(points, 0.5, 4.0) * (k % 2 ? -1.0 : 1.0));
    const std::complex<double> w = want(s), g = got(s);
    if (!(std::abs(g - w) <= 1e-7 * std::max(1.0, std::abs(w)))) {
      std::ostringstream m;
      m << what << ": the value at s = " << s << " is " << g;
      if (grade::hidden_variant()) {
        m << ", off by " << std::abs(g - w) << " (tolerance " << 1e-7 * std::max(1.0, std::abs(w)) << ")";
      } else {
        m << ", expected " << w;
      }
      return grade::wrong(m.str());
    }
  }
  return true;
}

bool same_realization(const std::string& what, const json& sys, const Tf& want, Eigen::Index order) {
  const MatrixXd A = grade::matrix(grade::get(sys, "A"), what + ": A"), B = grade::matrix(grade::get(sys, "B"), what + ": B"),
                 C = grade::matrix(grade::get(sys, "C"), what + ": C"), D = grade::matrix(grade::get(sys, "D"), what + ": D");
  if (A.rows() != order || A.cols() != order || B.rows() != order || B.cols() != 1 || C.rows() != 1 || C.cols() != order ||
      D.size() != 1)
    return grade::wrong(what + ": expected A " + std::to_string(order) + " x " + std::to_string(order) + ", B " +
                        std::to_string(order) + " x 1, C 1 x " + std::to_string(order) + ", D 1 x 1 (a minimal realization)");
  return same_values(what + ": C(sI - A)^-1 B + D", [&](std::complex<double> s) { return ss_value(A, B, C, D(0, 0), s); }, want);
}

bool check_run(const std::string& what, const json& run, const MatrixXd& X, const MatrixXd& c, const MatrixXd* K,
               double rtol) {
  const double scale = std::max(1.0, X.cwiseAbs().maxCoeff());
  bool ok = grade::close(what + ": x at the sample times", grade::matrix(grade::get(run, "x"), "x"), X, 0.0, rtol * scale);
  const VectorXd y = X * c.transpose();
  ok = ok && grade::close(what + ": y = cx at the sample times", grade::vector(grade::get(run, "y"), "y"), y, 0.0,
                          rtol * std::max(1.0, y.cwiseAbs().maxCoeff()));
  if (K && ok) {
    const VectorXd u = -X * K->transpose();
    ok = grade::close(what + ": u = -Kx at the sample times", grade::vector(grade::get(run, "u"), "u"), u, 0.0,
                      rtol * std::max(1.0, u.cwiseAbs().maxCoeff()));
  }
  return ok;
}

bool check_peaks(const std::string& what, const json& run, const MatrixXd& F, const MatrixXd& b, const MatrixXd& c,
                 const MatrixXd& K, const VectorXd& x0, const json& data, double rtol) {
  const double t_end = grade::number(data["t_end"]), dt = grade::number(data["dt"]);
  const VectorXd t = VectorXd::LinSpaced(static_cast<Eigen::Index>(std::round(t_end / dt)) + 1, 0.0, t_end);
  const ctl::Response r = ctl::initial(ctl::ss(F, b, c, MatrixXd::Zero(1, 1)), x0, t);
  const double peak_y = r.y.cwiseAbs().maxCoeff(), peak_u = (r.x * K.transpose()).cwiseAbs().maxCoeff();
  return grade::close(what + ": max |y| over the grid", grade::number(grade::get(run, "peak_y")), peak_y, rtol, 1e-9) &&
         grade::close(what + ": max |u| over the grid", grade::number(grade::get(run, "peak_u")), peak_u, rtol, 1e-9);
}

bool places_poles(const std::string& what, const MatrixXd& F, const MatrixXd& flipped, const VectorXd& want,
                  const std::string& sign_hint, const std::string& compared) {
  const VectorXd got = ctl::charpoly(F);
  const double tol = 1e-7 * std::max(1.0, want.cwiseAbs().maxCoeff());
  if ((got - want).cwiseAbs().maxCoeff() <= tol) return true;
  if ((ctl::charpoly(flipped) - want).cwiseAbs().maxCoeff() <= tol) return grade::wrong(what + ": " + sign_hint);
  return grade::same_polynomial(what + ": " + compared, got, want, 1e-7);
}

}  // namespace grade
