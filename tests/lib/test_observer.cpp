// Unit tests of the observers (9-1)-(9-13) and the observer-based regulator (9-14)-(9-16):
// placed observer poles through the characteristic polynomial, the minimal-order observer's
// defining equation (9-8) and its error decay e(t) = e^{Tt}e(0) (9-13) in simulation, the
// separation principle (9-16), both sign conventions, and the error paths.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <limits>
#include <string>

#include "ctl/errors.hpp"
#include "ctl/expm.hpp"
#include "ctl/observer.hpp"
#include "ctl/placement.hpp"
#include "expect_error.hpp"
#include "pole_checks.hpp"
#include "ctl/polynomial.hpp"
#include "ctl/response.hpp"
#include "ctl/state_space.hpp"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;
using cd = std::complex<double>;

using ctl_test::charpoly_distance;

// 演習8-2 / 演習9-1 plant.
MatrixXd lecture_A() {
  MatrixXd A(4, 4);
  A << 0, 1, 3, -1, 0, -1, -2, 2, -1, 0, -2, -1, -1, 0, -3, 0;
  return A;
}
MatrixXd lecture_b() { return (MatrixXd(4, 1) << 0, 0, 1, 0).finished(); }
MatrixXd lecture_c() { return (MatrixXd(1, 4) << 1, 0, 0, 0).finished(); }

// A 6-state, 2-output, 2-input plant (lightly damped modes), observable and controllable.
void mimo_plant(MatrixXd& A, MatrixXd& B, MatrixXd& C) {
  A.resize(6, 6);
  A << 0, 1, 0, 0, 0, 0,  //
      -4, -0.2, 1, 0, 0, 0, //
      0, 0, 0, 1, 0, 0,     //
      1, 0, -9, -0.1, 0, 0.5, //
      0, 0, 0, 0, -1, 2,    //
      0, 0.3, 0, 0, -2, -1;
  B.resize(6, 2);
  B << 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 1, 1;
  C.resize(2, 6);
  C << 1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0;
}

TEST(Observer, FullOrderGainLectureExercise91) {
  const MatrixXd A = lecture_A(), c = lecture_c();
  for (double p0 : {-1.0, -3.0}) {
    const VectorXcd p = VectorXcd::Constant(4, p0);
    const MatrixXd L = ctl::observer_gain(A, c, p), La = ctl::observer_gain_acker(A, c, p);
    EXPECT_EQ(L.rows(), 4);
    EXPECT_EQ(L.cols(), 1);
    EXPECT_LT(charpoly_distance(A - L * c, p), 1e-13) << p0;
    EXPECT_LT((L - La).norm() / La.norm(), 1e-12) << p0;
    // Duality (9-5): the same numbers as the controller gain of the dual pair.
    EXPECT_EQ((L.transpose() - ctl::place(A.transpose(), c.transpose(), p)).norm(), 0.0);
  }
}

TEST(Observer, FullOrderMultiOutputComplexPoles) {
  MatrixXd A, B, C;
  mimo_plant(A, B, C);
  VectorXcd p(6);
  p << cd(-2, 1), cd(-2, -1), -3.0, -4.0, cd(-5, 2), cd(-5, -2);
  const MatrixXd L = ctl::observer_gain(A, C, p);
  EXPECT_LT(charpoly_distance(A - L * C, p), 1e-13);
}

// The full-order observer as a model: the estimation error obeys e' = (A - LC)e for any input.
TEST(Observer, FullOrderObserverErrorDecays) {
  const MatrixXd A = lecture_A(), b = lecture_b(), c = lecture_c();
  const VectorXcd p = VectorXcd::Constant(4, -3.0);
  const MatrixXd L = ctl::observer_gain(A, c, p);
  const ctl::StateSpace plant = ctl::ss(A, b, c, MatrixXd::Zero(1, 1));
  const ctl::StateSpace obs = ctl::full_order_observer(plant, L);
  // Plant and observer together, driven by u: state [x; x̂].
  MatrixXd Aa(8, 8), Ba(8, 1);
  Aa << A, MatrixXd::Zero(4, 4), obs.B.rightCols(1) * c, obs.A;
  Ba << b, obs.B.leftCols(1);
  const ctl::StateSpace aug = ctl::ss(Aa, Ba, MatrixXd::Identity(8, 8), MatrixXd::Zero(8, 1));
  const int N = 401;
  const VectorXd t = VectorXd::LinSpaced(N, 0.0, 8.0);
  const MatrixXd u = t.array().sin().matrix();
  VectorXd x0(8);
  x0 << 1, -0.5, 0.3, 0.2, 0, 0, 0, 0;
  const ctl::Response r = ctl::lsim(aug, u, t, x0);
  const VectorXd e0 = x0.head(4);
  for (int k : {40, 100, 200, 400}) {
    const VectorXd e = r.x.row(k).head(4).transpose() - r.x.row(k).tail(4).transpose();
    const VectorXd e_exact = ctl::expm((A - L * c) * t(k)) * e0;
    EXPECT_LT((e - e_exact).norm(), 1e-9 * e0.norm()) << t(k);
  }
  EXPECT_LT((r.x.row(N - 1).head(4) - r.x.row(N - 1).tail(4)).norm(), 2e-6);
}

// Minimal-order observer with given poles: (9-8), (9-6), eig(T), and (9-13) in simulation.
TEST(Observer, MinimalOrderLecturePlant) {
  const MatrixXd A = lecture_A(), b = lecture_b(), c = lecture_c();
  VectorXcd p(3);
  p << -2.0, cd(-3, 1), cd(-3, -1);
  const ctl::MinimalObserver ob = ctl::minimal_observer(A, b, c, p);
  ASSERT_EQ(ob.T.rows(), 3);
  ASSERT_EQ(ob.V.rows(), 3);
  ASSERT_EQ(ob.V.cols(), 4);
  EXPECT_LT(charpoly_distance(ob.T, p), 1e-14);
  EXPECT_LT(ob.residual, 1e-14);
  EXPECT_LT((ob.V * (A - ob.L * c) - ob.T * ob.V).norm(), 1e-12);  // (9-8)
  EXPECT_LT((ob.V * ob.L - ob.VL).norm(), 1e-13);
  EXPECT_LT((ob.V * b - ob.VB).norm(), 1e-14);
  // (9-9): [Psi Theta] = [C; V]⁻¹.
  MatrixXd CV(4, 4), PT(4, 4);
  CV << c, ob.V;
  PT << ob.Psi, ob.Theta;
  EXPECT_LT((PT * CV - MatrixXd::Identity(4, 4)).norm(), 1e-13);
  EXPECT_LT(ob.cond_CV, 1e3);

  // Simulate the plant with u = sin t and the observer (9-10) from ẑ(0) = 0: state [x; ẑ].
  MatrixXd Aa = MatrixXd::Zero(7, 7), Ba(7, 1);
  Aa.topLeftCorner(4, 4) = A;
  Aa.bottomLeftCorner(3, 4) = ob.VL * c;
  Aa.bottomRightCorner(3, 3) = ob.T;
  Ba << b, ob.VB;
  const ctl::StateSpace aug = ctl::ss(Aa, Ba, MatrixXd::Identity(7, 7), MatrixXd::Zero(7, 1));
  const int N = 501;
  const VectorXd t = VectorXd::LinSpaced(N, 0.0, 10.0);
  const MatrixXd u = t.array().sin().matrix();
  VectorXd x0 = VectorXd::Zero(7);
  x0.head(4) << 0.5, -1, 0.25, 1;
  const ctl::Response r = ctl::lsim(aug, u, t, x0);
  const ctl::StateSpace est = ob.system();
  const VectorXd e0 = ob.V * x0.head(4);  // z(0) - ẑ(0)
  for (int k : {25, 100, 250, 500}) {
    const VectorXd x = r.x.row(k).head(4).transpose(), zh = r.x.row(k).tail(3).transpose();
    VectorXd uy(2);
    uy << u(k, 0), (c * x)(0);
    const VectorXd xhat = est.C * zh + est.D * uy;  // (9-9)
    const VectorXd err_exact = ob.Theta * (ctl::expm(ob.T * t(k)) * e0);  // x - x̂ = Theta e^{Tt} e(0), (9-13)
    EXPECT_LT((x - xhat - err_exact).norm(), 1e-9 * e0.norm()) << t(k);
  }
  // The slowest observer pole is -2: after 10 s the error is below ‖Θ‖ e^{-20} × (a few).
  const VectorXd xe = r.x.row(N - 1).head(4).transpose();
  VectorXd uy(2);
  uy << u(N - 1, 0), (c * xe)(0);
  EXPECT_LT((xe - (est.C * r.x.row(N - 1).tail(3).transpose() + est.D * uy)).norm(), 1e-6);
}

TEST(Observer, MinimalOrderMultiOutput) {
  MatrixXd A, B, C;
  mimo_plant(A, B, C);
  VectorXcd p(4);
  p << -2.0, -3.0, cd(-4, 2), cd(-4, -2);
  const ctl::MinimalObserver ob = ctl::minimal_observer(A, B, C, p);
  EXPECT_LT(charpoly_distance(ob.T, p), 1e-13);
  EXPECT_LT(ob.residual, 1e-14);
  MatrixXd CV(6, 6);
  CV << C, ob.V;
  EXPECT_EQ(Eigen::FullPivLU<MatrixXd>(CV).rank(), 6);  // (9-6)
}

// Luenberger's form: T and G = VL given, V from the Sylvester equation VA - TV = GC.
TEST(Observer, MinimalOrderGivenT) {
  const MatrixXd A = lecture_A(), b = lecture_b(), c = lecture_c();
  // eig(A) = {1, -1, -1, -2}: T must not share an eigenvalue with A (the Sylvester equation).
  const MatrixXd T = (VectorXd(3) << -3, -4, -5).finished().asDiagonal();
  const MatrixXd G = MatrixXd::Ones(3, 1);
  const ctl::MinimalObserver ob = ctl::minimal_observer(A, b, c, T, G);
  EXPECT_EQ((ob.T - T).norm(), 0.0);
  EXPECT_LT(ob.residual, 1e-13);
  EXPECT_LT((ob.V * A - T * ob.V - G * c).norm(), 1e-12 * ob.V.norm());
  EXPECT_LT((c * ob.L).norm(), 1e-13);
  EXPECT_LT((ob.V * ob.L - G).norm(), 1e-12);
  // For diagonal T each row of V solves vᵢ(A - tᵢI) = gᵢc: vᵢ = gᵢ c (A - tᵢI)⁻¹.
  for (int i = 0; i < 3; ++i) {
    const MatrixXd vi = c * (A - T(i, i) * MatrixXd::Identity(4, 4)).inverse();
    EXPECT_LT((ob.V.row(i) - vi).norm(), 1e-13 * vi.norm()) << i;
  }
}

// (9-15), (9-16): the augmented closed loop has the controller and the observer poles.
TEST(Observer, SeparationPrinciple) {
  const MatrixXd A = lecture_A(), b = lecture_b(), c = lecture_c();
  VectorXcd pk(4), pl(4);
  pk << -1.0, -2.0, cd(-1, 1), cd(-1, -1);
  pl << -4.0, -5.0, -6.0, -7.0;
  const MatrixXd K = ctl::place(A, b, pk), L = ctl::observer_gain(A, c, pl);
  const ctl::StateSpace plant = ctl::ss(A, b, c, MatrixXd::Zero(1, 1));
  const ctl::StateSpace cl = ctl::observer_regulator(plant, K, L);
  ASSERT_EQ(cl.states(), 8);
  VectorXcd all(8);
  all << pk, pl;
  EXPECT_LT(charpoly_distance(cl.A, all), 1e-12);
  // The lecture's (9-15) with its signs (u = K_l x̂, observer gain -L_l): K_l = -K, L_l = -L.
  const MatrixXd Kl = -K, Ll = -L;
  MatrixXd lect(8, 8);
  lect << A, b * Kl, -Ll * c, A + b * Kl + Ll * c;
  EXPECT_LT((cl.A - lect).norm(), 1e-14 * lect.norm());
  // det(sI - cl) = det(sI - (A - LC)) det(sI - (A - BK)) (9-16), as polynomials.
  const VectorXd prod = ctl::conv(ctl::charpoly(A - b * K), ctl::charpoly(A - L * c));
  const VectorXd got = ctl::charpoly(cl.A);
  EXPECT_LT((got - prod).norm() / prod.norm(), 1e-12);
}

TEST(Observer, SeparationMimo) {
  MatrixXd A, B, C;
  mimo_plant(A, B, C);
  VectorXcd pk(6), pl(6);
  pk << -1.0, -1.5, cd(-2, 1), cd(-2, -1), -2.5, -3.0;
  pl << -6.0, -7.0, cd(-8, 3), cd(-8, -3), -9.0, -10.0;
  const MatrixXd K = ctl::place(A, B, pk), L = ctl::observer_gain(A, C, pl);
  const ctl::StateSpace cl = ctl::observer_regulator(ctl::ss(A, B, C, MatrixXd::Zero(2, 2)), K, L);
  VectorXcd all(12);
  all << pk, pl;
  EXPECT_LT(charpoly_distance(cl.A, all), 1e-11);
}

TEST(Observer, Errors) {
  const MatrixXd A = lecture_A(), b = lecture_b();
  // An unobservable output: x₂ alone does not see the rest (Aᵀ's structure), check the rank.
  MatrixXd A2 = MatrixXd::Zero(3, 3), c2(1, 3);
  A2.diagonal() << -1, -2, -3;
  c2 << 1, 1, 0;
  const VectorXcd p3 = VectorXcd::Constant(3, -1.0);
  EXPECT_THROW_MESSAGE(ctl::observer_gain(A2, c2, p3), ctl::StructureError,
                       "observer_gain: (C, A) is not observable (rank 2 < 3)");
  EXPECT_THROW(ctl::observer_gain_acker(A2, c2, p3), ctl::StructureError);
  MatrixXd C2 = MatrixXd::Identity(2, 4);
  EXPECT_THROW_MESSAGE(ctl::observer_gain_acker(A, C2, VectorXcd::Constant(4, -1.0)), ctl::DimensionError,
                       "c must have 1 row");
  EXPECT_THROW(ctl::observer_gain(A, MatrixXd::Ones(1, 3), VectorXcd::Constant(4, -1.0)), ctl::DimensionError);
  EXPECT_THROW_MESSAGE(ctl::minimal_observer(A, b, MatrixXd::Identity(4, 4), VectorXcd(0)), ctl::DimensionError,
                       "C must have fewer rows than states");
  EXPECT_THROW_MESSAGE(ctl::minimal_observer(A, b, lecture_c(), VectorXcd::Constant(4, -1.0)), ctl::DimensionError,
                       "poles must have n - p = 3 entries");
  MatrixXd Cdep(2, 4);
  Cdep << 1, 0, 0, 0, 2, 0, 0, 0;
  EXPECT_THROW_MESSAGE(ctl::minimal_observer(A, b, Cdep, VectorXcd::Constant(2, -1.0)), ctl::ValueError,
                       "C must have full row rank");
  const MatrixXd Tun = (VectorXd(3) << -2, 1, -4).finished().asDiagonal();
  EXPECT_THROW_MESSAGE(ctl::minimal_observer(A, b, lecture_c(), Tun, MatrixXd::Ones(3, 1)), ctl::ValueError,
                       "T must be stable");
  // G = 0 gives V = 0: [C; V] singular.
  EXPECT_THROW_MESSAGE(ctl::minimal_observer(A, b, lecture_c(), -MatrixXd::Identity(3, 3) * 5.0, MatrixXd::Zero(3, 1)),
                       ctl::StructureError, "[C; V] is singular");
  const ctl::StateSpace plant = ctl::ss(A, b, lecture_c(), MatrixXd::Zero(1, 1));
  EXPECT_THROW_MESSAGE(ctl::full_order_observer(plant, MatrixXd::Ones(3, 1)), ctl::DimensionError,
                       "full_order_observer: L must be 4x1");
  EXPECT_THROW(ctl::observer_regulator(plant, MatrixXd::Ones(1, 3), MatrixXd::Ones(4, 1)), ctl::DimensionError);
  // T sharing the eigenvalue -2 with A: the Sylvester equation (9-8) is singular.
  const MatrixXd Tshared = (VectorXd(3) << -2, -3, -4).finished().asDiagonal();
  EXPECT_THROW(ctl::minimal_observer(A, b, lecture_c(), Tshared, MatrixXd::Ones(3, 1)), ctl::Error);
  MatrixXd Lnan = MatrixXd::Ones(4, 1);
  Lnan(2, 0) = std::nan("");
  EXPECT_THROW(ctl::observer_regulator(plant, MatrixXd::Ones(1, 4), Lnan), ctl::ValueError);
}

}  // namespace
