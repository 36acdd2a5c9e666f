#pragma once
// The minimum-effort lane change: the path from y = 0 to y = offset over a given distance that
// needs the least turning (∫ κ² ds, κ = v2/v1 the curvature) with both wheel speeds within bounds at
// the cruising speed, found by direct collocation and Ipopt (collocation.hpp), in x as the
// independent variable: y' = tan θ, θ' = κ/cos θ.
#include <Eigen/Dense>

#include <string>

#include "controllers.hpp"

namespace robot {

struct LaneChange {
  double offset = 0.1;    ///< lateral displacement [m]
  double length = 0.22;   ///< along x [m] (short enough for the wheel-speed bounds to act)
  double start = 0.3;     ///< x where the manoeuvre begins [m]
  double v1 = 0.1;        ///< cruising speed [m/s]
  double v_min = 0.05;    ///< slowest wheel [m/s]
  double v_max = 0.15;    ///< fastest wheel [m/s]
  double track = 0.118;   ///< d [m]
  int intervals = 50;
};

struct LanePath {
  Eigen::VectorXd x, y, theta, kappa;  ///< nodes (x from `start`)
  double kappa_bound = 0.0;            ///< |κ| allowed by the wheel-speed bounds [1/m]
  double cost = 0.0;                   ///< ∫ κ² ds [1/m]
  double cubic_cost = 0.0;             ///< the same for the smooth cubic y = offset(3ξ² - 2ξ³), for comparison
  double cubic_max_kappa = 0.0;        ///< the cubic's largest |κ| [1/m]
  std::string status;
  int iterations = 0;
  Reference reference;                 ///< y_r(x), y_r', y_r'' for the tracking controller
};

/// |κ| <= min(2(v_max/v1 - 1)/d, 2(1 - v_min/v1)/d): v1(1 ± κd/2) stays in [v_min, v_max].
double curvature_bound(const LaneChange& lc);

/// Solves the lane change (Hermite-Simpson collocation). Throws ctl::ValueError for bounds that
/// exclude v1 or a non-positive length.
LanePath optimal_lane_change(const LaneChange& lc);

}  // namespace robot
