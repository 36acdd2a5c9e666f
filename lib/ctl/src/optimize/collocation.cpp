// collocation.hpp: trapezoidal and Hermite-Simpson transcriptions as a sparse ctl::Nlp.
//
// Variables z = [x_0 u_0 | x_1 u_1 | ... | x_N u_N | (Hermite-Simpson) x_m0 u_m0 | ... | x_m,N-1 u_m,N-1 | (free) T].
// "Points" p = 0..P-1 are the nodes 0..N, then (Hermite-Simpson) the midpoints N+1..2N; point p's
// (x, u) sit at z[p nz .. p nz + nz), nz = nx + nu. Constraints: trapezoidal N·nx defects;
// Hermite-Simpson N·nx interpolation rows (x_m - (x_k + x_{k+1})/2 - h/8 (f_k - f_{k+1})) then
// N·nx Simpson defects. Every nonlinear term is h times a function of one point's (x, u), so
// first derivatives are per-point blocks ∂f/∂(x, u) and the Hessian of the Lagrangian is block
// diagonal per point (h ∇²ψ_p, ψ_p = σ w_p l + ν_p'f) plus the row of T ((1/N) ∇ψ_p).
#include "ctl/collocation.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ctl/errors.hpp"
#include "../number_text.hpp"

namespace ctl {

namespace {

using D1 = Dual<double>;
using D2 = Dual<Dual<double>>;
using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

const double kInf = std::numeric_limits<double>::infinity();

using detail::num;
[[noreturn]] void dimension(const std::string& what) { throw DimensionError("solve_ocp: " + what); }
[[noreturn]] void value(const std::string& what) { throw ValueError("solve_ocp: " + what); }

// Empty → ±inf of size n; otherwise size n, no NaN, lower <= upper.
void bounds(const VectorXd& lo_in, const VectorXd& hi_in, Index n, const std::string& name, VectorXd& lo, VectorXd& hi) {
  lo = lo_in.size() == 0 ? VectorXd::Constant(n, -kInf) : lo_in;
  hi = hi_in.size() == 0 ? VectorXd::Constant(n, kInf) : hi_in;
  if (lo.size() != n) dimension(name + "_lower has size " + std::to_string(lo.size()) + ", expected " + std::to_string(n));
  if (hi.size() != n) dimension(name + "_upper has size " + std::to_string(hi.size()) + ", expected " + std::to_string(n));
  for (Index i = 0; i < n; ++i) {
    if (std::isnan(lo[i]) || std::isnan(hi[i])) value(name + " bound " + std::to_string(i) + " is NaN");
    if (lo[i] > hi[i])
      value(name + "_lower(" + std::to_string(i) + ") = " + num(lo[i]) + " > " + name + "_upper(" + std::to_string(i) +
            ") = " + num(hi[i]));
  }
}

struct Transcription {
  detail::OcpFunctions fn;
  Index nx = 0, nu = 0, nz = 0, N = 0, P = 0, n = 0, m = 0, T_index = -1;
  bool hs = false, free_T = false, has_phi = false;
  double T_fixed = 1.0, time_weight = 0.0;
  VectorXd w;  // quadrature weight of each point (times h)

  // Caches at the last z: values, and first derivatives.
  VectorXd z_values, z_derivs;
  bool have_values = false, have_derivs = false;
  MatrixXd F;                // nx x P: f at each point
  VectorXd L;                // P: l at each point
  std::vector<MatrixXd> Fz;  // P blocks nx x nz: ∂f/∂(x, u)
  MatrixXd Lz;               // nz x P: ∇l

  Index off(Index p) const { return p * nz; }
  Index mid(Index k) const { return N + 1 + k; }
  double T(const VectorXd& z) const { return free_T ? z[T_index] : T_fixed; }

  void values(const VectorXd& z) {
    if (have_values && z == z_values) return;
    for (Index p = 0; p < P; ++p) {
      const VectorXd x = z.segment(off(p), nx), u = z.segment(off(p) + nx, nu);
      const VectorXd fx = fn.d0.f(x, u);
      if (fx.size() != nx)
        throw DimensionError("solve_ocp: dynamics returned " + std::to_string(fx.size()) + " values, expected nx = " +
                             std::to_string(nx));
      F.col(p) = fx;
      L[p] = fn.d0.l(x, u);
    }
    z_values = z;
    have_values = true;
  }

  void derivatives(const VectorXd& z) {
    if (have_derivs && z == z_derivs) return;
    detail::OcpVector<D1> x(nx), u(nu);
    for (Index p = 0; p < P; ++p) {
      for (Index i = 0; i < nx; ++i) x[i] = D1(z[off(p) + i]);
      for (Index i = 0; i < nu; ++i) u[i] = D1(z[off(p) + nx + i]);
      for (Index i = 0; i < nz; ++i) {
        D1& seed = i < nx ? x[i] : u[i - nx];
        seed.d = 1.0;
        const detail::OcpVector<D1> fx = fn.d1.f(x, u);
        if (fx.size() != nx)
          throw DimensionError("solve_ocp: dynamics returned " + std::to_string(fx.size()) + " values, expected nx = " +
                               std::to_string(nx));
        const D1 lx = fn.d1.l(x, u);
        for (Index r = 0; r < nx; ++r) Fz[static_cast<std::size_t>(p)](r, i) = fx[r].d;
        Lz(i, p) = lx.d;
        if (i == 0) {
          for (Index r = 0; r < nx; ++r) F(r, p) = fx[r].v;
          L[p] = lx.v;
        }
        seed.d = 0.0;
      }
    }
    z_derivs = z_values = z;
    have_derivs = have_values = true;
  }

  double objective(const VectorXd& z) {
    values(z);
    double J = T(z) / static_cast<double>(N) * w.dot(L) + time_weight * T(z);
    if (has_phi) J += fn.d0.phi(z.segment(off(N), nx));
    return J;
  }

  VectorXd gradient(const VectorXd& z) {
    derivatives(z);
    const double h = T(z) / static_cast<double>(N);
    VectorXd g = VectorXd::Zero(n);
    for (Index p = 0; p < P; ++p) g.segment(off(p), nz) = h * w[p] * Lz.col(p);
    if (has_phi) {
      auto phi = [this](const detail::OcpVector<D1>& x) { return fn.d1.phi(x); };
      g.segment(off(N), nx) += ctl::gradient(phi, VectorXd(z.segment(off(N), nx)));
    }
    if (free_T) g[T_index] = w.dot(L) / static_cast<double>(N) + time_weight;
    return g;
  }

  VectorXd constraints(const VectorXd& z) {
    values(z);
    const double h = T(z) / static_cast<double>(N);
    VectorXd c(m);
    for (Index k = 0; k < N; ++k) {
      const VectorXd xk = z.segment(off(k), nx), xk1 = z.segment(off(k + 1), nx);
      if (!hs) {
        c.segment(k * nx, nx) = xk1 - xk - h / 2 * (F.col(k) + F.col(k + 1));
      } else {
        const VectorXd xm = z.segment(off(mid(k)), nx);
        c.segment(k * nx, nx) = xm - (xk + xk1) / 2 - h / 8 * (F.col(k) - F.col(k + 1));
        c.segment(N * nx + k * nx, nx) = xk1 - xk - h / 6 * (F.col(k) + 4 * F.col(mid(k)) + F.col(k + 1));
      }
    }
    return c;
  }

  // The Jacobian's entries in one fixed order; `put(row, col, value)` records structure or value.
  template <class Put>
  void jacobian_entries(double T_now, Put&& put) const {
    const double h = T_now / static_cast<double>(N), dN = static_cast<double>(N);
    auto eye = [](Index i, Index r) { return i == r ? 1.0 : 0.0; };
    for (Index k = 0; k < N; ++k) {
      const MatrixXd& A = Fz[static_cast<std::size_t>(k)];
      const MatrixXd& B = Fz[static_cast<std::size_t>(k + 1)];
      for (Index r = 0; r < nx; ++r) {
        if (!hs) {
          const Index row = k * nx + r;
          for (Index i = 0; i < nz; ++i) put(row, off(k) + i, -eye(i, r) - h / 2 * A(r, i));
          for (Index i = 0; i < nz; ++i) put(row, off(k + 1) + i, eye(i, r) - h / 2 * B(r, i));
          if (free_T) put(row, T_index, -(F(r, k) + F(r, k + 1)) / (2 * dN));
        } else {
          const MatrixXd& M = Fz[static_cast<std::size_t>(mid(k))];
          const Index ri = k * nx + r, rs = N * nx + k * nx + r;
          put(ri, off(mid(k)) + r, 1.0);
          for (Index i = 0; i < nz; ++i) put(ri, off(k) + i, -0.5 * eye(i, r) - h / 8 * A(r, i));
          for (Index i = 0; i < nz; ++i) put(ri, off(k + 1) + i, -0.5 * eye(i, r) + h / 8 * B(r, i));
          if (free_T) put(ri, T_index, -(F(r, k) - F(r, k + 1)) / (8 * dN));
          for (Index i = 0; i < nz; ++i) put(rs, off(k) + i, -eye(i, r) - h / 6 * A(r, i));
          for (Index i = 0; i < nz; ++i) put(rs, off(mid(k)) + i, -4 * h / 6 * M(r, i));
          for (Index i = 0; i < nz; ++i) put(rs, off(k + 1) + i, eye(i, r) - h / 6 * B(r, i));
          if (free_T) put(rs, T_index, -(F(r, k) + 4 * F(r, mid(k)) + F(r, k + 1)) / (6 * dN));
        }
      }
    }
  }

  // ν_p: the multiplier weights of h f(z_p) in the Lagrangian (see the file comment).
  VectorXd nu_of(Index p, const VectorXd& lambda) const {
    VectorXd v = VectorXd::Zero(nx);
    if (!hs) {
      if (p >= 1) v -= 0.5 * lambda.segment((p - 1) * nx, nx);
      if (p < N) v -= 0.5 * lambda.segment(p * nx, nx);
    } else if (p <= N) {
      if (p < N) v += -lambda.segment(p * nx, nx) / 8 - lambda.segment(N * nx + p * nx, nx) / 6;
      if (p >= 1) v += lambda.segment((p - 1) * nx, nx) / 8 - lambda.segment(N * nx + (p - 1) * nx, nx) / 6;
    } else {
      v = -4.0 / 6.0 * lambda.segment(N * nx + (p - N - 1) * nx, nx);
    }
    return v;
  }

  // Hessian entries: per point the lower triangle of its nz x nz block, then (free T) the row of T.
  template <class Put>
  void hessian_structure(Put&& put) const {
    for (Index p = 0; p < P; ++p)
      for (Index i = 0; i < nz; ++i)
        for (Index j = 0; j <= i; ++j) put(off(p) + i, off(p) + j);
    if (free_T)
      for (Index p = 0; p < P; ++p)
        for (Index i = 0; i < nz; ++i) put(T_index, off(p) + i);
  }

  VectorXd hessian(const VectorXd& z, double sigma, const VectorXd& lambda) {
    derivatives(z);
    const double h = T(z) / static_cast<double>(N);
    VectorXd out(P * nz * (nz + 1) / 2 + (free_T ? P * nz : 0));
    Index k = 0;
    detail::OcpVector<D2> x(nx), u(nu);
    MatrixXd Hphi;
    if (has_phi) {
      auto phi = [this](const detail::OcpVector<D2>& y) { return fn.d2.phi(y); };
      Hphi = ctl::hessian(phi, VectorXd(z.segment(off(N), nx)));
    }
    std::vector<VectorXd> nus(static_cast<std::size_t>(P));
    for (Index p = 0; p < P; ++p) {
      const VectorXd nu_p = nu_of(p, lambda);
      nus[static_cast<std::size_t>(p)] = nu_p;
      const double s = sigma * w[p];
      for (Index i = 0; i < nx; ++i) x[i] = D2(z[off(p) + i]);
      for (Index i = 0; i < nu; ++i) u[i] = D2(z[off(p) + nx + i]);
      auto at = [&](Index i) -> D2& { return i < nx ? x[i] : u[i - nx]; };
      for (Index i = 0; i < nz; ++i)
        for (Index j = 0; j <= i; ++j) {
          at(i).v.d = 1.0;
          at(j).d.v = 1.0;
          const detail::OcpVector<D2> fx = fn.d2.f(x, u);
          D2 psi = s * fn.d2.l(x, u);
          for (Index r = 0; r < nx; ++r) psi += nu_p[r] * fx[r];
          double hij = h * psi.d.d;
          if (p == N && has_phi && i < nx) hij += sigma * Hphi(i, j);
          out[k++] = hij;
          at(i).v.d = 0.0;
          at(j).d.v = 0.0;
        }
    }
    if (free_T)
      for (Index p = 0; p < P; ++p) {
        const VectorXd grad_psi = sigma * w[p] * Lz.col(p) + Fz[static_cast<std::size_t>(p)].transpose() * nus[static_cast<std::size_t>(p)];
        for (Index i = 0; i < nz; ++i) out[k++] = grad_psi[i] / static_cast<double>(N);
      }
    return out;
  }
};

// The sizes and times of the problem: nx, nu, x0, N, T, time_weight and the free-time range.
void check_sizes_and_times(const OcpProblem& pr) {
  const Index nx = pr.x0.size(), nu = pr.nu;
  if (nx == 0) dimension("x0 is empty");
  if (nu < 1) dimension("nu = " + std::to_string(nu) + ": at least one input is needed");
  for (Index i = 0; i < nx; ++i)
    if (!std::isfinite(pr.x0[i])) value("x0(" + std::to_string(i) + ") = " + num(pr.x0[i]) + " is not finite");
  if (pr.N < 1) value("N = " + std::to_string(pr.N) + " intervals: need N >= 1");
  if (!std::isfinite(pr.T) || pr.T <= 0) value("T = " + num(pr.T) + " must be finite and > 0");
  if (!std::isfinite(pr.time_weight)) value("time_weight = " + num(pr.time_weight) + " is not finite");
  if (pr.free_final_time) {
    if (std::isnan(pr.T_min) || !(pr.T_min > 0)) value("T_min = " + num(pr.T_min) + " must be > 0 for a free final time");
    if (std::isnan(pr.T_max) || pr.T_min > pr.T_max)
      value("T_min = " + num(pr.T_min) + " > T_max = " + num(pr.T_max));
    if (pr.T < pr.T_min || pr.T > pr.T_max)
      value("the guess T = " + num(pr.T) + " is outside [T_min, T_max] = [" + num(pr.T_min) + ", " + num(pr.T_max) + "]");
  }
}

// The bounds with the empty ones made ±inf: path bounds on x, bounds on u and on x(T).
struct Bounds {
  VectorXd xl, xu, ul, uu, fl, fu;
};

// The bounds of pr, checked against each other and x0, then the sizes of the guesses.
Bounds checked_bounds_and_guesses(const OcpProblem& pr) {
  const Index nx = pr.x0.size(), nu = pr.nu, N = pr.N;
  Bounds b;
  bounds(pr.x_lower, pr.x_upper, nx, "x", b.xl, b.xu);
  bounds(pr.u_lower, pr.u_upper, nu, "u", b.ul, b.uu);
  bounds(pr.xf_lower, pr.xf_upper, nx, "xf", b.fl, b.fu);
  for (Index i = 0; i < nx; ++i) {
    if (pr.x0[i] < b.xl[i] || pr.x0[i] > b.xu[i])
      value("x0(" + std::to_string(i) + ") = " + num(pr.x0[i]) + " is outside the path bounds [" + num(b.xl[i]) + ", " +
            num(b.xu[i]) + "]");
    if (std::max(b.fl[i], b.xl[i]) > std::min(b.fu[i], b.xu[i]))
      value("the bounds of x(T)(" + std::to_string(i) + ") [" + num(b.fl[i]) + ", " + num(b.fu[i]) +
            "] do not meet the path bounds [" + num(b.xl[i]) + ", " + num(b.xu[i]) + "]");
  }
  if (pr.X_guess.size() != 0 && (pr.X_guess.rows() != N + 1 || pr.X_guess.cols() != nx))
    dimension("X_guess is " + std::to_string(pr.X_guess.rows()) + " x " + std::to_string(pr.X_guess.cols()) +
              ", expected (N+1) x nx = " + std::to_string(N + 1) + " x " + std::to_string(nx));
  if (pr.U_guess.size() != 0 && (pr.U_guess.rows() != N + 1 || pr.U_guess.cols() != nu))
    dimension("U_guess is " + std::to_string(pr.U_guess.rows()) + " x " + std::to_string(pr.U_guess.cols()) +
              ", expected (N+1) x nu = " + std::to_string(N + 1) + " x " + std::to_string(nu));
  return b;
}

// The transcription's sizes, quadrature weights and (zeroed) caches for pr.
std::shared_ptr<Transcription> transcribe(const OcpProblem& pr, const detail::OcpFunctions& fn) {
  auto tr = std::make_shared<Transcription>();
  Transcription& s = *tr;
  const Index nx = pr.x0.size(), N = pr.N;
  s.fn = fn;
  s.nx = nx;
  s.nu = pr.nu;
  s.nz = nx + pr.nu;
  s.N = N;
  s.hs = pr.method == Collocation::hermite_simpson;
  s.P = s.hs ? 2 * N + 1 : N + 1;
  s.free_T = pr.free_final_time;
  s.T_fixed = pr.T;
  s.time_weight = pr.time_weight;
  s.has_phi = static_cast<bool>(fn.d0.phi);
  s.n = s.P * s.nz + (s.free_T ? 1 : 0);
  s.T_index = s.free_T ? s.P * s.nz : -1;
  s.m = (s.hs ? 2 : 1) * N * nx;
  s.w = VectorXd::Zero(s.P);
  for (Index k = 0; k < N; ++k) {
    if (s.hs) {
      s.w[k] += 1.0 / 6;
      s.w[k + 1] += 1.0 / 6;
      s.w[s.mid(k)] += 4.0 / 6;
    } else {
      s.w[k] += 0.5;
      s.w[k + 1] += 0.5;
    }
  }
  s.F = MatrixXd::Zero(nx, s.P);
  s.L = VectorXd::Zero(s.P);
  s.Fz.assign(static_cast<std::size_t>(s.P), MatrixXd::Zero(nx, s.nz));
  s.Lz = MatrixXd::Zero(s.nz, s.P);
  return tr;
}

// The starting guess at the nodes: X_guess, or x0 to the middle of the x(T) bounds in a straight
// line; U_guess, or 0 clipped to the bounds of u. X0.row(0) is x0.
struct NodeGuess {
  MatrixXd X0, U0;
};

NodeGuess node_guess(const OcpProblem& pr, const Bounds& b) {
  const Index nx = pr.x0.size(), nu = pr.nu, N = pr.N;
  VectorXd target(nx);
  for (Index i = 0; i < nx; ++i) {
    const bool lo = std::isfinite(b.fl[i]), hi = std::isfinite(b.fu[i]);
    target[i] = lo && hi ? (b.fl[i] + b.fu[i]) / 2 : lo ? b.fl[i] : hi ? b.fu[i] : pr.x0[i];
  }
  NodeGuess g{MatrixXd(N + 1, nx), MatrixXd(N + 1, nu)};
  for (Index k = 0; k <= N; ++k) {
    const double a = static_cast<double>(k) / static_cast<double>(N);
    if (pr.X_guess.size())
      g.X0.row(k) = pr.X_guess.row(k);
    else
      g.X0.row(k) = ((1 - a) * pr.x0 + a * target).transpose();
    for (Index j = 0; j < nu; ++j)
      g.U0(k, j) = pr.U_guess.size() ? pr.U_guess(k, j) : std::min(std::max(0.0, b.ul[j]), b.uu[j]);
  }
  g.X0.row(0) = pr.x0.transpose();
  return g;
}

// The NLP's variables: starting point (midpoints halfway between the nodes) and bounds (x(0)
// fixed, x(T) within the x(T) bounds, T in [T_min, T_max]); the defects are equalities g = 0.
Nlp variables(const Transcription& s, const OcpProblem& pr, const Bounds& b, const NodeGuess& g) {
  const Index nx = s.nx, nu = s.nu, N = s.N;
  Nlp nlp;
  nlp.x0.resize(s.n);
  nlp.x_lower.resize(s.n);
  nlp.x_upper.resize(s.n);
  for (Index p = 0; p < s.P; ++p) {
    VectorXd x, u, lo = b.xl, hi = b.xu;
    if (p <= N) {
      x = g.X0.row(p).transpose();
      u = g.U0.row(p).transpose();
    } else {
      const Index k = p - N - 1;
      x = (g.X0.row(k) + g.X0.row(k + 1)).transpose() / 2;
      u = (g.U0.row(k) + g.U0.row(k + 1)).transpose() / 2;
    }
    if (p == 0) lo = hi = pr.x0;
    if (p == N) {
      lo = lo.cwiseMax(b.fl);
      hi = hi.cwiseMin(b.fu);
    }
    nlp.x0.segment(s.off(p), nx) = x;
    nlp.x0.segment(s.off(p) + nx, nu) = u;
    nlp.x_lower.segment(s.off(p), nx) = lo;
    nlp.x_upper.segment(s.off(p), nx) = hi;
    nlp.x_lower.segment(s.off(p) + nx, nu) = b.ul;
    nlp.x_upper.segment(s.off(p) + nx, nu) = b.uu;
  }
  if (s.free_T) {
    nlp.x0[s.T_index] = pr.T;
    nlp.x_lower[s.T_index] = pr.T_min;
    nlp.x_upper[s.T_index] = pr.T_max;
  }
  nlp.g_lower = nlp.g_upper = VectorXd::Zero(s.m);
  return nlp;
}

// The Jacobian's (and with exact_hessian the Hessian's) structure and the callbacks of nlp, all
// evaluated by the transcription; returns pr.nlp with options.hessian set.
NlpOptions connect(Nlp& nlp, const std::shared_ptr<Transcription>& tr, const OcpProblem& pr) {
  tr->jacobian_entries(pr.T, [&](Index r, Index c, double) {
    nlp.jac_rows.push_back(static_cast<int>(r));
    nlp.jac_cols.push_back(static_cast<int>(c));
  });
  nlp.f = [tr](const VectorXd& z) { return tr->objective(z); };
  nlp.grad_f = [tr](const VectorXd& z) { return tr->gradient(z); };
  nlp.g = [tr](const VectorXd& z) { return tr->constraints(z); };
  const std::size_t nnz = nlp.jac_rows.size();
  nlp.jac_values = [tr, nnz](const VectorXd& z) {
    tr->derivatives(z);
    VectorXd v(static_cast<Index>(nnz));
    Index k = 0;
    tr->jacobian_entries(tr->T(z), [&](Index, Index, double x) { v[k++] = x; });
    return v;
  };
  NlpOptions options = pr.nlp;
  if (pr.exact_hessian) {
    tr->hessian_structure([&](Index r, Index c) {
      nlp.hess_rows.push_back(static_cast<int>(r));
      nlp.hess_cols.push_back(static_cast<int>(c));
    });
    nlp.hess_values = [tr](const VectorXd& z, double sigma, const VectorXd& lambda) { return tr->hessian(z, sigma, lambda); };
    options.hessian = NlpHessian::exact;
  } else {
    options.hessian = NlpHessian::limited_memory;
  }
  return options;
}

// The result: the NLP's size and outcome, and the solution z split into nodes (and midpoints).
OcpResult unpack(const Transcription& s, const OcpProblem& pr, const Nlp& nlp, NlpResult solution) {
  const Index nx = s.nx, nu = s.nu, N = s.N;
  OcpResult r;
  r.method = pr.method;
  r.N = pr.N;
  r.variables = static_cast<int>(s.n);
  r.constraints = static_cast<int>(s.m);
  r.jacobian_nonzeros = static_cast<int>(nlp.jac_rows.size());
  r.hessian_nonzeros = static_cast<int>(nlp.hess_rows.size());
  r.nlp = std::move(solution);
  const VectorXd& z = r.nlp.x;
  r.T = s.T(z);
  r.cost = r.nlp.objective;
  r.t = VectorXd::LinSpaced(N + 1, 0.0, r.T);
  r.X.resize(N + 1, nx);
  r.U.resize(N + 1, nu);
  for (Index k = 0; k <= N; ++k) {
    r.X.row(k) = z.segment(s.off(k), nx).transpose();
    r.U.row(k) = z.segment(s.off(k) + nx, nu).transpose();
  }
  if (s.hs) {
    const double h = r.T / static_cast<double>(N);
    r.t_mid = VectorXd::LinSpaced(N, h / 2, r.T - h / 2);
    r.X_mid.resize(N, nx);
    r.U_mid.resize(N, nu);
    for (Index k = 0; k < N; ++k) {
      r.X_mid.row(k) = z.segment(s.off(s.mid(k)), nx).transpose();
      r.U_mid.row(k) = z.segment(s.off(s.mid(k)) + nx, nu).transpose();
    }
  }
  return r;
}

}  // namespace

namespace detail {

OcpResult solve_ocp(const OcpProblem& pr, const OcpFunctions& fn) {
  check_sizes_and_times(pr);
  const Bounds b = checked_bounds_and_guesses(pr);
  const std::shared_ptr<Transcription> tr = transcribe(pr, fn);
  const NodeGuess guess = node_guess(pr, b);
  Nlp nlp = variables(*tr, pr, b, guess);
  // The dynamics' size at the start is part of the problem's shape: check it here, not in Ipopt.
  const VectorXd f0 = fn.d0.f(pr.x0, VectorXd(guess.U0.row(0).transpose()));
  if (f0.size() != pr.x0.size())
    dimension("dynamics(x0, u) returned " + std::to_string(f0.size()) + " values, expected nx = " +
              std::to_string(pr.x0.size()));
  const NlpOptions options = connect(nlp, tr, pr);
  return unpack(*tr, pr, nlp, solve_nlp(nlp, options));
}

}  // namespace detail

Eigen::VectorXd ocp_control(const OcpResult& r, double t) {
  if (r.N < 1 || r.U.rows() != r.N + 1) throw ValueError("ocp_control: the result holds no solution");
  const bool hs = r.method == Collocation::hermite_simpson;
  if (hs && r.U_mid.rows() != r.N) throw ValueError("ocp_control: a Hermite-Simpson result without midpoints");
  const double slack = 1e-12 * r.T;
  if (std::isnan(t) || t < -slack || t > r.T + slack)
    throw ValueError("ocp_control: t = " + num(t) + " is outside [0, T] = [0, " + num(r.T) + "]");
  const double h = r.T / r.N;
  const Index k = std::min<Index>(r.N - 1, static_cast<Index>(std::max(0.0, std::floor(t / h))));
  const double tau = std::min(1.0, std::max(0.0, (t - static_cast<double>(k) * h) / h));
  const VectorXd uk = r.U.row(k).transpose(), uk1 = r.U.row(k + 1).transpose();
  if (!hs) return (1 - tau) * uk + tau * uk1;
  // Lagrange basis on τ = 0, ½, 1.
  const VectorXd um = r.U_mid.row(k).transpose();
  return 2 * (tau - 0.5) * (tau - 1) * uk - 4 * tau * (tau - 1) * um + 2 * tau * (tau - 0.5) * uk1;
}

}  // namespace ctl
