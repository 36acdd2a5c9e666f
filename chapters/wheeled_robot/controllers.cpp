#include "controllers.hpp"

#include <algorithm>
#include <cmath>

namespace robot {

Reference::Value Reference::at(double x) const {
  if (xs.empty()) return {offset, 0.0, 0.0};
  if (x <= xs.front()) return {ys.front(), slopes.front(), 0.0};
  if (x >= xs.back()) return {ys.back(), slopes.back(), 0.0};
  const auto k = static_cast<std::size_t>(std::upper_bound(xs.begin(), xs.end(), x) - xs.begin()) - 1;
  const double f = (x - xs[k]) / (xs[k + 1] - xs[k]);
  auto lerp = [&](const std::vector<double>& v) { return v[k] + f * (v[k + 1] - v[k]); };
  return {lerp(ys), lerp(slopes), lerp(second)};
}

double SpeedPI::update(double vd, double v1, long dt_ms) {
  integral += (vd - v1) * static_cast<double>(dt_ms) / 1000.0;
  return kp * (vd - v1) + ki * integral;
}

double HeadingPID::update(double e, long dt_ms) {
  const double dt = static_cast<double>(dt_ms);
  ei += e * dt / 1000.0;
  ed = (e - e0) / dt * 1000.0;
  e0 = e;
  return kp * e + ki * ei + kd * ed;
}

TimeAxisController TimeAxisController::with_poles(double lambda, double mu) {
  TimeAxisController c;
  c.k2 = 2 * lambda + mu;
  c.k1 = lambda * lambda + 2 * lambda * mu;
  c.k0 = lambda * lambda * mu;
  return c;
}

double TimeAxisController::update(const Reference& ref, double x, double y, double theta, double v1) {
  const Reference::Value r = ref.at(x);
  const double e = r.y - y, slope = std::tan(theta);
  if (std::abs(e) < integrate_within) integral += e * (x - x_old);
  x_old = x;
  const double w = r.second + k1 * e + k2 * (r.slope - slope) + k0 * integral;
  const double c = std::cos(theta);
  return w * v1 * c * c * c;
}

}  // namespace robot
