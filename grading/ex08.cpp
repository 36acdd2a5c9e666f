// The graded tests of 演習8 (free, step and sine responses, pole placement, LQR designs, their poles
// and responses): one TEST per item, named ex08.itemK_what, with its points and a hint for the
// student (GRADE). Each runs the program on the lecture's data and on seeded random variants
// (grade::check_variants: an answer typed in from the lecture fails) and compares with references
// computed here by ctl from the data it generated — never with numbers of the program under test,
// nor with numbers written into this file (the lecture's data is data).
#include <Eigen/Dense>
#include <ctl/ctl.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <string>
#include <vector>

#include "exercise_inputs.hpp"
#include "grader.hpp"
#include "shared.hpp"

using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;
using grade::json;

namespace {

json ex08_lecture() { return ctl_test::lecture_input("ex08"); }

struct Ex08Data {
  MatrixXd A, b, c;
  VectorXd x0, times;
};
Ex08Data ex08_data(const json& d) {
  Ex08Data p{grade::matrix(d["A"], "A"), grade::vector(d["b"], "b"), grade::vector(d["c"], "c").transpose(),
             grade::vector(d["x0"], "x0"), grade::vector(d["sample_times"], "sample_times")};
  return p;
}

// A random 3-state system with a real pole and a lightly damped (or slightly unstable) pair.
MatrixXd random_oscillator(std::mt19937_64& g) {
  for (;;) {
    const double lambda = grade::uniform(g, -2.0, -0.2), sigma = grade::uniform(g, -0.3, 0.05), omega = grade::uniform(g, 0.5, 3.0);
    const MatrixXd J = grade::real_modes({lambda}, sigma, omega);
    const MatrixXd T = grade::random_matrix(g, 3, 3, -1.0, 1.0) + 1.5 * MatrixXd::Identity(3, 3);
    if (ctl::cond(T) > 10.0) continue;
    return T * J * T.inverse();
  }
}

// x(t) for u = a sin(ωt) from 0: the exosystem w = (a sin ωt, a cos ωt) appended to the state.
VectorXd sine_state(const MatrixXd& A, const MatrixXd& b, double amp, double omega, double t) {
  const Eigen::Index n = A.rows();
  MatrixXd M = MatrixXd::Zero(n + 2, n + 2);
  M.topLeftCorner(n, n) = A;
  M.block(0, n, n, 1) = b;
  M(n, n + 1) = omega;
  M(n + 1, n) = -omega;
  VectorXd z = VectorXd::Zero(n + 2);
  z(n + 1) = amp;
  return (ctl::expm(M * t) * z).head(n);
}

// Random variants of the 4-state data: a random controllable system, pole sets (distinct real,
// a complex pair, a repeated pole), a random x0 and weights over five decades.
json ex08_random(std::mt19937_64& g) {
  MatrixXd A, b;
  grade::random_controllable(g, 4, A, b);
  json d{{"A", grade::to_json(A)},
         {"b", grade::to_json(VectorXd(b.col(0)))},
         {"c", grade::to_json(VectorXd(grade::random_matrix(g, 4, 1).col(0)))},
         {"x0", grade::to_json(VectorXd(grade::random_matrix(g, 4, 1, -1.0, 1.0).col(0)))}};
  json sets = json::array();
  sets.push_back(json::array());
  for (int k = 0; k < 4; ++k) sets.back().push_back(-0.5 - k * grade::uniform(g, 0.5, 1.0));
  const double s = grade::uniform(g, 0.5, 2.0), w = grade::uniform(g, 0.5, 2.0);
  sets.push_back(json::array({json::array({-s, w}), json::array({-s, -w}), -grade::uniform(g, 1.0, 3.0), -grade::uniform(g, 1.0, 3.0)}));
  const double p = grade::uniform(g, 1.0, 3.0);
  sets.push_back(json::array({-p, -p, -p, -p}));
  d["pole_sets"] = sets;
  json ws = json::array();
  for (int k = 0; k < 3; ++k) ws.push_back(json::array({std::pow(10.0, grade::uniform(g, -1.0, 3.0)), std::pow(10.0, grade::uniform(g, -1.0, 3.0))}));
  d["weights"] = ws;
  return d;
}

json ex08_random_1(std::mt19937_64& g) {
  const MatrixXd A = random_oscillator(g);
  json x0s = json::array();
  for (int k = 0; k < 2; ++k) x0s.push_back(grade::to_json(VectorXd(grade::random_matrix(g, 3, 1, -1.0, 1.0).col(0))));
  return {{"A1", grade::to_json(A)},
          {"b1", grade::to_json(VectorXd(grade::random_matrix(g, 3, 1).col(0)))},
          {"c1", grade::to_json(VectorXd(grade::random_matrix(g, 3, 1).col(0)))},
          {"x0s1", x0s},
          {"sine_amplitude", std::round(grade::uniform(g, 1.0, 6.0))},
          {"sine_omega", std::round(grade::uniform(g, 0.5, 3.0) * 10.0) / 10.0}};
}

TEST(ex08, item1_responses) {
  GRADE(3, "演習8-1: |sI - A| (descending coefficients), its roots, and x, y of the free responses (u = 0), the step "
           "response (u = 1) and the response to u = a sin(ωt) from x(0) = 0, sampled at sample_times. Reread 4-2 "
           "(responses) and 5-1 (poles); ctl::charpoly, ctl::pole, ctl::initial, ctl::step, ctl::lsim.");
  grade::check_variants("1", ex08_lecture(), ex08_random_1, [](const grade::Variant& v, const json& a) {
    const MatrixXd A = grade::matrix(v.data["A1"], "A1"), b = grade::vector(v.data["b1"], "b1"),
                   c = grade::vector(v.data["c1"], "c1").transpose();
    const VectorXd times = grade::vector(v.data["sample_times"], "sample_times");
    const VectorXd p = ctl::charpoly(A);
    if (!grade::same_polynomial(v.label + ": |sI - A|", grade::vector(grade::get(a, "charpoly"), "charpoly"), p, 1e-9)) return false;
    if (!grade::same_roots(v.label + ": poles", grade::complex_vector(grade::get(a, "poles"), "poles"), p, 1e-8)) return false;
    const json& initial = grade::get(a, "initial");
    const auto x0s = v.data["x0s1"];
    if (!grade::is_list(initial, x0s.size(),
                        v.label + ": expected one initial response per x0 (" + std::to_string(x0s.size()) + ")"))
      return false;
    auto states = [&](const std::function<VectorXd(double)>& f) {
      MatrixXd X(times.size(), 3);
      for (Eigen::Index k = 0; k < times.size(); ++k) X.row(k) = f(times(k)).transpose();
      return X;
    };
    for (std::size_t k = 0; k < x0s.size(); ++k) {
      const VectorXd x0 = grade::vector(x0s[k], "x0");
      if (!grade::check_run(v.label + ": initial response from x0 #" + std::to_string(k + 1), initial[k],
                            states([&](double t) { return grade::x_at(A, x0, t); }), c, nullptr, 1e-8))
        return false;
    }
    if (!grade::check_run(v.label + ": step response", grade::get(a, "step"),
                          states([&](double t) { return grade::step_state(A, b, t); }), c, nullptr, 1e-8))
      return false;
    // u = a sin ωt is smooth, not piecewise constant: a zero-order hold (lsim's default) is first
    // order in dt, a first-order hold second order; both are within this tolerance at dt = 1e-3.
    const double amp = grade::number(v.data["sine_amplitude"]), omega = grade::number(v.data["sine_omega"]);
    if (!grade::check_run(v.label + ": response to u = " + std::to_string(amp) + " sin(" + std::to_string(omega) + " t)",
                          grade::get(a, "sine"), states([&](double t) { return sine_state(A, b, amp, omega, t); }), c, nullptr, 5e-3))
      return false;
    return true;
  });
}

// K for u = -Kx: A - bK must have the poles.
bool check_placed_gain(const std::string& what, const MatrixXd& A, const MatrixXd& b, const MatrixXd& K, const VectorXcd& poles) {
  if (K.rows() != 1 || K.cols() != A.rows()) return grade::wrong(what + ": K must be 1 x " + std::to_string(A.rows()));
  return grade::places_poles(what, A - b * K, A + b * K, ctl::poly(poles),
                             "your K places the poles for u = +Kx (the lecture's sign); the answer is the gain for u = -Kx, as "
                             "MATLAB's acker returns it (符号に注意)",
                             "|sI - (A - bK)| against the polynomial of the poles");
}

TEST(ex08, item2_pole_placement) {
  GRADE(3, "演習8-2: for each pole set, the gain K (1 x n) for u = -Kx such that A - bK has exactly those poles. "
           "Reread 8-1, (8-5) (Ackermann); ctl::acker(A, b, poles) or ctl::place.");
  grade::check_variants("2", ex08_lecture(), ex08_random, [](const grade::Variant& v, const json& a) {
    const Ex08Data d = ex08_data(v.data);
    const json& gains = grade::get(a, "gains");
    if (!grade::is_list(gains, v.data["pole_sets"].size(), v.label + ": expected one gain per pole set")) return false;
    for (std::size_t k = 0; k < gains.size(); ++k) {
      const VectorXcd poles = grade::complex_vector(v.data["pole_sets"][k], "pole_sets");
      if (!check_placed_gain(v.label + ", pole set " + std::to_string(k + 1), d.A, d.b,
                             grade::matrix(grade::get(gains[k], "K"), "K"), poles))
        return false;
    }
    return true;
  });
}

TEST(ex08, item3_closed_loop_responses) {
  GRADE(3, "演習8-3: for each pole set, the response of x' = (A - bK)x from x0 with the gain of item 2: x, the output "
           "y = cx and the input u = -Kx at sample_times (and their peaks). Reread 8-1 (8-3); ctl::initial on "
           "ctl::ss(A - b*K, b, c, 0), u = -x K'.");
  grade::check_variants("3", ex08_lecture(), ex08_random, [](const grade::Variant& v, const json& a) {
    const Ex08Data d = ex08_data(v.data);
    const json& runs = grade::get(a, "runs");
    if (!grade::is_list(runs, v.data["pole_sets"].size(), v.label + ": expected one response per pole set")) return false;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const MatrixXd K = ctl::acker(d.A, d.b, grade::complex_vector(v.data["pole_sets"][k], "pole_sets"));
      const MatrixXd F = d.A - d.b * K;
      const std::string what = v.label + ", pole set " + std::to_string(k + 1);
      if (!grade::check_run(what, runs[k], grade::free_states(F, d.x0, d.times), d.c, &K, 1e-6)) return false;
      if (!grade::check_peaks(what, runs[k], F, d.b, d.c, K, d.x0, v.data, 1e-6)) return false;
    }
    return true;
  });
}

// 演習8-4 to 8-6: one answer of `list` per weighting (q, r) of the data, each checked by `check`
// against the optimal design for Q = qI, R = r (`what` names the weighting); false at the first
// that fails. `one` says what each answer is ("one design per weighting").
using Ex08DesignCheck =
    std::function<bool(const Ex08Data& d, const ctl::LqrResult& ref, const json& answer, const std::string& what)>;
bool ex08_check_weightings(const grade::Variant& v, const json& list, const std::string& one, const Ex08DesignCheck& check) {
  const Ex08Data d = ex08_data(v.data);
  if (!grade::is_list(list, v.data["weights"].size(), v.label + ": expected " + one)) return false;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const double q = grade::number(v.data["weights"][k][0]), r = grade::number(v.data["weights"][k][1]);
    const ctl::LqrResult ref = ctl::lqr(d.A, d.b, q * MatrixXd::Identity(4, 4), MatrixXd::Constant(1, 1, r));
    if (!check(d, ref, list[k], v.label + ", Q = " + std::to_string(q) + " I, r = " + std::to_string(r))) return false;
  }
  return true;
}

TEST(ex08, item4_lqr) {
  GRADE(3, "演習8-4: for each weighting Q = qI, R = r, the optimal gain K (u = -Kx) and the positive definite solution "
           "P of the Riccati equation. Reread 8-2 (8-16)-(8-18); ctl::lqr(A, b, Q, R) returns {K, S, poles}.");
  grade::check_variants("4", ex08_lecture(), ex08_random, [](const grade::Variant& v, const json& a) {
    return ex08_check_weightings(
        v, grade::get(a, "designs"), "one design per weighting",
        [](const Ex08Data&, const ctl::LqrResult& ref, const json& design, const std::string& what) {
          return grade::close(what + ": K", grade::matrix(grade::get(design, "K"), "K"), ref.K, 1e-6, 1e-9) &&
                 grade::close(what + ": P", grade::matrix(grade::get(design, "P"), "P"), ref.S, 1e-6, 1e-9);
        });
  });
}

TEST(ex08, item5_lqr_poles) {
  GRADE(2, "演習8-5: for each weighting, the closed-loop poles: the eigenvalues of A - bK with the optimal K of item 4. "
           "Reread 8-2 and 5-1; (A - b*K).eigenvalues() or ctl::lqr(...).poles.");
  grade::check_variants("5", ex08_lecture(), ex08_random, [](const grade::Variant& v, const json& a) {
    return ex08_check_weightings(
        v, grade::get(a, "designs"), "one pole list per weighting",
        [](const Ex08Data& d, const ctl::LqrResult& ref, const json& design, const std::string& what) {
          return grade::same_roots(what + ": closed-loop poles",
                                   grade::complex_vector(grade::get(design, "poles"), "poles"),
                                   ctl::charpoly(d.A - d.b * ref.K), 1e-7);
        });
  });
}

TEST(ex08, item6_lqr_initial_responses) {
  GRADE(3, "演習8-6: for each weighting, the initial response of the optimal regulator from x0: x, y = cx and u = -Kx "
           "at sample_times (and their peaks). Reread 8-2; ctl::lqr, then ctl::initial on ctl::ss(A - b*K, b, c, 0).");
  grade::check_variants("6", ex08_lecture(), ex08_random, [](const grade::Variant& v, const json& a) {
    return ex08_check_weightings(
        v, grade::get(a, "runs"), "one response per weighting",
        [&v](const Ex08Data& d, const ctl::LqrResult& ref, const json& run, const std::string& what) {
          const MatrixXd F = d.A - d.b * ref.K;
          return grade::check_run(what, run, grade::free_states(F, d.x0, d.times), d.c, &ref.K, 1e-6) &&
                 grade::check_peaks(what, run, F, d.b, d.c, ref.K, d.x0, v.data, 1e-6);
        });
  });
}

}  // namespace
