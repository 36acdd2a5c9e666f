#pragma once
// The wheeled mobile robot of chapter 12 (RoboDesigner RDS-X25) as the program of appendix E sees
// it: a differential drive on the unicycle kinematics (12-3)-(12-5), motors driven by a PWM duty
// v·km (saturated at maxDuty), and encoders whose pulses are counted with the sign of the
// commanded direction.
#include <random>

namespace robot {

/// The robot's parameters as the program of appendix E states them.
struct Geometry {
  double track = 0.118;          ///< d, distance between the wheels [m]
  double wheel_diameter = 0.064; ///< the program's `r`, a diameter [m]
  int pulses_per_turn = 768;     ///< gear 48 × 16 pulses per motor turn
  /// a = r·π/768, distance per pulse [m] (the program's `a`; 2πr/C of (D-8) with r a radius).
  double distance_per_pulse() const;
};

/// Wheel ground speeds [m/s].
struct WheelSpeeds {
  double right = 0.0, left = 0.0;
};

/// The wheel-speed split: v1 = (v_r + v_l)/2 (D-11) and v2 = (v_r - v_l)/d (D-12), (D-13) give
/// v_r = v1 + v2·d/2 and v_l = v1 - v2·d/2 (the line the text's conversion garbled).
WheelSpeeds wheel_speeds(double v1, double v2, double track);
/// (D-11), (D-13): v1 and v2 from the wheel speeds.
void body_speeds(const WheelSpeeds& w, double track, double& v1, double& v2);

/// Position (x, y) of the axle center [m] and heading θ [rad] in the ground frame (図 12-1).
struct Pose {
  double x = 0.0, y = 0.0, theta = 0.0;
};

/// The unicycle (12-3)-(12-5) moved for a time h at constant v1, v2: the exact arc (a straight
/// segment when v2 = 0).
Pose unicycle_arc(const Pose& p, double v1, double v2, double h);

/// The motors as the program drives them (motorDrive: duty = (int)(|v|·km), at most maxDuty) and
/// what the program does not know: a first-order lag and a dead band (Coulomb friction) per wheel.
struct MotorModel {
  int km = 600;              ///< the program's duty per (m/s)
  int max_duty = 150;        ///< the program's limiter
  bool effects = true;       ///< false: the ideal wheel, speed = duty/km at once
  double time_constant = 0.05;   ///< motor and wheel lag [s] (assumed)
  int dead_band_right = 10;  ///< duty the friction of the right gearbox absorbs (assumed)
  int dead_band_left = 25;   ///< ... of the left one (stiffer; assumed)
};

/// The program's duty command for a wheel speed v (motorDrive): sign and (int)(|v|·km) limited to
/// maxDuty; 0 when v is 0 or NaN (neither `v > 0` nor `v < 0` holds).
int duty_command(double v, const MotorModel& m);
/// Steady wheel speed for a signed duty: (|duty| - dead band)/km, 0 inside the dead band.
double steady_speed(int duty, int dead_band, const MotorModel& m);

/// The encoder interface: pulses are counted as +1 when the commanded speed is >= 0 and -1 when it
/// is < 0 (count_r / count_l), whatever the wheel really does; NaN commands count nothing.
/// Pulses arriving while the loop period is shorter than `short_period_ms` are lost with
/// probability `drop_probability` (the text's missed pulses).
struct EncoderModel {
  double short_period_ms = 4.0;
  double drop_probability = 0.02;
};

/// The loop period of the program: computation plus serial printing (Serial.print of 5 values,
/// "about 3 ms each" as the program's comment says), with jitter; millis() makes dt an integer.
struct LoopTiming {
  bool serial = true;        ///< false: no printing, the loop takes only its computation time
  double compute_ms = 1.0;   ///< computation time of one pass [ms] (assumed)
  double serial_ms = 15.0;   ///< 5 values × 3 ms [ms]
  double jitter_ms = 2.0;    ///< uniform jitter [0, jitter) added to each pass [ms]
  double mean_period_ms() const;
};

/// The physical robot: true pose, wheel speeds, wheel travel, and the two encoder counters.
class Robot {
 public:
  Robot(const Geometry& g, const MotorModel& m, const EncoderModel& e, unsigned seed);

  /// Runs for `duration` [s] with the wheel commands (m/s, as the program's vr, vl) held; `short_pass`
  /// marks a loop period short enough to lose pulses. Integrates the lag exactly and the pose by
  /// RK4 on steps of at most 1 ms.
  void advance(double command_right, double command_left, double duration, bool short_pass);

  const Pose& pose() const { return pose_; }
  const WheelSpeeds& wheels() const { return wheels_; }
  long count_right() const { return count_right_; }
  long count_left() const { return count_left_; }
  long dropped_pulses() const { return dropped_; }
  long miscounted_pulses() const { return miscounted_; }  ///< counted with the wrong sign

 private:
  void count(double travel_before, double travel_after, double command, long& counter);
  Geometry g_;
  MotorModel m_;
  EncoderModel e_;
  std::mt19937 rng_;
  Pose pose_;
  WheelSpeeds wheels_;
  double travel_right_ = 0.0, travel_left_ = 0.0;
  long count_right_ = 0, count_left_ = 0, dropped_ = 0, miscounted_ = 0;
  bool short_pass_ = false;
};

}  // namespace robot
