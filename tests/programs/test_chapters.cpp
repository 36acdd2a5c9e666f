// The chapter programs 3-7 run as a student runs them (--json, --brief, --lang ja, --help, --plot),
// and their --json output holds the lecture's numbers. Expected values are computed here
// independently: closed forms from the lecture, exact integer arithmetic, or Eigen on the same data
// (never the program's own route through the library).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "answer_checks.hpp"
#include "json_values.hpp"
#include "run_program.hpp"
#include "test_paths.hpp"

namespace {

using nlohmann::json;
using cd = std::complex<double>;
using ctl_test::cvec;
using ctl_test::krylov;
using ctl_test::mat;
using ctl_test::num;
using ctl_test::polyval;
using ctl_test::ss_value;
using ctl_test::vec;
const double kPi = std::acos(-1.0);

// --- reading the JSON -------------------------------------------------------------------------

// G(s) from a {"num", "den"} object.
cd tf_at(const json& G, cd s) { return polyval(vec(G["num"]), s) / polyval(vec(G["den"]), s); }

// Checks that a JSON transfer function equals num/den (given in descending powers) as a rational
// function, by comparing values at a few complex points.
void expect_tf(const json& G, const std::vector<double>& n, const std::vector<double>& d, double tol = 1e-9) {
  ASSERT_TRUE(G.contains("num") && G.contains("den")) << G.dump();
  for (cd s : {cd(0.3, 0.7), cd(-1.7, 2.1), cd(2.5, -0.4)}) {
    const cd want = polyval(n, s) / polyval(d, s);
    EXPECT_NEAR(std::abs(tf_at(G, s) - want), 0.0, tol * std::max(1.0, std::abs(want))) << "at s = " << s << ": " << G.dump();
  }
}

// Multiset comparison of complex values (order-free): each expected value is matched once.
void expect_same_set(std::vector<cd> got, std::vector<cd> want, double tol) {
  ASSERT_EQ(got.size(), want.size());
  for (const cd& w : want) {
    std::size_t best = 0;
    double dist = INFINITY;
    for (std::size_t k = 0; k < got.size(); ++k)
      if (std::abs(got[k] - w) < dist) {
        dist = std::abs(got[k] - w);
        best = k;
      }
    EXPECT_LE(dist, tol) << "expected value " << w << " not found";
    got.erase(got.begin() + static_cast<std::ptrdiff_t>(best));
  }
}

// --- every program runs ---------------------------------------------------------------------------

// Every program of the course map (scripts/course_map.tsv: name, section, title per line), so a
// new chapter is covered by these checks as soon as it joins the tour.
std::vector<std::string> course_programs() {
  std::ifstream in(ctl_test::source_dir() + "/scripts/course_map.tsv");
  std::vector<std::string> names;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') names.push_back(line.substr(0, line.find('\t')));
  return names;
}
const std::vector<std::string> kPrograms = course_programs();

class EveryChapter : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryChapter, JsonIsOneObjectWithItsKeys) {
  const json j = ctl_test::run_json(GetParam());
  ASSERT_TRUE(j.is_object());
  EXPECT_GT(j.size(), 5u);
}

TEST_P(EveryChapter, TextBriefJapaneseAndHelpExitZero) {
  const std::string path = ctl_test::program_path(GetParam());
  const auto text = ctl_test::run_program(path, {});
  EXPECT_EQ(text.exit_code, 0) << text.err;
  EXPECT_TRUE(text.err.empty()) << text.err;
  const auto brief = ctl_test::run_program(path, {"--brief"});
  EXPECT_EQ(brief.exit_code, 0) << brief.err;
  EXPECT_LT(brief.out.size(), text.out.size());
  const auto ja = ctl_test::run_program(path, {"--lang", "ja"});
  EXPECT_EQ(ja.exit_code, 0) << ja.err;
  EXPECT_NE(ja.out.find("→"), std::string::npos);
  EXPECT_NE(ja.out, text.out);
  const auto help = ctl_test::run_program(path, {"--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("JSON keys"), std::string::npos);
  // Printed values are cleaned: no negative zero.
  for (const char* bad : {" -0 ", " -0\n", "(-0,", " -0,"})
    EXPECT_EQ(text.out.find(bad), std::string::npos) << "'" << bad << "' in the text of " << GetParam();
}

TEST_P(EveryChapter, PlotWritesFigureFilesThatParse) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("ctl_plot_test_" + GetParam());
  std::filesystem::remove_all(dir);
  // The child inherits the environment: skip rendering (tested with scripts/plot elsewhere).
  setenv("CTL_PLOT_SCRIPT", "/bin/true", 1);
  const auto run = ctl_test::run_program(ctl_test::program_path(GetParam()), {"--plot", dir.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  int files = 0;
  if (std::filesystem::exists(dir))
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.path().extension() != ".json") continue;
      ++files;
      std::ifstream f(entry.path());
      const json fig = json::parse(f);
      EXPECT_EQ(fig["name"].get<std::string>() + ".json", entry.path().filename().string());
      ASSERT_FALSE(fig["axes"].empty()) << entry.path();
      for (const auto& ax : fig["axes"]) {
        ASSERT_FALSE(ax["series"].empty()) << entry.path();
        for (const auto& s : ax["series"]) {
          EXPECT_EQ(s["x"].size(), s["y"].size());
          EXPECT_FALSE(s["x"].empty());
        }
      }
    }
  // ch03 has no figure of its own; chapters 4-7 have figures where the lecture has them.
  if (GetParam() != "ch03_system_representation" && GetParam() != "ch07_controllability_observability") {
    EXPECT_GT(files, 0) << GetParam() << " wrote no figure";
  }
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Chapters, EveryChapter, ::testing::ValuesIn(kPrograms),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

// --- chapter 3 ------------------------------------------------------------------------------------

TEST(Chapter3, TransferFunctionsOfTheLecture) {
  const json j = ctl_test::run_json("ch03_system_representation");
  expect_tf(j["eq3_8_G"], {1}, {1, 0.5, 2});
  // poles of s² + 0.5 s + 2: -1/4 ± j√(2 - 1/16)
  expect_same_set(cvec(j["eq3_8_poles"]), {cd(-0.25, std::sqrt(2 - 0.0625)), cd(-0.25, -std::sqrt(2 - 0.0625))}, 1e-12);
  expect_tf(j["eq3_11_T"], {1}, {1, 3});  // (1/(s+1)) / (1 + 2/(s+1))
  // (3-12) of (3-1) divided by m = 1: a = 0.5, b = 2, c = 1
  expect_tf(j["eq3_12_G"], {1}, {1, 0.5, 2});
  expect_tf(j["eq3_20_G"], {1}, {1, 0.5, 2});
  expect_tf(j["eq3_27_G_before"], {1}, {1, 3, 2});
  expect_tf(j["eq3_27_G_after"], {1}, {1, 3, 2});
  const Eigen::MatrixXd A = (Eigen::MatrixXd(2, 2) << 0, 1, -2, -0.5).finished(), B = (Eigen::MatrixXd(2, 1) << 0, 1).finished();
  EXPECT_EQ(mat(j["eq3_17"]["A"]), A);  // (3-17): [0 1; -b -a]
  EXPECT_EQ(mat(j["eq3_17"]["B"]), B);  // (0, c)
  EXPECT_EQ(mat(j["eq3_17"]["C"]), (Eigen::MatrixXd(1, 2) << 1, 0).finished());
  // controllable canonical form (7-7): companion with last row (-b, -a), B = e2, c in C
  EXPECT_EQ(mat(j["tf2ss"]["A"]), A);
  EXPECT_EQ(mat(j["tf2ss"]["B"]), B);
  EXPECT_EQ(mat(j["tf2ss"]["C"]), (Eigen::MatrixXd(1, 2) << 1, 0).finished());
}

// --- chapter 4 ------------------------------------------------------------------------------------

// e^{At} for the example A = [0 1; -2 -3] (eigenvalues -1, -2) in closed form.
Eigen::Matrix2d exp_At(double t) {
  Eigen::Matrix2d A;
  A << 0, 1, -2, -3;
  return (2 * std::exp(-t) - std::exp(-2 * t)) * Eigen::Matrix2d::Identity() + (std::exp(-t) - std::exp(-2 * t)) * A;
}

TEST(Chapter4, MatrixExponentialProperties) {
  const json j = ctl_test::run_json("ch04_time_response");
  EXPECT_EQ(mat(j["eq4_4_expm_t0"]), Eigen::MatrixXd::Identity(2, 2));  // (4-4), exactly
  EXPECT_LT((mat(j["eq4_3_expm_t1"]) - exp_At(1.0)).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT(num(j["eq4_3_closed_form_error"]), 1e-14);
  EXPECT_LT(num(j["eq4_5_error"]), 1e-14);
  EXPECT_LT(num(j["eq4_7_error"]), 1e-8);  // a central difference with h = 1e-5
  EXPECT_LT(num(j["eq4_8_error"]), 1e-14);
  EXPECT_LT(num(j["eq4_6_error"]), 1e-13);
  EXPECT_LT((mat(j["eq4_6_laplace_t1"]) - exp_At(1.0)).cwiseAbs().maxCoeff(), 1e-13);
}

TEST(Chapter4, FirstOrderStepAndModes) {
  const json j = ctl_test::run_json("ch04_time_response");
  EXPECT_EQ(vec(j["fig4_1_pole"]), (std::vector<double>{-1, -5}));
  // 2 % settling of 1 - e^{-at}: t = ln(50)/a
  EXPECT_NEAR(vec(j["fig4_1_settling_time"])[0], std::log(50.0), 1e-3);
  EXPECT_NEAR(vec(j["fig4_1_settling_time"])[1], std::log(50.0) / 5, 1e-3);
  EXPECT_LT(num(j["fig4_1_max_error"]), 1e-12);
  EXPECT_EQ(vec(j["eq4_15_charpoly"]), (std::vector<double>{1, 3, 2}));
  // Y(s) = (s + 3)/((s + 1)(s + 2)) = 2/(s + 1) - 1/(s + 2)
  const auto p = cvec(j["eq4_16_poles"]), res = cvec(j["eq4_16_residues"]);
  expect_same_set(p, {-1.0, -2.0}, 1e-12);
  expect_same_set(res, {2.0, -1.0}, 1e-12);
  EXPECT_LT(num(j["eq4_16_max_error"]), 1e-12);
  // 1/(s(s + 1)(s + 2)) = (1/2)/s - 1/(s + 1) + (1/2)/(s + 2)
  const auto fp = cvec(j["eq4_18_poles"]), fr = cvec(j["eq4_18_residues"]);
  ASSERT_EQ(fp.size(), 3u);
  for (std::size_t k = 0; k < fp.size(); ++k) {
    const cd want = std::abs(fp[k]) < 1e-12 ? 0.5 : std::abs(fp[k] + 1.0) < 1e-9 ? -1.0 : 0.5;
    EXPECT_NEAR(std::abs(fr[k] - want), 0.0, 1e-12) << "residue at " << fp[k];
  }
}

// --- chapter 5 ------------------------------------------------------------------------------------

TEST(Chapter5, FirstOrderAndEigenvalues) {
  const json j = ctl_test::run_json("ch05_stability");
  EXPECT_NEAR(vec(j["eq5_1_y_at_3"])[0], std::exp(-3.0), 1e-12);
  EXPECT_NEAR(vec(j["eq5_1_y_at_3"])[1], std::exp(3.0), 1e-10);
  EXPECT_LT(num(j["eq5_1_max_error"]), 1e-12);
  EXPECT_LT(num(j["eq5_2_max_difference"]), 1e-12);
  EXPECT_FALSE(j["eq5_2_stable"].get<bool>());
  for (const auto& z : cvec(j["eq5_2_eigenvalues"])) EXPECT_LT(std::abs(polyval({1, 1, 1, 2}, z)), 1e-12);
  // Routh: s³ + 2s² + 3s + 1 (2·3 > 1) stable; s³ + s² + s + 2 (1·1 < 2) two sign changes.
  EXPECT_EQ(j["routh_stable_sign_changes"].get<int>(), 0);
  EXPECT_EQ(j["routh_unstable_sign_changes"].get<int>(), 2);
  // first column of s³ + s² + s + 2: 1, 1, (1·1 - 1·2)/1 = -1, 2
  EXPECT_EQ(vec(j["routh_unstable_first_column"]), (std::vector<double>{1, 1, -1, 2}));
}

// --- chapter 6 ------------------------------------------------------------------------------------

TEST(Chapter6, FeedbackAndSteadyStateError) {
  const json j = ctl_test::run_json("ch06_output_feedback");
  expect_tf(j["eq6_1_G"], {1}, {1, -0.5});  // (6-1)
  expect_same_set(cvec(j["eq6_1_poles"]), {0.5}, 1e-15);
  const double K = num(j["eq6_2_K"]);
  EXPECT_EQ(K, 1.5);
  expect_tf(j["eq6_3_T"], {1}, {1, -0.5 + K});  // (6-3)
  expect_same_set(cvec(j["eq6_3_poles"]), {0.5 - K}, 1e-14);
  // (6-4): (K - 1.5)/(K - 0.5) = 0 for the lecture's K, by the formula, T(0) and a simulation
  EXPECT_EQ(num(j["eq6_4_K"]), K);
  EXPECT_NEAR(num(j["eq6_4_error_formula"]), (K - 1.5) / (K - 0.5), 1e-15);
  EXPECT_NEAR(num(j["eq6_4_error_dcgain"]), 0.0, 1e-12);
  EXPECT_NEAR(num(j["eq6_4_error_simulated"]), 0.0, 1e-9);  // e^{-40} of the transient left
}

TEST(Chapter6, PIDControlErrors) {
  const json j = ctl_test::run_json("ch06_output_feedback");
  expect_tf(j["eq6_3_plant"], {1}, {1, 1});
  const std::vector<double> g = vec(j["eq6_5_7_gains"]);
  ASSERT_EQ(g.size(), 3u);
  // (6-8) P: 1/(1 + K_P); (6-9) I: 0; (6-10) D: r
  const std::vector<double> want{1.0 / (1.0 + g[0]), 0.0, 1.0};
  for (const char* key : {"eq6_8_10_error_formula", "eq6_8_10_error_dcgain", "eq6_8_10_error_simulated"}) {
    const std::vector<double> e = vec(j[key]);
    ASSERT_EQ(e.size(), 3u) << key;
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(e[k], want[k], 1e-8) << key << " " << k;
  }
}

// 6-4, 6-5 on L = 2/(s - 0.5): |L(jω)| = 2/√(ω² + 1/4), ∠L = -180° + atan(2ω); |L| = 1 at ω = √3.75,
// pm = atan(2√3.75); the phase is -180° only at ω = 0, gm = 1/|L(0)| = 1/4; the closed loop s + 1.5 is stable.
TEST(Chapter6, BodeAndMarginsOfTheLoop61) {
  const json j = ctl_test::run_json("ch06_output_feedback");
  expect_tf(j["bode_L"], {2}, {1, -0.5});
  const std::vector<double> w = vec(j["bode_w"]), mag = vec(j["bode_gain_db"]), ph = vec(j["bode_phase_deg"]);
  ASSERT_EQ(w.size(), 3u);
  ASSERT_EQ(mag.size(), 3u);
  ASSERT_EQ(ph.size(), 3u);
  const double deg = 180.0 / kPi;
  for (std::size_t k = 0; k < w.size(); ++k) {
    EXPECT_NEAR(mag[k], 20.0 * std::log10(2.0 / std::sqrt(w[k] * w[k] + 0.25)), 1e-9) << w[k];
    EXPECT_NEAR(ph[k], -180.0 + std::atan(2.0 * w[k]) * deg, 1e-9) << w[k];
  }
  EXPECT_NEAR(num(j["margin_wcp"]), std::sqrt(3.75), 1e-12);
  EXPECT_NEAR(num(j["margin_pm"]), std::atan(2.0 * std::sqrt(3.75)) * deg, 1e-9);
  EXPECT_EQ(num(j["margin_wcg"]), 0.0);
  EXPECT_NEAR(num(j["margin_gm"]), 0.25, 1e-14);
  EXPECT_NEAR(num(j["margin_gm_db"]), 20.0 * std::log10(0.25), 1e-12);
  EXPECT_EQ(vec(j["margin_all_wcg"]), std::vector<double>{0.0});
  ASSERT_EQ(vec(j["margin_all_gm"]).size(), 1u);
  EXPECT_NEAR(vec(j["margin_all_gm"])[0], 0.25, 1e-14);
  ASSERT_EQ(vec(j["margin_all_wcp"]).size(), 1u);
  EXPECT_NEAR(vec(j["margin_all_wcp"])[0], std::sqrt(3.75), 1e-12);
  EXPECT_NEAR(vec(j["margin_all_pm"])[0], std::atan(2.0 * std::sqrt(3.75)) * deg, 1e-9);
  EXPECT_TRUE(j["margin_closed_loop_stable"].get<bool>());
  EXPECT_EQ(j["margin_open_loop_rhp_poles"].get<int>(), 1);
}

// --- chapter 7 ------------------------------------------------------------------------------------

TEST(Chapter7, UncontrollableUnobservableExample) {
  const json j = ctl_test::run_json("ch07_controllability_observability");
  EXPECT_EQ(mat(j["eq7_1_ctrb"]), (Eigen::MatrixXd(2, 2) << 1, 1, 0, 0).finished());
  EXPECT_EQ(mat(j["eq7_1_obsv"]), (Eigen::MatrixXd(2, 2) << 1, -1, 1, -1).finished());
  EXPECT_EQ(j["eq7_1_ctrb_rank"].get<int>(), 1);
  EXPECT_EQ(j["eq7_1_obsv_rank"].get<int>(), 1);
  EXPECT_FALSE(j["eq7_1_controllable"].get<bool>());
  EXPECT_FALSE(j["eq7_1_observable"].get<bool>());
  // λ = 1: full rank; λ = 2: the mode e^{2t} is uncontrollable and unobservable
  EXPECT_EQ(vec(j["eq7_6_pbh_ranks"]), (std::vector<double>{2, 1}));
  EXPECT_EQ(vec(j["eq7_13_pbh_ranks"]), (std::vector<double>{2, 1}));
  expect_tf(j["eq7_1_G"], {1}, {1, -1});  // (s - 2)/((s - 1)(s - 2))
  EXPECT_EQ(vec(j["eq7_1_G_minreal"]["den"]).size(), 2u);
  expect_tf(j["eq7_1_G_minreal"], {1}, {1, -1});
}

TEST(Chapter7, CanonicalFormsAndDual) {
  const json j = ctl_test::run_json("ch07_controllability_observability");
  const Eigen::MatrixXd A = mat(j["eq7_7_example"]["A"]), B = mat(j["eq7_7_example"]["B"]),
                        C = mat(j["eq7_7_example"]["C"]);
  ASSERT_EQ(A.rows(), 3);
  const Eigen::MatrixXd Ac = mat(j["eq7_7"]["A"]), Bc = mat(j["eq7_7"]["B"]), Cc = mat(j["eq7_7"]["C"]);
  // (7-7): ones on the superdiagonal of the first n-1 rows, B = e_n
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(Ac(i, k), k == i + 1 ? 1.0 : 0.0, 1e-12);
  EXPECT_LT((Bc - Eigen::Vector3d(0, 0, 1)).cwiseAbs().maxCoeff(), 1e-12);
  // (7-8): the last row is -a0, -a1, -a2 of |sI - A|, checked by determinants at s = 0, ±1
  const auto charp = [&](double s) { return (s * Eigen::Matrix3d::Identity() - A).determinant(); };
  const double a0 = charp(0.0), one = charp(1.0), minus = charp(-1.0);
  // |sI - A| = s³ + a2 s² + a1 s + a0: p(1) + p(-1) = 2 a2 + 2 a0, p(1) - p(-1) = 2 + 2 a1
  const double a2 = (one + minus) / 2 - a0, a1 = (one - minus) / 2 - 1;
  EXPECT_NEAR(Ac(2, 0), -a0, 1e-9);
  EXPECT_NEAR(Ac(2, 1), -a1, 1e-9);
  EXPECT_NEAR(Ac(2, 2), -a2, 1e-9);
  // same transfer function (7-9), also for the observable form (7-14)
  const Eigen::MatrixXd Ao = mat(j["eq7_14"]["A"]), Bo = mat(j["eq7_14"]["B"]), Co = mat(j["eq7_14"]["C"]);
  for (cd s : {cd(0.4, 1.3), cd(-2.2, 0.5)}) {
    const cd g = ss_value(A, B, C, 0.0, s);
    EXPECT_NEAR(std::abs(ss_value(Ac, Bc, Cc, 0.0, s) - g), 0.0, 1e-9 * std::max(1.0, std::abs(g)));
    EXPECT_NEAR(std::abs(ss_value(Ao, Bo, Co, 0.0, s) - g), 0.0, 1e-9 * std::max(1.0, std::abs(g)));
    EXPECT_NEAR(std::abs(tf_at(j["eq7_9_G"], s) - g), 0.0, 1e-9 * std::max(1.0, std::abs(g)));
  }
  EXPECT_LT((Co - Eigen::RowVector3d(0, 0, 1)).cwiseAbs().maxCoeff(), 1e-12);
  // T maps the example onto (7-7): T A = Ã T
  const Eigen::MatrixXd T = mat(j["eq7_7_T"]);
  EXPECT_LT((T * A - Ac * T).cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, T.cwiseAbs().maxCoeff()));
  // (7-11): anti-triangular with ones on the anti-diagonal, det = (-1)^(n(n-1)/2) = -1 for n = 3
  EXPECT_NEAR(num(j["eq7_11_det"]), -1.0, 1e-12);
  EXPECT_NEAR(num(j["eq7_5_det"]), krylov(A, B).determinant(), 1e-9);
  // (7-21) dual system
  EXPECT_EQ(mat(j["eq7_21_dual"]["A"]), A.transpose());
  EXPECT_EQ(mat(j["eq7_21_dual"]["B"]), C.transpose());
  EXPECT_EQ(mat(j["eq7_21_dual"]["C"]), B.transpose());
  EXPECT_EQ(num(j["eq7_19_difference"]), 0.0);
  EXPECT_FALSE(j["eq7_21_dual_7_1_controllable"].get<bool>());
  EXPECT_FALSE(j["eq7_21_dual_7_1_observable"].get<bool>());
}

TEST(Chapter7, Stabilisable) {
  const json j = ctl_test::run_json("ch07_controllability_observability");
  EXPECT_EQ(mat(j["eq7_16_ctrb"]), (Eigen::MatrixXd(2, 2) << 1, 1, 0, 0).finished());
  EXPECT_EQ(j["eq7_16_rank"].get<int>(), 1);
  EXPECT_FALSE(j["eq7_15_controllable"].get<bool>());
  EXPECT_TRUE(j["eq7_15_stabilizable"].get<bool>());
  EXPECT_EQ(mat(j["eq7_18_A"]), (Eigen::MatrixXd(2, 2) << -1, 0, 0, -1).finished());  // 1 - k1 = -1
  expect_same_set(cvec(j["eq7_18_poles"]), {-1.0, -1.0}, 1e-14);
}

}  // namespace
