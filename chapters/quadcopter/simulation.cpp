#include "simulation.hpp"

#include <cmath>

#include "attitude.hpp"
#include "linearization.hpp"

namespace quad {

DiscretePid::DiscretePid(const RateGains& g, double Ts, PidForm form) : g_(g), Ts_(Ts), form_(form) {}

double DiscretePid::update(double e) {
  if (form_ == PidForm::positional) {
    sum_ += e;
    u_ = g_.K * (e + Ts_ * g_.inv_Ti * sum_ + g_.Td / Ts_ * (e - e1_));
  } else {
    u_ += g_.K * ((e - e1_) + Ts_ * g_.inv_Ti * e + g_.Td / Ts_ * (e - 2 * e1_ + e2_));
  }
  e2_ = e1_;
  e1_ = e;
  return u_;
}

Flight fly(const Parameters& p, const Controllers& c, const FlightPlan& plan) {
  const double Ts = 1.0 / plan.controller_rate;
  const int sub = static_cast<int>(std::lround(Ts / plan.dt));
  const double h = Ts / sub;
  const int N = static_cast<int>(std::lround(plan.t_end / Ts));
  const double e0 = hover(p).e0;
  DiscretePid roll(c.roll.rate, Ts, plan.form), pitch(c.pitch.rate, Ts, plan.form), yaw(c.yaw.rate, Ts, plan.form),
      climb(c.altitude.rate, Ts, plan.form);
  Flight f{Eigen::VectorXd(N + 1), Eigen::MatrixXd(N + 1, kStates), Eigen::MatrixXd(N + 1, 3), Eigen::MatrixXd(N + 1, 4), 0};
  State x = hover_state(p);
  for (int k = 0; k <= N; ++k) {
    const double t = k * Ts;
    const bool stepped = t >= plan.t_step;
    const Eigen::Vector3d euler = euler_from_dcm(dcm_from_quaternion(x.segment<4>(iq1)));
    const Eigen::Vector3d ref = stepped ? plan.angles : Eigen::Vector3d::Zero();
    const double z_ref = stepped ? plan.Z : 0.0;
    Eigen::Vector3d rate_ref = Eigen::Vector3d::Zero();
    double w_ref = 0.0;
    if (plan.outer_loops) {
      rate_ref << c.roll.outer * (ref(0) - euler(0)), c.pitch.outer * (ref(1) - euler(1)), c.yaw.outer * (ref(2) - euler(2));
      w_ref = c.altitude.outer * (z_ref - x(iZ));
    }
    Eigen::Vector4d controls;  // (δT, δa, δe, δr)
    controls << -climb.update(w_ref - x(iw)), roll.update(rate_ref(0) - x(ip)), pitch.update(rate_ref(1) - x(iq)),
        yaw.update(rate_ref(2) - x(ir));
    if (stepped) controls(2) += plan.pitch_disturbance;
    Voltages e = Voltages::Constant(e0) + mix(controls);
    const Voltages clipped = e.cwiseMax(0.0).cwiseMin(p.battery_voltage);
    if (clipped != e) ++f.clipped_samples;
    f.t(k) = t;
    f.x.row(k) = x.transpose();
    f.euler.row(k) = euler.transpose();
    f.volts.row(k) = clipped.transpose();
    if (k == N) break;
    for (int s = 0; s < sub; ++s) x = rk4_step(p, x, clipped, h);
  }
  return f;
}

ctl::TransferFunction cascade_closed_loop(const ctl::TransferFunction& inner_loop, double K_outer) {
  const ctl::TransferFunction one = ctl::tf(Eigen::VectorXd::Ones(1), Eigen::VectorXd::Ones(1));
  const ctl::TransferFunction outer = ctl::tf((Eigen::VectorXd(1) << K_outer).finished(), (Eigen::VectorXd(2) << 1.0, 0.0).finished());
  return ctl::feedback(ctl::series(ctl::feedback(inner_loop, one), outer), one);
}

}  // namespace quad
