// The graded tests of 演習9 (observer gains, the estimation error, the observer-based regulator): one
// TEST per item, named ex09.itemK_what, with its points and a hint for the student (GRADE). Each
// runs the program on the lecture's data and on seeded random variants (grade::check_variants: an
// answer typed in from the lecture fails) and compares with references computed here by ctl from
// the data it generated — never with numbers of the program under test, nor with numbers written
// into this file (the lecture's data is data).
#include <Eigen/Dense>
#include <ctl/ctl.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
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

json ex09_lecture() { return ctl_test::lecture_input("ex09"); }

struct Ex09Data {
  MatrixXd A, b, c;
  VectorXd x0, xhat0, times;
};
Ex09Data ex09_data(const json& d) {
  return {grade::matrix(d["A"], "A"), grade::vector(d["b"], "b"), grade::vector(d["c"], "c").transpose(),
          grade::vector(d["x0"], "x0"), grade::vector(d["xhat0"], "xhat0"), grade::vector(d["sample_times"], "sample_times")};
}

// Four poles: distinct real, a complex pair with two real, or one repeated pole.
json ex09_pole_set(std::mt19937_64& g, int kind) {
  if (kind == 0) {
    json s = json::array();
    for (int k = 0; k < 4; ++k) s.push_back(-0.5 - k * grade::uniform(g, 0.5, 1.0));
    return s;
  }
  if (kind == 1) {
    const double s = grade::uniform(g, 0.5, 2.0), w = grade::uniform(g, 0.5, 2.0);
    return json::array({json::array({-s, w}), json::array({-s, -w}), -grade::uniform(g, 1.0, 3.0), -grade::uniform(g, 1.0, 3.0)});
  }
  const double p = grade::uniform(g, 1.0, 4.0);
  return json::array({-p, -p, -p, -p});
}

// Random variants: a random controllable and observable 4-state system, two observer pole sets
// and two regulator pole sets of different kinds, random x0 and x̂(0) and noise intensities.
json ex09_random_once(std::mt19937_64& g);

// Variants whose observer-based loops stay moderate (‖[x; x̂](t)‖ below 100 at the sample times for
// every pairing): a repeated pole of K and of L together on a random plant can give a transient of
// 10⁴ whose simulation, by any correct method, is only good to about 1e-4 relative.
json ex09_random(std::mt19937_64& g) {
  for (;;) {
    const json d = ex09_random_once(g);
    const MatrixXd A = grade::matrix(d["A"], "A"), b = grade::vector(d["b"], "b"), c = grade::vector(d["c"], "c").transpose();
    const Eigen::Index n = A.rows();
    VectorXd z0(2 * n);
    z0 << grade::vector(d["x0"], "x0"), grade::vector(d["xhat0"], "xhat0");
    double peak = 0.0;
    for (const json& kp : d["pole_sets"])
      for (const json& lp : d["observer_pole_sets"]) {
        const MatrixXd K = ctl::acker(A, b, grade::complex_vector(kp, "pole_sets"));
        const MatrixXd L = ctl::observer_gain(A, c, grade::complex_vector(lp, "observer_pole_sets"));
        MatrixXd M(2 * n, 2 * n);
        M << A, -b * K, L * c, A - b * K - L * c;
        for (double t : {0.5, 1.0, 2.0, 3.0, 5.0, 10.0}) peak = std::max(peak, (ctl::expm(M * t) * z0).norm());
      }
    if (peak < 100.0) return d;
  }
}

json ex09_random_once(std::mt19937_64& g) {
  MatrixXd A, b, c;
  for (;;) {
    grade::random_controllable(g, 4, A, b);
    c = grade::random_matrix(g, 1, 4);
    if (ctl::cond(ctl::obsv(A, c)) < 1e3) break;
  }
  const int lk = grade::uniform_int(g, 0, 2), kk = grade::uniform_int(g, 0, 2);
  return {{"A", grade::to_json(A)},
          {"b", grade::to_json(VectorXd(b.col(0)))},
          {"c", grade::to_json(VectorXd(c.row(0).transpose()))},
          {"observer_pole_sets", json::array({ex09_pole_set(g, lk), ex09_pole_set(g, (lk + 1) % 3)})},
          {"pole_sets", json::array({ex09_pole_set(g, kk), ex09_pole_set(g, (kk + 2) % 3)})},
          {"x0", grade::to_json(VectorXd(grade::random_matrix(g, 4, 1, -1.0, 1.0).col(0)))},
          {"xhat0", grade::to_json(VectorXd(grade::random_matrix(g, 4, 1, -1.0, 1.0).col(0)))},
          {"process_noise", grade::round_to(grade::uniform(g, 0.1, 10.0), 0.01)},
          {"measurement_noise", grade::round_to(grade::uniform(g, 0.1, 10.0), 0.01)}};
}

// L for x̂' = Ax̂ + bu + L(y - cx̂): A - Lc must have the poles.
bool check_observer_gain(const std::string& what, const MatrixXd& A, const MatrixXd& c, const MatrixXd& L, const VectorXcd& poles) {
  if (L.rows() != A.rows() || L.cols() != 1) return grade::wrong(what + ": L must be " + std::to_string(A.rows()) + " x 1");
  return grade::places_poles(what, A - L * c, A + L * c, ctl::poly(poles),
                             "your L places the poles of A + Lc (the lecture's sign, (9-4) with -L); the answer is the gain of "
                             "x̂' = Ax̂ + bu + L(y - cx̂), MATLAB's place(A', c', p)' (符号に注意)",
                             "|sI - (A - Lc)| against the polynomial of the poles");
}

TEST(ex09, item1_observer_gain) {
  GRADE(3, "演習9-1: for each observer pole set, the gain L (n x 1) of x̂' = Ax̂ + bu + L(y - cx̂) such that A - Lc has "
           "exactly those poles. Reread 9-1 (9-4), (9-5) and the duality (7-21); ctl::observer_gain(A, c, poles).");
  grade::check_variants("1", ex09_lecture(), ex09_random, [](const grade::Variant& v, const json& a) {
    const Ex09Data d = ex09_data(v.data);
    const json& gains = grade::get(a, "gains");
    if (!grade::is_list(gains, v.data["observer_pole_sets"].size(),
                        v.label + ": expected one gain per observer pole set"))
      return false;
    for (std::size_t k = 0; k < gains.size(); ++k) {
      const VectorXcd poles = grade::complex_vector(v.data["observer_pole_sets"][k], "observer_pole_sets");
      if (!check_observer_gain(v.label + ", observer pole set " + std::to_string(k + 1), d.A, d.c,
                               grade::matrix(grade::get(gains[k], "L"), "L"), poles))
        return false;
    }
    return true;
  });
}

TEST(ex09, item2_estimation_error) {
  GRADE(3, "演習9-1: for each observer pole set, the estimation error e = x - x̂ and its norm at sample_times, from x(0) = x0 "
           "and x̂(0) = xhat0: e' = (A - Lc)e. Reread 9-1 (9-5); ctl::initial on ctl::ss(A - L*c, b, c, 0) from x0 - xhat0.");
  grade::check_variants("2", ex09_lecture(), ex09_random, [](const grade::Variant& v, const json& a) {
    const Ex09Data d = ex09_data(v.data);
    const json& runs = grade::get(a, "runs");
    if (!grade::is_list(runs, v.data["observer_pole_sets"].size(),
                        v.label + ": expected one error run per observer pole set"))
      return false;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const MatrixXd L = ctl::observer_gain(d.A, d.c, grade::complex_vector(v.data["observer_pole_sets"][k], "observer_pole_sets"));
      const MatrixXd E = grade::free_states(d.A - L * d.c, d.x0 - d.xhat0, d.times);
      const VectorXd norms = E.rowwise().norm();
      const std::string what = v.label + ", observer pole set " + std::to_string(k + 1);
      const double scale = std::max(1.0, E.cwiseAbs().maxCoeff());
      if (!grade::close(what + ": e = x - x̂ at the sample times", grade::matrix(grade::get(runs[k], "e"), "e"), E, 0.0, 1e-6 * scale))
        return false;
      if (!grade::close(what + ": ‖e‖ at the sample times", grade::vector(grade::get(runs[k], "error_norm"), "error_norm"), norms,
                        0.0, 1e-6 * scale))
        return false;
    }
    return true;
  });
}

TEST(ex09, item3_observer_regulator) {
  GRADE(4, "演習9-2: for every pairing of a regulator pole set (K of 演習8-2, u = -Kx̂) and an observer pole set (L of item 1), "
           "the response of the loop (9-15) from x(0) = x0, x̂(0) = xhat0: [x, x̂], y = cx and u = -Kx̂ at sample_times, "
           "the peaks of |y| and |u|, and |sI - M| of the loop's matrix M. Reread 9-3 (9-14)-(9-16); "
           "ctl::observer_regulator(ctl::ss(A, b, c, 0), K, L), ctl::initial from [x0; xhat0], ctl::charpoly.");
  grade::check_variants("3", ex09_lecture(), ex09_random, [](const grade::Variant& v, const json& a) {
    const Ex09Data d = ex09_data(v.data);
    const Eigen::Index n = d.A.rows();
    const json& runs = grade::get(a, "runs");
    const std::size_t nk = v.data["pole_sets"].size(), nl = v.data["observer_pole_sets"].size();
    if (!grade::is_list(runs, nk * nl,
                        v.label + ": expected one response per pairing (regulator set, observer set), " +
                            std::to_string(nk * nl)))
      return false;
    VectorXd z0(2 * n);
    z0 << d.x0, d.xhat0;
    for (std::size_t i = 0; i < nk; ++i)
      for (std::size_t j = 0; j < nl; ++j) {
        const MatrixXd K = ctl::acker(d.A, d.b, grade::complex_vector(v.data["pole_sets"][i], "pole_sets"));
        const MatrixXd L = ctl::observer_gain(d.A, d.c, grade::complex_vector(v.data["observer_pole_sets"][j], "observer_pole_sets"));
        // (9-15) in MATLAB's signs: [x'; x̂'] = [A, -bK; Lc, A - bK - Lc][x; x̂]
        MatrixXd M(2 * n, 2 * n);
        M << d.A, -d.b * K, L * d.c, d.A - d.b * K - L * d.c;
        const MatrixXd Z = grade::free_states(M, z0, d.times);
        MatrixXd C2 = MatrixXd::Zero(1, 2 * n), K2 = MatrixXd::Zero(1, 2 * n);
        C2.leftCols(n) = d.c;
        K2.rightCols(n) = K;
        const std::string what = v.label + ", regulator set " + std::to_string(i + 1) + ", observer set " + std::to_string(j + 1);
        const json& run = runs[i * nl + j];
        // 1e-5 relative to the largest state: a repeated pole with a large transient amplifies the
        // rounding of a simulation over thousands of steps to about 1e-6 of the peak
        if (!grade::check_run(what, run, Z, C2, &K2, 1e-5)) return false;
        if (!grade::check_peaks(what, run, M, MatrixXd::Zero(2 * n, 1), C2, K2, z0, v.data, 1e-5)) return false;
        // (9-16): the poles of the loop are those of A - bK and of A - Lc
        const VectorXd want = ctl::conv(ctl::poly(grade::complex_vector(v.data["pole_sets"][i], "pole_sets")),
                                        ctl::poly(grade::complex_vector(v.data["observer_pole_sets"][j], "observer_pole_sets")));
        if (!grade::same_polynomial(what + ": |sI - (9-15)| = |sI - (A - bK)|·|sI - (A - Lc)| (9-16)",
                                    grade::vector(grade::get(run, "charpoly"), "charpoly"), want, 1e-7))
          return false;
      }
    return true;
  });
}

TEST(ex09, item4_kalman_filter) {
  GRADE(3, "演習9 (9-4): the steady-state Kalman filter for Q = q I (process_noise) and R = r (measurement_noise): P, the "
           "positive definite solution of PA' + AP - Pc'r⁻¹cP + Q = 0, the gain L = Pc'/r and the poles of A - Lc. Reread "
           "9-4 (9-17)-(9-20); ctl::lqe with G = I.");
  grade::check_variants("4", ex09_lecture(), ex09_random, [](const grade::Variant& v, const json& a) {
    const Ex09Data d = ex09_data(v.data);
    const Eigen::Index n = d.A.rows();
    const double q = grade::number(v.data["process_noise"]), r = grade::number(v.data["measurement_noise"]);
    const MatrixXd P = grade::matrix(grade::get(a, "P"), "P"), L = grade::matrix(grade::get(a, "L"), "L");
    if (P.rows() != n || P.cols() != n || L.rows() != n || L.cols() != 1)
      return grade::wrong(v.label + ": P must be " + std::to_string(n) + " x " + std::to_string(n) + " and L " + std::to_string(n) + " x 1");
    // (9-20) relative to the size of its terms, and the stabilizing (positive definite) solution
    const MatrixXd Q = q * MatrixXd::Identity(n, n);
    const MatrixXd res = P * d.A.transpose() + d.A * P - P * d.c.transpose() * d.c * P / r + Q;
    const double scale = Q.norm() + 2.0 * d.A.norm() * P.norm() + P.squaredNorm() / r;
    if (!grade::close(v.label + ": the residual of (9-20) relative to its terms", res.norm() / scale, 0.0, 0.0, 1e-9)) return false;
    if (!grade::close(v.label + ": P symmetric", P, MatrixXd(P.transpose()), 1e-9, 1e-12)) return false;
    if (Eigen::LLT<MatrixXd>(0.5 * (P + P.transpose())).info() != Eigen::Success)
      return grade::wrong(v.label + ": P must be positive definite (the stabilizing solution of (9-20))");
    if (!grade::close(v.label + ": L = Pc'/r (9-19)", L, MatrixXd(P * d.c.transpose() / r), 1e-9, 1e-12)) return false;
    return grade::same_roots(v.label + ": the poles of A - Lc", grade::complex_vector(grade::get(a, "poles"), "poles"),
                             ctl::charpoly(d.A - L * d.c), 1e-7);
  });
}

}  // namespace
