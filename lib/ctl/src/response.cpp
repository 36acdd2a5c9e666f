#include "ctl/response.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "ctl/analysis.hpp"
#include "checks.hpp"
#include "ctl/errors.hpp"
#include "ctl/expm.hpp"
#include "ctl/linalg.hpp"
#include "error_context.hpp"
#include "number_text.hpp"

namespace ctl {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

using detail::num;

std::string fn_arg(const char* function, const char* what) { return std::string(function) + ": " + what; }

// A hand-built StateSpace is checked as ss() would (sizes, finiteness).
void validate(const char* function, const StateSpace& sys) {
  check::model(function, sys);
}

// As validate, and sys must be continuous.
void validate_continuous(const char* function, const StateSpace& sys) {
  validate(function, sys);
  if (sys.is_discrete())
    throw ValueError(fn_arg(function, "sys must be continuous (got Ts = ") + num(sys.Ts) + ")");
}

void check_input_index(const char* function, const StateSpace& sys, int input) {
  if (sys.inputs() == 0)
    throw DimensionError(fn_arg(function, "sys has no inputs (B is ") + check::shape(sys.B) + "): input " +
                         std::to_string(input) + " does not exist");
  if (input < 0 || input >= sys.inputs())
    throw DimensionError(fn_arg(function, "input must be in 0..") + std::to_string(sys.inputs() - 1) + " (got " +
                         std::to_string(input) + ")");
}

// Uniform, increasing t with at least two samples (relative spacing tolerance 1e-6); returns dt.
double uniform_step(const char* function, const Eigen::VectorXd& t) {
  if (t.size() < 2) throw DimensionError(fn_arg(function, "t must have at least 2 samples (got ") + std::to_string(t.size()) + ")");
  check::finite(function, "t", t);
  const Eigen::Index N = t.size();
  const double dt = (t(N - 1) - t(0)) / static_cast<double>(N - 1);
  if (!(dt > 0.0)) throw ValueError(fn_arg(function, "t must be increasing (t(0) = ") + num(t(0)) + ", t(end) = " + num(t(N - 1)) + ")");
  for (Eigen::Index k = 0; k + 1 < N; ++k) {
    const double d = t(k + 1) - t(k);
    if (std::abs(d - dt) > 1e-6 * dt)
      throw ValueError(fn_arg(function, "t must be uniformly spaced (step ") + num(d) + " at index " + std::to_string(k) +
                       ", mean step " + num(dt) + ")");
  }
  return dt;
}

// The step of a time vector for sys: any uniform step for a continuous model; for a discrete
// one the sample time itself, from a multiple of it (relative 1e-6).
double simulation_step(const char* function, const StateSpace& sys, const Eigen::VectorXd& t) {
  const double dt = uniform_step(function, t);
  if (!sys.is_discrete()) return dt;
  if (std::abs(dt - sys.Ts) > 1e-6 * sys.Ts)
    throw ValueError(fn_arg(function, "t must advance by the sample time of the discrete sys (Ts = ") + num(sys.Ts) +
                     ", got step " + num(dt) + ")");
  const double k0 = t(0) / sys.Ts;
  if (std::abs(k0 - std::round(k0)) > 1e-6 * std::max(1.0, std::abs(k0)))
    throw ValueError(fn_arg(function, "t must start at a multiple of the sample time Ts = ") + num(sys.Ts) + " (got t(0) = " +
                     num(t(0)) + ")");
  return dt;
}

// Exact one-step maps over h (Van Loan 1978): from e^{Mh} of the augmented matrix,
//   ZOH: M = [A B; 0 0]           → Φ = e^{Ah}, Γ0 = ∫₀ʰ e^{Aτ}dτ B,
//   FOH: M = [A B 0; 0 0 I/h; 0 0 0] → also Γ1 = (1/h)∫₀ʰ e^{A(h-s)} s ds B,
// so that with u linear between samples x[k+1] = Φx[k] + (Γ0 - Γ1)u[k] + Γ1 u[k+1] (4-2).
struct HoldMaps {
  Eigen::MatrixXd Phi, Gamma0, Gamma1;
};

HoldMaps hold_maps(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double h, Hold hold) {
  const Eigen::Index n = A.rows(), m = B.cols();
  const Eigen::Index size = hold == Hold::ZOH ? n + m : n + 2 * m;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(size, size);
  M.topLeftCorner(n, n) = A * h;
  M.block(0, n, n, m) = B * h;
  if (hold == Hold::FOH) M.block(n, n + m, m, m).setIdentity();  // (I/h)·h
  const Eigen::MatrixXd F = size > 0 ? expm(M) : M;  // a model with no states and no inputs: nothing to map
  HoldMaps maps;
  maps.Phi = F.topLeftCorner(n, n);
  maps.Gamma0 = F.block(0, n, n, m);
  if (hold == Hold::FOH) maps.Gamma1 = F.block(0, n + m, n, m);
  return maps;
}

// x[k] = Φx[k-1] + w[k] over the rows of X (N x n): row 0 holds x[0], row k ≥ 1 holds w[k] on
// entry and x[k] on return. For n ≤ kFixedStates the state and Φ are fixed-size Eigen objects
// (registers, unrolled products) and the rows are read and written through plain strided
// loads and stores; larger n use the dynamic matrix-vector product.
constexpr int kFixedStates = 8;

template <int n>
void recurse_fixed(const Eigen::MatrixXd& Phi, Eigen::MatrixXd& X) {
  using State = Eigen::Matrix<double, n, 1>;
  const Eigen::Matrix<double, n, n> P = Phi;
  const Eigen::Index N = X.rows();
  double* x_of = X.data();  // x_of[i·N + k] = X(k, i)
  State x, w;
  for (int i = 0; i < n; ++i) x(i) = x_of[i * N];
  for (Eigen::Index k = 1; k < N; ++k) {
    for (int i = 0; i < n; ++i) w(i) = x_of[i * N + k];
    x = P * x + w;
    for (int i = 0; i < n; ++i) x_of[i * N + k] = x(i);
  }
}

template <int n = 1>
void recurse(const Eigen::MatrixXd& Phi, Eigen::MatrixXd& X) {
  if constexpr (n <= kFixedStates) {
    if (X.cols() == n) return recurse_fixed<n>(Phi, X);
    return recurse<n + 1>(Phi, X);
  } else {
    Eigen::VectorXd x = X.row(0).transpose(), next(X.cols());
    for (Eigen::Index k = 1; k < X.rows(); ++k) {
      next.noalias() = Phi * x;
      x = next + X.row(k).transpose();
      X.row(k) = x.transpose();
    }
  }
}

// The simulation loop shared by lsim, step, impulse and initial. Arguments already checked; u is
// taken by value and moved into the result. The states are written straight into the N x n
// result: its rows 1..N-1 first receive the input terms of every step (one or two matrix
// products), then the recursion x[k+1] = Φx[k] + w[k] runs in place (recurse). No N-sized
// temporaries besides the outputs. The N-row products are coefficient-based (lazyProduct): their
// inner dimension (inputs, states) is small, and the blocked product would first zero-fill the
// N-row result.
// A discrete sys is its own one-step map (Φ, Γ0) = (A, B), its input a sequence (hold ZOH).
Response simulate(const StateSpace& sys, Eigen::MatrixXd u, const Eigen::VectorXd& t, const Eigen::VectorXd& x0,
                  double dt, Hold hold) {
  const Eigen::Index N = t.size(), n = sys.states();
  const HoldMaps maps = sys.is_discrete() ? HoldMaps{sys.A, sys.B, {}} : hold_maps(sys.A, sys.B, dt, hold);
  Response r;
  r.x.resize(N, n);
  r.x.row(0) = x0.transpose();
  if (hold == Hold::ZOH) {
    r.x.bottomRows(N - 1) = u.topRows(N - 1).lazyProduct(maps.Gamma0.transpose());
  } else {
    const Eigen::MatrixXd G01 = (maps.Gamma0 - maps.Gamma1).transpose();
    r.x.bottomRows(N - 1) = u.topRows(N - 1).lazyProduct(G01);
    r.x.bottomRows(N - 1) += u.bottomRows(N - 1).lazyProduct(maps.Gamma1.transpose());
  }
  recurse(maps.Phi, r.x);
  r.y = r.x.lazyProduct(sys.C.transpose()) + u.lazyProduct(sys.D.transpose());  // y = Cx + Du (3-18)
  r.t = t;
  r.u = std::move(u);
  return r;
}

// Eigenvalues of A grouped into clusters (a computed k-fold eigenvalue is spread by about
// eps^(1/k)·‖A‖; the mean of the cluster is well conditioned), each marked relevant when one of
// its members is seen by the input-output map.
// Each cluster also carries its weight: the largest share of a member in the response (its
// residue relative to the largest, in the impulse or in the step measure), 1 when the residues
// are not reliable. Discrete A: the clusters are formed on the continuous equivalents
// log(λ)/Ts; a dead-beat mode (λ = 0, no logarithm) is reported by `deadbeat`.
struct Cluster {
  std::complex<double> mean;
  int multiplicity = 0;
  bool relevant = false;
  double weight = 1.0;
};

struct Modes {
  std::vector<Cluster> clusters;
  bool deadbeat = false;
};

std::vector<Cluster> clusters_of(const Eigen::VectorXcd& lambda, const std::vector<bool>& relevant,
                                 const std::vector<double>& weight, double spread) {
  using cd = std::complex<double>;
  const Eigen::Index n = lambda.size();
  // Single-linkage clusters: within 1 % of each other or within `spread` (eps^(1/4)·‖A‖₁).
  std::vector<int> label(static_cast<size_t>(n), -1);
  std::vector<Cluster> clusters;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (label[static_cast<size_t>(i)] >= 0) continue;
    const int id = static_cast<int>(clusters.size());
    std::vector<Eigen::Index> members{i};
    label[static_cast<size_t>(i)] = id;
    for (size_t q = 0; q < members.size(); ++q) {
      const cd li = lambda(members[q]);
      for (Eigen::Index j = 0; j < n; ++j) {
        if (label[static_cast<size_t>(j)] >= 0) continue;
        const cd lj = lambda(j);
        if (std::abs(li - lj) <= 1e-2 * std::max(std::abs(li), std::abs(lj)) + spread) {
          label[static_cast<size_t>(j)] = id;
          members.push_back(j);
        }
      }
    }
    Cluster c;
    c.weight = 0.0;
    for (const Eigen::Index j : members) {
      c.mean += lambda(j);
      c.relevant = c.relevant || relevant[static_cast<size_t>(j)];
      c.weight = std::max(c.weight, weight[static_cast<size_t>(j)]);
    }
    c.multiplicity = static_cast<int>(members.size());
    c.mean /= static_cast<double>(members.size());
    clusters.push_back(c);
  }
  return clusters;
}

Modes mode_clusters(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C, double Ts) {
  using cd = std::complex<double>;
  const Eigen::Index n = A.rows();
  if (n == 0) return {};
  const Eigen::EigenSolver<Eigen::MatrixXd> es(A, true);
  if (es.info() != Eigen::Success)
    throw ConvergenceError("default_time_vector: the eigenvalue iteration on sys.A did not converge");
  const Eigen::VectorXcd eigenvalues = es.eigenvalues();
  const Eigen::MatrixXcd V = es.eigenvectors();

  // Modal residues: with A = VΛV⁻¹ the impulse response is Σ (Cvᵢ)(wᵢᵀB) e^{λᵢt} (discrete:
  // λᵢᵏ); a mode whose residue is negligible in the impulse and in the step (residue/|λ|,
  // discrete residue/|1 - λ|) measure is not seen. A (nearly) defective V gives no reliable
  // residues: every mode then counts, with weight 1.
  std::vector<bool> relevant(static_cast<size_t>(n), true);
  std::vector<double> weight(static_cast<size_t>(n), 1.0);
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(V);
  if (lu.rcond() > static_cast<double>(n) * kEps) {
    const Eigen::MatrixXcd WB = lu.solve(B.cast<cd>());
    const Eigen::MatrixXcd CV = C.cast<cd>() * V;
    Eigen::VectorXd r(n), s(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      r(i) = CV.col(i).norm() * WB.row(i).norm();
      const double distance = Ts > 0.0 ? std::abs(1.0 - eigenvalues(i)) : std::abs(eigenvalues(i));
      s(i) = distance > 0 ? r(i) / distance : 0.0;
    }
    const double rmax = r.maxCoeff(), smax = s.maxCoeff();
    if (r.allFinite() && s.allFinite() && rmax > 0) {
      for (Eigen::Index i = 0; i < n; ++i) {
        const auto k = static_cast<size_t>(i);
        relevant[k] = r(i) > 1e-8 * rmax || s(i) > 1e-8 * smax;
        weight[k] = std::max(r(i) / rmax, smax > 0 ? s(i) / smax : 0.0);
      }
    }
  }

  Modes modes;
  Eigen::VectorXcd lambda = eigenvalues;
  if (Ts > 0.0) {
    std::vector<Eigen::Index> kept;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (eigenvalues(i) == 0.0) {
        modes.deadbeat = modes.deadbeat || relevant[static_cast<size_t>(i)];
        continue;
      }
      kept.push_back(i);
    }
    lambda.resize(static_cast<Eigen::Index>(kept.size()));
    std::vector<bool> kept_relevant;
    std::vector<double> kept_weight;
    for (size_t j = 0; j < kept.size(); ++j) {
      lambda(static_cast<Eigen::Index>(j)) = std::log(eigenvalues(kept[j])) / Ts;
      kept_relevant.push_back(relevant[static_cast<size_t>(kept[j])]);
      kept_weight.push_back(weight[static_cast<size_t>(kept[j])]);
    }
    relevant = kept_relevant;
    weight = kept_weight;
  }
  modes.clusters = clusters_of(lambda, relevant, weight, std::pow(kEps, 0.25) * norm1(A) / (Ts > 0.0 ? Ts : 1.0));
  return modes;
}

// The window and the finest step the modes that matter ask for (continuous: 40 samples per
// period, 20 per time constant; discrete: dt = Ts). tfinal = 0 when nothing sets a time scale.
struct TimeScale {
  double tfinal = 0.0, dt = kInf;
};

TimeScale time_scale(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C, double Ts) {
  const bool discrete = Ts > 0.0;
  const double a_scale = A.size() > 0 ? norm1(A) / (discrete ? Ts : 1.0) : 0.0;  // in rad/s
  double t_settle = 0.0;     // stable modes: 7 time constants (+2 per extra multiplicity), weighted
  double t_marginal = 0.0;   // undamped modes: 5 periods
  double t_unstable = kInf;  // unstable modes: growth by e³ of the fastest one
  double dt = kInf;          // 40 samples per period, 20 per time constant
  const Modes modes = mode_clusters(A, B, C, Ts);
  if (modes.deadbeat) t_settle = static_cast<double>(A.rows()) * Ts;  // λ = 0: gone after n samples
  for (const Cluster& c : modes.clusters) {
    if (!c.relevant) continue;
    const double mag = std::abs(c.mean), sigma = c.mean.real(), omega = std::abs(c.mean.imag());
    if (mag <= 1e-10 * a_scale) continue;  // integrator: no time scale of its own
    const bool oscillatory = omega > 1e-9 * mag;
    const double period = oscillatory ? 2 * kPi / omega : kInf;
    if (oscillatory) dt = std::min(dt, period / 40);
    if (std::abs(sigma) <= 1e-9 * mag) {  // undamped: never decays, must not set tfinal by 1/|σ|
      t_marginal = std::max(t_marginal, 5 * period);
      continue;
    }
    dt = std::min(dt, 1.0 / (20 * std::abs(sigma)));
    if (sigma < 0) {
      // Below 0.1 % of the largest share: e^{-7} ≈ 0.1 % for the largest, sooner for a mode
      // whose share is smaller (a nearly cancelled pole-zero pair: none at all).
      const double decades = 7.0 + std::log(c.weight) + 2.0 * (c.multiplicity - 1);
      t_settle = std::max(t_settle, std::min(std::max(decades, 0.0) / -sigma, 50 * period));  // ≤ 50 periods
    } else {
      t_unstable = std::min(t_unstable, std::min(3.0 / sigma, 50 * period));
    }
  }
  TimeScale scale;
  scale.tfinal = std::isfinite(t_unstable) ? t_unstable : std::max(t_settle, t_marginal);
  scale.dt = discrete ? Ts : dt;
  return scale;
}

// The sample times 0, Ts, ..., K·Ts of a discrete model with K >= k_min covering tfinal, at most
// k_max steps.
Eigen::VectorXd sample_times(double Ts, double tfinal, double k_min, double k_max) {
  const double K = std::clamp(std::ceil(tfinal / Ts * (1.0 - 1e-12)), k_min, k_max);
  return Eigen::VectorXd::LinSpaced(static_cast<Eigen::Index>(K) + 1, 0.0, K).array() * Ts;
}

Eigen::VectorXd time_vector_for(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C, double Ts) {
  const TimeScale scale = time_scale(A, B, C, Ts);
  if (Ts > 0.0) return sample_times(Ts, scale.tfinal > 0.0 ? scale.tfinal : 100.0 * Ts, 19.0, 99999.0);
  const double tfinal = scale.tfinal > 0.0 ? scale.tfinal : 10.0;  // no time scale: static gain or integrators
  const double wanted = std::isfinite(scale.dt) ? std::ceil(tfinal / scale.dt) + 1 : 100.0;
  const Eigen::Index N = static_cast<Eigen::Index>(std::clamp(wanted, 100.0, 10000.0));
  return Eigen::VectorXd::LinSpaced(N, 0.0, tfinal);
}

}  // namespace

StateSpace c2d(const StateSpace& sys, double Ts, Hold hold) {
  validate_continuous("c2d", sys);
  if (!(Ts > 0.0) || !std::isfinite(Ts)) throw ValueError("c2d: Ts must be positive and finite (got " + num(Ts) + ")");
  const HoldMaps maps = hold_maps(sys.A, sys.B, Ts, hold);
  if (hold == Hold::ZOH) return StateSpace{maps.Phi, maps.Gamma0, sys.C, sys.D, Ts};
  // FOH in the causal standard form of the shifted state ξ[k] = x[k] - Γ1 u[k]:
  //   ξ[k+1] = Φξ[k] + (Γ0 + ΦΓ1 - Γ1)u[k],  y[k] = Cξ[k] + (D + CΓ1)u[k]   (MATLAB's form).
  StateSpace d{maps.Phi, maps.Gamma0 + maps.Phi * maps.Gamma1 - maps.Gamma1, sys.C, sys.D + sys.C * maps.Gamma1, Ts};
  return d;
}

Eigen::VectorXd time_grid(double t_end, double dt) {
  check::positive("time_grid", "t_end", t_end);
  check::positive("time_grid", "dt", dt);
  const double n = std::round(t_end / dt);
  if (std::abs(n * dt - t_end) > 1e-9 * t_end)
    throw ValueError("time_grid: t_end must be a multiple of dt within 1e-9·t_end (got t_end = " + num(t_end) +
                     ", dt = " + num(dt) + ")");
  if (n > 1e6)
    throw ValueError("time_grid: dt must give at most 1e6 steps up to t_end (got t_end / dt = " + num(n) + ")");
  return Eigen::VectorXd::LinSpaced(static_cast<Eigen::Index>(n) + 1, 0.0, t_end);
}

Eigen::VectorXd default_time_vector(const StateSpace& sys) {
  validate("default_time_vector", sys);
  return time_vector_for(sys.A, sys.B, sys.C, sys.Ts);
}

Response lsim(const StateSpace& sys, const Eigen::MatrixXd& u, const Eigen::VectorXd& t, const Eigen::VectorXd& x0,
              Hold hold) {
  validate("lsim", sys);
  const double dt = simulation_step("lsim", sys, t);
  if (sys.is_discrete() && hold != Hold::ZOH)
    throw ValueError("lsim: hold must be ZOH for a discrete sys (its input is the sequence u[k])");
  check::size("lsim", "u", u, t.size(), sys.inputs());
  check::finite("lsim", "u", u);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(sys.states());
  if (x0.size() != 0) {
    check::size("lsim", "x0", x0, sys.states(), 1);
    check::finite("lsim", "x0", x0);
    x = x0;
  }
  return simulate(sys, u, t, x, dt, hold);
}

Response lsim(const TransferFunction& G, const Eigen::VectorXd& u, const Eigen::VectorXd& t, Hold hold) {
  return lsim(detail::in_context("lsim", [&] { return tf2ss(G); }), Eigen::MatrixXd(u), t, Eigen::VectorXd(), hold);
}

Response initial(const StateSpace& sys, const Eigen::VectorXd& x0, const Eigen::VectorXd& t) {
  validate("initial", sys);
  check::size("initial", "x0", x0, sys.states(), 1);
  check::finite("initial", "x0", x0);
  // The free response C e^{At} x0 is the impulse response of (A, x0, C): its modes set the time.
  const Eigen::VectorXd tt = t.size() == 0 ? time_vector_for(sys.A, x0, sys.C, sys.Ts) : t;
  const double dt = simulation_step("initial", sys, tt);
  return simulate(sys, Eigen::MatrixXd::Zero(tt.size(), sys.inputs()), tt, x0, dt, Hold::ZOH);
}

Response step(const StateSpace& sys, const Eigen::VectorXd& t, int input) {
  validate("step", sys);
  check_input_index("step", sys, input);
  const Eigen::VectorXd tt = t.size() == 0 ? time_vector_for(sys.A, sys.B.col(input), sys.C, sys.Ts) : t;
  const double dt = simulation_step("step", sys, tt);
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(tt.size(), sys.inputs());
  u.col(input).setOnes();  // ZOH is exact for a constant input
  return simulate(sys, std::move(u), tt, Eigen::VectorXd::Zero(sys.states()), dt, Hold::ZOH);
}

Response step(const TransferFunction& G, const Eigen::VectorXd& t) {
  return step(detail::in_context("step", [&] { return tf2ss(G); }), t, 0);
}

Response impulse(const StateSpace& sys, const Eigen::VectorXd& t, int input) {
  validate("impulse", sys);
  check_input_index("impulse", sys, input);
  const Eigen::VectorXd tt = t.size() == 0 ? time_vector_for(sys.A, sys.B.col(input), sys.C, sys.Ts) : t;
  const double dt = simulation_step("impulse", sys, tt);
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(tt.size(), sys.inputs());
  if (sys.is_discrete()) {  // MATLAB's unit-area pulse: u[0] = 1/Ts
    u(0, input) = 1.0 / sys.Ts;
    return simulate(sys, std::move(u), tt, Eigen::VectorXd::Zero(sys.states()), dt, Hold::ZOH);
  }
  // x(0⁺) = B e_input; for t > 0 the input is zero (the Dirac part Dδ(t) is not a sample).
  return simulate(sys, std::move(u), tt, sys.B.col(input), dt, Hold::ZOH);
}

Response impulse(const TransferFunction& G, const Eigen::VectorXd& t) {
  return impulse(detail::in_context("impulse", [&] { return tf2ss(G); }), t, 0);
}

namespace {

// Time at which the segment (t0, z0) → (t1, z1) crosses level (linear interpolation).
double crossing(double t0, double z0, double t1, double z1, double level) {
  if (z1 == z0) return t1;
  return t0 + (level - z0) * (t1 - t0) / (z1 - z0);
}

// Vertex of the parabola through three samples around an interior extremum at index i
// (returns the sample itself at the ends or for a flat triple).
void refine_extremum(const Eigen::VectorXd& v, const Eigen::VectorXd& t, Eigen::Index i, double& value, double& time) {
  value = v(i);
  time = t(i);
  if (i == 0 || i + 1 >= v.size()) return;
  const double ta = t(i - 1) - t(i), tb = t(i + 1) - t(i);
  const double fa = v(i - 1) - v(i), fb = v(i + 1) - v(i);
  // f(τ) = pτ² + qτ through (0,0), (ta,fa), (tb,fb).
  const double det = ta * tb * (ta - tb);
  if (det == 0.0) return;
  const double p = (fa * tb - fb * ta) / det;
  const double q = (fb * ta * ta - fa * tb * tb) / det;
  if (p == 0.0) return;
  const double tau = -q / (2 * p);
  if (!(tau >= ta && tau <= tb)) return;
  value = v(i) + p * tau * tau + q * tau;
  time = t(i) + tau;
}

}  // namespace

StepInfo stepinfo(const Eigen::VectorXd& y, const Eigen::VectorXd& t, double yfinal) {
  if (t.size() < 2) throw DimensionError("stepinfo: t must have at least 2 samples (got " + std::to_string(t.size()) + ")");
  check::size("stepinfo", "y", y, t.size(), 1);
  check::finite("stepinfo", "t", t);
  check::finite("stepinfo", "y", y);
  if (!std::isfinite(yfinal) || yfinal == 0.0)
    throw ValueError("stepinfo: yfinal must be finite and nonzero (got " + num(yfinal) + ")");
  const Eigen::Index N = t.size();
  for (Eigen::Index k = 0; k + 1 < N; ++k)
    if (!(t(k + 1) > t(k))) throw ValueError("stepinfo: t must be strictly increasing (at index " + std::to_string(k) + ")");

  // Normalised response z = y/yfinal (yinit = 0, MATLAB's convention for step data).
  const Eigen::VectorXd z = y / yfinal;
  StepInfo s;
  s.final_value = yfinal;

  // Rise time: first 10 % crossing to the first 90 % crossing after it.
  Eigen::Index i10 = 0;
  while (i10 < N && z(i10) < 0.1) ++i10;
  Eigen::Index i90 = i10;
  while (i90 < N && z(i90) < 0.9) ++i90;
  if (i90 < N) {
    const double t10 = i10 == 0 ? t(0) : crossing(t(i10 - 1), z(i10 - 1), t(i10), z(i10), 0.1);
    const double t90 = i90 == 0 ? t(0) : crossing(t(i90 - 1), z(i90 - 1), t(i90), z(i90), 0.9);
    s.rise_time = t90 - t10;
    // The infimum and supremum over t >= t90 of a response that tends to yfinal include yfinal.
    s.settling_min = std::min(y.tail(N - i90).minCoeff(), yfinal);
    s.settling_max = std::max(y.tail(N - i90).maxCoeff(), yfinal);
  } else {
    s.rise_time = s.settling_min = s.settling_max = kNaN;
  }

  // Settling time: the last exit from the band |z - 1| <= 2 %, interpolated on its edge.
  Eigen::Index last_out = -1;
  for (Eigen::Index k = N - 1; k >= 0; --k)
    if (std::abs(z(k) - 1.0) > 0.02) {
      last_out = k;
      break;
    }
  if (last_out < 0) {
    s.settling_time = t(0);
  } else if (last_out == N - 1) {
    s.settling_time = kNaN;  // not settled within t
  } else {
    const double edge = z(last_out) > 1.0 ? 1.02 : 0.98;
    s.settling_time = crossing(t(last_out), z(last_out), t(last_out + 1), z(last_out + 1), edge);
  }

  // Overshoot / undershoot in percent of yfinal; peak = max |y| (parabolic refinement).
  Eigen::Index imax = 0, imin = 0, ipeak = 0;
  z.maxCoeff(&imax);
  z.minCoeff(&imin);
  const Eigen::VectorXd ay = y.cwiseAbs();
  ay.maxCoeff(&ipeak);
  double zmax = 0, zmin = 0, tdummy = 0;
  refine_extremum(z, t, imax, zmax, tdummy);
  Eigen::VectorXd negz = -z;
  refine_extremum(negz, t, imin, zmin, tdummy);
  zmin = -zmin;
  s.overshoot = 100.0 * std::max(0.0, zmax - 1.0);
  s.undershoot = 100.0 * std::max(0.0, -zmin);
  refine_extremum(ay, t, ipeak, s.peak, s.peak_time);
  return s;
}

StepInfo stepinfo(const TransferFunction& G) {
  const StateSpace sys = detail::in_context("stepinfo", [&] { return tf2ss(G); });
  if (!is_stable(G)) throw StructureError("stepinfo: G must be stable (a pole has Re >= 0, so there is no final value)");
  const double yfinal = dcgain(G);
  if (yfinal == 0.0)
    throw ValueError("stepinfo: dcgain(G) must be nonzero (the step percentages are relative to the final value 0)");
  // The window of the modes that matter on the finest step they ask for (at least 2000 steps;
  // discrete: the samples), extended until the response has settled into the 2 % band (lightly
  // damped modes are cut at 50 periods there).
  const TimeScale scale = time_scale(sys.A, sys.B, sys.C, sys.Ts);
  double tfinal = scale.tfinal > 0.0 ? scale.tfinal : (sys.is_discrete() ? 100.0 * sys.Ts : 10.0);
  StepInfo info;
  for (int attempt = 0; attempt < 8; ++attempt, tfinal *= 2) {
    Eigen::VectorXd t;
    if (sys.is_discrete()) {
      t = sample_times(sys.Ts, tfinal, 20.0, 200000.0);
    } else {
      const double wanted = std::isfinite(scale.dt) ? std::ceil(tfinal / scale.dt) + 1 : 2001.0;
      t = Eigen::VectorXd::LinSpaced(static_cast<Eigen::Index>(std::clamp(wanted, 2001.0, 200001.0)), 0.0, tfinal);
    }
    const Response r = step(sys, t, 0);
    info = stepinfo(Eigen::VectorXd(r.y.col(0)), t, yfinal);
    if (std::isfinite(info.settling_time)) return info;
  }
  return info;
}

}  // namespace ctl
