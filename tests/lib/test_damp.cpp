// Unit tests of damp (damp.hpp): the second-order closed form ωn, ζ, poles on the axes (MATLAB's
// conventions), the discrete poles of a sampled model mapping back to the continuous ωn and ζ,
// and the sort by ωn.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <limits>

#include "ctl/damp.hpp"
#include "ctl/errors.hpp"
#include "ctl/expm.hpp"
#include "ctl/linalg.hpp"
#include "ctl/state_space.hpp"
#include "ctl/transfer_function.hpp"

#include "expect_error.hpp"

namespace {

using ctl::vec;
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Damp, SecondOrderClosedForm) {
  // s² + 2ζωn s + ωn²: both poles have natural frequency ωn and damping ζ.
  for (double wn : {0.5, 2.0, 30.0})
    for (double zeta : {0.05, 0.5, 0.99, 1.0, 2.0, -0.3}) {
      const ctl::Damping d = ctl::damp(ctl::tf(vec({wn * wn}), vec({1, 2 * zeta * wn, wn * wn})));
      ASSERT_EQ(d.wn.size(), 2);
      for (int k = 0; k < 2; ++k) {
        if (std::abs(zeta) < 1.0) {
          EXPECT_NEAR(d.wn(k), wn, 1e-14 * wn);
          EXPECT_NEAR(d.zeta(k), zeta, 1e-14);
        } else {
          // overdamped: two real poles -wn(ζ ± √(ζ² - 1)), each with |ζ| = 1
          const double p = -wn * (zeta + (k == 0 ? -1 : 1) * std::sqrt(zeta * zeta - 1));
          EXPECT_NEAR(d.wn(k), std::abs(p), 1e-7 * wn) << "zeta " << zeta;
          EXPECT_NEAR(d.zeta(k), zeta > 0 ? 1.0 : -1.0, 1e-14) << "zeta " << zeta;
        }
        EXPECT_NEAR(std::abs(d.p(k)), d.wn(k), 1e-14 * wn);
      }
    }
}

TEST(Damp, MatlabConventionsOnTheAxes) {
  // 1/(s(s² + 4)): s = 0 → ωn = 0, ζ = -cos(0) = -1; ±2j → ωn = 2, ζ = 0. Sorted by ωn.
  const ctl::Damping d = ctl::damp(ctl::tf(vec({1}), vec({1, 0, 4, 0})));
  ASSERT_EQ(d.wn.size(), 3);
  EXPECT_EQ(d.wn(0), 0.0);
  EXPECT_EQ(d.zeta(0), -1.0);
  EXPECT_NEAR(d.wn(1), 2.0, 1e-14);
  EXPECT_NEAR(d.wn(2), 2.0, 1e-14);
  EXPECT_NEAR(d.zeta(1), 0.0, 1e-15);
  // Discrete 1/(z(z - 0.5)): z = 0 → ωn = Inf, ζ = 1; z = 0.5 → ωn = ln 2/Ts, ζ = 1.
  const ctl::Damping dz = ctl::damp(ctl::tf(vec({1}), vec({1, -0.5, 0}), 0.1));
  EXPECT_NEAR(dz.wn(0), std::log(2.0) / 0.1, 1e-13);
  EXPECT_EQ(dz.zeta(0), 1.0);
  EXPECT_EQ(dz.wn(1), kInf);
  EXPECT_EQ(dz.zeta(1), 1.0);
}

TEST(Damp, SampledModelGivesTheContinuousValues) {
  // The poles of e^{AT} are e^{pT}: damp of the discrete model returns the continuous ωn and ζ
  // (|Im p|·T < π), in the same order.
  Eigen::MatrixXd A(4, 4);
  A << 0, 1, 0, 0, -4, -0.4, 0, 0, 0, 0, 0, 1, 0, 0, -25, -6;
  const Eigen::MatrixXd B = Eigen::MatrixXd::Ones(4, 1), C = Eigen::MatrixXd::Ones(1, 4);
  const ctl::StateSpace sc = ctl::ss(A, B, C, Eigen::MatrixXd::Zero(1, 1));
  const double T = 0.05;
  const ctl::StateSpace sd = ctl::ss(ctl::expm(A * T), B, C, Eigen::MatrixXd::Zero(1, 1), T);
  const ctl::Damping dc = ctl::damp(sc), dd = ctl::damp(sd);
  ASSERT_EQ(dd.wn.size(), 4);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(dd.wn(k), dc.wn(k), 1e-11 * dc.wn(k));
    EXPECT_NEAR(dd.zeta(k), dc.zeta(k), 1e-11);
  }
  EXPECT_NEAR(dc.wn(0), 2.0, 1e-14);
  EXPECT_NEAR(dc.zeta(0), 0.1, 1e-14);
  EXPECT_NEAR(dc.wn(3), 5.0, 1e-14);
  EXPECT_NEAR(dc.zeta(3), 0.6, 1e-14);
}

TEST(Damp, ErrorPaths) {
  Eigen::MatrixXd A(2, 2);
  A << 0, std::nan(""), 1, 0;
  EXPECT_THROW_MESSAGE(ctl::damp(ctl::StateSpace{A, Eigen::MatrixXd::Ones(2, 1), Eigen::MatrixXd::Ones(1, 2),
                                                  Eigen::MatrixXd::Zero(1, 1)}),
                       ctl::ValueError, "damp");
}

}  // namespace
