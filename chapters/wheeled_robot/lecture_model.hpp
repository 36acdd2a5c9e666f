#pragma once
// The lecture's own analysis of the trajectory control (12-4): the ideal robot (12-3)-(12-5) or
// its linearization (12-11) under assumption 1 (v1 constant) with the PID law (12-10) in
// continuous form, the closed-loop polynomials of (12-14), and the program's speed loop (12-7) as
// the discrete system it is at the loop's period.
#include <Eigen/Dense>

#include "experiment.hpp"

namespace robot {

/// Characteristic polynomial of y_r → y for v1/s² (12-12) under kp + kd s (12-14):
/// s² + v1 kd s + v1 kp; with ki ≠ 0 (PID) s³ + v1 kd s² + v1 kp s + v1 ki. Descending powers.
Eigen::VectorXd tracking_polynomial(double kp, double ki, double kd, double v1);

/// The lecture's simulations: the nonlinear model (12-3)-(12-5) (`linear` false, 図 12-6, 12-8) with
/// the robot starting at rest and v1 from the speed loop (12-7) (Kp = 2, Ki = 8, wheels with a 0.05 s
/// lag), or the linear model ÿ = v1 v2, x = v1 t (12-11) with v1 = vd from the start (assumption 1;
/// `linear` true, 図 12-7, θ ≈ ẏ/v1); v2 = kp e + ki ∫e + kd ė with ė = -ẏ exact, until x > xd.
/// Dormand-Prince, samples every 10 ms. The odometry columns of the trace equal the true pose.
Trace simulate_lecture_model(double kp, double ki, double kd, double vd, double yr, double xd, bool linear);

/// Poles of the program's speed loop (12-7) per pass of period h [s]: u1 = Kp(vd - v1) + Ki Σ(vd -
/// v1)h with v1 the mean wheel speed over the previous pass, for wheels that follow the command
/// with a first-order lag tau [s] (tau = 0: the ideal wheel, v1 = the previous u1).
Eigen::VectorXcd speed_loop_poles(double kp, double ki, double h, double tau);

}  // namespace robot
