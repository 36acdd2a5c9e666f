// Controllable (7-7) and observable (7-14) canonical forms.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <complex>
#include <random>
#include <string>

#include <ctl/ctl.hpp>

#include "expect_error.hpp"

namespace {

using cd = std::complex<double>;

// C(sI - A)⁻¹B + D at a complex point, by a complex LU solve (independent of the library).
cd frequency_response(const ctl::StateSpace& sys, cd s) {
  const Eigen::Index n = sys.states();
  const Eigen::MatrixXcd M = s * Eigen::MatrixXcd::Identity(n, n) - sys.A.cast<cd>();
  const Eigen::VectorXcd x = M.partialPivLu().solve(sys.B.col(0).cast<cd>());
  return (sys.C.row(0).cast<cd>() * x)(0) + sys.D(0, 0);
}

// A model from its transfer function data in the form (7-7), moved by a known similarity.
struct Planted {
  ctl::StateSpace canonical, sys;
  Eigen::MatrixXd T0;  // sys = ss2ss(canonical, T0): x = T0 x_c
};

Planted planted(const Eigen::VectorXd& a /* a0..a_{n-1} */, const Eigen::VectorXd& b /* b0..b_{n-1} */,
                double d, unsigned seed) {
  const Eigen::Index n = a.size();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  A.diagonal(1).setOnes();
  A.row(n - 1) = -a.transpose();
  const ctl::StateSpace c = ctl::ss(A, Eigen::VectorXd::Unit(n, n - 1), b.transpose(), Eigen::MatrixXd::Constant(1, 1, d));
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd T0 = Eigen::MatrixXd::Identity(n, n) * 2.0;
  for (Eigen::Index i = 0; i < T0.size(); ++i) T0(i) += 0.5 * u(gen);
  return {c, ctl::ss2ss(c, T0), T0};
}

TEST(CanonicalForms, ControllableFormRecoversCoefficientsAndTransform) {
  // G = (2s² - s + 3)/(s³ + 6s² + 11s + 6): a = (6, 11, 6), b = (3, -1, 2).
  const Planted p = planted(Eigen::Vector3d(6, 11, 6), Eigen::Vector3d(3, -1, 2), 0.5, 1);
  const ctl::CanonicalForm cf = ctl::controllable_canonical(p.sys);
  // The form (7-7): structure exact, last row -a, B = e3, C = (b0 b1 b2), D kept.
  EXPECT_EQ(cf.sys.A.topRows(2), p.canonical.A.topRows(2));
  EXPECT_LT((cf.sys.A.row(2) - p.canonical.A.row(2)).norm(), 1e-12);
  EXPECT_EQ(cf.sys.B, p.canonical.B);
  EXPECT_LT((cf.sys.C - p.canonical.C).norm(), 1e-12);
  EXPECT_EQ(cf.sys.D, p.canonical.D);
  // The canonical form of a controllable SISO model is unique, so x̃ = T x undoes x = T0 x_c.
  EXPECT_LT((cf.T * p.T0 - Eigen::MatrixXd::Identity(3, 3)).norm(), 1e-12);
  // (3-26) residuals without inverses: T A = Ã T, T B = B̃, C = C̃ T.
  EXPECT_LT((cf.T * p.sys.A - cf.sys.A * cf.T).norm(), 1e-12);
  EXPECT_LT((cf.T * p.sys.B - cf.sys.B).norm(), 1e-12);
  EXPECT_LT((p.sys.C - cf.sys.C * cf.T).norm(), 1e-12);
}

TEST(CanonicalForms, ObservableFormIsTheDual) {
  const Planted p = planted(Eigen::Vector4d(24, 50, 35, 10), Eigen::Vector4d(1, 0, -2, 1), 0.0, 2);
  const ctl::CanonicalForm of = ctl::observable_canonical(p.sys);
  // (7-14): ones on the subdiagonal, last column -a, C = e_nᵀ, B = (b0 ... b3)ᵀ.
  Eigen::MatrixXd Ao = p.canonical.A.transpose();
  EXPECT_EQ(of.sys.A.leftCols(3), Ao.leftCols(3));
  EXPECT_LT((of.sys.A.col(3) - Ao.col(3)).norm(), 1e-11);
  EXPECT_EQ(of.sys.C, Eigen::RowVector4d(0, 0, 0, 1));
  EXPECT_LT((of.sys.B - p.canonical.C.transpose()).norm(), 1e-11);
  // T = W̃⁻¹·obsv(A, C) has entries of the size of the aᵢ times ‖A‖³: residuals relative to it.
  const double scale = of.T.norm() * std::max(1.0, p.sys.A.norm());
  EXPECT_LT((of.T * p.sys.A - of.sys.A * of.T).norm(), 1e-14 * scale);
  EXPECT_LT((p.sys.C - of.sys.C * of.T).norm(), 1e-14 * scale);
  // Through (7-21): the observable form is the dual of the controllable form of the dual.
  const ctl::CanonicalForm cd_ = ctl::controllable_canonical(ctl::dual(p.sys));
  EXPECT_LT((ctl::dual(cd_.sys).A - of.sys.A).norm(), 1e-12);
  EXPECT_LT((ctl::dual(cd_.sys).B - of.sys.B).norm(), 1e-11);
  // Same transfer function (7-9) for all three realizations.
  for (cd s : {cd(0.5, 1.0), cd(-3.0, 0.2), cd(2.0, -4.0)}) {
    const cd g = frequency_response(p.sys, s);
    EXPECT_LT(std::abs(frequency_response(of.sys, s) - g), 1e-12 * std::max(1.0, std::abs(g)));
    EXPECT_LT(std::abs(frequency_response(ctl::controllable_canonical(p.sys).sys, s) - g),
              1e-12 * std::max(1.0, std::abs(g)));
  }
}

TEST(CanonicalForms, Exercise7PairIsBroughtToTheForm) {
  // 演習7 (A, b2, c2): G = (3s² + 4s - 3)/(s⁴ + 3s³ + s² - 3s - 2) (sympy), so (7-7) has the
  // last row (2, 3, -1, -3) and C = (-3, 4, 3, 0).
  Eigen::MatrixXd A(4, 4);
  A << 0, 1, 3, -1, 0, -1, -2, 2, -1, 0, -2, -1, -1, 0, -3, 0;
  const ctl::StateSpace sys =
      ctl::ss(A, Eigen::VectorXd::Unit(4, 2), Eigen::RowVectorXd::Unit(4, 0), Eigen::MatrixXd::Zero(1, 1));
  const ctl::CanonicalForm cf = ctl::controllable_canonical(sys);
  EXPECT_LT((cf.sys.A.row(3) - Eigen::RowVector4d(2, 3, -1, -3)).norm(), 1e-12);
  EXPECT_LT((cf.sys.C - Eigen::RowVector4d(-3, 4, 3, 0)).norm(), 1e-12);
  const ctl::CanonicalForm of = ctl::observable_canonical(sys);
  EXPECT_LT((of.sys.A.col(3) - Eigen::Vector4d(2, 3, -1, -3)).norm(), 1e-12);
  EXPECT_LT((of.sys.B - Eigen::Vector4d(-3, 4, 3, 0)).norm(), 1e-12);
}

TEST(CanonicalForms, DiscreteModelKeepsSampleTime) {
  const Planted p = planted(Eigen::Vector2d(0.06, -0.5), Eigen::Vector2d(1, 1), 0.0, 3);
  ctl::StateSpace sd = p.sys;
  sd.Ts = 0.05;
  EXPECT_EQ(ctl::controllable_canonical(sd).sys.Ts, 0.05);
  EXPECT_EQ(ctl::observable_canonical(sd).sys.Ts, 0.05);
}

TEST(CanonicalForms, RandomModelsRoundTrip) {
  std::mt19937 gen(77);
  std::normal_distribution<double> g;
  for (int n = 1; n <= 6; ++n) {
    Eigen::MatrixXd A(n, n), b(n, 1), c(1, n);
    for (Eigen::Index i = 0; i < A.size(); ++i) A(i) = g(gen);
    for (Eigen::Index i = 0; i < n; ++i) {
      b(i) = g(gen);
      c(i) = g(gen);
    }
    const ctl::StateSpace sys = ctl::ss(A, b, c, Eigen::MatrixXd::Zero(1, 1));
    const ctl::CanonicalForm cf = ctl::controllable_canonical(sys);
    const ctl::CanonicalForm of = ctl::observable_canonical(sys);
    const double scale = 1e-12 * std::max(1.0, cf.T.norm() * A.norm());
    EXPECT_LT((cf.T * A - cf.sys.A * cf.T).norm(), scale * 10) << n;
    EXPECT_LT((cf.T * b - cf.sys.B).norm(), 1e-12 * std::max(1.0, cf.T.norm())) << n;
    EXPECT_LT((of.T * A - of.sys.A * of.T).norm(), 1e-11 * std::max(1.0, of.T.norm() * A.norm())) << n;
    // Both forms carry the characteristic polynomial (7-8) and the same numerator (7-9).
    EXPECT_LT((cf.sys.A.row(n - 1).transpose() - of.sys.A.col(n - 1)).norm(), 1e-12) << n;
    EXPECT_LT((cf.sys.C.transpose() - of.sys.B).norm(), 1e-10 * std::max(1.0, of.sys.B.norm())) << n;
  }
}

TEST(CanonicalForms, ErrorPaths) {
  Eigen::MatrixXd A(2, 2);
  A << 1, 1, 0, 2;
  const ctl::StateSpace s71 = ctl::ss(A, Eigen::Vector2d(1, 0), Eigen::RowVector2d(1, -1), Eigen::MatrixXd::Zero(1, 1));
  EXPECT_THROW_MESSAGE(ctl::controllable_canonical(s71), ctl::Error,
                       "controllable_canonical: (A, B) is not controllable (rank 1 < 2)");
  EXPECT_THROW_MESSAGE(ctl::observable_canonical(s71), ctl::Error,
                       "observable_canonical: (C, A) is not observable (rank 1 < 2)");
  EXPECT_THROW(ctl::controllable_canonical(s71), ctl::StructureError);
  const ctl::StateSpace mimo = ctl::ss(A, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(2, 2),
                                       Eigen::MatrixXd::Zero(2, 2));
  EXPECT_THROW_MESSAGE(ctl::controllable_canonical(mimo), ctl::Error,
                       "controllable_canonical: sys.B must have 1 columns");
  EXPECT_THROW_MESSAGE(ctl::observable_canonical(mimo), ctl::Error, "observable_canonical: sys.C must have 1 rows");
  EXPECT_THROW(ctl::observable_canonical(mimo), ctl::DimensionError);
}

}  // namespace
