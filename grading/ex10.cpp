// The graded tests of 演習10 (the servo with an internal model: the models, the design, the
// tracking): one TEST per item, named ex10.itemK_what, with its points and a hint for the student
// (GRADE). Each runs the program on the lecture's data and on seeded random variants
// (grade::check_variants: an answer typed in from the lecture fails) and compares with references
// computed here by ctl from the data it generated — never with numbers of the program under test,
// nor with numbers written into this file (the lecture's data is data).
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

json ex10_lecture() { return ctl_test::lecture_input("ex10"); }

// Random variants: a second-order plant without zeros (stable or not) and one with a stable real
// zero, the three kinds of reference with random amplitudes and frequency, five distinct poles.
json ex10_random(std::mt19937_64& g) {
  auto r2 = [&](double lo, double hi) { return std::round(grade::uniform(g, lo, hi) * 100.0) / 100.0; };
  json plants = json::array();
  plants.push_back({{"num", json::array({r2(0.5, 3.0)})}, {"den", json::array({1.0, r2(-1.5, 1.5), r2(0.3, 2.0)})}});
  const double g1 = r2(0.5, 2.0);
  plants.push_back({{"num", json::array({g1, g1 * r2(0.5, 3.0)})}, {"den", json::array({1.0, r2(-1.5, 1.5), r2(0.3, 2.0)})}});
  json refs = json::array({json{{"kind", "step"}, {"amplitude", r2(1.0, 4.0)}}, json{{"kind", "ramp"}, {"amplitude", r2(0.5, 3.0)}},
                           json{{"kind", "sine"}, {"amplitude", r2(0.5, 2.0)}, {"omega", std::round(grade::uniform(g, 0.5, 2.0) * 10.0) / 10.0}}});
  json poles = json::array();
  double p = -1.5;
  for (int k = 0; k < 5; ++k) {
    poles.push_back(p);
    p -= r2(0.5, 1.0);
  }
  return {{"plants", plants}, {"references", refs}, {"poles", poles}};
}

// The internal model of a reference of the data (10-5): s, s² or s² + ω².
VectorXd ex10_model(const json& ref) {
  const std::string kind = ref["kind"].get<std::string>();
  if (kind == "step") return (VectorXd(2) << 1, 0).finished();
  if (kind == "ramp") return (VectorXd(3) << 1, 0, 0).finished();
  const double w = grade::number(ref["omega"]);
  return (VectorXd(3) << 1, 0, w * w).finished();
}

ctl::StateSpace ex10_plant(const json& p) {
  return ctl::tf2ss(ctl::tf(grade::vector(p["num"], "num"), grade::vector(p["den"], "den")));
}

VectorXcd ex10_poles(const json& data, Eigen::Index count) {
  return grade::complex_vector(data["poles"], "poles").head(count);
}

TEST(ex10, item1_internal_model) {
  GRADE(2, "演習10: for each reference, its internal model r(s), the unstable modes of R(s): s for a step, s² for a ramp, "
           "s² + ω² for a sine (monic, descending powers). Reread 10-2 (10-5).");
  grade::check_variants("1", ex10_lecture(), ex10_random, [](const grade::Variant& v, const json& a) {
    const json& models = grade::get(a, "models");
    if (!grade::is_list(models, v.data["references"].size(),
                        v.label + ": expected one internal model per reference"))
      return false;
    for (std::size_t j = 0; j < models.size(); ++j) {
      const json& ref = v.data["references"][j];
      if (!grade::same_polynomial(v.label + ", reference " + ref.dump() + ": r(s)", grade::vector(grade::get(models[j], "model"), "model"),
                                  ex10_model(ref), 1e-12))
        return false;
    }
    return true;
  });
}

TEST(ex10, item2_servo_design) {
  GRADE(3, "演習10: for each plant and reference, the gain K (1 x (n + q)) for u = -Kz on the augmented state z = (x, ξ) of "
           "the plant realized by ctl::tf2ss with the internal model of item 1, placing the first n + q poles, and the "
           "closed-loop poles. Reread 10-2 (10-5)-(10-7); ctl::servo_place.");
  grade::check_variants("2", ex10_lecture(), ex10_random, [](const grade::Variant& v, const json& a) {
    const json& designs = grade::get(a, "designs");
    const std::size_t np = v.data["plants"].size(), nr = v.data["references"].size();
    if (!grade::is_list(designs, np * nr,
                        v.label + ": expected one design per plant and reference (" + std::to_string(np * nr) + ")"))
      return false;
    for (std::size_t i = 0; i < np; ++i)
      for (std::size_t j = 0; j < nr; ++j) {
        const json& ref = v.data["references"][j];
        const json& got = designs[i * nr + j];
        const std::string what = v.label + ", plant " + std::to_string(i + 1) + ", reference " + ref.dump();
        const VectorXd model = ex10_model(ref);
        const ctl::ServoPlant sp = ctl::servo_augment(ex10_plant(v.data["plants"][i]), model);
        const Eigen::Index N = sp.A_a.rows();
        const VectorXcd poles = ex10_poles(v.data, N);
        const MatrixXd K = grade::matrix(grade::get(got, "K"), "K");
        if (K.rows() != 1 || K.cols() != N) {
          grade::wrong(what + ": K must be 1 x " + std::to_string(N));
          return false;
        }
        const VectorXd want = ctl::poly(poles);
        if (!grade::places_poles(what, sp.A_a - sp.B_a * K, sp.A_a + sp.B_a * K, want,
                                 "your K places the poles for u = +Kz (the lecture's sign); the answer is the gain for u = -Kz (符号に注意)",
                                 "|sI - (A_a - B_a K)| on the augmented plant of ctl::tf2ss and servo_augment against the polynomial "
                                 "of the poles"))
          return false;
        if (!grade::same_roots(what + ": closed-loop poles", grade::complex_vector(grade::get(got, "poles"), "poles"), want, 1e-7))
          return false;
      }
    return true;
  });
}

// The closed loop of the servo (placed by ctl) driven by its reference, exactly: the reference is
// the output of an exosystem w' = Sw (a step: S = 0; a ramp: the double integrator; a sine: the
// oscillator), appended to the closed loop z' = Fz + B_r r. Returns y and e = r - y at the times.
struct Ex10Ref {
  MatrixXd M, C;  // state (z, w); rows of C: y, r
  VectorXd s0;
};
Ex10Ref ex10_exact(const ctl::ServoDesign& d, const json& ref) {
  const std::string kind = ref["kind"].get<std::string>();
  const double a = grade::number(ref["amplitude"]);
  const Eigen::Index N = d.closed_loop.states();
  const Eigen::Index q = kind == "step" ? 1 : 2;
  MatrixXd S = MatrixXd::Zero(q, q);
  VectorXd w0(q);
  if (kind == "step") {
    w0 << a;
  } else if (kind == "ramp") {
    S(0, 1) = 1.0;  // (r, r')
    w0 << 0.0, a;
  } else {
    const double w = grade::number(ref["omega"]);
    S(0, 1) = w;  // (a sin wt, a cos wt)
    S(1, 0) = -w;
    w0 << 0.0, a;
  }
  Ex10Ref e;
  e.M = MatrixXd::Zero(N + q, N + q);
  e.M.topLeftCorner(N, N) = d.closed_loop.A;
  e.M.block(0, N, N, 1) = d.closed_loop.B.col(0);
  e.M.bottomRightCorner(q, q) = S;
  e.C = MatrixXd::Zero(2, N + q);
  e.C.block(0, 0, 1, N) = d.closed_loop.C.row(0);
  e.C(0, N) = d.closed_loop.D(0, 0);
  e.C(1, N) = 1.0;
  e.s0 = VectorXd::Zero(N + q);
  e.s0.tail(q) = w0;
  return e;
}

// The servo of plant i designed (ctl::servo_place) for the internal model of ref with the data's poles.
ctl::ServoDesign ex10_design(const json& data, std::size_t i, const json& ref) {
  const VectorXd model = ex10_model(ref);
  const ctl::StateSpace P = ex10_plant(data["plants"][i]);
  return ctl::servo_place(P, model, ex10_poles(data, P.states() + model.size() - 1));
}

// A run of items 3 and 4 (the servo d driven by ref from rest) against the exact response: y and e at
// the sample times, e(t_end) and the largest |e| for t >= t_tail on the grid.
bool ex10_check_run(const std::string& what, const json& run, const ctl::ServoDesign& d, const json& ref, const json& data) {
  const double t_end = grade::number(data["t_end"]), dt = grade::number(data["dt"]), t_tail = grade::number(data["t_tail"]);
  const VectorXd times = grade::vector(data["sample_times"], "sample_times");
  const auto steps = static_cast<Eigen::Index>(std::round(t_end / dt)), tail = static_cast<Eigen::Index>(std::round(t_tail / dt));
  const Ex10Ref e = ex10_exact(d, ref);
  VectorXd y(times.size()), err(times.size());
  for (Eigen::Index k = 0; k < times.size(); ++k) {
    const VectorXd o = e.C * ctl::expm(e.M * times(k)) * e.s0;
    y(k) = o(0);
    err(k) = o(1) - o(0);
  }
  // the tail on the grid: from t_tail, one step of e^{M dt} at a time
  const MatrixXd Phi = ctl::expm(e.M * dt);
  VectorXd s = ctl::expm(e.M * (tail * dt)) * e.s0;
  double tail_error = 0.0, final_error = 0.0;
  for (Eigen::Index k = tail; k <= steps; ++k) {
    const VectorXd o = e.C * s;
    final_error = o(1) - o(0);
    tail_error = std::max(tail_error, std::abs(final_error));
    s = Phi * s;
  }
  // a zero-order hold (lsim's default) lags the ramp and the sine by about dt/2: allowed
  const double scale = std::max(1.0, y.cwiseAbs().maxCoeff());
  return grade::close(what + ": y at the sample times", grade::vector(grade::get(run, "y"), "y"), y, 0.0, 5e-3 * scale) &&
         grade::close(what + ": e = y_d - y at the sample times", grade::vector(grade::get(run, "e"), "e"), err, 0.0, 5e-3 * scale) &&
         grade::close(what + ": e(t_end)", grade::number(grade::get(run, "final_error")), final_error, 1e-3, 5e-3) &&
         grade::close(what + ": max |e| for t >= t_tail", grade::number(grade::get(run, "tail_error")), tail_error, 1e-3, 5e-3);
}

TEST(ex10, item3_tracking) {
  GRADE(4, "演習10: for each plant and reference, the servo of item 2 driven by y_d from rest: y and e = y_d - y at "
           "sample_times, the final error e(t_end) and the largest |e| for t >= t_tail (the error must vanish: the "
           "internal model). Reread 10-2 (10-7); ctl::lsim on the design's closed_loop (outputs y, e), first-order hold.");
  grade::check_variants("3", ex10_lecture(), ex10_random, [](const grade::Variant& v, const json& a) {
    const json& runs = grade::get(a, "runs");
    const std::size_t np = v.data["plants"].size(), nr = v.data["references"].size();
    if (!grade::is_list(runs, np * nr,
                        v.label + ": expected one run per plant and reference (" + std::to_string(np * nr) + ")"))
      return false;
    for (std::size_t i = 0; i < np; ++i)
      for (std::size_t j = 0; j < nr; ++j) {
        const json& ref = v.data["references"][j];
        const std::string what = v.label + ", plant " + std::to_string(i + 1) + ", reference " + ref.dump();
        if (!ex10_check_run(what, runs[i * nr + j], ex10_design(v.data, i, ref), ref, v.data)) return false;
      }
    return true;
  });
}

// The steady-state error of the servo d driven by ref, from E(s) = C_e(sI - F)⁻¹B + D_e of its
// closed loop (r to e) by the final value theorem: a step a·E(0); a ramp a·E'(0) = -a·C_e F⁻²B when
// E(0) = 0, unbounded otherwise; a sine the amplitude a·|E(jω)|.
double ex10_steady_state_error(const ctl::ServoDesign& d, const json& ref) {
  const ctl::StateSpace& cl = d.closed_loop;
  const MatrixXd Ce = cl.C.row(1);
  const double a = grade::number(ref["amplitude"]), De = cl.D(1, 0);
  const std::string kind = ref["kind"].get<std::string>();
  if (kind == "sine") return a * std::abs(grade::ss_value(cl.A, cl.B, Ce, De, {0.0, grade::number(ref["omega"])}));
  const Eigen::PartialPivLU<MatrixXd> F(cl.A);
  const double E0 = De - (Ce * F.solve(cl.B))(0, 0);
  if (kind == "step") return a * E0;
  if (std::abs(E0) > 1e-9) return INFINITY;
  return -a * (Ce * F.solve(F.solve(cl.B)))(0, 0);
}

TEST(ex10, item4_design_against_reference) {
  GRADE(3, "演習10: for each plant, the servo designed for each reference (its internal model) driven by each reference: y "
           "and e at sample_times, e(t_end), the largest |e| for t >= t_tail, and the steady-state error: lim e(t) for a step "
           "or a ramp (+inf when |e| grows), the amplitude a|E(jω)| for a sine. Reread 10-1 (10-3), table 10-1 and 10-2 "
           "(10-7); ctl::ss2tf(closed_loop, 0, 1), ctl::steady_state_error.");
  grade::check_variants("4", ex10_lecture(), ex10_random, [](const grade::Variant& v, const json& a) {
    const json& runs = grade::get(a, "runs");
    const std::size_t np = v.data["plants"].size(), nr = v.data["references"].size();
    if (!grade::is_list(runs, np * nr * nr,
                        v.label + ": expected one run per plant, design and reference (" + std::to_string(np * nr * nr) + ")"))
      return false;
    for (std::size_t i = 0; i < np; ++i)
      for (std::size_t j = 0; j < nr; ++j) {
        const ctl::ServoDesign d = ex10_design(v.data, i, v.data["references"][j]);
        for (std::size_t k = 0; k < nr; ++k) {
          const json& ref = v.data["references"][k];
          const json& run = runs[(i * nr + j) * nr + k];
          const std::string what = v.label + ", plant " + std::to_string(i + 1) + ", designed for " +
                                   v.data["references"][j].dump() + ", driven by " + ref.dump();
          if (!ex10_check_run(what, run, d, ref, v.data)) return false;
          const double want = ex10_steady_state_error(d, ref), got = grade::number(grade::get(run, "steady_state_error"));
          if (std::isinf(want)) {
            // +inf, or null where the JSON has no number for it
            if (std::isfinite(got) || got < 0) return grade::wrong(what + ": |e| grows without bound, the steady-state error is +inf");
          } else if (!grade::close(what + ": the steady-state error", got, want, 1e-6, 1e-9)) {
            return false;
          }
        }
      }
    return true;
  });
}

}  // namespace
