// The graded tests of the exercises: one TEST per item, named exNN.itemK_what, each with its
// points and a hint for the student (GRADE). Every test runs the program on the lecture's data
// and on seeded random variants (so an answer typed in from the lecture fails) and compares with
// references computed here by ctl from the data it generated — never with numbers of the
// program under test, and never with numbers written into this file (the lecture's data is data).
#include <ctl/ctl.hpp>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "grader.hpp"

using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;
using grade::json;

namespace {

constexpr int kRandomVariants = 3;

// The lecture's data and `count` random variants (the keys `random` returns replace the lecture's).
std::vector<grade::Variant> variants(const json& lecture, const std::string& salt,
                                     const std::function<json(std::mt19937_64&)>& random) {
  std::vector<grade::Variant> out{{"the lecture's data", lecture}};
  std::mt19937_64 g = grade::rng(salt);
  for (int k = 1; k <= kRandomVariants; ++k) {
    json d = lecture;
    const json r = random(g);
    for (auto it = r.begin(); it != r.end(); ++it) d[it.key()] = it.value();
    out.push_back({"random variant " + std::to_string(k), d});
  }
  return out;
}

MatrixXd random_matrix(std::mt19937_64& g, Eigen::Index n, Eigen::Index m, double lo = -2.0, double hi = 2.0) {
  MatrixXd M(n, m);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < m; ++j) M(i, j) = std::round(grade::uniform(g, lo, hi) * 100.0) / 100.0;
  return M;
}

// A random controllable (A, b) with n states, reasonably conditioned (the answers of any correct
// method then agree to far better than the tolerances).
void random_controllable(std::mt19937_64& g, Eigen::Index n, MatrixXd& A, MatrixXd& b) {
  for (;;) {
    A = random_matrix(g, n, n);
    b = random_matrix(g, n, 1);
    const Eigen::JacobiSVD<MatrixXd> svd(ctl::ctrb(A, b));
    const VectorXd s = svd.singularValues();
    if (s(n - 1) > 0 && s(0) / s(n - 1) < 1e3 && A.cwiseAbs().maxCoeff() > 0.5) return;
  }
}

// A random 3-state system with a real pole and a lightly damped (or slightly unstable) pair.
MatrixXd random_oscillator(std::mt19937_64& g) {
  for (;;) {
    const double lambda = grade::uniform(g, -2.0, -0.2), sigma = grade::uniform(g, -0.3, 0.05), omega = grade::uniform(g, 0.5, 3.0);
    MatrixXd J = MatrixXd::Zero(3, 3);
    J(0, 0) = lambda;
    J(1, 1) = J(2, 2) = sigma;
    J(1, 2) = omega;
    J(2, 1) = -omega;
    const MatrixXd T = random_matrix(g, 3, 3, -1.0, 1.0) + 1.5 * MatrixXd::Identity(3, 3);
    const Eigen::JacobiSVD<MatrixXd> svd(T);
    if (svd.singularValues()(0) / svd.singularValues()(2) > 10.0) continue;
    return T * J * T.inverse();
  }
}

VectorXd x_at(const MatrixXd& A, const VectorXd& x0, double t) { return ctl::expm(A * t) * x0; }

// x(t) of x' = Ax + b·1 from 0: the upper block of e^{[A b; 0 0]t}[0; 1].
VectorXd step_state(const MatrixXd& A, const MatrixXd& b, double t) {
  const Eigen::Index n = A.rows();
  MatrixXd M = MatrixXd::Zero(n + 1, n + 1);
  M.topLeftCorner(n, n) = A;
  M.topRightCorner(n, 1) = b;
  VectorXd z = VectorXd::Zero(n + 1);
  z(n) = 1.0;
  return (ctl::expm(M * t) * z).head(n);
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

// The samples of a run in the answer, checked against states X (one row per sample time).
bool check_run(const std::string& what, const json& run, const MatrixXd& X, const MatrixXd& c, const MatrixXd* K,
               double rtol) {
  const double scale = std::max(1.0, X.cwiseAbs().maxCoeff());
  bool ok = grade::close(what + ": x at the sample times", grade::matrix(grade::get(run, "x"), "x"), X, 0.0, rtol * scale);
  const VectorXd y = X * c.transpose();
  ok = ok && grade::close(what + ": y = cx at the sample times", grade::vector(grade::get(run, "y"), "y"), y, 0.0,
                          rtol * std::max(1.0, y.cwiseAbs().maxCoeff()));
  if (K && ok) {
    const VectorXd u = -X * K->transpose();
    ok = grade::close(what + ": u = -Kx at the sample times", grade::vector(grade::get(run, "u"), "u"), u, 0.0,
                      rtol * std::max(1.0, u.cwiseAbs().maxCoeff()));
  }
  return ok;
}

// ---------------------------------------------------------------------------------------------
// 演習8
// ---------------------------------------------------------------------------------------------

json ex08_lecture() {
  return json::parse(R"({
    "A1": [[0, 1, 0], [0, 0, 1], [-9, -9, -1]], "b1": [0, 0, 1], "c1": [9, 0, 1],
    "x0s1": [[1, 0, 0], [0, 1, 0]], "sine_amplitude": 5, "sine_omega": 1, "t_end1": 20, "dt1": 0.001,
    "A": [[0, 1, 3, -1], [0, -1, -2, 2], [-1, 0, -2, -1], [-1, 0, -3, 0]], "b": [0, 0, 1, 0], "c": [1, 0, 0, 0],
    "pole_sets": [[-1, -1, -1, -1], [-3, -3, -3, -3]], "x0": [1, 0, 1, 0],
    "weights": [[1, 1], [1, 1000], [1000, 1]], "t_end": 15, "dt": 0.005, "sample_times": [1, 2, 5, 10]})");
}

struct Ex08Data {
  MatrixXd A, b, c;
  VectorXd x0, times;
};
Ex08Data ex08_data(const json& d) {
  Ex08Data p{grade::matrix(d["A"], "A"), grade::vector(d["b"], "b"), grade::vector(d["c"], "c").transpose(),
             grade::vector(d["x0"], "x0"), grade::vector(d["sample_times"], "sample_times")};
  return p;
}

// Random variants of the 4-state data: a random controllable system, pole sets (distinct real,
// a complex pair, a repeated pole), a random x0 and weights over five decades.
json ex08_random(std::mt19937_64& g) {
  MatrixXd A, b;
  random_controllable(g, 4, A, b);
  json d{{"A", grade::to_json(A)}, {"b", grade::to_json(VectorXd(b.col(0)))}, {"c", grade::to_json(VectorXd(random_matrix(g, 4, 1).col(0)))},
         {"x0", grade::to_json(VectorXd(random_matrix(g, 4, 1, -1.0, 1.0).col(0)))}};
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
  for (int k = 0; k < 2; ++k) x0s.push_back(grade::to_json(VectorXd(random_matrix(g, 3, 1, -1.0, 1.0).col(0))));
  return {{"A1", grade::to_json(A)},
          {"b1", grade::to_json(VectorXd(random_matrix(g, 3, 1).col(0)))},
          {"c1", grade::to_json(VectorXd(random_matrix(g, 3, 1).col(0)))},
          {"x0s1", x0s},
          {"sine_amplitude", std::round(grade::uniform(g, 1.0, 6.0))},
          {"sine_omega", std::round(grade::uniform(g, 0.5, 3.0) * 10.0) / 10.0}};
}

TEST(ex08, item1_responses) {
  GRADE(3, "演習8-1: |sI - A| (descending coefficients), its roots, and x, y of the free responses (u = 0), the step "
           "response (u = 1) and the response to u = a sin(ωt) from x(0) = 0, sampled at sample_times. Reread 4-2 "
           "(responses) and 5-1 (poles); ctl::charpoly, ctl::pole, ctl::initial, ctl::step, ctl::lsim.");
  for (const grade::Variant& v : variants(ex08_lecture(), "ex08.item1", ex08_random_1)) {
    SCOPED_TRACE("the data of " + v.label + " (what --input got): " + v.data.dump());
    const auto a = grade::run_item("1", v.data, v.label);
    if (!a) return;
    const MatrixXd A = grade::matrix(v.data["A1"], "A1"), b = grade::vector(v.data["b1"], "b1"),
                   c = grade::vector(v.data["c1"], "c1").transpose();
    const VectorXd times = grade::vector(v.data["sample_times"], "sample_times");
    const VectorXd p = ctl::charpoly(A);
    if (!grade::same_polynomial(v.label + ": |sI - A|", grade::vector(grade::get(*a, "charpoly"), "charpoly"), p, 1e-9)) return;
    if (!grade::same_roots(v.label + ": poles", grade::complex_vector(grade::get(*a, "poles"), "poles"), p, 1e-8)) return;
    const json& initial = grade::get(*a, "initial");
    const auto x0s = v.data["x0s1"];
    if (!initial.is_array() || initial.size() != x0s.size()) {
      grade::wrong(v.label + ": expected one initial response per x0 (" + std::to_string(x0s.size()) + ")");
      return;
    }
    auto states = [&](const std::function<VectorXd(double)>& f) {
      MatrixXd X(times.size(), 3);
      for (Eigen::Index k = 0; k < times.size(); ++k) X.row(k) = f(times(k)).transpose();
      return X;
    };
    for (std::size_t k = 0; k < x0s.size(); ++k) {
      const VectorXd x0 = grade::vector(x0s[k], "x0");
      if (!check_run(v.label + ": initial response from x0 #" + std::to_string(k + 1), initial[k],
                     states([&](double t) { return x_at(A, x0, t); }), c, nullptr, 1e-8))
        return;
    }
    if (!check_run(v.label + ": step response", grade::get(*a, "step"), states([&](double t) { return step_state(A, b, t); }), c,
                   nullptr, 1e-8))
      return;
    // u = a sin ωt is smooth, not piecewise constant: a zero-order hold (lsim's default) is first
    // order in dt, a first-order hold second order; both are within this tolerance at dt = 1e-3.
    const double amp = grade::number(v.data["sine_amplitude"]), omega = grade::number(v.data["sine_omega"]);
    if (!check_run(v.label + ": response to u = " + std::to_string(amp) + " sin(" + std::to_string(omega) + " t)",
                   grade::get(*a, "sine"), states([&](double t) { return sine_state(A, b, amp, omega, t); }), c, nullptr, 5e-3))
      return;
  }
}

// K for u = -Kx: |sI - (A - bK)| must be the polynomial of the poles. The coefficients are
// compared (not eigenvalues: a repeated pole's computed eigenvalues scatter by eps^(1/4)).
bool check_placed_gain(const std::string& what, const MatrixXd& A, const MatrixXd& b, const MatrixXd& K, const VectorXcd& poles) {
  if (K.rows() != 1 || K.cols() != A.rows()) return grade::wrong(what + ": K must be 1 x " + std::to_string(A.rows()));
  const VectorXd want = ctl::poly(poles);
  const VectorXd got = ctl::charpoly(A - b * K);
  const double tol = 1e-7 * std::max(1.0, want.cwiseAbs().maxCoeff());
  if ((got - want).cwiseAbs().maxCoeff() <= tol) return true;
  if ((ctl::charpoly(A + b * K) - want).cwiseAbs().maxCoeff() <= tol)
    return grade::wrong(what + ": your K places the poles for u = +Kx (the lecture's sign); the answer is the gain for "
                               "u = -Kx, as MATLAB's acker returns it (符号に注意)");
  return grade::same_polynomial(what + ": |sI - (A - bK)| against the polynomial of the poles", got, want, 1e-7);
}

TEST(ex08, item2_pole_placement) {
  GRADE(3, "演習8-2: for each pole set, the gain K (1 x n) for u = -Kx such that A - bK has exactly those poles. "
           "Reread 8-1, (8-5) (Ackermann); ctl::acker(A, b, poles) or ctl::place.");
  for (const grade::Variant& v : variants(ex08_lecture(), "ex08.item2", ex08_random)) {
    SCOPED_TRACE("the data of " + v.label + " (what --input got): " + v.data.dump());
    const auto a = grade::run_item("2", v.data, v.label);
    if (!a) return;
    const Ex08Data d = ex08_data(v.data);
    const json& gains = grade::get(*a, "gains");
    if (!gains.is_array() || gains.size() != v.data["pole_sets"].size()) {
      grade::wrong(v.label + ": expected one gain per pole set");
      return;
    }
    for (std::size_t k = 0; k < gains.size(); ++k) {
      const VectorXcd poles = grade::complex_vector(v.data["pole_sets"][k], "pole_sets");
      if (!check_placed_gain(v.label + ", pole set " + std::to_string(k + 1), d.A, d.b,
                             grade::matrix(grade::get(gains[k], "K"), "K"), poles))
        return;
    }
  }
}

// The states of x' = Fx from x0 at the sample times.
MatrixXd free_states(const MatrixXd& F, const VectorXd& x0, const VectorXd& times) {
  MatrixXd X(times.size(), F.rows());
  for (Eigen::Index k = 0; k < times.size(); ++k) X.row(k) = x_at(F, x0, times(k)).transpose();
  return X;
}

// The peaks of |y| and |u| over the grid 0:dt:t_end, by ctl on the same grid.
bool check_peaks(const std::string& what, const json& run, const MatrixXd& F, const MatrixXd& b, const MatrixXd& c,
                 const MatrixXd& K, const VectorXd& x0, const json& data) {
  const double t_end = grade::number(data["t_end"]), dt = grade::number(data["dt"]);
  const VectorXd t = VectorXd::LinSpaced(static_cast<Eigen::Index>(std::round(t_end / dt)) + 1, 0.0, t_end);
  const ctl::Response r = ctl::initial(ctl::ss(F, b, c, MatrixXd::Zero(1, 1)), x0, t);
  const double peak_y = r.y.cwiseAbs().maxCoeff(), peak_u = (r.x * K.transpose()).cwiseAbs().maxCoeff();
  return grade::close(what + ": max |y| over the grid", grade::number(grade::get(run, "peak_y")), peak_y, 1e-6, 1e-9) &&
         grade::close(what + ": max |u| over the grid", grade::number(grade::get(run, "peak_u")), peak_u, 1e-6, 1e-9);
}

TEST(ex08, item3_closed_loop_responses) {
  GRADE(3, "演習8-3: for each pole set, the response of x' = (A - bK)x from x0 with the gain of item 2: x, the output "
           "y = cx and the input u = -Kx at sample_times (and their peaks). Reread 8-1 (8-3); ctl::initial on "
           "ctl::ss(A - b*K, b, c, 0), u = -x K'.");
  for (const grade::Variant& v : variants(ex08_lecture(), "ex08.item3", ex08_random)) {
    SCOPED_TRACE("the data of " + v.label + " (what --input got): " + v.data.dump());
    const auto a = grade::run_item("3", v.data, v.label);
    if (!a) return;
    const Ex08Data d = ex08_data(v.data);
    const json& runs = grade::get(*a, "runs");
    if (!runs.is_array() || runs.size() != v.data["pole_sets"].size()) {
      grade::wrong(v.label + ": expected one response per pole set");
      return;
    }
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const MatrixXd K = ctl::acker(d.A, d.b, grade::complex_vector(v.data["pole_sets"][k], "pole_sets"));
      const MatrixXd F = d.A - d.b * K;
      const std::string what = v.label + ", pole set " + std::to_string(k + 1);
      if (!check_run(what, runs[k], free_states(F, d.x0, d.times), d.c, &K, 1e-6)) return;
      if (!check_peaks(what, runs[k], F, d.b, d.c, K, d.x0, v.data)) return;
    }
  }
}

TEST(ex08, item4_lqr) {
  GRADE(3, "演習8-4: for each weighting Q = qI, R = r, the optimal gain K (u = -Kx) and the positive definite solution "
           "P of the Riccati equation. Reread 8-2 (8-16)-(8-18); ctl::lqr(A, b, Q, R) returns {K, S, poles}.");
  for (const grade::Variant& v : variants(ex08_lecture(), "ex08.item4", ex08_random)) {
    SCOPED_TRACE("the data of " + v.label + " (what --input got): " + v.data.dump());
    const auto a = grade::run_item("4", v.data, v.label);
    if (!a) return;
    const Ex08Data d = ex08_data(v.data);
    const json& designs = grade::get(*a, "designs");
    if (!designs.is_array() || designs.size() != v.data["weights"].size()) {
      grade::wrong(v.label + ": expected one design per weighting");
      return;
    }
    for (std::size_t k = 0; k < designs.size(); ++k) {
      const double q = grade::number(v.data["weights"][k][0]), r = grade::number(v.data["weights"][k][1]);
      const ctl::LqrResult ref = ctl::lqr(d.A, d.b, q * MatrixXd::Identity(4, 4), MatrixXd::Constant(1, 1, r));
      const std::string what = v.label + ", Q = " + std::to_string(q) + " I, r = " + std::to_string(r);
      if (!grade::close(what + ": K", grade::matrix(grade::get(designs[k], "K"), "K"), ref.K, 1e-6, 1e-9)) return;
      if (!grade::close(what + ": P", grade::matrix(grade::get(designs[k], "P"), "P"), ref.S, 1e-6, 1e-9)) return;
    }
  }
}

TEST(ex08, item5_lqr_poles) {
  GRADE(2, "演習8-5: for each weighting, the closed-loop poles: the eigenvalues of A - bK with the optimal K of item 4. "
           "Reread 8-2 and 5-1; (A - b*K).eigenvalues() or ctl::lqr(...).poles.");
  for (const grade::Variant& v : variants(ex08_lecture(), "ex08.item5", ex08_random)) {
    SCOPED_TRACE("the data of " + v.label + " (what --input got): " + v.data.dump());
    const auto a = grade::run_item("5", v.data, v.label);
    if (!a) return;
    const Ex08Data d = ex08_data(v.data);
    const json& designs = grade::get(*a, "designs");
    if (!designs.is_array() || designs.size() != v.data["weights"].size()) {
      grade::wrong(v.label + ": expected one pole list per weighting");
      return;
    }
    for (std::size_t k = 0; k < designs.size(); ++k) {
      const double q = grade::number(v.data["weights"][k][0]), r = grade::number(v.data["weights"][k][1]);
      const MatrixXd K = ctl::lqr(d.A, d.b, q * MatrixXd::Identity(4, 4), MatrixXd::Constant(1, 1, r)).K;
      const std::string what = v.label + ", Q = " + std::to_string(q) + " I, r = " + std::to_string(r);
      if (!grade::same_roots(what + ": closed-loop poles", grade::complex_vector(grade::get(designs[k], "poles"), "poles"),
                             ctl::charpoly(d.A - d.b * K), 1e-7))
        return;
    }
  }
}

TEST(ex08, item6_lqr_initial_responses) {
  GRADE(3, "演習8-6: for each weighting, the initial response of the optimal regulator from x0: x, y = cx and u = -Kx "
           "at sample_times (and their peaks). Reread 8-2; ctl::lqr, then ctl::initial on ctl::ss(A - b*K, b, c, 0).");
  for (const grade::Variant& v : variants(ex08_lecture(), "ex08.item6", ex08_random)) {
    SCOPED_TRACE("the data of " + v.label + " (what --input got): " + v.data.dump());
    const auto a = grade::run_item("6", v.data, v.label);
    if (!a) return;
    const Ex08Data d = ex08_data(v.data);
    const json& runs = grade::get(*a, "runs");
    if (!runs.is_array() || runs.size() != v.data["weights"].size()) {
      grade::wrong(v.label + ": expected one response per weighting");
      return;
    }
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const double q = grade::number(v.data["weights"][k][0]), r = grade::number(v.data["weights"][k][1]);
      const MatrixXd K = ctl::lqr(d.A, d.b, q * MatrixXd::Identity(4, 4), MatrixXd::Constant(1, 1, r)).K;
      const MatrixXd F = d.A - d.b * K;
      const std::string what = v.label + ", Q = " + std::to_string(q) + " I, r = " + std::to_string(r);
      if (!check_run(what, runs[k], free_states(F, d.x0, d.times), d.c, &K, 1e-6)) return;
      if (!check_peaks(what, runs[k], F, d.b, d.c, K, d.x0, v.data)) return;
    }
  }
}

}  // namespace
