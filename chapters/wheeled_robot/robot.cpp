#include "robot.hpp"

#include <algorithm>
#include <cmath>

namespace robot {

namespace {
const double kPi = std::acos(-1.0);
constexpr double kMaxStep = 1e-3;  // largest integration step [s]
}  // namespace

double Geometry::distance_per_pulse() const { return wheel_diameter * kPi / pulses_per_turn; }

double LoopTiming::mean_period_ms() const { return compute_ms + (serial ? serial_ms : 0.0) + jitter_ms / 2.0; }

WheelSpeeds wheel_speeds(double v1, double v2, double track) { return {v1 + v2 * track / 2.0, v1 - v2 * track / 2.0}; }

void body_speeds(const WheelSpeeds& w, double track, double& v1, double& v2) {
  v1 = (w.right + w.left) / 2.0;
  v2 = (w.right - w.left) / track;
}

Pose unicycle_arc(const Pose& p, double v1, double v2, double h) {
  const double th1 = p.theta + v2 * h;
  if (std::abs(v2 * h) < 1e-12) return {p.x + v1 * h * std::cos(p.theta), p.y + v1 * h * std::sin(p.theta), th1};
  const double R = v1 / v2;  // radius of the arc (signed)
  return {p.x + R * (std::sin(th1) - std::sin(p.theta)), p.y - R * (std::cos(th1) - std::cos(p.theta)), th1};
}

int duty_command(double v, const MotorModel& m) {
  int duty = 0;
  if (v > 0)
    duty = static_cast<int>(v * m.km);
  else if (v < 0)
    duty = -static_cast<int>(-v * m.km);
  return std::clamp(duty, -m.max_duty, m.max_duty);
}

double steady_speed(int duty, int dead_band, const MotorModel& m) {
  const int effective = std::max(0, std::abs(duty) - dead_band);
  return (duty < 0 ? -1.0 : 1.0) * effective / m.km;
}

Robot::Robot(const Geometry& g, const MotorModel& m, const EncoderModel& e, unsigned seed)
    : g_(g), m_(m), e_(e), rng_(seed) {}

void Robot::count(double travel_before, double travel_after, double command, long& counter) {
  const double a = g_.distance_per_pulse();
  const long edges = static_cast<long>(std::floor(travel_after / a)) - static_cast<long>(std::floor(travel_before / a));
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (long k = 0; k < std::abs(edges); ++k) {
    if ((short_pass_ && uniform(rng_) < e_.drop_probability) || std::isnan(command)) {
      ++dropped_;
      continue;
    }
    const long sign = command >= 0 ? 1 : -1;
    counter += sign;
    if (sign * edges < 0) ++miscounted_;
  }
}

void Robot::advance(double command_right, double command_left, double duration, bool short_pass) {
  short_pass_ = short_pass;
  const bool lag = m_.effects && m_.time_constant > 0.0;
  const double target_r = steady_speed(duty_command(command_right, m_), m_.effects ? m_.dead_band_right : 0, m_);
  const double target_l = steady_speed(duty_command(command_left, m_), m_.effects ? m_.dead_band_left : 0, m_);
  if (!lag) wheels_ = {target_r, target_l};
  const int steps = std::max(1, static_cast<int>(std::ceil(duration / kMaxStep)));
  const double h = duration / steps, tau = m_.time_constant;
  // The lag's decay over half a step and a whole step, and the travel it adds: the same every step.
  const double f_half = lag ? std::exp(-h / (2 * tau)) : 0.0, f_full = f_half * f_half;
  const double transient = lag ? tau * (1.0 - f_full) : 0.0;
  for (int s = 0; s < steps; ++s) {
    const WheelSpeeds w0 = wheels_;
    // Wheel speeds at the start, middle and end of the step: the exact first-order response.
    auto speeds = [&](double f) {
      return WheelSpeeds{target_r + (w0.right - target_r) * f, target_l + (w0.left - target_l) * f};
    };
    const WheelSpeeds at[3] = {w0, speeds(f_half), speeds(f_full)};
    auto rate = [&](const Pose& p, int k) {
      double v1 = 0.0, v2 = 0.0;
      body_speeds(at[k], g_.track, v1, v2);
      return Pose{v1 * std::cos(p.theta), v1 * std::sin(p.theta), v2};
    };
    auto along = [](const Pose& p, const Pose& k, double c) { return Pose{p.x + c * k.x, p.y + c * k.y, p.theta + c * k.theta}; };
    const Pose k1 = rate(pose_, 0), k2 = rate(along(pose_, k1, h / 2), 1), k3 = rate(along(pose_, k2, h / 2), 1),
               k4 = rate(along(pose_, k3, h), 2);
    pose_ = {pose_.x + h / 6 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x), pose_.y + h / 6 * (k1.y + 2 * k2.y + 2 * k3.y + k4.y),
             pose_.theta + h / 6 * (k1.theta + 2 * k2.theta + 2 * k3.theta + k4.theta)};
    // Wheel travel over the step: the integral of the exact speed.
    const double before_r = travel_right_, before_l = travel_left_;
    travel_right_ += target_r * h + (w0.right - target_r) * transient;
    travel_left_ += target_l * h + (w0.left - target_l) * transient;
    wheels_ = at[2];
    count(before_r, travel_right_, command_right, count_right_);
    count(before_l, travel_left_, command_left, count_left_);
  }
}

}  // namespace robot
