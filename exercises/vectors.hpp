#pragma once
// A vector from a list of numbers, for polynomial coefficients in the exercises and their solutions:
// v({1, 0, 2}). (In exercises/ so that a solution copied over its skeleton still compiles.)
#include <Eigen/Core>

#include <initializer_list>

namespace exercise {

inline Eigen::VectorXd v(std::initializer_list<double> c) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(c.size()));
  Eigen::Index k = 0;
  for (double x : c) out(k++) = x;
  return out;
}

}  // namespace exercise
