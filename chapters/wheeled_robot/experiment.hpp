#pragma once
// One run of the program of appendix E on the simulated robot: the loop of `loop()` (odometry,
// PI speed loop, heading law, wheel split, stop at x > xd) at its own varying period, the robot
// between passes, and the figures of the run measured on the true pose.
#include <string>
#include <vector>

#include "controllers.hpp"
#include "robot.hpp"

namespace robot {

/// The heading law of a run.
enum class Steering {
  pid,        ///< (12-10) in the program's discrete form
  time_axis,  ///< the exact-linearization law of section 12-5
};

struct ExperimentConfig {
  Geometry geometry;
  MotorModel motor;
  EncoderModel encoder;
  LoopTiming timing;
  double vd = 0.1;  ///< translational speed target [m/s]
  double xd = 2.0;  ///< stop when the odometry's x exceeds xd [m]
  SpeedPI speed;    ///< Kp = 2.0, Ki = 8.0 (12-3)
  Steering steering = Steering::pid;
  double kp = 30.0, ki = 0.0, kd = 45.0;  ///< experiment ① (ki = 10 for ②)
  TimeAxisController nonlinear = TimeAxisController::with_poles(20.0, 4.0);  ///< poles -20, -20, -4 per metre
  Reference reference;      ///< y_r = 0.1 m unless a path is given
  unsigned seed = 1;        ///< loop jitter and pulse loss
  double max_time = 120.0;  ///< give up after this long [s]
};

/// The experiment of 12-3 as the program runs it: ① (number 1) kp = 30, ki = 0, kd = 45, ② (number 2)
/// ki = 10. Throws ctl::ValueError for another number.
ExperimentConfig experiment(int number);

/// Samples at every pass of the loop: time, true pose, odometry, the program's speeds and inputs.
struct Trace {
  std::vector<double> t, x, y, theta, x_odo, y_odo, theta_odo, v1, u1, u2, dt_ms;
};

/// What a run shows (m unless stated), measured on the true pose or on the pose the odometry reports.
struct RunMetrics {
  double final_error = 0.0;        ///< y_r - y when the program stops the robot
  double overshoot = 0.0;          ///< how far y passes the final target (0 if never)
  double settling_distance = 0.0;  ///< x after which |y_r - y| <= 5 mm for good (NaN: never)
  double odometry_error = 0.0;     ///< |odometry position - true position| at the stop
  double max_theta_deg = 0.0;      ///< largest |θ| [deg]
  double lateral_std = 0.0;        ///< standard deviation of y_r - y over x in [1.2, xd] (steady state)
  double stop_time = 0.0;          ///< [s]
  long passes = 0, dropped_pulses = 0, miscounted_pulses = 0, nan_passes = 0;
};

struct RunResult {
  Trace trace;
  RunMetrics truth;  ///< on the true pose (a camera's view)
  RunMetrics seen;   ///< on the odometry's pose (what the program controls and prints)
  bool reached = false;  ///< the odometry passed xd before max_time
};

/// Simulates the program on the robot until it stops (x > xd) or max_time.
RunResult run_experiment(const ExperimentConfig& config);

/// The figures of a trajectory: lateral error e = y_r(x) - y, the final target y_r(end); on the
/// true pose, or (`odometry`) on the odometry's.
RunMetrics measure(const Trace& trace, const Reference& reference, double xd, bool odometry = false);

}  // namespace robot
