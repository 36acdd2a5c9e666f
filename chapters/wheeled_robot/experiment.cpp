#include "experiment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <ctl/errors.hpp>

#include "odometry.hpp"

namespace robot {

namespace {
const double kPi = std::acos(-1.0);
constexpr double kSettleBand = 0.005;  // 5 mm
constexpr double kSteadyFrom = 1.2;    // x from which the run counts as steady [m]
}  // namespace

ExperimentConfig experiment(int number) {
  if (number != 1 && number != 2) throw ctl::ValueError("robot::experiment: number must be 1 or 2 (experiments ① and ② of 12-3), not " + std::to_string(number));
  ExperimentConfig c;
  c.ki = number == 2 ? 10.0 : 0.0;
  return c;
}

RunMetrics measure(const Trace& tr, const Reference& reference, double xd, bool odometry) {
  RunMetrics m;
  const std::size_t n = tr.t.size();
  const std::vector<double>& X = odometry ? tr.x_odo : tr.x;
  const std::vector<double>& Y = odometry ? tr.y_odo : tr.y;
  const std::vector<double>& Th = odometry ? tr.theta_odo : tr.theta;
  if (n == 0) return m;
  const double target = reference.at(std::numeric_limits<double>::infinity()).y;
  const double start = Y.front(), direction = target >= start ? 1.0 : -1.0;
  m.settling_distance = std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0, sum2 = 0.0;
  long steady = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double e = reference.at(X[k]).y - Y[k];
    m.overshoot = std::max(m.overshoot, direction * (Y[k] - target));
    m.max_theta_deg = std::max(m.max_theta_deg, std::abs(Th[k]) * 180.0 / kPi);
    if (std::abs(e) > kSettleBand) m.settling_distance = std::numeric_limits<double>::quiet_NaN();
    else if (std::isnan(m.settling_distance)) m.settling_distance = X[k];
    if (X[k] >= kSteadyFrom && X[k] <= xd) {
      sum += e;
      sum2 += e * e;
      ++steady;
    }
  }
  m.final_error = reference.at(X.back()).y - Y.back();
  m.odometry_error = std::hypot(tr.x_odo.back() - tr.x.back(), tr.y_odo.back() - tr.y.back());
  if (steady > 1) {
    const double mean = sum / steady;
    m.lateral_std = std::sqrt(std::max(0.0, sum2 / steady - mean * mean));
  }
  m.stop_time = tr.t.back();
  m.passes = static_cast<long>(n);
  return m;
}

RunResult run_experiment(const ExperimentConfig& c) {
  RunResult out;
  Robot bot(c.geometry, c.motor, c.encoder, c.seed);
  Odometry odo(c.geometry.distance_per_pulse(), c.geometry.track);
  SpeedPI speed = c.speed;
  HeadingPID pid(c.kp, c.ki, c.kd, c.reference.at(0.0).y);
  TimeAxisController nonlinear = c.nonlinear;
  std::mt19937 jitter(c.seed + 7u);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  double t = 0.0;  // [s]
  long time_old = 0, nan_passes = 0;
  Trace& tr = out.trace;
  while (t < c.max_time) {
    const long time = static_cast<long>(std::floor(t * 1000.0));  // millis()
    const long dt = time - time_old;
    time_old = time;
    odo.update(bot.count_right(), bot.count_left(), dt);
    const double u1 = speed.update(c.vd, odo.v1, dt);
    double u2 = 0.0;
    if (c.steering == Steering::pid)
      u2 = pid.update(c.reference.at(odo.x).y - odo.y, dt);
    else
      u2 = nonlinear.update(c.reference, odo.x, odo.y, odo.theta, odo.v1);
    if (std::isnan(u2)) ++nan_passes;
    WheelSpeeds cmd = wheel_speeds(u1, u2, c.geometry.track);
    const bool stop = odo.x > c.xd;
    if (stop) cmd = {0.0, 0.0};
    const Pose& p = bot.pose();
    for (auto [v, x] : {std::pair{&tr.t, t}, {&tr.x, p.x}, {&tr.y, p.y}, {&tr.theta, p.theta}, {&tr.x_odo, odo.x},
                        {&tr.y_odo, odo.y}, {&tr.theta_odo, odo.theta}, {&tr.v1, odo.v1}, {&tr.u1, u1}, {&tr.u2, u2},
                        {&tr.dt_ms, static_cast<double>(dt)}})
      v->push_back(x);
    if (stop) {
      out.reached = true;
      break;
    }
    const double pass_ms = c.timing.compute_ms + (c.timing.serial ? c.timing.serial_ms : 0.0) + c.timing.jitter_ms * uniform(jitter);
    bot.advance(cmd.right, cmd.left, pass_ms / 1000.0, pass_ms < c.encoder.short_period_ms);
    t += pass_ms / 1000.0;
  }
  for (RunMetrics* m : {&out.truth, &out.seen}) {
    *m = measure(tr, c.reference, c.xd, m == &out.seen);
    m->dropped_pulses = bot.dropped_pulses();
    m->miscounted_pulses = bot.miscounted_pulses();
    m->nan_passes = nan_passes;
  }
  return out;
}

}  // namespace robot
