#include "ctl/kalman.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "ctl/checks.hpp"
#include "ctl/errors.hpp"
#include "error_context.hpp"

namespace ctl {

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// Symmetric square root S with S S' = Q of a covariance (eigendecomposition, so a singular Q is
// fine); throws when Q has a clearly negative eigenvalue.
MatrixXd covariance_root(const char* fn, const char* name, const MatrixXd& Q) {
  const Eigen::SelfAdjointEigenSolver<MatrixXd> es(MatrixXd(0.5 * (Q + Q.transpose())));
  VectorXd d = es.eigenvalues();
  const double tol = 1e3 * std::numeric_limits<double>::epsilon() * std::max(1.0, d.cwiseAbs().maxCoeff());
  if (d.size() && d(0) < -tol)
    throw ValueError(std::string(fn) + ": " + name + " must be a covariance (positive semidefinite; smallest eigenvalue " +
                     std::to_string(d(0)) + ")");
  d = d.cwiseMax(0.0).cwiseSqrt();
  return es.eigenvectors() * d.asDiagonal();
}

// Standard normal samples by Box-Muller on std::mt19937_64 (the same stream on every platform,
// unlike std::normal_distribution, whose algorithm is implementation-defined).
class Gaussian {
 public:
  explicit Gaussian(std::uint64_t seed) : rng_(seed) {}
  double operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    constexpr double two_pi = 6.283185307179586476925286766559;
    const double u1 = (static_cast<double>(rng_() >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
    const double u2 = static_cast<double>(rng_() >> 11) * 0x1.0p-53;          // [0, 1)
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(two_pi * u2);
    has_spare_ = true;
    return r * std::cos(two_pi * u2);
  }
  VectorXd vector(Index n) {
    VectorXd v(n);
    for (Index i = 0; i < n; ++i) v(i) = (*this)();
    return v;
  }

 private:
  std::mt19937_64 rng_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

MatrixXd sample_covariance(const MatrixXd& E, Index from) {
  const MatrixXd tail = E.rightCols(E.cols() - from);
  return tail * tail.transpose() / static_cast<double>(tail.cols());
}

}  // namespace

KalmanSimulation simulate_kalman(const StateSpace& plant, const MatrixXd& G, const MatrixXd& Q, const MatrixXd& R,
                                 const KalmanSimulationOptions& o) {
  const char* fn = "simulate_kalman";
  if (!(plant.Ts > 0))
    throw ValueError(std::string(fn) + ": plant must be discrete-time (Ts > 0; sample a continuous plant with c2d)");
  const Index n = plant.A.rows(), m = plant.B.cols(), p = plant.C.rows();
  if (o.steps < 1) throw ValueError(std::string(fn) + ": options.steps must be at least 1");
  if (o.burn_in < 0 || o.burn_in >= o.steps)
    throw ValueError(std::string(fn) + ": options.burn_in must be in [0, steps)");
  if (o.x0.size()) check::rows(fn, "options.x0", o.x0, n);
  if (o.xhat0.size()) check::rows(fn, "options.xhat0", o.xhat0, n);
  if (o.u.size()) check::size(fn, "options.u", o.u, m, o.steps);
  if (o.u.size()) check::finite(fn, "options.u", o.u);
  KalmanSimulation out;
  // dlqe checks shapes, finiteness, Q ⪰ 0, R ≻ 0 (its messages then start with "simulate_kalman: ").
  out.design = detail::in_context(fn, [&] { return dlqe(plant.A, G, plant.C, Q, R); });
  const MatrixXd Sv = covariance_root(fn, "Q", Q), Sw = covariance_root(fn, "R", R);
  const MatrixXd& M = out.design.M;

  Gaussian gauss(o.seed);
  const Index N = o.steps;
  out.x.resize(n, N);
  out.y.resize(p, N);
  out.xpred.resize(n, N);
  out.xfilt.resize(n, N);
  MatrixXd innovation(p, N);
  VectorXd x = o.x0.size() ? VectorXd(o.x0) : VectorXd::Zero(n);
  VectorXd xp = o.xhat0.size() ? VectorXd(o.xhat0) : VectorXd::Zero(n);
  const VectorXd zero_u = VectorXd::Zero(m);
  for (Index k = 0; k < N; ++k) {
    const VectorXd u = o.u.size() ? VectorXd(o.u.col(k)) : zero_u;
    const VectorXd y = plant.C * x + plant.D * u + Sw * gauss.vector(Sw.cols());
    const VectorXd nu = y - plant.C * xp - plant.D * u;
    const VectorXd xf = xp + M * nu;
    out.x.col(k) = x;
    out.y.col(k) = y;
    out.xpred.col(k) = xp;
    out.xfilt.col(k) = xf;
    innovation.col(k) = nu;
    x = plant.A * x + plant.B * u + G * (Sv * gauss.vector(Sv.cols()));
    xp = plant.A * xf + plant.B * u;
  }
  out.error_covariance = sample_covariance(out.x - out.xpred, o.burn_in);
  out.filtered_error_covariance = sample_covariance(out.x - out.xfilt, o.burn_in);
  out.measurement_error_covariance = sample_covariance(innovation, o.burn_in);
  return out;
}

}  // namespace ctl
