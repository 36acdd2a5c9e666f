#pragma once
// A vector from a list of numbers, for the coefficients of the solutions' polynomials: v({1, 0, 2}).
#include <Eigen/Core>

#include <initializer_list>

namespace solution {

inline Eigen::VectorXd v(std::initializer_list<double> c) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(c.size()));
  Eigen::Index k = 0;
  for (double x : c) out(k++) = x;
  return out;
}

}  // namespace solution
