#pragma once
/// \file ode.hpp
/// Integration of nonlinear models x' = f(t, x) (and f(t, x, u) with u = u(t, x)) for the
/// mechanics chapters and the case studies.
#include <Eigen/Core>
#include <functional>

namespace ctl {

/// Right-hand side f(t, x) of x' = f(t, x).
using OdeRhs = std::function<Eigen::VectorXd(double t, const Eigen::VectorXd& x)>;
/// Right-hand side f(t, x, u) and input law u(t, x) of a controlled model.
using ControlledRhs = std::function<Eigen::VectorXd(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u)>;
using InputLaw = std::function<Eigen::VectorXd(double t, const Eigen::VectorXd& x)>;

/// Trajectory: t (N), x (N x n), row k at t(k). rhs_evaluations counts the calls of f;
/// rejected_steps the steps the error control refused (dopri45).
struct Trajectory {
  Eigen::VectorXd t;
  Eigen::MatrixXd x;
  int rhs_evaluations = 0;
  int rejected_steps = 0;
};

/// One step of the classical fourth-order Runge-Kutta method from x(t) to x(t + h):
/// x + h/6 (k1 + 2k2 + 2k3 + k4) with k1 = f(t, x), k2 = f(t + h/2, x + h/2 k1),
/// k3 = f(t + h/2, x + h/2 k2), k4 = f(t + h, x + h k3) (4 evaluations of f; local error O(h⁵)).
/// For a model with an input held over the step, f closes over it.
/// Throws ValueError for an empty f, a non-finite t, h <= 0 or non-finite, NaN/Inf in x, or when
/// f returns a vector of the wrong size or non-finite values ("rk4_step: f(t, x) must return ...");
/// DimensionError for an empty x.
Eigen::VectorXd rk4_step(const OdeRhs& f, double t, const Eigen::VectorXd& x, double h);

/// Classical fixed-step fourth-order Runge-Kutta from t0 to t1 in `steps` equal steps of
/// rk4_step; returns every step (steps + 1 rows, the last exactly at t1); 4 evaluations of f per
/// step.
/// Throws ValueError for steps < 1, t1 <= t0 or non-finite times, an empty f, NaN/Inf x0, or when
/// f returns a vector of the wrong size or non-finite values ("rk4: f(t, x) must return ...";
/// DimensionError for an empty x0).
Trajectory rk4(const OdeRhs& f, const Eigen::VectorXd& x0, double t0, double t1, int steps);

/// Options of the adaptive integrator.
struct OdeOptions {
  double rtol = 1e-6, atol = 1e-9;
  double h0 = 0.0;        ///< first step (0: chosen automatically, Hairer-Nørsett-Wanner II.4)
  double hmax = 0.0;      ///< largest step (0: t1 - t0)
  int max_steps = 1000000;  ///< attempted (accepted + rejected) steps
  Eigen::VectorXd t_out;  ///< output times in [t0, t1], nondecreasing (dense output); empty: every accepted step
};

/// Adaptive Dormand-Prince 5(4) (Dormand & Prince 1980) with FSAL (6 new evaluations per step),
/// local extrapolation (the 5th-order solution is kept), error control per component
/// (atol + rtol·max(|x|, |x_new|), RMS norm <= 1), PI step-size control (Gustafsson: factor
/// 0.9·err^{-0.17}·err_old^{0.04} within [0.2, 10], no growth right after a rejection),
/// automatic initial step, and 4th-order dense output at t_out by the continuous extension of
/// Shampine (1986) used in Hairer's DOPRI5 (Hairer, Nørsett, Wanner, Solving ODEs I, II.4-II.6;
/// MATLAB `ode45`). The steps taken do not depend on t_out.
/// Throws ValueError for bad arguments (as rk4, plus rtol/atol < 0 or both 0, h0/hmax < 0,
/// max_steps < 1, t_out outside [t0, t1] or decreasing) and when f returns a wrong size or
/// NaN/Inf; ConvergenceError when the step size underflows (h < 10·eps·|t|, e.g. at a
/// finite-time blow-up) or max_steps is exceeded.
Trajectory dopri45(const OdeRhs& f, const Eigen::VectorXd& x0, double t0, double t1,
                   const OdeOptions& options = {});

/// Closes the loop u = law(t, x) around f(t, x, u) and returns the autonomous right-hand side
/// f(t, x, law(t, x)) (f and law are copied). Throws ValueError when either is empty.
OdeRhs close_loop(const ControlledRhs& f, const InputLaw& law);

}  // namespace ctl
