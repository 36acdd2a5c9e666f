#pragma once
// Simulated flight of the nonlinear model (model.hpp) under the lecture's attitude control system
// (簡単な姿勢制御システムの一例): per axis an inner rate loop (PID, or PI, or P) and an outer P loop
// on the angle, and likewise a vertical-speed loop inside an altitude loop (スラスト制御系). The
// controller runs at its own rate (the text advises about 500 Hz) with its outputs held between
// samples (zero-order hold), adds the hover feed-forward e0 to the mixed voltages, and the
// battery clips each voltage to [0, 11.1] V. The plant is integrated by RK4 with a step well
// below the controller period.
#include <ctl/ctl.hpp>

#include <Eigen/Dense>

#include "model.hpp"

namespace quad {

// The rate controller K(1 + 1/(Ti s) + Td s); inv_Ti = 0 without the integral.
struct RateGains {
  double K = 0.0, inv_Ti = 0.0, Td = 0.0;
};

// Positional u_k = K(e_k + (Ts/Ti)Σe + (Td/Ts)(e_k - e_{k-1})) or incremental
// u_k = u_{k-1} + K((e_k - e_{k-1}) + (Ts/Ti)e_k + (Td/Ts)(e_k - 2e_{k-1} + e_{k-2})): the same
// sequence in exact arithmetic.
enum class PidForm { positional, incremental };

class DiscretePid {
 public:
  DiscretePid(const RateGains& g, double Ts, PidForm form);
  double update(double error);

 private:
  RateGains g_;
  double Ts_;
  PidForm form_;
  double sum_ = 0.0, e1_ = 0.0, e2_ = 0.0, u_ = 0.0;
};

// One axis: outer angle (or altitude) gain and the inner rate gains.
struct AxisControl {
  double outer = 0.0;
  RateGains rate;
};

struct Controllers {
  AxisControl roll, pitch, yaw, altitude;  // altitude: Z → w loop; its rate gains act on -δT
};

struct FlightPlan {
  double t_end = 2.0;            // [s]
  double dt = 2e-4;              // RK4 step [s]
  double controller_rate = 500;  // [Hz]
  double t_step = 0.1;           // the references step at this time [s]
  Eigen::Vector3d angles = Eigen::Vector3d::Zero();  // (φ, θ, ψ) references after t_step [rad]
  double Z = 0.0;                // altitude reference after t_step (z down: -1 is 1 m up) [m]
  bool outer_loops = true;       // false: rate loops only, with zero rate references
  double pitch_disturbance = 0.0;  // added to δe from t_step on [V]
  PidForm form = PidForm::positional;
};

struct Flight {
  Eigen::VectorXd t;       // controller sample times
  Eigen::MatrixXd x;       // state at t (rows)
  Eigen::MatrixXd euler;   // (φ, θ, ψ) at t
  Eigen::MatrixXd volts;   // applied (clipped) motor voltages FR, FL, RR, RL
  int clipped_samples = 0; // controller samples at which some voltage was clipped
};

Flight fly(const Parameters& p, const Controllers& c, const FlightPlan& plan);

// The cascade's closed loop from the outer reference to the outer output: inner loop L (rate),
// closed, then K_outer/s around it, closed: feedback(K_outer·feedback(L, 1)/s, 1).
ctl::TransferFunction cascade_closed_loop(const ctl::TransferFunction& inner_loop, double K_outer);

}  // namespace quad
