#pragma once
// The controllers of chapter 12 in the discrete form the program of appendix E runs them (sums for
// integrals, differences for derivatives, the time step from millis()), and the nonlinear tracking
// law of section 12-5 with x as the new time axis.
#include <vector>

namespace robot {

/// The target path y_r(x) with its slope and second derivative: a constant (the lane of 図 12-2)
/// or a sampled path (linear interpolation; straight beyond its ends).
struct Reference {
  double offset = 0.1;  ///< y_r when no path is given [m]
  std::vector<double> xs, ys, slopes, second;  ///< the sampled path: x, y_r, y_r', y_r''
  struct Value {
    double y, slope, second;
  };
  Value at(double x) const;
};

/// The PI speed loop (12-7) as the program runs it: vli += (vd - v1)·dt; u1 = Kp(vd - v1) + Ki·vli.
struct SpeedPI {
  double kp = 2.0, ki = 8.0;
  double integral = 0.0;  ///< the program's vli [m]
  double update(double vd, double v1, long dt_ms);
};

/// The PID heading loop (12-8)-(12-10) as the program runs it: e = y_r - y, ei += e·dt,
/// ed = (e - e0)/dt, u2 = kp e + ki ei + kd ed, e0 = e (e0 starts at y_r). With dt = 0 the
/// program divides 0 by 0: ed and u2 are NaN for that pass, as on the robot.
struct HeadingPID {
  double kp = 30.0, ki = 0.0, kd = 45.0;
  double e0 = 0.0, ei = 0.0, ed = 0.0;
  HeadingPID(double kp_, double ki_, double kd_, double yr) : kp(kp_), ki(ki_), kd(kd_), e0(yr) {}
  double update(double e, long dt_ms);
};

/// Exact linearization of (12-3)-(12-5) with x as the time axis (section 12-5, the time-axis state
/// control form): y' = dy/dx = tan θ and y'' = v2/(v1 cos³θ), so v2 = w·v1·cos³θ makes y'' = w,
/// linear in the new input. w = y_r'' + k1 e + k2 e' + k0 ∫e dx with e = y_r - y puts the error
/// poles (in x, per metre) at the roots of s³ + k2 s² + k1 s + k0.
struct TimeAxisController {
  double k0 = 0.0, k1 = 0.0, k2 = 0.0;
  double integrate_within = 0.02;  ///< the integral runs only while |e| is below this [m] (no wind-up in the manoeuvre)
  double integral = 0.0;  ///< ∫ e dx [m²]
  double x_old = 0.0;
  /// Gains for the poles -λ (double) and -μ: (s + λ)²(s + μ).
  static TimeAxisController with_poles(double lambda, double mu);
  /// One pass: odometry pose (x, y, θ), measured v1; returns v2 [rad/s].
  double update(const Reference& ref, double x, double y, double theta, double v1);
};

}  // namespace robot
