#include "ctl/kalman.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "checks.hpp"
#include "ctl/errors.hpp"
#include "error_context.hpp"
#include "riccati_detail.hpp"

namespace ctl {

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;
using detail::check_weight_psd;
using detail::closed_loop_poles;

// Shapes of the Kalman problem: A n x n, G n x q, C p x n, Q q x q, R p x p, N q x p.
void check_kalman_shapes(const char* fn, const MatrixXd& A, const MatrixXd& G, const MatrixXd& C, const MatrixXd& Q,
                         const MatrixXd& R, const MatrixXd* N) {
  check::square(fn, "A", A);
  const Index n = A.rows();
  check::rows(fn, "G", G, n);
  check::nonempty(fn, "G", G);
  check::cols(fn, "C", C, n);
  check::nonempty(fn, "C", C);
  check::size(fn, "Q", Q, G.cols(), G.cols());
  check::size(fn, "R", R, C.rows(), C.rows());
  if (N) check::size(fn, "N", *N, G.cols(), C.rows());
  check::finite(fn, "G", G);
  check::finite(fn, "Q", Q);
  check::symmetric(fn, "Q", Q);
  check_weight_psd(fn, "Q", Q);
}

// A Riccati failure of the dual problem (A', C') named in the filter's terms: an uncontrollable
// mode of (A', C') is an unobservable mode of (C, A).
[[noreturn]] void rethrow_dual(const StructureError& e) {
  std::string msg = e.what();
  const std::string from = "(A, B) is not stabilizable (uncontrollable", to = "(C, A) is not detectable (unobservable";
  const auto at = msg.find(from);
  if (at != std::string::npos) msg.replace(at, from.size(), to);
  throw StructureError(msg);
}

MatrixXd dual_care(const char* fn, const MatrixXd& A, const MatrixXd& C, const MatrixXd& W, const MatrixXd& R,
                   const MatrixXd* GN) {
  try {
    return detail::care_solution(fn, A.transpose(), C.transpose(), W, R, GN);
  } catch (const StructureError& e) {
    rethrow_dual(e);
  }
}

LqeResult lqe_impl(const char* fn, const MatrixXd& A, const MatrixXd& G, const MatrixXd& C, const MatrixXd& Q,
                   const MatrixXd& R, const MatrixXd* N) {
  check_kalman_shapes(fn, A, G, C, Q, R, N);
  // Duality (7-21): the filter Riccati equation (9-20) is the regulator equation of (A', C').
  const MatrixXd W = G * Q * G.transpose();
  LqeResult out;
  if (N) {
    const MatrixXd GN = G * *N;
    out.P = dual_care(fn, A, C, 0.5 * (W + W.transpose()), R, &GN);
    out.L = R.llt().solve(C * out.P + GN.transpose()).transpose();
  } else {
    out.P = dual_care(fn, A, C, 0.5 * (W + W.transpose()), R, nullptr);
    out.L = R.llt().solve(C * out.P).transpose();
  }
  out.poles = closed_loop_poles(A - out.L * C, false);
  return out;
}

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

LqeResult lqe(const MatrixXd& A, const MatrixXd& G, const MatrixXd& C, const MatrixXd& Q, const MatrixXd& R) {
  return lqe_impl("lqe", A, G, C, Q, R, nullptr);
}
LqeResult lqe(const MatrixXd& A, const MatrixXd& G, const MatrixXd& C, const MatrixXd& Q, const MatrixXd& R,
              const MatrixXd& N) {
  return lqe_impl("lqe", A, G, C, Q, R, &N);
}

DlqeResult dlqe(const MatrixXd& A, const MatrixXd& G, const MatrixXd& C, const MatrixXd& Q, const MatrixXd& R) {
  const char* fn = "dlqe";
  check_kalman_shapes(fn, A, G, C, Q, R, nullptr);
  const MatrixXd W = G * Q * G.transpose();
  DareResult d;
  try {
    d = detail::dare_solution(fn, A.transpose(), C.transpose(), 0.5 * (W + W.transpose()), R, nullptr);
  } catch (const StructureError& e) {
    rethrow_dual(e);
  }
  DlqeResult out;
  out.P = d.X;
  const MatrixXd S = C * out.P * C.transpose() + R;  // innovation covariance
  out.M = S.ldlt().solve(C * out.P).transpose();
  out.L = A * out.M;
  const MatrixXd Z = out.P - out.M * C * out.P;
  out.Z = 0.5 * (Z + Z.transpose());
  out.poles = closed_loop_poles(A - out.L * C, true);
  return out;
}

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
