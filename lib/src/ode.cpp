#include "ctl/ode.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "ctl/checks.hpp"
#include "ctl/errors.hpp"
#include "number_text.hpp"

namespace ctl {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

using detail::num;

// f(t, x) with its result checked: the size of x and finite entries.
Eigen::VectorXd evaluate(const char* function, const OdeRhs& f, double t, const Eigen::VectorXd& x) {
  Eigen::VectorXd dx = f(t, x);
  if (dx.size() != x.size())
    throw ValueError(std::string(function) + ": f(t, x) must return a vector of size " + std::to_string(x.size()) +
                     " (got " + std::to_string(dx.size()) + " at t = " + num(t) + ")");
  if (!dx.allFinite())
    throw ValueError(std::string(function) + ": f(t, x) must return finite values (got NaN or Inf at t = " + num(t) + ")");
  return dx;
}

void check_problem(const char* function, const OdeRhs& f, const Eigen::VectorXd& x0, double t0, double t1) {
  if (!f) throw ValueError(std::string(function) + ": f must be callable (got an empty function)");
  check::nonempty(function, "x0", x0);
  check::finite(function, "x0", x0);
  if (!std::isfinite(t0) || !std::isfinite(t1) || !(t1 > t0))
    throw ValueError(std::string(function) + ": t1 must be finite and greater than t0 (got t0 = " + num(t0) +
                     ", t1 = " + num(t1) + ")");
}

// Dormand-Prince 5(4) tableau (Dormand & Prince 1980; Hairer-Nørsett-Wanner I, Table II.5.2).
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                 a65 = -5103.0 / 18656;
// 5th-order weights (= the last stage, FSAL).
constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84;
// Differences b - b̂ to the embedded 4th-order solution (error estimate).
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200, e6 = 22.0 / 525,
                 e7 = -1.0 / 40;
// Continuous extension of order 4 (Shampine 1986, as in Hairer's DOPRI5 code).
constexpr double d1 = -12715105075.0 / 11282082432, d3 = 87487479700.0 / 32700410799,
                 d4 = -10690763975.0 / 1880347072, d5 = 701980252875.0 / 199316789632,
                 d6 = -1453857185.0 / 822651844, d7 = 69997945.0 / 29380423;

// RMS norm of v scaled by atol + rtol·max(|x|, |y|) (HNW I, (4.11)).
double scaled_norm(const Eigen::VectorXd& v, const Eigen::VectorXd& x, const Eigen::VectorXd& y, double atol,
                   double rtol) {
  const Eigen::ArrayXd sc = atol + rtol * x.cwiseAbs().cwiseMax(y.cwiseAbs()).array();
  return std::sqrt((v.array() / sc).square().mean());
}

}  // namespace

Trajectory rk4(const OdeRhs& f, const Eigen::VectorXd& x0, double t0, double t1, int steps) {
  check_problem("rk4", f, x0, t0, t1);
  if (steps < 1) throw ValueError("rk4: steps must be at least 1 (got " + std::to_string(steps) + ")");
  const Eigen::Index n = x0.size();
  const double h = (t1 - t0) / steps;
  Trajectory tr;
  tr.t.resize(steps + 1);
  tr.x.resize(steps + 1, n);
  Eigen::VectorXd x = x0;
  tr.t(0) = t0;
  tr.x.row(0) = x.transpose();
  for (int k = 0; k < steps; ++k) {
    const double t = t0 + k * h;
    // Classical RK4: x+ = x + h/6 (k1 + 2k2 + 2k3 + k4).
    const Eigen::VectorXd k1 = evaluate("rk4", f, t, x);
    const Eigen::VectorXd k2 = evaluate("rk4", f, t + h / 2, x + (h / 2) * k1);
    const Eigen::VectorXd k3 = evaluate("rk4", f, t + h / 2, x + (h / 2) * k2);
    const Eigen::VectorXd k4 = evaluate("rk4", f, t + h, x + h * k3);
    x += (h / 6) * (k1 + 2 * k2 + 2 * k3 + k4);
    tr.t(k + 1) = k + 1 == steps ? t1 : t0 + (k + 1) * h;
    tr.x.row(k + 1) = x.transpose();
  }
  tr.rhs_evaluations = 4 * steps;
  return tr;
}

Trajectory dopri45(const OdeRhs& f, const Eigen::VectorXd& x0, double t0, double t1, const OdeOptions& opt) {
  const char* fn = "dopri45";
  check_problem(fn, f, x0, t0, t1);
  if (!std::isfinite(opt.rtol) || !std::isfinite(opt.atol) || opt.rtol < 0 || opt.atol < 0 ||
      (opt.rtol == 0 && opt.atol == 0))
    throw ValueError("dopri45: options.rtol and options.atol must be finite, >= 0 and not both 0 (got rtol = " +
                     num(opt.rtol) + ", atol = " + num(opt.atol) + ")");
  if (!std::isfinite(opt.h0) || opt.h0 < 0)
    throw ValueError("dopri45: options.h0 must be >= 0 (got " + num(opt.h0) + ")");
  if (!std::isfinite(opt.hmax) || opt.hmax < 0)
    throw ValueError("dopri45: options.hmax must be >= 0 (got " + num(opt.hmax) + ")");
  if (opt.max_steps < 1)
    throw ValueError("dopri45: options.max_steps must be at least 1 (got " + std::to_string(opt.max_steps) + ")");
  const Eigen::VectorXd& t_out = opt.t_out;
  check::finite(fn, "options.t_out", t_out);
  for (Eigen::Index k = 0; k < t_out.size(); ++k) {
    if (t_out(k) < t0 || t_out(k) > t1)
      throw ValueError("dopri45: options.t_out must lie in [t0, t1] (entry " + std::to_string(k) + " is " +
                       num(t_out(k)) + ")");
    if (k > 0 && t_out(k) < t_out(k - 1))
      throw ValueError("dopri45: options.t_out must be nondecreasing (at entry " + std::to_string(k) + ")");
  }

  const Eigen::Index n = x0.size();
  const double rtol = opt.rtol, atol = opt.atol;
  const double hmax = opt.hmax > 0 ? std::min(opt.hmax, t1 - t0) : t1 - t0;
  int evaluations = 0;
  auto rhs = [&](double t, const Eigen::VectorXd& x) {
    ++evaluations;
    return evaluate(fn, f, t, x);
  };

  // Output storage: either every accepted step or the requested t_out (dense output).
  const bool dense = t_out.size() > 0;
  std::vector<double> ts;
  std::vector<Eigen::VectorXd> xs;
  Eigen::MatrixXd xout(dense ? t_out.size() : 0, n);
  Eigen::Index next_out = 0;
  if (!dense) {
    ts.push_back(t0);
    xs.push_back(x0);
  }

  Eigen::VectorXd x = x0;
  Eigen::VectorXd k1 = rhs(t0, x);
  double t = t0;

  // Initial step (HNW I, II.4 "starting step size"): h from ‖x0‖/‖f0‖ and a second-derivative
  // estimate, so that h⁵·max(‖f'‖, ‖f''‖) ≈ 0.01 in the scaled norm.
  double h = opt.h0;
  if (h == 0.0) {
    const double dx0 = scaled_norm(x0, x0, x0, atol, rtol);
    const double df0 = scaled_norm(k1, x0, x0, atol, rtol);
    double h0 = (dx0 < 1e-5 || df0 < 1e-5) ? 1e-6 : 0.01 * dx0 / df0;
    h0 = std::min(h0, hmax);
    const Eigen::VectorXd x1 = x0 + h0 * k1;
    const Eigen::VectorXd f1 = rhs(t0 + h0, x1);
    const double d2 = scaled_norm(f1 - k1, x0, x0, atol, rtol) / h0;
    const double dmax = std::max(df0, d2);
    const double h1 = dmax <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dmax, 1.0 / 5);
    h = std::min(100 * h0, h1);
  }
  h = std::min(h, hmax);

  // PI step-size control (Gustafsson; HNW II, IV.2 and the DOPRI5 code): h·err^{-α}·err_old^{β}.
  constexpr double beta = 0.04, alpha = 0.2 - 0.75 * beta, safety = 0.9, facmin = 0.2, facmax = 10.0;
  double err_old = 1e-4;
  bool last_rejected = false;
  int accepted = 0, rejected = 0;

  Eigen::VectorXd k2(n), k3(n), k4(n), k5(n), k6(n), k7(n), xs_stage(n), x_new(n), err(n);
  while (t < t1) {
    if (accepted + rejected >= opt.max_steps)
      throw ConvergenceError("dopri45: options.max_steps = " + std::to_string(opt.max_steps) +
                             " exceeded at t = " + num(t) + " (h = " + num(h) + ")");
    if (!(h > 0.0) || h < 10 * kEps * std::abs(t))  // t + h no longer differs from t
      throw ConvergenceError("dopri45: step size underflow at t = " + num(t) + " (h = " + num(h) + ")");
    bool final_step = false;
    if (t + 1.01 * h >= t1 && t1 - t <= hmax) {  // land exactly on t1
      h = t1 - t;
      final_step = true;
    }
    xs_stage = x + h * (a21 * k1);
    k2 = rhs(t + c2 * h, xs_stage);
    xs_stage = x + h * (a31 * k1 + a32 * k2);
    k3 = rhs(t + c3 * h, xs_stage);
    xs_stage = x + h * (a41 * k1 + a42 * k2 + a43 * k3);
    k4 = rhs(t + c4 * h, xs_stage);
    xs_stage = x + h * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4);
    k5 = rhs(t + c5 * h, xs_stage);
    xs_stage = x + h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5);
    k6 = rhs(t + h, xs_stage);
    x_new = x + h * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6);
    const double t_new = final_step ? t1 : t + h;
    k7 = rhs(t_new, x_new);  // FSAL: k1 of the next step
    err = h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
    const double e = scaled_norm(err, x, x_new, atol, rtol);

    if (e <= 1.0) {
      // Accepted: dense output on [t, t_new] (HNW I, II.6: x(t + θh) as a quartic in θ), then advance.
      if (dense) {
        const Eigen::VectorXd diff = x_new - x;
        const Eigen::VectorXd bspl = h * k1 - diff;
        const Eigen::VectorXd r4 = diff - h * k7 - bspl;
        const Eigen::VectorXd r5 = h * (d1 * k1 + d3 * k3 + d4 * k4 + d5 * k5 + d6 * k6 + d7 * k7);
        while (next_out < t_out.size() && t_out(next_out) <= t_new) {
          const double th = (t_out(next_out) - t) / h, th1 = 1.0 - th;
          xout.row(next_out++) = (x + th * (diff + th1 * (bspl + th * (r4 + th1 * r5)))).transpose();
        }
      }
      t = t_new;
      x = x_new;
      k1 = k7;
      ++accepted;
      if (!dense) {
        ts.push_back(t);
        xs.push_back(x);
      }
      const double en = std::max(e, 1e-10);
      double fac = safety * std::pow(en, -alpha) * std::pow(err_old, beta);
      fac = std::clamp(fac, facmin, facmax);
      if (last_rejected) fac = std::min(fac, 1.0);
      h = std::min(h * fac, hmax);
      err_old = std::max(e, 1e-4);
      last_rejected = false;
    } else {
      ++rejected;
      h *= std::max(facmin, safety * std::pow(e, -alpha));
      last_rejected = true;
    }
  }
  Trajectory tr;
  if (dense) {
    tr.t = t_out;
    tr.x = xout;
  } else {
    tr.t.resize(static_cast<Eigen::Index>(ts.size()));
    tr.x.resize(static_cast<Eigen::Index>(ts.size()), n);
    for (size_t k = 0; k < ts.size(); ++k) {
      tr.t(static_cast<Eigen::Index>(k)) = ts[k];
      tr.x.row(static_cast<Eigen::Index>(k)) = xs[k].transpose();
    }
  }
  tr.rhs_evaluations = evaluations;
  tr.rejected_steps = rejected;
  return tr;
}

OdeRhs close_loop(const ControlledRhs& f, const InputLaw& law) {
  if (!f) throw ValueError("close_loop: f must be callable (got an empty function)");
  if (!law) throw ValueError("close_loop: law must be callable (got an empty function)");
  return [f, law](double t, const Eigen::VectorXd& x) { return f(t, x, law(t, x)); };
}

}  // namespace ctl
