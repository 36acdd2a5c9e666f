// Unit tests of the servo library (chapter 10): the loop type and the steady-state errors of
// table 10-1 against hand-computed constants (10-1)-(10-4), the internal-model augmentation
// (10-5)-(10-7) against hand-written matrices, pole placement through the characteristic
// polynomial, zero steady-state error in simulation for the references of 演習10 on the stable and
// the unstable plant, the ramp left by a lone integrator, LQR optimality, and the error paths.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "ctl/analysis.hpp"
#include "ctl/errors.hpp"
#include "ctl/polynomial.hpp"
#include "ctl/response.hpp"
#include "ctl/servo.hpp"
#include "ctl/state_space.hpp"
#include "ctl/transfer_function.hpp"
#include "expect_error.hpp"
#include "pole_checks.hpp"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;
using cd = std::complex<double>;

const double kInf = std::numeric_limits<double>::infinity();

using ctl::vec;

ctl::TransferFunction tf(std::initializer_list<double> n, std::initializer_list<double> d) { return ctl::tf(vec(n), vec(d)); }

// x' = Ax + bu, y = cx for c0/(s² + a1 s + a0) in the controllable canonical form (7-7).
ctl::StateSpace second_order(double c0, double a1, double a0) {
  MatrixXd A(2, 2), B(2, 1), C(1, 2);
  A << 0, 1, -a0, -a1;
  B << 0, 1;
  C << c0, 0;
  return ctl::ss(A, B, C, MatrixXd::Zero(1, 1));
}

// --- 10-1: table 10-1 ---------------------------------------------------------------------------

// Loops of type 0..3 whose closed loops are (s + 1)^(N+1): d_L + n_L = (s + 1)^(N+1), so the
// error constants are read off by hand: type 0 K/(s + 1) (K_p = K), type 1 1/(s(s + 2)) (K_v = 1/2),
// type 2 (3s + 1)/(s²(s + 3)) (K_a = 1/3), type 3 (6s² + 4s + 1)/(s³(s + 4)).
TEST(ServoTable101, TypesAndErrorConstants) {
  const VectorXd one = vec({1});
  const VectorXd step = vec({1, 0}), ramp = vec({1, 0, 0}), parabola = vec({1, 0, 0, 0});
  for (double K : {0.5, 1.0, 4.0, 9.0}) {
    const ctl::TransferFunction L0 = tf({K}, {1, 1});
    EXPECT_EQ(ctl::system_type(L0), 0);
    EXPECT_NEAR(ctl::steady_state_error(L0, one, step), 1.0 / (1.0 + K), 1e-15);
    EXPECT_NEAR(ctl::steady_state_error(L0, vec({3}), step), 3.0 / (1.0 + K), 1e-15);  // (10-3) with r_d = 3
    EXPECT_EQ(ctl::steady_state_error(L0, one, ramp), kInf);
    EXPECT_EQ(ctl::steady_state_error(L0, one, parabola), kInf);
  }
  const ctl::TransferFunction L1 = tf({1}, {1, 2, 0});
  EXPECT_EQ(ctl::system_type(L1), 1);
  EXPECT_EQ(ctl::steady_state_error(L1, one, step), 0.0);  // (10-4)
  EXPECT_NEAR(ctl::steady_state_error(L1, one, ramp), 2.0, 1e-15);
  EXPECT_NEAR(ctl::steady_state_error(L1, vec({2}), ramp), 4.0, 1e-15);  // y_d = 2t
  EXPECT_EQ(ctl::steady_state_error(L1, one, parabola), kInf);

  const ctl::TransferFunction L2 = tf({3, 1}, {1, 3, 0, 0});
  EXPECT_EQ(ctl::system_type(L2), 2);
  EXPECT_EQ(ctl::steady_state_error(L2, one, step), 0.0);
  EXPECT_EQ(ctl::steady_state_error(L2, one, ramp), 0.0);
  EXPECT_NEAR(ctl::steady_state_error(L2, one, parabola), 3.0, 1e-15);  // R = 1/s³: r = t²/2, 1/K_a

  const ctl::TransferFunction L3 = tf({6, 4, 1}, {1, 4, 0, 0, 0});
  EXPECT_EQ(ctl::system_type(L3), 3);
  for (const VectorXd& den : {step, ramp, parabola}) EXPECT_EQ(ctl::steady_state_error(L3, one, den), 0.0);
}

TEST(ServoTable101, KvOfAType1LoopWithGain) {
  // K/(s(s + 1)): ramp error 1/K_v = 1/K for every K > 0 (closed loop s² + s + K stable).
  for (double K : {0.25, 1.0, 7.0}) {
    const ctl::TransferFunction L = tf({K}, {1, 1, 0});
    EXPECT_NEAR(ctl::steady_state_error(L, vec({1}), vec({1, 0, 0})), 1.0 / K, 1e-15 / K);
  }
}

TEST(ServoTable101, TypeCountsNetIntegratorsWithTolerance) {
  EXPECT_EQ(ctl::system_type(tf({1, 0}, {1, 1, 0})), 0);        // s/(s(s + 1)): the zero cancels the integrator
  EXPECT_EQ(ctl::system_type(tf({1, 0, 0}, {1, 1, 0})), 0);     // more zeros than poles at 0
  EXPECT_EQ(ctl::system_type(tf({0}, {1, 1})), 0);              // the zero loop
  EXPECT_EQ(ctl::system_type(tf({1}, {1, 3, 1e-17})), 1);       // rounding-level constant term
  EXPECT_EQ(ctl::system_type(tf({1}, {1, 3, 1e-6})), 0);        // a slow pole, not an integrator
  // A loop from a state-space model: 1/(s(s + 2)) realized and converted back.
  EXPECT_EQ(ctl::system_type(ctl::ss2tf(ctl::tf2ss(tf({1}, {1, 2, 0})))), 1);
}

TEST(ServoTable101, UnstableClosedLoopThrows) {
  // 1/(s - 2): 1 + L = 0 at s = 1; K/(s(s + 1)) with K < 0.
  for (const ctl::TransferFunction& L : {tf({1}, {1, -2}), tf({-1}, {1, 1, 0}), tf({1}, {1, 0, 0})}) {
    EXPECT_THROW_MESSAGE(ctl::steady_state_error(L, vec({1}), vec({1, 0})), ctl::StructureError, "final value theorem");
  }
}

TEST(ServoTable101, InternalModelOfASinusoidInTheLoop) {
  // d_L = (s² + 1)(s + 3), n_L = (s + 1)³ - d_L = 2s - 2: sin t is followed with zero error (10-7).
  const ctl::TransferFunction L = tf({2, -2}, {1, 3, 1, 3});
  EXPECT_EQ(ctl::steady_state_error(L, vec({1}), vec({1, 0, 1})), 0.0);
  // A type-1 loop has no model of sin t: the error oscillates forever.
  EXPECT_THROW(ctl::steady_state_error(tf({1}, {1, 2, 0}), vec({1}), vec({1, 0, 1})), ctl::StructureError);
  // A growing reference e^t that the loop does not contain: the error diverges.
  EXPECT_EQ(ctl::steady_state_error(tf({1}, {1, 2, 0}), vec({1}), vec({1, -1})), kInf);
  // R = 1/(s² + 1)² = ((sin t - t cos t)/2): one copy of s² + 1 in the loop leaves a bounded
  // oscillation (no final value); a loop without the mode lets the error grow like t cos t.
  EXPECT_THROW(ctl::steady_state_error(L, vec({1}), vec({1, 0, 2, 0, 1})), ctl::StructureError);
  EXPECT_EQ(ctl::steady_state_error(tf({1}, {1, 2, 0}), vec({1}), vec({1, 0, 2, 0, 1})), kInf);
  // A decaying reference e^{-2t}: the final value 0 whatever the loop.
  EXPECT_EQ(ctl::steady_state_error(tf({1}, {1, 1}), vec({1}), vec({1, 2})), 0.0);
}

TEST(ServoTable101, ArgumentErrors) {
  const ctl::TransferFunction L = tf({1}, {1, 1});
  EXPECT_THROW(ctl::steady_state_error(L, vec({1, 0, 0}), vec({1, 0})), ctl::ValueError);  // improper R
  EXPECT_THROW(ctl::steady_state_error(L, vec({1}), VectorXd()), ctl::DimensionError);
  EXPECT_THROW(ctl::steady_state_error(L, vec({NAN}), vec({1, 0})), ctl::ValueError);
  EXPECT_THROW(ctl::steady_state_error(L, vec({1}), vec({0, 0})), ctl::ValueError);
  ctl::TransferFunction bad = L;
  bad.den = vec({1, NAN});
  EXPECT_THROW(ctl::system_type(bad), ctl::ValueError);
  EXPECT_THROW(ctl::system_type(ctl::tf(vec({1}), vec({1, -1}), 0.1)), ctl::ValueError);
  // Ill-posed loop: L = -(s + 2)/(s + 1) has 1 + L(∞) = 0.
  EXPECT_THROW(ctl::steady_state_error(tf({-1, -2}, {1, 1}), vec({1}), vec({1, 0})), ctl::ValueError);
}

// --- 10-2: the augmented plant ------------------------------------------------------------------

TEST(ServoAugment, HandWrittenMatricesIntegratorAndSinusoid) {
  const ctl::StateSpace P = second_order(2, 1, 1);  // 2/(s² + s + 1)
  const ctl::ServoPlant a = ctl::servo_augment(P, vec({1, 0}));
  MatrixXd Aa(3, 3), Ba(3, 1), Br(3, 1), Ca(1, 3);
  Aa << 0, 1, 0, -1, -1, 0, -2, 0, 0;
  Ba << 0, 1, 0;
  Br << 0, 0, 1;
  Ca << 2, 0, 0;
  EXPECT_EQ(a.A_a, Aa);
  EXPECT_EQ(a.B_a, Ba);
  EXPECT_EQ(a.B_r, Br);
  EXPECT_EQ(a.C_a, Ca);
  EXPECT_EQ(a.D_a, MatrixXd::Zero(1, 1));
  EXPECT_EQ(a.plant_order, 2);
  EXPECT_EQ(a.model_degree, 1);
  EXPECT_EQ(a.model_order, 1);

  // r(s) = 2s² + 2 is normalized to s² + 1: A_r = [0 1; -1 0], b_r = (0 1)ᵀ.
  const ctl::ServoPlant b = ctl::servo_augment(P, vec({2, 0, 2}));
  EXPECT_EQ(b.reference_poly, vec({1, 0, 1}));
  MatrixXd Ab(4, 4), Bb(4, 1), Brb(4, 1);
  Ab << 0, 1, 0, 0, -1, -1, 0, 0, 0, 0, 0, 1, -2, 0, -1, 0;
  Bb << 0, 1, 0, 0;
  Brb << 0, 0, 0, 1;
  EXPECT_EQ(b.A_a, Ab);
  EXPECT_EQ(b.B_a, Bb);
  EXPECT_EQ(b.B_r, Brb);
  EXPECT_EQ(b.model_order, 2);
  // The model states see e: the transfer function from r to ξ₁ (the first model state) with u = 0
  // is 1/r(s) times the error r - y = r, i.e. 1/(s² + 1).
  const ctl::TransferFunction G = ctl::ss2tf(ctl::ss(b.A_a, b.B_r, (MatrixXd(1, 4) << 0, 0, 1, 0).finished(), MatrixXd::Zero(1, 1)));
  for (cd s : {cd(0.3, 0.7), cd(-1.2, 2.0)}) EXPECT_NEAR(std::abs(G(s) - 1.0 / (s * s + 1.0)), 0.0, 1e-12);
}

TEST(ServoAugment, MultiOutputWithFeedthrough) {
  // Two outputs, two inputs, D ≠ 0, r(s) = s: A_a = [A 0; -C 0], B_a = [B; -D], B_r = [0; I].
  MatrixXd A(3, 3), B(3, 2), C(2, 3), D(2, 2);
  A << -1, 1, 0, 0, -2, 1, 0, 0, -3;
  B << 1, 0, 0, 1, 1, 1;
  C << 1, 0, 0, 0, 1, 1;
  D << 0.5, 0, 0, -0.25;
  const ctl::ServoPlant a = ctl::servo_augment(ctl::ss(A, B, C, D), vec({1, 0}));
  MatrixXd Aa = MatrixXd::Zero(5, 5), Ba(5, 2), Br = MatrixXd::Zero(5, 2);
  Aa.topLeftCorner(3, 3) = A;
  Aa.bottomLeftCorner(2, 3) = -C;
  Ba << B, -D;
  Br.bottomRows(2).setIdentity();
  EXPECT_EQ(a.A_a, Aa);
  EXPECT_EQ(a.B_a, Ba);
  EXPECT_EQ(a.B_r, Br);
  EXPECT_EQ(a.D_a, D);
  EXPECT_EQ(a.model_order, 2);
  // With r(s) = s², each output gets [0 1; 0 0] driven into its second state.
  const ctl::ServoPlant b = ctl::servo_augment(ctl::ss(A, B, C, D), vec({1, 0, 0}));
  EXPECT_EQ(b.model_order, 4);
  MatrixXd Mb = MatrixXd::Zero(4, 2);
  Mb(1, 0) = 1;
  Mb(3, 1) = 1;
  EXPECT_EQ(b.B_r.bottomRows(4), Mb);
  EXPECT_EQ(b.A_a.bottomLeftCorner(4, 3), -Mb * C);
  EXPECT_EQ(b.B_a.bottomRows(4), -Mb * D);
  MatrixXd Ma = MatrixXd::Zero(4, 4);
  Ma(0, 1) = 1;
  Ma(2, 3) = 1;
  EXPECT_EQ(b.A_a.bottomRightCorner(4, 4), Ma);
}

TEST(ServoAugment, Errors) {
  const ctl::StateSpace P = second_order(2, 1, 1);
  // The plant zero at s = 0 with an integrator model (the condition of 10-2).
  ctl::StateSpace Pz = P;
  Pz.C << 0, 1;  // s/(s² + s + 1)
  EXPECT_THROW_MESSAGE(ctl::servo_augment(Pz, vec({1, 0})), ctl::StructureError, "s = 0");
  EXPECT_THROW(ctl::servo_place(Pz, vec({1, 0}), vec({-1, -2, -3}).cast<cd>()), ctl::StructureError);
  // (s² + 1)/((s + 1)(s + 2)(s + 3)) cannot follow sin t: the zeros ±j are roots of r(s).
  {
    const ctl::StateSpace Pj = ctl::tf2ss(tf({1, 0, 1}, {1, 6, 11, 6}));
    EXPECT_THROW_MESSAGE(ctl::servo_augment(Pj, vec({1, 0, 1})), ctl::StructureError, "1i");
    EXPECT_NO_THROW(ctl::servo_augment(Pj, vec({1, 0})));  // a step is fine
  }
  // Fewer inputs than outputs.
  {
    ctl::StateSpace P2 = P;
    P2.C = MatrixXd::Identity(2, 2);
    P2.D = MatrixXd::Zero(2, 1);
    EXPECT_THROW(ctl::servo_augment(P2, vec({1, 0})), ctl::StructureError);
  }
  // An unstable mode no input reaches: not stabilizable.
  {
    MatrixXd A(3, 3), B(3, 1), C(1, 3);
    A << 0, 1, 0, -1, -1, 0, 0, 0, 1;
    B << 0, 1, 0;
    C << 2, 0, 1;
    EXPECT_THROW(ctl::servo_augment(ctl::ss(A, B, C, MatrixXd::Zero(1, 1)), vec({1, 0})), ctl::StructureError);
    // The same with a stable uncontrollable mode: stabilizable, so LQR works, but place cannot move it.
    A(2, 2) = -4;
    const ctl::StateSpace Ps = ctl::ss(A, B, C, MatrixXd::Zero(1, 1));
    EXPECT_NO_THROW(ctl::servo_augment(Ps, vec({1, 0})));
    EXPECT_THROW(ctl::servo_place(Ps, vec({1, 0}), vec({-1, -2, -3, -4}).cast<cd>()), ctl::StructureError);
    const ctl::ServoDesign d = ctl::servo_lqr(Ps, vec({1, 0}), MatrixXd::Identity(4, 4), MatrixXd::Identity(1, 1));
    EXPECT_TRUE(ctl::is_stable(d.closed_loop));
  }
  // Sizes and values.
  ctl::StateSpace bad = P;
  bad.B = MatrixXd::Zero(3, 1);
  EXPECT_THROW(ctl::servo_augment(bad, vec({1, 0})), ctl::DimensionError);
  bad = P;
  bad.A(0, 0) = NAN;
  EXPECT_THROW(ctl::servo_augment(bad, vec({1, 0})), ctl::ValueError);
  bad = P;
  bad.D = MatrixXd::Zero(2, 1);
  EXPECT_THROW(ctl::servo_augment(bad, vec({1, 0})), ctl::DimensionError);
  EXPECT_THROW(ctl::servo_augment(P, vec({0, 1, 0})), ctl::ValueError);  // leading zero
  EXPECT_THROW(ctl::servo_augment(P, vec({2})), ctl::ValueError);        // no mode
  EXPECT_THROW(ctl::servo_augment(P, vec({1, NAN})), ctl::ValueError);
  EXPECT_THROW(ctl::servo_augment(P, VectorXd()), ctl::DimensionError);
  bad = P;
  bad.Ts = 0.1;
  EXPECT_THROW(ctl::servo_augment(bad, vec({1, 0})), ctl::ValueError);
  EXPECT_THROW(ctl::servo_place(P, vec({1, 0}), vec({-1, -2}).cast<cd>()), ctl::DimensionError);
  EXPECT_THROW(ctl::servo_place(P, vec({1, 0}), vec({-1, -2, NAN}).cast<cd>()), ctl::ValueError);
  EXPECT_THROW(ctl::servo_lqr(P, vec({1, 0}), MatrixXd::Identity(2, 2), MatrixXd::Identity(1, 1)), ctl::DimensionError);
  EXPECT_THROW(ctl::servo_lqr(P, vec({1, 0}), MatrixXd::Identity(3, 3), MatrixXd::Identity(2, 2)), ctl::DimensionError);
  EXPECT_THROW(ctl::servo_lqr(P, vec({1, 0}), MatrixXd::Identity(3, 3), -MatrixXd::Identity(1, 1)), ctl::Error);
}

// --- servo_place and the steady-state error in simulation (演習10) ---------------------------

struct Reference {
  const char* name;
  VectorXd model;                   // r(s)
  double (*value)(double t);        // y_d(t)
  double second_derivative_bound;   // max |y_d''|, for the hold error of lsim
};

double step3(double) { return 3.0; }
double ramp2(double t) { return 2.0 * t; }
double sine(double t) { return std::sin(t); }

const std::vector<Reference>& references() {
  static const std::vector<Reference> refs{{"step y_d = 3", vec({1, 0}), step3, 0.0},
                                           {"ramp y_d = 2t", vec({1, 0, 0}), ramp2, 0.0},
                                           {"sinusoid y_d = sin t", vec({1, 0, 1}), sine, 1.0}};
  return refs;
}

// Distinct real poles -1, -1.5, ...: the slowest decays like e^{-t}.
VectorXcd chosen_poles(Eigen::Index N) {
  VectorXcd p(N);
  for (Eigen::Index k = 0; k < N; ++k) p(k) = -1.0 - 0.5 * static_cast<double>(k);
  return p;
}

// ∫|h(t)|dt of the impulse response from r to y (first output), by the rectangle rule on a fine
// grid with a 10 % margin: the L1 gain that bounds the effect of the input interpolation error.
double l1_gain(const ctl::StateSpace& cl) {
  ctl::StateSpace y = cl;
  y.C = cl.C.topRows(1);
  y.D = cl.D.topRows(1);
  const VectorXd t = VectorXd::LinSpaced(20001, 0.0, 60.0);
  const ctl::Response h = ctl::impulse(y, t);
  return 1.1 * h.y.cwiseAbs().sum() * (t(1) - t(0));
}

// Simulates e = y_d - y to t = 40 s with lsim (FOH: exact for piecewise-linear y_d) and checks
// that the error over the last 10 s is below the bound derived from the slowest pole σ:
//   transient  100·max|e|·e^{σ·30}  (modal amplification margin 100),
//   hold       2·‖h‖₁·dt²/8·max|y_d''|  (linear interpolation error through the L1 gain),
//   rounding   1e-9·max(1, max|y_d|).
void expect_tracks(const ctl::ServoDesign& d, const Reference& ref, const std::string& what) {
  const double dt = 0.002, t_end = 40.0, t_tail = 30.0;
  const auto N = static_cast<Eigen::Index>(std::lround(t_end / dt)) + 1;
  const VectorXd t = VectorXd::LinSpaced(N, 0.0, t_end);
  VectorXd u(N);
  for (Eigen::Index k = 0; k < N; ++k) u(k) = ref.value(t(k));
  const ctl::Response res = ctl::lsim(d.closed_loop, u, t, {}, ctl::Hold::FOH);
  ASSERT_EQ(res.y.cols(), 2);
  // The second output is e = r - y.
  EXPECT_NEAR((res.y.col(1) - (u - res.y.col(0))).cwiseAbs().maxCoeff(), 0.0, 1e-9 * std::max(1.0, u.cwiseAbs().maxCoeff()));
  double sigma = -kInf;
  for (Eigen::Index i = 0; i < d.poles.size(); ++i) sigma = std::max(sigma, d.poles(i).real());
  ASSERT_LT(sigma, 0.0);
  const double emax = res.y.col(1).cwiseAbs().maxCoeff();
  const double tol = 100.0 * emax * std::exp(sigma * t_tail) + 2.0 * l1_gain(d.closed_loop) * dt * dt / 8.0 * ref.second_derivative_bound +
                     1e-9 * std::max(1.0, u.cwiseAbs().maxCoeff());
  const auto tail = static_cast<Eigen::Index>(std::lround(t_tail / dt));
  const double tail_error = res.y.col(1).tail(N - tail).cwiseAbs().maxCoeff();
  EXPECT_LE(tail_error, tol) << what << ": max|e| over [30, 40] s = " << tail_error << " (peak error " << emax << ")";
  EXPECT_GT(emax, 10.0 * tol) << what << ": the error should be visible during the transient";
}

TEST(ServoPlace, PolesAndZeroErrorStableAndUnstablePlants) {
  // 演習10-1: 2/(s² + s + 1); 演習10-2: the unstable 2/(s² - s + 1).
  for (double a1 : {1.0, -1.0}) {
    const ctl::StateSpace P = second_order(2, a1, 1);
    for (const Reference& ref : references()) {
      const std::string what = std::string(a1 > 0 ? "2/(s²+s+1), " : "2/(s²-s+1), ") + ref.name;
      const Eigen::Index N = 2 + ref.model.size() - 1;
      const VectorXcd p = chosen_poles(N);
      const ctl::ServoDesign d = ctl::servo_place(P, ref.model, p);
      ASSERT_EQ(d.K.rows(), 1);
      ASSERT_EQ(d.K.cols(), N);
      EXPECT_EQ(d.Kx, d.K.leftCols(2));
      EXPECT_EQ(d.Kxi, d.K.rightCols(N - 2));
      EXPECT_LT(ctl_test::charpoly_distance(d.plant.A_a - d.plant.B_a * d.K, p), 1e-10) << what;
      EXPECT_EQ(d.closed_loop.A, d.plant.A_a - d.plant.B_a * d.K);
      EXPECT_LT(ctl_test::charpoly_distance(d.closed_loop.A, d.poles), 1e-10) << what;
      expect_tracks(d, ref, what);
    }
  }
}

TEST(ServoPlace, IntegratorAloneLeavesTheRampErrorOfTable101) {
  // r(s) = s only: a ramp y_d = 2t leaves the constant error 2/K_v. The servo is the unity-feedback
  // loop L = P'(s)·(-K_ξ/s) with the inner loop P' = C(sI - A + BK_x)⁻¹B.
  for (double a1 : {1.0, -1.0}) {
    const ctl::StateSpace P = second_order(2, a1, 1);
    const ctl::ServoDesign d = ctl::servo_place(P, vec({1, 0}), chosen_poles(3));
    const MatrixXd Ai = P.A - P.B * d.Kx;
    const double P0 = (P.C * (-Ai).partialPivLu().solve(P.B))(0, 0);  // P'(0)
    const double Kv = -d.Kxi(0, 0) * P0;
    const ctl::TransferFunction inner = ctl::ss2tf(ctl::ss(Ai, P.B, P.C, P.D));
    const ctl::TransferFunction L = ctl::series(ctl::tf(vec({-d.Kxi(0, 0)}), vec({1, 0})), inner);
    EXPECT_EQ(ctl::system_type(L), 1);
    const double predicted = ctl::steady_state_error(L, vec({2}), vec({1, 0, 0}));
    EXPECT_NEAR(predicted, 2.0 / Kv, 1e-12 * std::abs(2.0 / Kv));
    EXPECT_GT(std::abs(predicted), 0.1);
    // Simulation: the error settles to the constant (FOH is exact for the ramp).
    const VectorXd t = VectorXd::LinSpaced(4001, 0.0, 40.0);
    const ctl::Response res = ctl::lsim(d.closed_loop, 2.0 * t, t, {}, ctl::Hold::FOH);
    const double sigma = d.poles.real().maxCoeff();
    const double tol = 100.0 * res.y.col(1).cwiseAbs().maxCoeff() * std::exp(sigma * 30.0) + 1e-9 * 80.0;
    EXPECT_LE((res.y.col(1).tail(1001).array() - predicted).abs().maxCoeff(), tol);
  }
}

TEST(ServoLqr, OptimalGainTracksTheUnstablePlant) {
  const ctl::StateSpace P = second_order(2, -1, 1);
  for (const Reference& ref : references()) {
    const Eigen::Index N = 2 + ref.model.size() - 1;
    MatrixXd Q = MatrixXd::Identity(N, N);
    Q.bottomRightCorner(N - 2, N - 2) *= 10.0;
    const MatrixXd R = MatrixXd::Identity(1, 1);
    const ctl::ServoDesign d = ctl::servo_lqr(P, ref.model, Q, R);
    ASSERT_TRUE(ctl::is_stable(d.closed_loop)) << ref.name;
    // Optimality (8-17), (8-18): with F = A_a - B_a K, the S of the Lyapunov equation
    // FᵀS + SF + Q + KᵀRK = 0 (solved here by the Kronecker product) gives back K = R⁻¹B_aᵀS.
    const MatrixXd F = d.plant.A_a - d.plant.B_a * d.K;
    const MatrixXd I = MatrixXd::Identity(N, N);
    MatrixXd Kron(N * N, N * N);
    for (Eigen::Index i = 0; i < N; ++i)
      for (Eigen::Index j = 0; j < N; ++j) {
        Kron.block(i * N, j * N, N, N) = F(j, i) * I;
        if (i == j) Kron.block(i * N, j * N, N, N) += F.transpose();
      }
    const MatrixXd rhs = -(Q + d.K.transpose() * R * d.K);
    const VectorXd s = Kron.partialPivLu().solve(Eigen::Map<const VectorXd>(rhs.data(), N * N));
    const MatrixXd S = Eigen::Map<const MatrixXd>(s.data(), N, N);
    EXPECT_LT((d.K - R.inverse() * d.plant.B_a.transpose() * S).norm(), 1e-8 * std::max(1.0, d.K.norm())) << ref.name;
    expect_tracks(d, ref, std::string("LQR, ") + ref.name);
  }
}

}  // namespace
