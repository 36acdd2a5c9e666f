#pragma once
// Odometry of appendix D as the program of appendix E computes it: θ from the count difference
// (D-15), the position by the sum update (D-16)-(D-21), the speeds (D-11), (D-13) from the change
// over the pass (dt in whole milliseconds from millis()).

namespace robot {

struct Odometry {
  double a = 0.0;  ///< distance per pulse [m]
  double d = 0.0;  ///< track [m]
  double x = 0.0, y = 0.0, theta = 0.0;  ///< estimated pose [m], [m], [rad]
  double theta_old = 0.0;
  double v1 = 0.0, v2 = 0.0;  ///< estimated speeds [m/s], [rad/s]
  long sum0 = 0;              ///< encR + encL of the previous pass (D-19)

  Odometry(double distance_per_pulse, double track) : a(distance_per_pulse), d(track) {}

  /// One pass of the program's block "自己位置計算": θ = (encR - encL)·a/d (D-15); when dt != 0,
  /// v2 = Δθ/dt, v1 = Δsum·a/2/dt (D-11), x += Δsum·a/2·cos θ (D-17), y += Δsum·a/2·sin θ (D-18),
  /// sum0 = sum (D-19)-(D-21). With dt = 0 the position and speeds are left as they were.
  void update(long enc_right, long enc_left, long dt_ms);
};

}  // namespace robot
