#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <ctl/ctl.hpp>

#include "expect_error.hpp"

namespace {

// (3-17): the realization of c/(s² + as + b) chosen in the lecture.
ctl::StateSpace lecture_3_17(double a, double b, double c) {
  Eigen::MatrixXd A(2, 2), B(2, 1), C(1, 2);
  A << 0, 1, -b, -a;
  B << 0, c;
  C << 1, 0;
  return ctl::ss(A, B, C, Eigen::MatrixXd::Zero(1, 1));
}

TEST(StateSpace, ScalarZeroDIsWidened) {
  const ctl::StateSpace sys = lecture_3_17(1, 2, 3);
  EXPECT_EQ(sys.D.rows(), 1);
  EXPECT_EQ(sys.D.cols(), 1);
  EXPECT_EQ(sys.states(), 2);
  EXPECT_FALSE(sys.is_discrete());
}

TEST(StateSpace, RejectsBadSizesAndValues) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(2, 2), B(3, 1), C(1, 2), D = Eigen::MatrixXd::Zero(1, 1);
  B.setOnes();
  C.setOnes();
  EXPECT_THROW(ctl::ss(A, B, C, D), ctl::DimensionError);
  EXPECT_THROW(ctl::ss(Eigen::MatrixXd(2, 3), Eigen::MatrixXd(2, 1), C, D), ctl::DimensionError);
  // No states (a static gain) is a model, but B must then have 0 rows.
  EXPECT_THROW(ctl::ss(Eigen::MatrixXd(0, 0), Eigen::MatrixXd(1, 1), Eigen::MatrixXd(1, 0), D), ctl::DimensionError);
  Eigen::MatrixXd Bn(2, 1);
  Bn << 1, std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW_MESSAGE(ctl::ss(A, Bn, C, D), ctl::ValueError, "ss: B");
  EXPECT_THROW(ctl::ss(A, Eigen::MatrixXd::Ones(2, 1), C, D, -1.0), ctl::ValueError);
}

TEST(StateSpace, SimilarityTransformMatchesDefinition) {
  // (3-26): Ã = T A T⁻¹, B̃ = T B, C̃ = C T⁻¹.
  const ctl::StateSpace sys = lecture_3_17(1, 2, 3);
  Eigen::MatrixXd T(2, 2);
  T << 2, 1, 1, 1;
  const ctl::StateSpace t = ctl::ss2ss(sys, T);
  const Eigen::MatrixXd Ti = T.inverse();
  EXPECT_LT((t.A - T * sys.A * Ti).norm(), 1e-14);
  EXPECT_LT((t.B - T * sys.B).norm(), 1e-14);
  EXPECT_LT((t.C - sys.C * Ti).norm(), 1e-14);
  EXPECT_THROW(ctl::ss2ss(sys, Eigen::MatrixXd::Zero(2, 2)), ctl::ValueError);
  EXPECT_THROW(ctl::ss2ss(sys, Eigen::MatrixXd::Identity(3, 3)), ctl::DimensionError);
}

TEST(StateSpace, DualTransposes) {
  // (7-21)
  const ctl::StateSpace sys = lecture_3_17(1, 2, 3);
  const ctl::StateSpace d = ctl::dual(sys);
  EXPECT_EQ(d.A, sys.A.transpose());
  EXPECT_EQ(d.B, sys.C.transpose());
  EXPECT_EQ(d.C, sys.B.transpose());
}

}  // namespace
