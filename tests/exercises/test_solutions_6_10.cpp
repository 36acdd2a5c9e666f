// The reference solutions of 演習6 .. 演習10 on the lecture's data hold the lecture's numbers:
// closed forms, exact integer arithmetic or a second route computed here with Eigen (never the
// solution's own route through the library). These answers live in solutions/ only (the chapter
// programs walk through them with it), so this file is compiled only when solutions/ is built.
#ifdef CTL_WITH_SOLUTIONS
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <nlohmann/json.hpp>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "answer_checks.hpp"
#include "json_values.hpp"
#include "run_program.hpp"

namespace {

using cd = std::complex<double>;
using ctl_test::ackermann;
using ctl_test::charpoly;
using ctl_test::conv;
using ctl_test::cvec;
using ctl_test::expect_poly;
using ctl_test::expect_same_set;
using ctl_test::expect_tf;
using ctl_test::int_rank;
using ctl_test::krylov;
using ctl_test::mat;
using ctl_test::num;
using ctl_test::polyval;
using ctl_test::quadratic_integral;
using ctl_test::repeated_root;
using ctl_test::ss_value;
using ctl_test::trajectory;
using ctl_test::vec;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using nlohmann::json;
const double kPi = std::acos(-1.0);

// The answered items of a solution program on the lecture's data.
json answered_items(const std::string& program) {
  const json items = ctl_test::run_json(program)["items"];
  for (const auto& [id, item] : items.items()) EXPECT_EQ(item["status"], "answered") << program << " item " << id;
  return items;
}

// --- 演習6 ---------------------------------------------------------------------------------------

// 6-1: G = 1/(s - 0.5), u = r - Ky: T = 1/(s - 0.5 + K) (6-3), the pole 0.5 - K, the unit step
// y = (1 - e^{-(K - 0.5)t})/(K - 0.5) (y = t for K = 0.5) and the error (K - 1.5)/(K - 0.5) (6-4)
// for K > 0.5, none otherwise. Every gain of the lecture's list, the unstable and marginal ones too.
TEST(Ex06Solution, StaticFeedbackClosedForms) {
  const json ex = answered_items("ex06_solution");
  const json& loops = ex["1"]["loops"];
  const std::vector<double> t = vec(ex["1"]["t"]);
  ASSERT_EQ(loops.size(), 8u);
  for (const json& L : loops) {
    const double K = L["K"].get<double>(), a = K - 0.5;
    expect_tf(L["T"], {1}, {1, a});
    expect_same_set(cvec(L["poles"]), {-a}, 1e-12);
    EXPECT_EQ(L["stable"].get<bool>(), K > 0.5) << K;
    const std::vector<double> y = vec(L["y"]), e = vec(L["e"]);
    ASSERT_EQ(y.size(), t.size());
    for (std::size_t k = 0; k < t.size(); ++k) {
      const double want = a == 0.0 ? t[k] : (1.0 - std::exp(-a * t[k])) / a;
      EXPECT_NEAR(y[k], want, 1e-9 * std::max(1.0, std::abs(want))) << "K = " << K << ", t = " << t[k];
      EXPECT_NEAR(e[k], 1.0 - want, 1e-9 * std::max(1.0, std::abs(want))) << "K = " << K << ", t = " << t[k];
    }
    if (K > 0.5)
      EXPECT_NEAR(num(L["steady_state_error"]), (K - 1.5) / a, 1e-12) << K;
    else
      EXPECT_FALSE(std::isfinite(num(L["steady_state_error"]))) << K;
  }
}

// 6-2: P = 1/(s + 1), C = K_P + K_I/s + K_D s: T = (K_D s² + K_P s + K_I)/((1 + K_D)s² + (1 + K_P)s + K_I)
// (without the factor s when K_I = 0); the error is 0 with K_I > 0 (6-9), 1/(1 + K_P) without
// ((6-8); (6-10) with K_P = 0). K_P = K_I cancels the plant pole -1.
TEST(Ex06Solution, PidLoopsClosedForms) {
  const json ex = answered_items("ex06_solution");
  const json& loops = ex["2"]["loops"];
  ASSERT_EQ(loops.size(), 7u);
  for (const json& L : loops) {
    const std::vector<double> g = vec(L["gains"]);
    ASSERT_EQ(g.size(), 3u);
    const double Kp = g[0], Ki = g[1], Kd = g[2];
    if (Ki != 0.0)
      expect_tf(L["T"], {Kd, Kp, Ki}, {1 + Kd, 1 + Kp, Ki});
    else
      expect_tf(L["T"], {Kd, Kp}, {1 + Kd, 1 + Kp});
    EXPECT_TRUE(L["stable"].get<bool>());
    EXPECT_NEAR(num(L["steady_state_error"]), Ki > 0.0 ? 0.0 : 1.0 / (1.0 + Kp), 1e-12) << L["gains"].dump();
    if (Kp == Ki && Kd == 0.0) expect_same_set(cvec(L["poles"]), {-Kp}, 1e-9);  // Kp/(s + Kp) after the cancellation
  }
}

// 6-3: Y/R for (1, 1, 1) is (s² + s + 1)/(2s² + 2s + 1); the tuned gains cancel the plant pole
// (K_P = K_I, K_D = 0): Kp/(s + Kp), rise ln 9/Kp, settling ln 50/Kp, no overshoot, no error.
TEST(Ex06Solution, PidDesign) {
  const json ex = answered_items("ex06_solution");
  expect_tf(ex["3"]["T"], {1, 1, 1}, {2, 2, 1});
  const json& tuned = ex["3"]["tuned"];
  const std::vector<double> g = vec(tuned["gains"]);
  ASSERT_EQ(g.size(), 3u);
  const double Kp = g[0];
  EXPECT_EQ(g[1], Kp);
  EXPECT_EQ(g[2], 0.0);
  expect_same_set(cvec(tuned["poles"]), {-Kp}, 1e-9);
  EXPECT_TRUE(tuned["stable"].get<bool>());
  EXPECT_NEAR(num(tuned["steady_state_error"]), 0.0, 1e-12);
  EXPECT_NEAR(num(tuned["rise_time"]), std::log(9.0) / Kp, 2e-3 * std::log(9.0) / Kp);
  EXPECT_NEAR(num(tuned["settling_time"]), std::log(50.0) / Kp, 2e-3 * std::log(50.0) / Kp);
  EXPECT_LE(num(tuned["settling_time"]), 1.0);  // the lecture data's target
  EXPECT_NEAR(num(tuned["overshoot"]), 0.0, 1e-6);
}

// 6-4: the Bode values of the seven L against L(jω) evaluated here, and the margins in closed form:
// 1/s and 1/(s² + s + 1) cross |L| = 1 at ω = 1 with the phase -90°; (s + 1)/(s² + s + 1) at √2
// with pm = 2 atan √2; 1/(s + 1) never; 1/(s³ + s² + s + 2) where (ω² - 1)(ω⁴ - 3) = 0, at ω = 1
// (L = 1) and 3^(1/4) (margin() reports the latter), never at -180° (L(jω) is real only at 0, 1,
// where it is positive); its closed loop s³ + s² + s + 3 is unstable (roots computed here).
TEST(Ex06Solution, BodeValuesAndMargins) {
  const json ex = answered_items("ex06_solution");
  const json& sys = ex["4"]["systems"];
  const std::vector<double> w = vec(ex["4"]["w"]);
  ASSERT_EQ(sys.size(), 7u);
  const double deg = 180.0 / kPi;
  for (const json& L : sys) {
    const std::vector<double> n = vec(L["num"]), d = vec(L["den"]), mag = vec(L["mag_db"]), ph = vec(L["phase_deg"]);
    ASSERT_EQ(mag.size(), w.size());
    for (std::size_t k = 0; k < w.size(); ++k) {
      const cd g = polyval(n, cd(0.0, w[k])) / polyval(d, cd(0.0, w[k]));
      EXPECT_NEAR(mag[k], 20.0 * std::log10(std::abs(g)), 1e-9) << L.dump();
      const double diff = ph[k] - std::arg(g) * deg;
      EXPECT_NEAR(diff - 360.0 * std::round(diff / 360.0), 0.0, 1e-9) << L.dump();
    }
    // proper: deg num <= deg den (the JSON may pad num with leading zeros to the length of den)
    const auto degree = [](const std::vector<double>& p) {
      std::size_t k = 0;
      while (k + 1 < p.size() && p[k] == 0.0) ++k;
      return p.size() - 1 - k;
    };
    EXPECT_EQ(L["proper"].get<bool>(), degree(n) <= degree(d)) << L.dump();
  }
  const auto margins = [&](std::size_t k) { return sys[k]["margins"]; };
  const auto all = [&](std::size_t k) { return sys[k]["all_margins"]; };
  // 1/s
  EXPECT_NEAR(num(margins(0)["pm"]), 90.0, 1e-9);
  EXPECT_NEAR(num(margins(0)["wcp"]), 1.0, 1e-12);
  EXPECT_FALSE(std::isfinite(num(margins(0)["gm"])));
  EXPECT_TRUE(all(0)["closed_loop_stable"].get<bool>());
  // 1/(s + 1): |L| < 1 for every ω > 0, the phase above -90°
  EXPECT_FALSE(std::isfinite(num(margins(2)["pm"])));
  EXPECT_FALSE(std::isfinite(num(margins(2)["gm"])));
  EXPECT_TRUE(vec(all(2)["pm_frequencies"]).empty());
  // 1/(s² + s + 1): (1 - ω²)² + ω² = 1 at ω = 1
  EXPECT_NEAR(num(margins(4)["pm"]), 90.0, 1e-9);
  EXPECT_NEAR(num(margins(4)["wcp"]), 1.0, 1e-12);
  EXPECT_FALSE(std::isfinite(num(margins(4)["gm"])));
  // (s + 1)/(s² + s + 1)
  EXPECT_NEAR(num(margins(5)["wcp"]), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(num(margins(5)["pm"]), 2.0 * std::atan(std::sqrt(2.0)) * deg, 1e-9);
  // 1/(s³ + s² + s + 2)
  const std::vector<double> wcp = vec(all(6)["pm_frequencies"]), pm = vec(all(6)["phase_margins"]);
  ASSERT_EQ(wcp.size(), 2u);
  ASSERT_EQ(pm.size(), 2u);
  EXPECT_NEAR(wcp[0], 1.0, 1e-12);
  EXPECT_NEAR(wcp[1], std::pow(3.0, 0.25), 1e-12);
  double pm2 = 180.0 + std::arg(1.0 / polyval({1, 1, 1, 2}, cd(0.0, wcp[1]))) * deg;
  if (pm2 > 180.0) pm2 -= 360.0;
  EXPECT_NEAR(std::abs(pm[0]), 180.0, 1e-9);
  EXPECT_NEAR(pm[1], pm2, 1e-9);
  EXPECT_TRUE(vec(all(6)["gm_frequencies"]).empty());
  EXPECT_NEAR(num(margins(6)["pm"]), pm2, 1e-9);
  EXPECT_NEAR(num(margins(6)["wcp"]), std::pow(3.0, 0.25), 1e-12);
  Eigen::Matrix3d companion;
  companion << -1, -1, -3, 1, 0, 0, 0, 1, 0;  // s³ + s² + s + 3
  EXPECT_EQ((companion.eigenvalues().real().array() > 0.0).count(), 2);
  EXPECT_FALSE(all(6)["closed_loop_stable"].get<bool>());
}

double max_abs(const MatrixXd& M) { return M.cwiseAbs().maxCoeff(); }

// --- 演習7 ---------------------------------------------------------------------------------------

// The matrix of 演習7 and its b1 = e1, b2 = e3, c1 = e2ᵀ, c2 = e1ᵀ.
MatrixXd ex07_A() {
  MatrixXd A(4, 4);
  A << 0, 1, 3, -1, 0, -1, -2, 2, -1, 0, -2, -1, -1, 0, -3, 0;
  return A;
}

// 1., 2.: the Krylov matrices and their exact ranks (integer arithmetic); 3.: each transfer function
// against c(sI - A)⁻¹b, the order of its minimal part the rank of the Hankel matrix obsv·ctrb (the
// dimension of the controllable and observable part); 4.: |sI - A| = (s - 1)(s + 1)²(s + 2).
TEST(Ex07Solution, RanksTransferFunctionsAndPoles) {
  const json ex = answered_items("ex07_solution");
  const MatrixXd A = ex07_A(), I = MatrixXd::Identity(4, 4);
  const std::vector<MatrixXd> b{I.col(0), I.col(2)}, c{I.row(1), I.row(0)};
  for (std::size_t k = 0; k < 2; ++k) {
    const MatrixXd C = krylov(A, b[k]), O = krylov(A.transpose(), c[k].transpose()).transpose();
    const json& pc = ex["1"]["pairs"][k];
    const json& po = ex["2"]["pairs"][k];
    EXPECT_EQ(mat(pc["matrix"]), C) << k;
    EXPECT_EQ(pc["rank"].get<int>(), int_rank(C)) << k;
    EXPECT_EQ(pc["controllable"].get<bool>(), int_rank(C) == 4) << k;
    EXPECT_EQ(mat(po["matrix"]), O) << k;
    EXPECT_EQ(po["rank"].get<int>(), int_rank(O)) << k;
    EXPECT_EQ(po["observable"].get<bool>(), int_rank(O) == 4) << k;
  }
  // (A, b1) and (c1, A) have rank 2: the lecture's pairs are not all controllable or observable
  EXPECT_FALSE(ex["1"]["pairs"][0]["controllable"].get<bool>());
  EXPECT_TRUE(ex["1"]["pairs"][1]["controllable"].get<bool>());
  EXPECT_FALSE(ex["2"]["pairs"][0]["observable"].get<bool>());
  EXPECT_TRUE(ex["2"]["pairs"][1]["observable"].get<bool>());
  for (std::size_t i = 0; i < 2; ++i)
    for (std::size_t j = 0; j < 2; ++j) {
      const json& p = ex["3"]["pairs"][2 * i + j];
      const std::string what = "(c" + std::to_string(i + 1) + ", A, b" + std::to_string(j + 1) + ")";
      for (cd s : {cd(0.3, 0.9), cd(-1.4, 2.2), cd(3.0, 0.1)}) {
        const cd g = ss_value(A, b[j], c[i], 0.0, s);
        for (const char* form : {"raw", "minimal"}) {
          const cd got = polyval(vec(p[form]["num"]), s) / polyval(vec(p[form]["den"]), s);
          EXPECT_NEAR(std::abs(got - g), 0.0, 1e-7 * std::max(1.0, std::abs(g))) << what << " " << form;
        }
      }
      const MatrixXd hankel = krylov(A.transpose(), c[i].transpose()).transpose() * krylov(A, b[j]);
      EXPECT_EQ(vec(p["raw"]["den"]).size(), 5u) << what;
      EXPECT_EQ(vec(p["minimal"]["den"]).size(), static_cast<std::size_t>(int_rank(hankel) + 1)) << what;
      const json& q = ex["4"]["pairs"][2 * i + j];
      const std::vector<double> charpoly = vec(q["charpoly"]);
      ASSERT_EQ(charpoly.size(), 5u);
      for (double s : {-3.0, 0.5, 2.0}) EXPECT_NEAR(polyval(charpoly, s).real(), (s * I - A).determinant(), 1e-9) << what;
      expect_same_set(cvec(q["from_A"]), {1.0, -1.0, -1.0, -2.0}, 1e-7);  // the double root -1 splits by about 1e-8
      // ii) the poles of the minimal part: the roots of its denominator, a subset of those of A
      const std::vector<double> den = vec(p["minimal"]["den"]);
      const std::vector<cd> poles = cvec(q["from_tf"]);
      ASSERT_EQ(poles.size(), den.size() - 1) << what;
      for (const cd& z : poles) {
        EXPECT_LT(std::abs(polyval(den, z)), 1e-7 * std::max(1.0, std::abs(den[0]))) << what << " " << z;
        EXPECT_LT(std::abs((z * Eigen::Matrix4cd::Identity() - A.cast<cd>()).determinant()), 1e-6) << what << " " << z;
      }
    }
}

// --- 演習8 ---------------------------------------------------------------------------------------

// 8-1: |sI - A| = (s + 1)(s² + 9); cA = -c, so y = e^{-t}y(0) and G(s) = 1/(s + 1): from x(0) =
// (1, 0, 0) y = 9e^{-t}, from (0, 1, 0) y = 0; the step gives y = 1 - e^{-t} and
// X₁ = 1/(s(s + 1)(s² + 9)) = 1/9·1/s - 1/10·1/(s + 1) - (s/90 + 1/10)/(s² + 9); u = 5 sin t gives
// y = 2.5(sin t - cos t + e^{-t}). The states against e^{At} (the sine through the exosystem).
TEST(Ex08Solution, PolesAndResponsesOfTheUndampedSystem) {
  const json j = answered_items("ex08_solution")["1"];
  MatrixXd A(3, 3);
  A << 0, 1, 0, 0, 0, 1, -9, -9, -1;
  const Eigen::Vector3d b(0, 0, 1);
  const std::vector<double> p = charpoly(A);
  expect_poly(p, {1, 1, 9, 9}, 1e-14, "Faddeev-LeVerrier");
  expect_poly(vec(j["charpoly"]), p, 1e-13, "|sI - A|");
  expect_same_set(cvec(j["poles"]), {-1.0, cd(0, 3), cd(0, -3)}, 1e-12);
  MatrixXd Ab = MatrixXd::Zero(5, 5);  // [x; sin t; cos t] for u = 5 sin t
  Ab.topLeftCorner(3, 3) = A;
  Ab.block(0, 3, 3, 1) = 5.0 * b;
  Ab(3, 4) = 1.0;
  Ab(4, 3) = -1.0;
  VectorXd z0 = VectorXd::Zero(5);
  z0(4) = 1.0;
  const std::vector<double> t = vec(j["t"]);
  ASSERT_EQ(t, (std::vector<double>{1, 2, 5, 10}));
  ASSERT_EQ(j["initial"].size(), 2u);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double s = t[i];
    const MatrixXd E = (A * s).exp();
    for (std::size_t k = 0; k < 2; ++k) {
      const MatrixXd x = mat(j["initial"][k]["x"]);
      EXPECT_LT(max_abs(x.row(static_cast<Eigen::Index>(i)).transpose() - E.col(static_cast<Eigen::Index>(k))), 1e-10) << s;
    }
    EXPECT_NEAR(vec(j["initial"][0]["y"])[i], 9.0 * std::exp(-s), 1e-10);
    EXPECT_NEAR(vec(j["initial"][1]["y"])[i], 0.0, 1e-10);
    EXPECT_NEAR(vec(j["step"]["y"])[i], 1.0 - std::exp(-s), 1e-10);
    EXPECT_NEAR(mat(j["step"]["x"])(static_cast<Eigen::Index>(i), 0),
                1.0 / 9 - std::exp(-s) / 10 - std::cos(3 * s) / 90 - std::sin(3 * s) / 30, 1e-10);
    EXPECT_NEAR(vec(j["sine"]["y"])[i], 2.5 * (std::sin(s) - std::cos(s) + std::exp(-s)), 1e-5);
    EXPECT_LT(max_abs(mat(j["sine"]["x"]).row(static_cast<Eigen::Index>(i)).transpose() - ((Ab * s).exp() * z0).head(3)), 1e-5);
  }
}

// The system of 演習8-2 (= 演習7 with b = e3, c = e1) and x(0) = (1, 0, 1, 0), which excites the
// unstable mode e^t (its left eigenvector w = (0 0 1 -1): wA = w, wx(0) = 1).
MatrixXd ex08_A() { return ex07_A(); }
const Eigen::Vector4d kB4(0, 0, 1, 0);
const Eigen::Vector4d kX0(1, 0, 1, 0);

// 8-2, 8-3: the single-input gain is unique, |sI - (A - bK)| = (s - p)⁴ decides it and Ackermann's
// formula written out gives it; the regulated response e^{(A - bK)t}x0 on the grid 0 .. 15 s,
// dt = 0.005 (x, y = x₁ and u = -Kx at the sample times, the peaks); poles at -3 need more input.
TEST(Ex08Solution, PolePlacementAndRegulatedResponses) {
  const json ex = answered_items("ex08_solution");
  const MatrixXd A = ex08_A();
  const Eigen::RowVector4d w(0, 0, 1, -1);
  ASSERT_EQ(max_abs(w * A - w), 0.0);
  ASSERT_EQ(w.dot(kX0), 1.0);
  const std::vector<double> times = vec(ex["3"]["t"]);
  std::vector<double> peak_u;
  for (std::size_t k = 0; k < 2; ++k) {
    const double pole = k == 0 ? -1.0 : -3.0;
    const json& g = ex["2"]["gains"][k];
    const MatrixXd K = mat(g["K"]);
    ASSERT_EQ(K.rows(), 1);
    ASSERT_EQ(K.cols(), 4);
    const std::vector<double> want = repeated_root(pole, 4);
    expect_poly(charpoly(A - kB4 * K), want, 1e-10, "eig(A - bK) of the gain");
    expect_poly(vec(g["charpoly"]), want, 1e-10, "the printed |sI - (A - bK)|");
    EXPECT_LT(max_abs(K - ackermann(A, kB4, {pole, pole, pole, pole})), 1e-9 * max_abs(K)) << pole;
    const json& run = ex["3"]["runs"][k];
    const MatrixXd F = A - kB4 * K;
    double pu = 0.0, py = 0.0;
    for (const VectorXd& x : trajectory(F, kX0, 15.0, 0.005)) {
      pu = std::max(pu, std::abs((K * x)(0)));
      py = std::max(py, std::abs(x(0)));
    }
    EXPECT_NEAR(num(run["peak_u"]), pu, 1e-9 * pu) << pole;
    EXPECT_NEAR(num(run["peak_y"]), py, 1e-9) << pole;
    EXPECT_GE(pu, std::abs((K * kX0)(0)) - 1e-12);  // |u(0)| = |K x0|
    for (std::size_t i = 0; i < times.size(); ++i) {
      const VectorXd x = (F * times[i]).exp() * kX0;
      const auto row = static_cast<Eigen::Index>(i);
      EXPECT_LT(max_abs(mat(run["x"]).row(row).transpose() - x), 1e-9 * std::max(1.0, x.norm())) << pole;
      EXPECT_NEAR(vec(run["y"])[i], x(0), 1e-9) << pole;
      EXPECT_NEAR(vec(run["u"])[i], -(K * x)(0), 1e-9 * std::max(1.0, pu)) << pole;
    }
    peak_u.push_back(pu);
  }
  EXPECT_GT(peak_u[1], peak_u[0]);
}

// 8-4 .. 8-6: P solves (8-18) (relative residual), is symmetric positive definite, K = b'P/r (8-17);
// the closed-loop poles are the eigenvalues of A - bK and stable; J = x0'Px0 (8-19) equals ∫x'(Q +
// K'rK)x dt by a Lyapunov equation; the peaks of the initial responses on 0 .. 15 s. r = 1000 (input
// expensive) needs the least input and lets the states move most, Q = 1000 I the reverse.
TEST(Ex08Solution, OptimalRegulatorsForThreeWeightings) {
  const json ex = answered_items("ex08_solution");
  const MatrixXd A = ex08_A();
  ASSERT_EQ(ex["4"]["designs"].size(), 3u);
  std::vector<double> peak_u, state_energy, input_energy;
  for (std::size_t k = 0; k < 3; ++k) {
    const json& d = ex["4"]["designs"][k];
    const MatrixXd Q = num(d["q"]) * MatrixXd::Identity(4, 4);
    const double r = num(d["r"]);
    const MatrixXd P = mat(d["P"]), K = mat(d["K"]);
    const MatrixXd res = P * A + A.transpose() * P - P * kB4 * kB4.transpose() * P / r + Q;
    EXPECT_LT(res.norm() / (Q.norm() + 2.0 * A.norm() * P.norm() + P.norm() * P.norm() / r), 1e-13) << k;
    EXPECT_LT(max_abs(P - P.transpose()), 1e-12 * P.norm()) << k;
    EXPECT_EQ(Eigen::LLT<MatrixXd>(P).info(), Eigen::Success) << k << ": P positive definite";
    EXPECT_LT(max_abs(K - kB4.transpose() * P / r), 1e-12 * std::max(1.0, max_abs(K))) << k;
    const MatrixXd F = A - kB4 * K;
    const Eigen::VectorXcd eig = F.eigenvalues();
    std::vector<cd> want(eig.data(), eig.data() + eig.size());
    for (const cd& z : want) EXPECT_LT(z.real(), 0.0) << k;
    EXPECT_EQ(num(ex["5"]["designs"][k]["q"]), num(d["q"]));
    expect_same_set(cvec(ex["5"]["designs"][k]["poles"]), want, 1e-8 * std::max(1.0, std::abs(want[0])));
    const double J = kX0.dot(P * kX0);
    EXPECT_NEAR(J, quadratic_integral(F, Q + K.transpose() * K * r, kX0), 1e-10 * J) << k;
    const json& run = ex["6"]["runs"][k];
    double pu = 0.0;
    for (const VectorXd& x : trajectory(F, kX0, 15.0, 0.005)) pu = std::max(pu, std::abs((K * x)(0)));
    EXPECT_NEAR(num(run["peak_u"]), pu, 1e-9 * pu) << k;
    peak_u.push_back(pu);
    state_energy.push_back(quadratic_integral(F, MatrixXd::Identity(4, 4), kX0));
    input_energy.push_back(quadratic_integral(F, K.transpose() * K, kX0));
  }
  EXPECT_LT(peak_u[1], peak_u[0]);
  EXPECT_GT(peak_u[2], peak_u[0]);
  EXPECT_LT(input_energy[1], input_energy[0]);
  EXPECT_GT(input_energy[2], input_energy[0]);
  EXPECT_GT(state_energy[1], state_energy[0]);
  EXPECT_LT(state_energy[2], state_energy[0]);
}

// --- 演習9 ---------------------------------------------------------------------------------------

// 9-1 on the system of 演習8-2 (x(0) = (1, 0, 1, 0), x̂(0) = 0): |sI - (A - Lc)| = (s + 1)⁴ and
// (s + 3)⁴ by Faddeev-LeVerrier, e(t) = e^{(A - Lc)t}e(0) at t = 1, 2, 5, 10 (about 5.1, 8.2, 3.5, 0.14
// with poles -1 and 3.4, 0.17, 1.3e-3, 3.8e-9 with -3: the error dies out, far faster with -3).
TEST(Ex09Solution, ObserverGainsAndEstimationErrors) {
  const json ex = answered_items("ex09_solution");
  const MatrixXd A = ex08_A();
  const Eigen::RowVector4d c(1, 0, 0, 0);
  const std::vector<double> t = vec(ex["2"]["t"]);
  ASSERT_EQ(t, (std::vector<double>{1, 2, 5, 10}));
  std::vector<std::vector<double>> norms;
  for (std::size_t k = 0; k < 2; ++k) {
    const double pole = k == 0 ? -1.0 : -3.0;
    const json& g = ex["1"]["gains"][k];
    const MatrixXd L = mat(g["L"]);
    ASSERT_EQ(L.rows(), 4);
    ASSERT_EQ(L.cols(), 1);
    expect_poly(charpoly(A - L * c), repeated_root(pole, 4), 1e-8, "|sI - (A - Lc)| of the gain");
    expect_poly(vec(g["charpoly"]), repeated_root(pole, 4), 1e-8, "the printed |sI - (A - Lc)|");
    const json& run = ex["2"]["runs"][k];
    const MatrixXd F = A - L * c;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const VectorXd e = (F * t[i]).exp() * kX0;
      EXPECT_LT(max_abs(mat(run["e"]).row(static_cast<Eigen::Index>(i)).transpose() - e), 1e-9 * std::max(1.0, e.norm())) << pole;
      EXPECT_NEAR(vec(run["error_norm"])[i], e.norm(), 1e-9 * std::max(1.0, e.norm())) << pole;
    }
    norms.push_back(vec(run["error_norm"]));
  }
  EXPECT_LT(norms[0][3], 0.05 * norms[0][1]);
  EXPECT_LT(norms[1][3], 1e-8);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_LT(norms[1][i], norms[0][i]) << i;
}

// 9-2: every pairing of the regulator poles (-1, -3, the gain of 演習8-2 by Ackermann's formula) and
// the observer poles (the L of 9-1): the loop (9-15) [A, -bK; Lc, A - bK - Lc] from (x(0), 0) on
// 0 .. 30 s (dt = 0.005), its peaks and samples, and |sI - (9-15)| = (s - p_K)⁴(s - p_L)⁴ (9-16).
// The faster observer recovers from x̂(0) = 0 sooner; swapping the poles of K and L gives the same
// output feedback, hence the same y.
TEST(Ex09Solution, ObserverBasedRegulators) {
  const json ex = answered_items("ex09_solution");
  const MatrixXd A = ex08_A();
  const Eigen::RowVector4d c(1, 0, 0, 0);
  const json& runs = ex["3"]["runs"];
  ASSERT_EQ(runs.size(), 4u);
  const std::vector<double> times = vec(ex["3"]["t"]);
  std::vector<double> peak_y;
  for (std::size_t i = 0; i < 2; ++i)
    for (std::size_t j = 0; j < 2; ++j) {
      const double pk = i == 0 ? -1.0 : -3.0, pl = j == 0 ? -1.0 : -3.0;
      const MatrixXd K = ackermann(A, kB4, {pk, pk, pk, pk}), L = mat(ex["1"]["gains"][j]["L"]);
      MatrixXd M(8, 8);
      M << A, -kB4 * K, L * c, A - kB4 * K - L * c;
      VectorXd z0 = VectorXd::Zero(8);
      z0.head(4) = kX0;
      double py = 0.0, pu = 0.0;
      for (const VectorXd& z : trajectory(M, z0, 30.0, 0.005)) {
        py = std::max(py, std::abs(z(0)));
        pu = std::max(pu, std::abs((K * z.tail(4))(0)));
      }
      const json& run = runs[2 * i + j];
      const std::string what = "K poles " + std::to_string(pk) + ", L poles " + std::to_string(pl);
      EXPECT_NEAR(num(run["peak_y"]), py, 1e-9 * py) << what;
      EXPECT_NEAR(num(run["peak_u"]), pu, 1e-9 * pu) << what;
      for (std::size_t k = 0; k < times.size(); ++k) {
        const VectorXd z = (M * times[k]).exp() * z0;
        EXPECT_LT(max_abs(mat(run["x"]).row(static_cast<Eigen::Index>(k)).transpose() - z), 1e-8 * std::max(1.0, z.norm())) << what;
      }
      expect_poly(vec(run["charpoly"]), conv(repeated_root(pk, 4), repeated_root(pl, 4)), 1e-8, what + ": (9-16)");
      peak_y.push_back(py);
    }
  EXPECT_LT(peak_y[1], peak_y[0]);                 // K at -1: the observer at -3 beats the one at -1
  EXPECT_NEAR(peak_y[1], peak_y[2], 1e-9 * peak_y[1]);  // (K -1, L -3) and (K -3, L -1): the same C(s)
}

// 9-4 for the system of 演習8-2 with Q = I, R = 1: P solves (9-20) (relative residual), is positive
// definite, L = Pc'/r (9-19), and A - Lc is stable with the stated poles.
TEST(Ex09Solution, KalmanFilterOfTheSystem) {
  const json j = answered_items("ex09_solution")["4"];
  const MatrixXd A = ex08_A(), P = mat(j["P"]), L = mat(j["L"]);
  const Eigen::RowVector4d c(1, 0, 0, 0);
  ASSERT_EQ(P.rows(), 4);
  const MatrixXd res = P * A.transpose() + A * P - P * c.transpose() * c * P + MatrixXd::Identity(4, 4);
  EXPECT_LT(res.norm() / (1.0 + 2.0 * A.norm() * P.norm() + P.norm() * P.norm()), 1e-13);
  EXPECT_LT(max_abs(P - P.transpose()), 1e-12 * P.norm());
  EXPECT_EQ(Eigen::LLT<MatrixXd>(P).info(), Eigen::Success);
  EXPECT_LT(max_abs(L - P * c.transpose()), 1e-12 * std::max(1.0, max_abs(L)));
  const Eigen::VectorXcd eig = (A - L * c).eigenvalues();
  std::vector<cd> want(eig.data(), eig.data() + eig.size());
  for (const cd& z : want) EXPECT_LT(z.real(), 0.0);
  expect_same_set(cvec(j["poles"]), want, 1e-9);
}

// --- 演習10 --------------------------------------------------------------------------------------

// The plant 2/(s² + a₁s + 1) in the controllable canonical form (tf2ss, (7-7)) augmented by r(s)
// for one output, built here by hand: z' = [A 0; -b_r C A_r] z + [B; 0] u + [0; b_r] r.
struct Augmented {
  MatrixXd A, B, Br, C;
};
Augmented augment(double a1, const std::vector<double>& r) {
  const auto q = static_cast<Eigen::Index>(r.size()) - 1;
  Augmented g;
  g.A = MatrixXd::Zero(2 + q, 2 + q);
  g.A(0, 1) = 1;
  g.A(1, 0) = -1;
  g.A(1, 1) = -a1;
  for (Eigen::Index i = 0; i + 1 < q; ++i) g.A(2 + i, 3 + i) = 1;
  for (Eigen::Index i = 0; i < q; ++i) g.A(1 + q, 2 + i) = -r[static_cast<std::size_t>(q - i)];
  g.A(1 + q, 0) = -2;  // -b_r·C with C = (2 0)
  g.B = MatrixXd::Zero(2 + q, 1);
  g.B(1, 0) = 1;
  g.Br = MatrixXd::Zero(2 + q, 1);
  g.Br(1 + q, 0) = 1;
  g.C = MatrixXd::Zero(1, 2 + q);
  g.C(0, 0) = 2;
  return g;
}

// E(s)/R(s) = 1 - C(sI - F)⁻¹B_r of the closed loop.
cd error_tf(const Augmented& g, const MatrixXd& F, cd s) { return 1.0 - ss_value(F, g.Br, g.C, 0.0, s); }

// d/ds E(s) at s = 0: C(sI - F)⁻²B_r at 0 = C F⁻² B_r.
double error_slope_at_0(const Augmented& g, const MatrixXd& F) {
  const Eigen::PartialPivLU<MatrixXd> lu = F.partialPivLu();
  return (g.C * lu.solve(lu.solve(g.Br)))(0, 0);
}

// sup_ω |T(jω)| of y/r on a log grid, with a 10 % margin.
double peak_gain(const Augmented& g, const MatrixXd& F) {
  double peak = 0.0;
  for (int k = 0; k <= 400; ++k) peak = std::max(peak, std::abs(1.0 - error_tf(g, F, cd(0, std::pow(10.0, -3.0 + 0.015 * k)))));
  return 1.1 * peak;
}

// The lecture's references y_d = 3, 2t, sin t with their internal models s, s², s² + 1.
const std::vector<std::vector<double>> kModels{{1, 0}, {1, 0, 0}, {1, 0, 1}};

// The steady-state error of the design F driven by reference k from E(s)/R(s): 3E(0); 2E'(0) when
// E(0) = 0 (+∞ otherwise); |E(j)| the amplitude for sin t (lim Im(E(j)e^{jt}) oscillates).
double steady_state_error(const Augmented& g, const MatrixXd& F, std::size_t k) {
  const cd E0 = error_tf(g, F, 0.0);
  if (k == 0) return 3.0 * E0.real();
  if (k == 1) return std::abs(E0) > 1e-9 ? INFINITY : 2.0 * error_slope_at_0(g, F);
  return std::abs(error_tf(g, F, cd(0, 1)));
}

// y_d(t) of reference k at t_end = 20 s: e(20) of design F recomputed from E(s): the step 3E(0) and
// the ramp 2E'(0) (when finite) are reached within e^{-2·15}; sin t leaves Im(E(j)e^{20j}).
double final_error(const Augmented& g, const MatrixXd& F, std::size_t k) {
  return k == 2 ? (error_tf(g, F, cd(0, 1)) * std::exp(cd(0, 20.0))).imag() : steady_state_error(g, F, k);
}

// 演習10 on the lecture's data (plants 2/(s² ± s + 1), poles -2, -3, -4 (, -5), 20 s with dt = 1 ms):
// the internal models; each gain places its poles on the augmented plant built here; each design
// driven by its own reference leaves no error (the internal model), and driven by every reference
// the steady-state error of table 10-1 and (10-7): the integrator alone leaves 2/K_v for the ramp
// and |E(j)| for sin t. Tolerance: the slowest pole -2 decays to e^{-2·15} times a modal amplitude
// below 1e4 at the tail; the first-order hold of sin t errs by dt²/8·(1 + sup|T|) through the loop.
TEST(Ex10Solution, ServoDesignsAndTheirErrors) {
  const json ex = answered_items("ex10_solution");
  ASSERT_EQ(ex["1"]["models"].size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(vec(ex["1"]["models"][k]["model"]), kModels[k]) << k;
  ASSERT_EQ(ex["2"]["designs"].size(), 6u);
  ASSERT_EQ(ex["3"]["runs"].size(), 6u);
  ASSERT_EQ(ex["4"]["runs"].size(), 18u);
  const double dt = 1e-3, settled = 1e4 * std::exp(-2.0 * 15.0) + 1e-9 * 40.0;
  for (std::size_t i = 0; i < 2; ++i) {
    const double a1 = i == 0 ? 1.0 : -1.0;
    for (std::size_t j = 0; j < 3; ++j) {
      const json& d = ex["2"]["designs"][3 * i + j];
      const Augmented g = augment(a1, kModels[j]);
      const MatrixXd K = mat(d["K"]);
      ASSERT_EQ(K.cols(), g.A.rows()) << i << " " << j;
      const MatrixXd F = g.A - g.B * K;
      // the stated poles -2, -3, ... are the eigenvalues of A_a - B_a K
      std::vector<cd> want;
      for (Eigen::Index m = 0; m < F.rows(); ++m) want.push_back(-2.0 - static_cast<double>(m));
      expect_same_set(cvec(d["poles"]), want, 1e-6);
      const Eigen::VectorXcd eig = F.eigenvalues();
      expect_same_set(std::vector<cd>(eig.data(), eig.data() + eig.size()), want, 1e-6);
      const double hold = 2.0 * dt * dt / 8.0 * (1.0 + peak_gain(g, F));
      // item 3: its own reference, no error left
      const json& own = ex["3"]["runs"][3 * i + j];
      EXPECT_NEAR(steady_state_error(g, F, j), 0.0, 1e-8) << i << " " << j;
      EXPECT_NEAR(num(own["final_error"]), final_error(g, F, j), settled + (j == 2 ? hold : 0.0)) << i << " " << j;
      EXPECT_LE(num(own["tail_error"]), settled + (j == 2 ? hold : 0.0)) << i << " " << j;
      // item 4: every reference
      for (std::size_t k = 0; k < 3; ++k) {
        const json& run = ex["4"]["runs"][9 * i + 3 * j + k];
        const std::string what = "plant " + std::to_string(i + 1) + ", design " + std::to_string(j) + ", reference " + std::to_string(k);
        EXPECT_EQ(run["design"].get<int>(), static_cast<int>(j)) << what;
        EXPECT_EQ(run["reference"].get<int>(), static_cast<int>(k)) << what;
        const double want_e = steady_state_error(g, F, k), got_e = num(run["steady_state_error"]);
        if (std::isinf(want_e)) {
          EXPECT_FALSE(std::isfinite(got_e)) << what;
          continue;
        }
        EXPECT_NEAR(got_e, want_e, 1e-9 * std::max(1.0, std::abs(want_e))) << what;
        const double tol = settled + (k == 2 ? hold : 0.0);
        EXPECT_NEAR(num(run["final_error"]), final_error(g, F, k), tol) << what;
        EXPECT_NEAR(num(run["tail_error"]), std::abs(want_e), tol + (k == 2 ? 1e-3 * std::abs(want_e) : 0.0)) << what;
      }
    }
    // the integrator-only design on the ramp: e(∞) = 2/K_v, K_v = -K_ξ·P'(0), P'(0) = C(-(A - BK_x))⁻¹B (type 1)
    const Augmented g = augment(a1, kModels[0]);
    const MatrixXd K = mat(ex["2"]["designs"][3 * i]["K"]);
    const MatrixXd Ai = g.A.topLeftCorner(2, 2) - g.B.topRows(2) * K.leftCols(2);
    const double P0 = (g.C.leftCols(2) * (-Ai).partialPivLu().solve(g.B.topRows(2)))(0, 0);
    const double e_ramp = 2.0 / (-K(0, 2) * P0);
    EXPECT_GT(std::abs(e_ramp), 0.1);
    EXPECT_NEAR(num(ex["4"]["runs"][9 * i + 1]["steady_state_error"]), e_ramp, 1e-9 * std::abs(e_ramp)) << i;
    EXPECT_GT(num(ex["4"]["runs"][9 * i + 2]["steady_state_error"]), 0.01) << i;  // sin t: an oscillating error stays
  }
}

}  // namespace
#endif  // CTL_WITH_SOLUTIONS
