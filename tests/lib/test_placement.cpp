// Unit tests of acker / place / place_checked (8-1)-(8-11): the lecture's example in both sign
// conventions, closed forms (integrator chains), hard cases (near-uncontrollable, badly scaled),
// every case of the benchmark collection copied into tests/data/place_cases.json, error paths.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "ctl/analysis.hpp"
#include "ctl/errors.hpp"
#include "ctl/placement.hpp"
#include "benchmark_cases.hpp"
#include "expect_error.hpp"
#include "high_precision.hpp"
#include "json_values.hpp"
#include "pole_checks.hpp"
#include "ctl/polynomial.hpp"

#include "test_paths.hpp"
#include "test_values.hpp"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;
using cd = std::complex<double>;
constexpr double kEps = std::numeric_limits<double>::epsilon();

using ctl_test::charpoly_distance;
using ctl_test::rel_err;

VectorXcd real_poles(std::initializer_list<double> v) {
  VectorXcd p(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) p(i++) = x;
  return p;
}

// Chain of n integrators x₁' = x₂, ..., xₙ' = u: companion form with zero coefficients, so the
// gain for poles -1, ..., -n is exactly the coefficient vector of ∏(s + i) in ascending powers.
void chain(int n, MatrixXd& A, MatrixXd& b) {
  A = MatrixXd::Zero(n, n);
  A.diagonal(1).setOnes();
  b = MatrixXd::Zero(n, 1);
  b(n - 1) = 1.0;
}

// Exact integer coefficients of ∏_{i=1..n}(s + i), rounded to double (long double, 64-bit
// significand, holds them exactly up to n = 20: the largest is below 2^64).
MatrixXd chain_gain_exact(int n) {
  std::vector<long double> c{1.0L};  // descending powers
  for (int i = 1; i <= n; ++i) {
    std::vector<long double> d(c.size() + 1, 0.0L);
    for (size_t k = 0; k < c.size(); ++k) {
      d[k] += c[k];
      d[k + 1] += c[k] * i;
    }
    c = d;
  }
  MatrixXd K(1, n);
  for (int j = 0; j < n; ++j) K(0, j) = static_cast<double>(c[static_cast<size_t>(n - j)]);
  return K;
}

// ---------------------------------------------------------------------------------------------
// The lecture's example (8-6)-(8-11).

TEST(Placement, LectureExampleBothSigns) {
  MatrixXd A(2, 2), b(2, 1);
  A << 0, 1, 1, 2;
  b << 0, 1;
  const VectorXcd p = real_poles({-1.0, -1.0});
  // The lecture's u = (k₁ k₂)x gives u = (-2 -4)x (8-11); MATLAB's u = -Kx gives K = (2 4).
  MatrixXd K_lecture(1, 2);
  K_lecture << -2, -4;
  const MatrixXd Ka = ctl::acker(A, b, p), Kp = ctl::place(A, b, p);
  EXPECT_LT(rel_err(Ka, -K_lecture), 4 * kEps);
  EXPECT_LT(rel_err(Kp, -K_lecture), 8 * kEps);
  // (8-9) with the lecture's sign: s² - (2 + k₂)s - (1 + k₁) = s² + 2s + 1.
  const VectorXd cl = ctl::charpoly(A + b * K_lecture);
  EXPECT_NEAR(cl(1), 2.0, 1e-7);
  EXPECT_NEAR(cl(2), 1.0, 1e-7);
  EXPECT_LT(charpoly_distance(A - b * Kp, p), 1e-14);
  const ctl::PlaceResult r = ctl::place_checked(A, b, p);
  EXPECT_LT(r.charpoly_error, 1e-14);
  // A double pole of a single-input loop is a Jordan block: eigenvalues scatter ~ sqrt(eps).
  EXPECT_LT(r.pole_error, 1e-7);
}

// 演習8-2: all poles at -1 and at -3 for the lecture's 4-state system.
TEST(Placement, Exercise82QuadruplePoles) {
  MatrixXd A(4, 4), b(4, 1);
  A << 0, 1, 3, -1, 0, -1, -2, 2, -1, 0, -2, -1, -1, 0, -3, 0;
  b << 0, 0, 1, 0;
  for (double p0 : {-1.0, -3.0}) {
    const VectorXcd p = VectorXcd::Constant(4, p0);
    const MatrixXd Ka = ctl::acker(A, b, p), Kp = ctl::place(A, b, p);
    EXPECT_LT(rel_err(Kp, Ka), 1e-12) << p0;
    EXPECT_LT(charpoly_distance(A - b * Kp, p), 1e-13) << p0;
  }
}

// ---------------------------------------------------------------------------------------------
// Closed forms and hard cases.

TEST(Placement, IntegratorChains) {
  for (int n : {10, 15, 20}) {
    MatrixXd A, b;
    chain(n, A, b);
    VectorXcd p(n);
    for (int i = 0; i < n; ++i) p(i) = -(i + 1.0);
    const MatrixXd K_exact = chain_gain_exact(n);
    const ctl::PlaceResult r = ctl::place_checked(A, b, p);
    const MatrixXd Ka = ctl::acker(A, b, p);
    std::printf("chain n=%2d  place: K rel err %.2e  charpoly err %.2e  (%s)   acker: K rel err %.2e\n", n,
                rel_err(r.K, K_exact), r.charpoly_error, r.method.c_str(), rel_err(Ka, K_exact));
    // The chain is its own controller form: K = coefficients, computed exactly up to rounding of
    // each coefficient (relative error of each below eps).
    // poly() accumulates at most n roundings per coefficient (all terms positive).
    for (int j = 0; j < n; ++j) {
      EXPECT_LE(std::abs(r.K(0, j) - K_exact(0, j)), n * kEps * K_exact(0, j)) << n << " " << j;
      EXPECT_LE(std::abs(Ka(0, j) - K_exact(0, j)), n * kEps * K_exact(0, j)) << n << " " << j;
    }
    EXPECT_LT(r.charpoly_error, 1e-13) << n;
  }
}

// A real pole repeated more often than rank B = r: the closed loop gets r Jordan chains of equal
// length (the smallest blocks possible: at most r eigenvectors exist). For λ repeated k times
// with r = 2 the Jordan structure is checked exactly: rank(F − λI) = n − 2 and (F − λI)^⌈k/2⌉
// annihilates the generalised eigenspace (the product with the other poles' factors is 0).
// Cases: the SLICOT SB01DD example (4-fold −1), and seeded random 5 x 5 pairs with −1 three
// times beside −2, −3 (chains 2 + 1) and −2 four times beside −1 (chains 2 + 2).
TEST(Placement, RepeatedBeyondRankGivesEqualJordanChains) {
  struct Case {
    MatrixXd A, B;
    VectorXcd poles;
    double lambda;
    int longest;
  };
  std::vector<Case> cases;
  MatrixXd A(4, 4), B(4, 2);
  A << -1, 0, 2, -3, 1, -4, 3, -1, 0, 2, 4, -5, 0, 0, -1, -2;
  B << 1, 0, 0, 0, 0, 0, 0, 1;
  cases.push_back({A, B, VectorXcd::Constant(4, -1.0), -1.0, 2});
  std::mt19937_64 rng(2026);
  std::normal_distribution<double> normal;
  auto random = [&](Eigen::Index r, Eigen::Index c) {
    MatrixXd M(r, c);
    for (Eigen::Index i = 0; i < M.size(); ++i) M(i) = normal(rng);
    return M;
  };
  cases.push_back({random(5, 5), random(5, 2), real_poles({-1.0, -1.0, -1.0, -2.0, -3.0}), -1.0, 2});
  cases.push_back({random(5, 5), random(5, 2), real_poles({-2.0, -2.0, -2.0, -2.0, -1.0}), -2.0, 2});
  for (const Case& c : cases) {
    const Eigen::Index n = c.A.rows();
    const ctl::PlaceResult r = ctl::place_checked(c.A, c.B, c.poles);
    EXPECT_EQ(r.method, "multi-input Jordan chains");
    const MatrixXd F = c.A - c.B * r.K, I = MatrixXd::Identity(n, n);
    const MatrixXd N = F - c.lambda * I;
    const double scale = F.norm();
    // Two chains: rank(F − λI) = n − 2 (two singular values at rounding level, the next not).
    const VectorXd sv = N.jacobiSvd().singularValues();
    EXPECT_LT(sv(n - 1), 1e-12 * scale);
    EXPECT_LT(sv(n - 2), 1e-12 * scale);
    EXPECT_GT(sv(n - 3), 1e-3 * scale);
    // (F − λI)^longest times the other poles' factors vanishes (each factor scaled to norm 1;
    // with a single chain for λ the product would be of order 1).
    MatrixXd P = I;
    for (int t = 0; t < c.longest; ++t) P = (P * N / N.norm()).eval();
    for (Eigen::Index i = 0; i < n; ++i)
      if (c.poles(i).real() != c.lambda) {
        const MatrixXd Fi = F - c.poles(i).real() * I;
        P = (P * Fi / Fi.norm()).eval();
      }
    std::printf("Jordan chains: sv %.1e %.1e %.1e (x |F|), product %.1e, pole error %.1e\n", sv(n - 1) / scale,
                sv(n - 2) / scale, sv(n - 3) / scale, P.norm(), ctl_test::pole_error_hp(c.A, c.B, r.K, c.poles));
    EXPECT_LT(P.norm(), 1e-12);
    // Blocks of size 2: the rounding moves the pole by ~√u, far less than u^(1/4) of one 4 x 4 block.
    EXPECT_LT(ctl_test::pole_error_hp(c.A, c.B, r.K, c.poles), 1e-6);
  }
}

// Diagonal A = diag(1, 2), b = (1, δ): for poles -1, -2 the closed form is K = (-6, 12/δ)
// (match s² + 3s + 2 with (s-1)(s-2) + k₁b₁(s-2) + k₂b₂(s-1)). The gain grows like 1/δ.
TEST(Placement, NearlyUncontrollable) {
  MatrixXd A(2, 2);
  A << 1, 0, 0, 2;
  const VectorXcd p = real_poles({-1.0, -2.0});
  for (double delta : {1e-4, 1e-8, 1e-12}) {
    MatrixXd b(2, 1), K_exact(1, 2);
    b << 1, delta;
    K_exact << -6, 12 / delta;
    const MatrixXd K = ctl::place(A, b, p), Ka = ctl::acker(A, b, p);
    EXPECT_LT(rel_err(K, K_exact), 8 * kEps) << delta;
    EXPECT_LT(std::abs(K(0, 0) + 6.0), 1e-9) << delta;
    EXPECT_LT(rel_err(Ka, K_exact), 1e-9) << delta;
  }
  MatrixXd b0(2, 1);
  b0 << 1, 0;
  EXPECT_THROW_MESSAGE(ctl::place(A, b0, p), ctl::StructureError, "place: (A, B) is not controllable (rank 1 < 2)");
}

// Scaling the states x̃ = D⁻¹x by D = diag(1e-3, 1, 1e3): the unique single-input gain becomes
// K̃ = K D exactly; multi-input placement still places the poles.
TEST(Placement, BadlyScaled) {
  MatrixXd A(3, 3), b(3, 1);
  A << 0, 1, 0, 0, 0, 1, -9, -9, -1;  // 演習8-1
  b << 0, 0, 1;
  VectorXcd p(3);
  p << -2.0, cd(-1, 2), cd(-1, -2);
  const Eigen::Vector3d d(1e-3, 1.0, 1e3);
  const MatrixXd As = d.cwiseInverse().asDiagonal() * A * d.asDiagonal(), bs = d.cwiseInverse().asDiagonal() * b;
  // Companion form: K = desired coefficients - own coefficients (reversed): s³ + 4s² + 9s + 10.
  MatrixXd K_exact(1, 3);
  K_exact << 10 - 9, 9 - 9, 4 - 1;
  const MatrixXd K = ctl::place(A, b, p);
  EXPECT_LT(std::abs(K(0, 0) - 1.0) + std::abs(K(0, 1)) + std::abs(K(0, 2) - 3.0), 1e-13);
  const MatrixXd Ks = ctl::place(As, bs, p);
  EXPECT_LT(rel_err(Ks * d.cwiseInverse().asDiagonal(), K_exact), 1e-13);
  EXPECT_LT(ctl::place_checked(As, bs, p).charpoly_error, 1e-13);

  MatrixXd Am(4, 4), Bm(4, 2);
  Am << 1.38, -0.2077, 6.715, -5.676, -0.5814, -4.29, 0, 0.675, 1.067, 4.273, -6.654, 5.893, 0.048, 4.273, 1.343,
      -2.104;
  Bm << 0, 0, 5.679, 0, 1.136, -3.146, 1.136, 0;
  const Eigen::Vector4d dm(1e-4, 1e-2, 1e2, 1e4);
  const MatrixXd Ams = dm.cwiseInverse().asDiagonal() * Am * dm.asDiagonal();
  const MatrixXd Bms = dm.cwiseInverse().asDiagonal() * Bm;
  const VectorXcd pm = real_poles({-0.2, -0.5, -5.0566, -8.6659});
  const ctl::PlaceResult r = ctl::place_checked(Ams, Bms, pm);
  EXPECT_LT(r.charpoly_error, 1e-10);
}

TEST(Placement, Errors) {
  MatrixXd A(2, 2), b(2, 1);
  A << 0, 1, 1, 2;
  b << 0, 1;
  const VectorXcd p = real_poles({-1.0, -2.0});
  EXPECT_THROW_MESSAGE(ctl::acker(A, MatrixXd::Identity(2, 2), p), ctl::Error, "acker: b must have 1 column");
  EXPECT_THROW(ctl::acker(A, MatrixXd::Identity(2, 2), p), ctl::DimensionError);
  MatrixXd Au(2, 2), bu(2, 1);
  Au << 1, 0, 0, 2;
  bu << 1, 0;
  EXPECT_THROW_MESSAGE(ctl::acker(Au, bu, p), ctl::Error, "acker: (A, b) is not controllable (rank 1 < 2)");
  EXPECT_THROW(ctl::acker(Au, bu, p), ctl::StructureError);
  VectorXcd bad(2);
  bad << cd(-1, 1), cd(-1, 2);
  EXPECT_THROW_MESSAGE(ctl::acker(A, b, bad), ctl::Error, "acker: poles must be closed under complex conjugation");
  EXPECT_THROW(ctl::place(A, b, bad), ctl::ValueError);
  EXPECT_THROW_MESSAGE(ctl::place(A, b, real_poles({-1.0})), ctl::Error, "place: poles must have 2 entries (got 1)");
  MatrixXd An = A;
  An(0, 1) = std::nan("");
  EXPECT_THROW_MESSAGE(ctl::place(An, b, p), ctl::Error, "place: A must be finite");
  EXPECT_THROW(ctl::place(An, b, p), ctl::ValueError);
  EXPECT_THROW_MESSAGE(ctl::place(A, MatrixXd::Ones(3, 1), p), ctl::Error, "place: B must have 2 rows");
  EXPECT_THROW_MESSAGE(ctl::place_checked(Au, bu, p), ctl::Error, "place_checked: (A, B) is not controllable");
  EXPECT_THROW_MESSAGE(ctl::placement_errors(A, b, MatrixXd::Ones(2, 2), p), ctl::Error,
                       "placement_errors: K must be 1x2");
}

// ---------------------------------------------------------------------------------------------
// The benchmark collection (tests/data/place_cases.json, copied from the shared benchmark folder
// by scripts/place_cases_from_benchmarks.py), one test per case, measured as its conventions say:
// the pole error of fl(A - BK) with its eigenvalues in 256-bit arithmetic (high_precision.hpp;
// SciPy's figures are from mpmath on the same matrix), and for single input (K unique) the error of
// K against the exact gain. Bar: max(2 × the better peer, 1e-14) (benchmark_cases.hpp), or the
// case's entry in tests/data/known_limits.json.

VectorXcd case_poles(const nlohmann::json& c) {
  const std::vector<cd> pv = ctl_test::cvec(c["poles"]);
  return Eigen::Map<const VectorXcd>(pv.data(), static_cast<Eigen::Index>(pv.size()));
}

// SciPy's best figure over its two methods (YT, KNV0); -1 when both failed. For the pole error,
// the smaller of the stored figure and this measure on SciPy's gain (the stricter bar).
double scipy_best(const nlohmann::json& c, const char* key) {
  const MatrixXd A = ctl_test::mat(c["A"]), B = ctl_test::mat(c["B"]);
  double best = -1.0;
  for (const char* run : {"scipy_yt", "scipy_knv0"}) {
    const nlohmann::json& s = c[run];
    if (s.is_null() || s["status"] != "ok" || !s.contains(key)) continue;
    double v = s[key].get<double>();
    if (std::string(key) == "poles_maxrel_err_mp_eig")
      v = std::min(v, ctl_test::pole_error_hp(A, B, ctl_test::mat(s["K"]), case_poles(c)));
    if (best < 0.0 || v < best) best = v;
  }
  return best;
}

// Octave's figure: the smaller (stricter) of the one quoted in octave_figures.json and this
// measure on Octave's own gain (octave_place_gains.txt); -1 when it has neither.
double octave_best(const nlohmann::json& c, const std::string& name) {
  double best = ctl_test::octave_figure("place", name, "pole_error");
  const nlohmann::json& K = ctl_test::octave_place_gain(name);
  if (!K.is_null()) {
    const double v = ctl_test::pole_error_hp(ctl_test::mat(c["A"]), ctl_test::mat(c["B"]), ctl_test::mat(K), case_poles(c));
    if (best < 0.0 || v < best) best = v;
  }
  return best;
}

class PlaceBenchmark : public ::testing::TestWithParam<std::string> {};

// The measure itself, on SciPy's own gains and on the rounded exact gain: the collection's
// multiprecision figures, or less where they were evaluated at lower precision (a 4-fold pole
// of an exact gain resolves to only 3e-15 at 60 digits; on chain_n15 and vandermonde_n15/n20 the
// stored figures for SciPy's gains are 10-20x above a 60-digit mpmath evaluation of the same
// fl(A - BK), which this measure reproduces: 5.08 for vandermonde_n15 against 62.2 stored).
TEST_P(PlaceBenchmark, PoleErrorMeasureAgreesWithTheCollection) {
  const nlohmann::json& c = ctl_test::benchmark_case("place", GetParam());
  const MatrixXd A = ctl_test::mat(c["A"]), B = ctl_test::mat(c["B"]);
  const VectorXcd p = case_poles(c);
  auto agrees = [](double ours, double theirs) { return ours <= 1.05 * theirs + 1e-15; };
  for (const char* run : {"scipy_yt", "scipy_knv0"}) {
    const nlohmann::json& s = c[run];
    if (s.is_null() || s["status"] != "ok") continue;
    const double theirs = s["poles_maxrel_err_mp_eig"].get<double>();
    const double ours = ctl_test::pole_error_hp(A, B, ctl_test::mat(s["K"]), p);
    EXPECT_TRUE(agrees(ours, theirs)) << run << ": " << ours << " vs SciPy's " << theirs;
  }
  if (c.contains("K_exact")) {
    const double theirs = c["rounded_exact_K_pole_error"].get<double>();
    const double ours = ctl_test::pole_error_hp(A, B, ctl_test::mat(c["K_exact"]), p);
    EXPECT_TRUE(agrees(ours, theirs)) << "rounded exact K: " << ours << " vs " << theirs;
  }
}

TEST_P(PlaceBenchmark, AsAccurateAsTheBetterPeer) {
  const std::string name = GetParam();
  const nlohmann::json& c = ctl_test::benchmark_case("place", name);
  const MatrixXd A = ctl_test::mat(c["A"]), B = ctl_test::mat(c["B"]);
  const VectorXcd p = case_poles(c);
  const nlohmann::json& limit = ctl_test::known_limit("place", name);
  const ctl::PlaceResult r = ctl::place_checked(A, B, p);
  const double err = ctl_test::pole_error_hp(A, B, r.K, p);
  const double scipy_err = scipy_best(c, "poles_maxrel_err_mp_eig");
  const double octave_err = octave_best(c, name);
  // No peer placed the poles (both refuse repeated single-input poles): the floor is the pole
  // error of the exact gain rounded to double, which no double-precision gain can beat.
  const double floor = c.contains("K_exact") ? c["rounded_exact_K_pole_error"].get<double>() : -1.0;
  const double bar = ctl_test::peer_bar(scipy_err, octave_err, std::max(2.0 * floor, 1e-14));
  double k_err = -1.0, k_bar = -1.0;
  if (c.contains("K_exact")) {
    k_err = rel_err(r.K, ctl_test::mat(c["K_exact"]));
    k_bar = ctl_test::peer_bar(scipy_best(c, "K_rel_err_vs_exact"), ctl_test::octave_figure("place", name, "K_rel_err"),
                               1e-14);
  }
  std::printf(
      "%-42s pole error %9.2e (SciPy %9.2e, Octave %9.2e, bar %9.2e)  K %9.2e (bar %9.2e)  cond(X) %9.2e  backward "
      "%9.2e  %s\n",
      name.c_str(), err, scipy_err, octave_err, bar, k_err, k_bar, r.eigvec_cond, r.backward_error, r.method.c_str());
  if (!limit.is_null() && limit["measure"] == "pole_error") {
    EXPECT_LE(err, 2.0 * limit["ours"].get<double>()) << name << ": above the documented limit";
  } else {
    EXPECT_LE(err, bar) << name;
  }
  if (k_err >= 0.0) {
    EXPECT_LE(k_err, k_bar) << name;
  }
  // place() returns the same gain, or throws the documented error.
  if (!limit.is_null() && limit["outcome"] == "throws") {
    EXPECT_THROW_MESSAGE(ctl::place(A, B, p), ctl::ConvergenceError, limit["message"].get<std::vector<std::string>>())
        << name;
  } else {
    EXPECT_EQ((ctl::place(A, B, p) - r.K).norm(), 0.0) << name;
  }
}

// The pole errors of K with each entry moved by -1, 0 or +1 ulp (seeded), sorted: how far the
// measure moves under rounding alone.
std::vector<double> one_ulp_spread(const MatrixXd& A, const MatrixXd& B, const MatrixXd& K, const VectorXcd& p,
                                   int samples, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> errors;
  for (int s = 0; s < samples; ++s) {
    MatrixXd Kp = K;
    for (Eigen::Index i = 0; i < Kp.size(); ++i) {
      const int step = static_cast<int>(rng() % 3) - 1;
      if (step != 0) Kp(i) = std::nextafter(Kp(i), step > 0 ? INFINITY : -INFINITY);
    }
    errors.push_back(ctl_test::pole_error_hp(A, B, Kp, p));
  }
  std::sort(errors.begin(), errors.end());
  return errors;
}

// Known limits at the rounding floor (status "inherent" with a rounding_spread): the peer's own
// gain, moved by at most one ulp per entry, spreads its pole error over the stored range, and ours
// lies inside it. The stored range is reproduced (same seed), so the table's figures stay true.
TEST(PlaceRoundingFloor, OursIsWithinTheBetterPeersOwnRoundingSpread) {
  int checked = 0;
  for (const auto& l : ctl_test::known_limits()) {
    if (l.at("family") != "place" || !l.contains("rounding_spread")) continue;
    const std::string name = l.at("case");
    const nlohmann::json& c = ctl_test::benchmark_case("place", name);
    const nlohmann::json& spread = l.at("rounding_spread");
    const MatrixXd A = ctl_test::mat(c["A"]), B = ctl_test::mat(c["B"]);
    const VectorXcd p = case_poles(c);
    const MatrixXd K_peer = ctl_test::mat(c[spread.at("gain").get<std::string>()]["K"]);
    const std::vector<double> e =
        one_ulp_spread(A, B, K_peer, p, spread.at("samples").get<int>(), spread.at("seed").get<unsigned>());
    EXPECT_NEAR(e.front(), spread.at("min").get<double>(), 0.05 * spread.at("min").get<double>()) << name;
    EXPECT_NEAR(e.back(), spread.at("max").get<double>(), 0.05 * spread.at("max").get<double>()) << name;
    const double ours = ctl_test::pole_error_hp(A, B, ctl::place_checked(A, B, p).K, p);
    EXPECT_LE(ours, e.back()) << name << ": outside the peer's rounding spread";
    ++checked;
  }
  EXPECT_GE(checked, 1);
}

INSTANTIATE_TEST_SUITE_P(Collection, PlaceBenchmark, ::testing::ValuesIn(ctl_test::benchmark_case_names("place")),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return ctl_test::gtest_case_name(info.param);
                         });

}  // namespace
