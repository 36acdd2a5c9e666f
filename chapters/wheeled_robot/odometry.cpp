#include "odometry.hpp"

#include <cmath>

namespace robot {

void Odometry::update(long enc_right, long enc_left, long dt_ms) {
  theta = static_cast<double>(enc_right - enc_left) * a / d;
  if (dt_ms != 0) {
    v2 = (theta - theta_old) / static_cast<double>(dt_ms) * 1000.0;
    const long sum = enc_right + enc_left;
    const double temp = static_cast<double>(sum - sum0);
    v1 = temp / 2.0 / static_cast<double>(dt_ms) * 1000.0 * a;
    x += temp * std::cos(theta) * a / 2.0;
    y += temp * std::sin(theta) * a / 2.0;
    sum0 = sum;
  }
  theta_old = theta;
}

}  // namespace robot
