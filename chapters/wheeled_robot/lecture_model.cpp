#include "lecture_model.hpp"

#include <Eigen/Dense>
#include <ctl/ctl.hpp>

#include <cmath>

namespace robot {

Eigen::VectorXd tracking_polynomial(double kp, double ki, double kd, double v1) {
  if (ki == 0.0) return (Eigen::VectorXd(3) << 1.0, v1 * kd, v1 * kp).finished();
  return (Eigen::VectorXd(4) << 1.0, v1 * kd, v1 * kp, v1 * ki).finished();
}

Trace simulate_lecture_model(double kp, double ki, double kd, double vd, double yr, double xd, bool linear) {
  // Nonlinear: (x, y, θ, z = ∫e, v1, ∫(vd - v1)), the robot starting at rest with the speed loop (12-7)
  // (Kp = 2, Ki = 8) on wheels with the lag kLag. Linear: (x, y, ẏ, z, -, -), v1 = vd from the start.
  constexpr double kLag = 0.05, kKp = 2.0, kKi = 8.0;
  const ctl::OdeRhs f = [=](double, const Eigen::VectorXd& s) {
    const double e = yr - s(1);
    Eigen::VectorXd ds = Eigen::VectorXd::Zero(6);
    if (linear) {
      const double v2 = kp * e + ki * s(3) - kd * s(2);
      ds << vd, s(2), vd * v2, e, 0.0, 0.0;
    } else {
      const double v1 = s(4), v2 = kp * e + ki * s(3) - kd * v1 * std::sin(s(2));
      const double u1 = kKp * (vd - v1) + kKi * s(5);
      ds << v1 * std::cos(s(2)), v1 * std::sin(s(2)), v2, e, (u1 - v1) / kLag, vd - v1;
    }
    return ds;
  };
  const double t_end = 1.5 * xd / vd;
  ctl::OdeOptions options;
  options.rtol = 1e-9;
  options.atol = 1e-12;
  options.t_out = Eigen::VectorXd::LinSpaced(static_cast<Eigen::Index>(t_end / 0.01) + 1, 0.0, t_end);
  const ctl::Trajectory run = ctl::dopri45(f, Eigen::VectorXd::Zero(6), 0.0, t_end, options);
  Trace tr;
  for (Eigen::Index k = 0; k < run.t.size(); ++k) {
    const double theta = linear ? run.x(k, 2) / vd : run.x(k, 2), v1 = linear ? vd : run.x(k, 4);
    const double de = linear ? -run.x(k, 2) : -v1 * std::sin(theta);
    for (auto [v, x] : {std::pair{&tr.t, run.t(k)}, {&tr.x, run.x(k, 0)}, {&tr.y, run.x(k, 1)}, {&tr.theta, theta},
                        {&tr.x_odo, run.x(k, 0)}, {&tr.y_odo, run.x(k, 1)}, {&tr.theta_odo, theta}, {&tr.v1, v1},
                        {&tr.u1, v1}, {&tr.u2, kp * (yr - run.x(k, 1)) + ki * run.x(k, 3) + kd * de}, {&tr.dt_ms, 10.0}})
      v->push_back(x);
    if (run.x(k, 0) > xd) break;
  }
  return tr;
}

Eigen::VectorXcd speed_loop_poles(double kp, double ki, double h, double tau) {
  // State (w, vli, U): wheel speed at the pass, the integral, the command held over the next pass.
  // w⁺ = αw + (1-α)U, v1 = βw + (1-β)U (the mean over the pass), vli⁺ = vli - h v1,
  // U⁺ = -Kp v1 + Ki vli⁺ (deviations from the steady state, vd = 0).
  const double alpha = tau > 0.0 ? std::exp(-h / tau) : 0.0;
  const double beta = tau > 0.0 ? tau * (1.0 - alpha) / h : 0.0;
  const double g = kp + ki * h;
  Eigen::Matrix3d M;
  M << alpha, 0.0, 1.0 - alpha,
       -h * beta, 1.0, -h * (1.0 - beta),
       -g * beta, ki, -g * (1.0 - beta);
  return M.eigenvalues();
}

}  // namespace robot
