#include "cart_pole_newton.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace ctl_test {

Eigen::Vector2d cart_pole_newton(const CartPoleData& c, const Eigen::Vector2d& q, const Eigen::Vector2d& qd, double u) {
  const double s = std::sin(q[1]), co = std::cos(q[1]), m = c.pole_mass, l = c.length;
  Eigen::Matrix2d M;
  M << c.cart_mass + m, m * l * co, m * l * co, m * l * l;
  const Eigen::Vector2d rhs(u + m * l * s * qd[1] * qd[1] - c.friction * qd[0], m * c.gravity * l * s);
  return M.ldlt().solve(rhs);
}

}  // namespace ctl_test
