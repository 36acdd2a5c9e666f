// The capstone (inverted pendulum) runs as a student runs it and its --json is consistent with
// independent computations: the upright linearization from the parameters by hand, the printed
// poles as eigenvalues of A - BK and A - LC (Eigen), the LQR gain as the Riccati solution's
// (S from the Hamiltonian's stable invariant subspace, computed here), and the simulations'
// outcomes (recovered, bounded force, recovery limits ordered as saturation implies).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <nlohmann/json.hpp>
#include <vector>

#include "cart_pole_newton.hpp"
#include "json_values.hpp"
#include "run_program.hpp"

namespace {

using cd = std::complex<double>;
using ctl_test::cvec;
using ctl_test::mat;
using ctl_test::num;
using Eigen::MatrixXd;
const double kPi = std::acos(-1.0);

const nlohmann::json& program() {
  static const nlohmann::json j = ctl_test::run_json("capstone_inverted_pendulum");
  return j;
}

std::vector<cd> eigenvalues(const MatrixXd& M) {
  const Eigen::VectorXcd e = M.eigenvalues();
  return std::vector<cd>(e.data(), e.data() + e.size());
}

void expect_same_set(std::vector<cd> got, std::vector<cd> want, double tol) {
  ASSERT_EQ(got.size(), want.size());
  for (const cd& w : want) {
    auto best = std::min_element(got.begin(), got.end(), [&](cd a, cd b) { return std::abs(a - w) < std::abs(b - w); });
    EXPECT_LT(std::abs(*best - w), tol * std::max(1.0, std::abs(w))) << w;
    got.erase(best);
  }
}

TEST(Capstone, LinearisationMatchesTheHandDerivation) {
  const auto& j = program();
  const double M = num(j["cart_mass"]), m = num(j["pole_mass"]), l = num(j["pole_length"]), b = num(j["friction"]), g = 9.81;
  MatrixXd A = MatrixXd::Zero(4, 4);
  A(0, 2) = A(1, 3) = 1;
  A(2, 1) = -m * g / M;
  A(2, 2) = -b / M;
  A(3, 1) = (M + m) * g / (M * l);
  A(3, 2) = b / (M * l);
  MatrixXd B(4, 1);
  B << 0, 0, 1 / M, -1 / (M * l);
  EXPECT_LT((mat(j["A"]) - A).norm(), 1e-12);
  EXPECT_LT((mat(j["B"]) - B).norm(), 1e-12);
  EXPECT_TRUE(j["controllable"].get<bool>());
  EXPECT_TRUE(j["observable"].get<bool>());
}

TEST(Capstone, PrintedPolesAreTheClosedLoopEigenvalues) {
  const auto& j = program();
  const MatrixXd A = mat(j["A"]), B = mat(j["B"]), K = mat(j["K"]), L = mat(j["L"]);
  MatrixXd C = MatrixXd::Zero(2, 4);
  C(0, 0) = C(1, 1) = 1;
  expect_same_set(cvec(j["regulator_poles"]), eigenvalues(A - B * K), 1e-9);
  expect_same_set(cvec(j["observer_poles"]), eigenvalues(A - L * C), 1e-9);
  for (const cd& p : cvec(j["regulator_poles"])) EXPECT_LT(p.real(), 0.0);
  for (const cd& p : cvec(j["observer_poles"])) EXPECT_LT(p.real(), 0.0);
}

// K = R⁻¹B'S with S from the stable invariant subspace of the Hamiltonian [A -BR⁻¹B'; -Q -A'],
// for the program's stated weights Q = diag(10, 50, 1, 1), R = 1.
TEST(Capstone, LqrGainSolvesTheRiccatiEquation) {
  const auto& j = program();
  const MatrixXd A = mat(j["A"]), B = mat(j["B"]), K = mat(j["K"]);
  MatrixXd H = MatrixXd::Zero(8, 8);
  H.topLeftCorner(4, 4) = A;
  H.topRightCorner(4, 4) = -B * B.transpose();
  H.bottomLeftCorner(4, 4).diagonal() << -10, -50, -1, -1;  // -Q, Q = diag(10, 50, 1, 1)
  H.bottomRightCorner(4, 4) = -A.transpose();
  Eigen::ComplexEigenSolver<MatrixXd> es(H);
  Eigen::MatrixXcd V(8, 4);
  int k = 0;
  for (int i = 0; i < 8; ++i)
    if (es.eigenvalues()[i].real() < 0) V.col(k++) = es.eigenvectors().col(i);
  ASSERT_EQ(k, 4);
  const MatrixXd S = (V.bottomRows(4) * V.topRows(4).inverse()).real();
  EXPECT_LT((K - B.transpose() * S).norm(), 1e-8 * K.norm());
}

TEST(Capstone, SimulationsRecoverAndRespectTheForceLimit) {
  const auto& j = program();
  const double umax = num(j["force_limit"]);
  EXPECT_LE(num(j["balance_max_force"]), umax + 1e-12);
  EXPECT_LT(num(j["balance_final_angle"]), 0.01);
  EXPECT_LT(num(j["balance_final_position"]), 0.05);
  EXPECT_LT(num(j["balance_estimation_error"]), 0.02);
  const double sat = num(j["recovery_angle"]), free = num(j["recovery_angle_unsaturated"]);
  EXPECT_GT(sat, 0.2);  // the balancing run starts at 0.2 rad and recovers
  EXPECT_LE(sat, free + 1e-3);
  EXPECT_LT(free, kPi / 2);
  EXPECT_NEAR(num(j["recovery_angle_deg"]), sat * 180 / kPi, 1e-9);
  EXPECT_GT(num(j["recovery_grid_ok"]), 0);
  EXPECT_LT(num(j["recovery_grid_ok"]), num(j["recovery_grid_total"]));
}

}  // namespace

namespace {

// The swing-up: Ipopt converges, the trajectory respects its bounds and boundary conditions, it
// obeys the cart-pole's equations of motion derived here by Newton (free bodies of cart and pole,
// independent of the program's Lagrangian and of the library): the trapezoidal defect of every
// interval is O(h³); its cost is ∫u² dt of the printed nodes (Simpson's rule); and the simulated
// plant ends upright after the hand-over to the LQR.
Eigen::Vector4d newton_rhs(const nlohmann::json& j, const Eigen::Vector4d& x, double u) {
  const ctl_test::CartPoleData c{num(j["cart_mass"]), num(j["pole_mass"]), num(j["pole_length"]), num(j["friction"])};
  const Eigen::Vector2d a = ctl_test::cart_pole_newton(c, x.head(2), x.tail(2), u);
  return Eigen::Vector4d(x[2], x[3], a[0], a[1]);
}

TEST(Capstone, SwingUpByIpoptAndHandOver) {
  const auto& j = program();
  EXPECT_EQ(j["swingup_status"].get<std::string>(), "solved");
  const double umax = num(j["force_limit"]);
  EXPECT_LE(num(j["swingup_max_force"]), umax * (1 + 1e-6));
  EXPECT_LE(num(j["swingup_max_position"]), 1.5 * (1 + 1e-6));
  EXPECT_GT(num(j["swingup_cost"]), 0.0);
  EXPECT_GT(num(j["swingup_iterations"]), 0);
  EXPECT_DOUBLE_EQ(num(j["swingup_time"]), 2.5);
  const double handover = num(j["swingup_handover_time"]);
  EXPECT_GT(handover, 0.0);
  EXPECT_LE(handover, 2.5 + 1e-9);
  EXPECT_LT(num(j["swingup_final_angle"]), 0.01);
  EXPECT_LT(num(j["swingup_final_position"]), 0.05);

  const std::vector<double> t = ctl_test::vec(j["swingup_t"]), U = ctl_test::vec(j["swingup_U"]);
  const MatrixXd X = mat(j["swingup_X"]);
  ASSERT_EQ(X.rows(), static_cast<Eigen::Index>(t.size()));
  ASSERT_EQ(U.size(), t.size());
  ASSERT_EQ(X.cols(), 4);
  const Eigen::Index N = X.rows() - 1;
  EXPECT_LT((X.row(0) - Eigen::RowVector4d(0, kPi, 0, 0)).norm(), 1e-8);
  EXPECT_LT(X.row(N).norm(), 1e-8);
  EXPECT_NEAR(t.back(), 2.5, 1e-12);
  double worst = 0, scale = 0;
  for (Eigen::Index k = 0; k < N; ++k) {
    const double h = t[k + 1] - t[k];
    const Eigen::Vector4d xk = X.row(k).transpose(), xk1 = X.row(k + 1).transpose();
    const Eigen::Vector4d defect = xk1 - xk - h / 2 * (newton_rhs(j, xk, U[k]) + newton_rhs(j, xk1, U[k + 1]));
    worst = std::max(worst, defect.norm());
    scale = std::max(scale, (xk1 - xk).norm());
  }
  EXPECT_LT(worst, 0.05 * scale) << "the optimal trajectory does not obey the cart-pole's equations of motion";
  ASSERT_EQ(N % 2, 0);
  double J = U[0] * U[0] + U[N] * U[N];
  for (Eigen::Index k = 1; k < N; ++k) J += (k % 2 ? 4.0 : 2.0) * U[k] * U[k];
  J *= (t[1] - t[0]) / 3;
  EXPECT_NEAR(J, num(j["swingup_cost"]), 0.02 * num(j["swingup_cost"]));
}

}  // namespace
