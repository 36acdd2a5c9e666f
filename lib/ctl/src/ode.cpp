#include "ctl/ode.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "checks.hpp"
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

// f callable and the state `argument` non-empty and finite.
void check_rhs_and_state(const char* function, const OdeRhs& f, const char* argument, const Eigen::VectorXd& x) {
  if (!f) throw ValueError(std::string(function) + ": f must be callable (got an empty function)");
  check::nonempty(function, argument, x);
  check::finite(function, argument, x);
}

void check_problem(const char* function, const OdeRhs& f, const Eigen::VectorXd& x0, double t0, double t1) {
  check_rhs_and_state(function, f, "x0", x0);
  if (!std::isfinite(t0) || !std::isfinite(t1) || !(t1 > t0))
    throw ValueError(std::string(function) + ": t1 must be finite and greater than t0 (got t0 = " + num(t0) +
                     ", t1 = " + num(t1) + ")");
}

// The classical RK4 step x(t) -> x(t + h), f's results checked under the name `function`.
Eigen::VectorXd classical_step(const char* function, const OdeRhs& f, double t, const Eigen::VectorXd& x, double h) {
  const Eigen::VectorXd k1 = evaluate(function, f, t, x);
  const Eigen::VectorXd k2 = evaluate(function, f, t + h / 2, x + (h / 2) * k1);
  const Eigen::VectorXd k3 = evaluate(function, f, t + h / 2, x + (h / 2) * k2);
  const Eigen::VectorXd k4 = evaluate(function, f, t + h, x + h * k3);
  return x + (h / 6) * (k1 + 2 * k2 + 2 * k3 + k4);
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

// The checks of dopri45's options (after check_problem): tolerances, h0, hmax, max_steps, t_out.
void check_dopri_options(const OdeOptions& opt, double t0, double t1) {
  const char* fn = "dopri45";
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
}

// PI step-size control (Gustafsson; HNW II, IV.2 and the DOPRI5 code): h·err^{-α}·err_old^{β}
// within [0.2, 10] after an accepted step, no growth right after a rejection.
class StepSizeControl {
 public:
  // The next h after a step of size h accepted with error norm e <= 1, at most hmax.
  double after_accepted(double h, double e, double hmax) {
    const double en = std::max(e, 1e-10);
    double fac = safety * std::pow(en, -alpha) * std::pow(err_old_, beta);
    fac = std::clamp(fac, facmin, facmax);
    if (last_rejected_) fac = std::min(fac, 1.0);
    err_old_ = std::max(e, 1e-4);
    last_rejected_ = false;
    return std::min(h * fac, hmax);
  }
  // The next h after a step of size h rejected with error norm e > 1.
  double after_rejected(double h, double e) {
    last_rejected_ = true;
    return h * std::max(facmin, safety * std::pow(e, -alpha));
  }

 private:
  static constexpr double beta = 0.04, alpha = 0.2 - 0.75 * beta, safety = 0.9, facmin = 0.2, facmax = 10.0;
  double err_old_ = 1e-4;
  bool last_rejected_ = false;
};

// The integration of dopri45 on checked arguments: the state (t, x, k1 = f(t, x)), the stages
// of the step being tried, and the output (every accepted step, or x at options.t_out).
class DormandPrince {
 public:
  DormandPrince(const OdeRhs& f, const Eigen::VectorXd& x0, double t0, double t1, const OdeOptions& opt)
      : f_(f), opt_(opt), t1_(t1), hmax_(opt.hmax > 0 ? std::min(opt.hmax, t1 - t0) : t1 - t0),
        dense_(opt.t_out.size() > 0), t_(t0), x_(x0), xout_(dense_ ? opt.t_out.size() : 0, x0.size()) {
    if (!dense_) {
      ts_.push_back(t0);
      xs_.push_back(x0);
    }
    k1_ = rhs(t0, x_);
  }

  // Steps from t0 to t1 (landing exactly on t1) and returns the trajectory.
  Trajectory run() {
    double h = first_step();
    StepSizeControl control;
    int accepted = 0, rejected = 0;
    while (t_ < t1_) {
      if (accepted + rejected >= opt_.max_steps)
        throw ConvergenceError("dopri45: options.max_steps = " + std::to_string(opt_.max_steps) +
                               " exceeded at t = " + num(t_) + " (h = " + num(h) + ")");
      if (!(h > 0.0) || h < 10 * kEps * std::abs(t_))  // t + h no longer differs from t
        throw ConvergenceError("dopri45: step size underflow at t = " + num(t_) + " (h = " + num(h) + ")");
      bool final_step = false;
      if (t_ + 1.01 * h >= t1_ && t1_ - t_ <= hmax_) {  // land exactly on t1
        h = t1_ - t_;
        final_step = true;
      }
      const double t_new = final_step ? t1_ : t_ + h;
      const double e = try_step(h, t_new);
      if (e <= 1.0) {
        accept(h, t_new);
        ++accepted;
        h = control.after_accepted(h, e, hmax_);
      } else {
        ++rejected;
        h = control.after_rejected(h, e);
      }
    }
    return trajectory(rejected);
  }

 private:
  Eigen::VectorXd rhs(double t, const Eigen::VectorXd& x) {
    ++evaluations_;
    return evaluate("dopri45", f_, t, x);
  }

  // options.h0, or the initial step of HNW I, II.4 ("starting step size"): h from ‖x0‖/‖f0‖ and a
  // second-derivative estimate, so that h⁵·max(‖f'‖, ‖f''‖) ≈ 0.01 in the scaled norm; at most hmax.
  double first_step() {
    const double rtol = opt_.rtol, atol = opt_.atol;
    double h = opt_.h0;
    if (h == 0.0) {
      const double dx0 = scaled_norm(x_, x_, x_, atol, rtol);
      const double df0 = scaled_norm(k1_, x_, x_, atol, rtol);
      double h0 = (dx0 < 1e-5 || df0 < 1e-5) ? 1e-6 : 0.01 * dx0 / df0;
      h0 = std::min(h0, hmax_);
      const Eigen::VectorXd x1 = x_ + h0 * k1_;
      const Eigen::VectorXd f1 = rhs(t_ + h0, x1);
      const double d2 = scaled_norm(f1 - k1_, x_, x_, atol, rtol) / h0;
      const double dmax = std::max(df0, d2);
      const double h1 = dmax <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dmax, 1.0 / 5);
      h = std::min(100 * h0, h1);
    }
    return std::min(h, hmax_);
  }

  // The stages of a step of size h to t_new and the 5th-order x_new (k7 = f(t_new, x_new), FSAL);
  // returns the scaled norm of the error estimate (accepted when <= 1).
  double try_step(double h, double t_new) {
    const Eigen::VectorXd& x = x_;
    k2_ = rhs(t_ + c2 * h, x + h * (a21 * k1_));
    k3_ = rhs(t_ + c3 * h, x + h * (a31 * k1_ + a32 * k2_));
    k4_ = rhs(t_ + c4 * h, x + h * (a41 * k1_ + a42 * k2_ + a43 * k3_));
    k5_ = rhs(t_ + c5 * h, x + h * (a51 * k1_ + a52 * k2_ + a53 * k3_ + a54 * k4_));
    k6_ = rhs(t_ + h, x + h * (a61 * k1_ + a62 * k2_ + a63 * k3_ + a64 * k4_ + a65 * k5_));
    x_new_ = x + h * (b1 * k1_ + b3 * k3_ + b4 * k4_ + b5 * k5_ + b6 * k6_);
    k7_ = rhs(t_new, x_new_);
    const Eigen::VectorXd err = h * (e1 * k1_ + e3 * k3_ + e4 * k4_ + e5 * k5_ + e6 * k6_ + e7 * k7_);
    return scaled_norm(err, x, x_new_, opt_.atol, opt_.rtol);
  }

  // The step just tried is accepted: dense output on [t, t_new] (HNW I, II.6: x(t + θh) as a
  // quartic in θ), then advance to (t_new, x_new, k7).
  void accept(double h, double t_new) {
    const Eigen::VectorXd& t_out = opt_.t_out;
    if (dense_) {
      const Eigen::VectorXd diff = x_new_ - x_;
      const Eigen::VectorXd bspl = h * k1_ - diff;
      const Eigen::VectorXd r4 = diff - h * k7_ - bspl;
      const Eigen::VectorXd r5 = h * (d1 * k1_ + d3 * k3_ + d4 * k4_ + d5 * k5_ + d6 * k6_ + d7 * k7_);
      while (next_out_ < t_out.size() && t_out(next_out_) <= t_new) {
        const double th = (t_out(next_out_) - t_) / h, th1 = 1.0 - th;
        xout_.row(next_out_++) = (x_ + th * (diff + th1 * (bspl + th * (r4 + th1 * r5)))).transpose();
      }
    }
    t_ = t_new;
    x_ = x_new_;
    k1_ = k7_;
    if (!dense_) {
      ts_.push_back(t_);
      xs_.push_back(x_);
    }
  }

  Trajectory trajectory(int rejected) const {
    Trajectory tr;
    if (dense_) {
      tr.t = opt_.t_out;
      tr.x = xout_;
    } else {
      tr.t.resize(static_cast<Eigen::Index>(ts_.size()));
      tr.x.resize(static_cast<Eigen::Index>(ts_.size()), x_.size());
      for (size_t k = 0; k < ts_.size(); ++k) {
        tr.t(static_cast<Eigen::Index>(k)) = ts_[k];
        tr.x.row(static_cast<Eigen::Index>(k)) = xs_[k].transpose();
      }
    }
    tr.rhs_evaluations = evaluations_;
    tr.rejected_steps = rejected;
    return tr;
  }

  const OdeRhs& f_;
  const OdeOptions& opt_;
  const double t1_, hmax_;
  const bool dense_;
  int evaluations_ = 0;
  double t_;
  Eigen::VectorXd x_, k1_, k2_, k3_, k4_, k5_, k6_, k7_, x_new_;
  std::vector<double> ts_;           // every accepted step (no t_out)
  std::vector<Eigen::VectorXd> xs_;
  Eigen::MatrixXd xout_;             // x at t_out (dense output)
  Eigen::Index next_out_ = 0;
};

}  // namespace

Eigen::VectorXd rk4_step(const OdeRhs& f, double t, const Eigen::VectorXd& x, double h) {
  const char* fn = "rk4_step";
  check_rhs_and_state(fn, f, "x", x);
  check::finite_scalar(fn, "t", t);
  check::positive(fn, "h", h);
  return classical_step(fn, f, t, x, h);
}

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
    x = classical_step("rk4", f, t0 + k * h, x, h);
    tr.t(k + 1) = k + 1 == steps ? t1 : t0 + (k + 1) * h;
    tr.x.row(k + 1) = x.transpose();
  }
  tr.rhs_evaluations = 4 * steps;
  return tr;
}

Trajectory dopri45(const OdeRhs& f, const Eigen::VectorXd& x0, double t0, double t1, const OdeOptions& opt) {
  check_problem("dopri45", f, x0, t0, t1);
  check_dopri_options(opt, t0, t1);
  return DormandPrince(f, x0, t0, t1, opt).run();
}

OdeRhs close_loop(const ControlledRhs& f, const InputLaw& law) {
  if (!f) throw ValueError("close_loop: f must be callable (got an empty function)");
  if (!law) throw ValueError("close_loop: law must be callable (got an empty function)");
  return [f, law](double t, const Eigen::VectorXd& x) { return f(t, x, law(t, x)); };
}

}  // namespace ctl
