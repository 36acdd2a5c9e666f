#include "lane_change.hpp"

#include <ctl/ctl.hpp>
#include <ctl/collocation.hpp>

#include <algorithm>
#include <cmath>

namespace robot {

double curvature_bound(const LaneChange& lc) {
  return std::min(2.0 * (lc.v_max / lc.v1 - 1.0) / lc.track, 2.0 * (1.0 - lc.v_min / lc.v1) / lc.track);
}

LanePath optimal_lane_change(const LaneChange& lc) {
  if (!(lc.length > 0.0)) throw ctl::ValueError("optimal_lane_change: length must be > 0");
  if (!(lc.v_min < lc.v1 && lc.v1 < lc.v_max))
    throw ctl::ValueError("optimal_lane_change: the wheel-speed bounds must satisfy v_min < v1 < v_max");
  LanePath out;
  out.kappa_bound = curvature_bound(lc);
  ctl::OcpProblem p;
  p.x0 = Eigen::Vector2d(0.0, 0.0);
  p.nu = 1;
  p.xf_lower = p.xf_upper = Eigen::Vector2d(lc.offset, 0.0);
  p.x_lower = Eigen::Vector2d(-1.0, -1.2);  // |θ| < 69°: tan and 1/cos stay tame
  p.x_upper = Eigen::Vector2d(1.0, 1.2);
  p.u_lower = Eigen::VectorXd::Constant(1, -out.kappa_bound);
  p.u_upper = Eigen::VectorXd::Constant(1, out.kappa_bound);
  p.T = lc.length;
  p.N = lc.intervals;
  p.method = ctl::Collocation::hermite_simpson;
  p.nlp.print_level = 0;
  const auto dynamics = [](const auto& s, const auto& u) {
    using S = typename std::decay_t<decltype(s)>::Scalar;
    using std::cos;
    using std::tan;
    Eigen::Matrix<S, Eigen::Dynamic, 1> ds(2);
    ds << tan(s(1)), u(0) / cos(s(1));
    return ds;
  };
  const auto effort = [](const auto& s, const auto& u) {
    using std::cos;
    return u(0) * u(0) / cos(s(1));  // κ² ds/dx
  };
  const ctl::OcpResult r = ctl::solve_ocp(p, dynamics, effort);
  out.status = ctl::status_name(r.nlp.status);
  out.iterations = r.nlp.iterations;
  out.cost = r.cost;
  out.x = r.t.array() + lc.start;
  out.y = r.X.col(0);
  out.theta = r.X.col(1);
  out.kappa = r.U.col(0);
  // The cubic with the same end conditions: y'' = 6 offset (1 - 2ξ)/L², κ = y''/(1 + y'²)^{3/2}.
  const int m = 2000;
  for (int k = 0; k < m; ++k) {
    const double xi = (k + 0.5) / m, slope = 6.0 * lc.offset * xi * (1.0 - xi) / lc.length;
    const double kappa = 6.0 * lc.offset * (1.0 - 2.0 * xi) / (lc.length * lc.length) / std::pow(1.0 + slope * slope, 1.5);
    out.cubic_cost += kappa * kappa * std::sqrt(1.0 + slope * slope) * lc.length / m;
    out.cubic_max_kappa = std::max(out.cubic_max_kappa, std::abs(kappa));
  }
  Reference& ref = out.reference;
  for (Eigen::Index k = 0; k < out.x.size(); ++k) {
    const double c = std::cos(out.theta(k));
    ref.xs.push_back(out.x(k));
    ref.ys.push_back(out.y(k));
    ref.slopes.push_back(std::tan(out.theta(k)));
    ref.second.push_back(out.kappa(k) / (c * c * c));  // y'' = κ (1 + y'²)^{3/2} = κ/cos³θ
  }
  ref.offset = lc.offset;
  return out;
}

}  // namespace robot
