// The graded tests of 演習6 (static and PID feedback loops, a PID design to a settling time, Bode
// data and margins): one TEST per item, named ex06.itemK_what, with its points and a hint for the
// student (GRADE). Each runs the program on the lecture's data and on seeded random variants
// (grade::check_variants: an answer typed in from the lecture fails) and compares with references
// computed here by ctl from the data it generated — never with numbers of the program under test,
// nor with numbers written into this file (the lecture's data is data).
#include <Eigen/Dense>
#include <ctl/ctl.hpp>
#include <program/program.hpp>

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

json ex06_lecture() { return ctl_test::lecture_input("ex06"); }

// Random variants: G = g/(s - p) with the inner loop stable (K_inner > p); gains K on both sides of
// p (no pole within 0.2 of the axis); PID sets with some gains 0; Bode data of random first, second
// and third order loops (some unstable, some with zeros) and an improper one.
json ex06_random(std::mt19937_64& g) {
  auto r = [&](double lo, double hi) { return grade::round_to(grade::uniform(g, lo, hi), 0.05); };
  const double p = r(-1.0, 1.0), gain = r(0.5, 2.0), inner = grade::round_to(p / gain + grade::uniform(g, 0.5, 2.5) / gain, 0.05);
  json gains = json::array();
  while (gains.size() < 5) {
    const double K = r(-0.5, 4.0);
    if (std::abs(gain * K - p) > 0.2) gains.push_back(K);
  }
  json sets = json::array();
  for (int k = 0; k < 5; ++k) {
    const int pattern = grade::uniform_int(g, 1, 7);  // bits: which of K_P, K_I, K_D are nonzero
    sets.push_back({pattern & 1 ? r(0.5, 10.0) : 0.0, pattern & 2 ? r(0.5, 10.0) : 0.0, pattern & 4 ? r(0.1, 2.0) : 0.0});
  }
  auto poly = [&](int degree) {
    json c = json::array({1.0});
    for (int k = 0; k < degree; ++k) c.push_back(r(-1.0, 3.0));
    return c;
  };
  json bode = json::array({json{{"num", {r(0.5, 3.0)}}, {"den", poly(1)}}, json{{"num", {r(0.5, 3.0), r(0.2, 2.0)}}, {"den", poly(2)}},
                           json{{"num", {r(1.0, 5.0)}}, {"den", poly(3)}}, json{{"num", {r(2.0, 8.0)}}, {"den", {1.0, r(0.5, 2.0), r(0.5, 2.0), 0.0}}},
                           json{{"num", {1.0, r(0.2, 2.0)}}, {"den", {r(0.5, 2.0)}}}});
  return {{"plant", {{"num", {gain}}, {"den", {1.0, -p}}}},
          {"gains", gains},
          {"sample_times", {r(0.1, 1.0), r(1.0, 3.0), r(3.0, 6.0), r(6.0, 10.0)}},
          {"inner_gain", inner},
          {"pid_sets", sets},
          {"pid", {r(0.5, 5.0), r(0.5, 5.0), r(0.1, 2.0)}},
          {"settling_time", r(0.3, 3.0)},
          {"bode", bode},
          {"frequencies", {r(0.05, 0.5), r(0.5, 2.0), r(2.0, 20.0)}}};
}

// The closed loop T = CP/(1 + CP) of 図 6-2 (P = G/(1 + K_inner G), C = K_P + K_I/s + K_D s) as
// polynomials, without the factor s in C when K_I = 0 (so no cancelled pole at 0).
struct Ex06Tf {
  VectorXd num, den;
};
Ex06Tf ex06_pid_loop(const VectorXd& nG, const VectorXd& dG, double inner, const VectorXd& k) {
  const VectorXd nP = nG, dP = ctl::polyadd(dG, inner * nG);
  const VectorXd nC = ctl::trim_leading_zeros(k(1) != 0.0 ? (VectorXd(3) << k(2), k(0), k(1)).finished() : (VectorXd(2) << k(2), k(0)).finished());
  const VectorXd dC = k(1) != 0.0 ? (VectorXd(2) << 1, 0).finished() : VectorXd::Ones(1);
  const VectorXd num = ctl::conv(nC, nP);
  return {num, ctl::trim_leading_zeros(ctl::polyadd(ctl::conv(dC, dP), num))};
}

// A loop of items 1 and 2 against T = num/den: the transfer function by its values, the poles, the
// verdict, y and e at the sample times (exact exponential of a realization) and the steady-state error.
bool ex06_check_loop(const std::string& what, const json& got, const Ex06Tf& T, const VectorXd& times) {
  if (!grade::same_values(what + ": T(s)", grade::tf_of(grade::get(got, "T"), what + ": T"),
                          [&](std::complex<double> s) { return ctl::polyval(T.num, s) / ctl::polyval(T.den, s); }))
    return false;
  const ctl::TransferFunction Tm = ctl::minreal(ctl::tf(T.num, T.den));
  if (!grade::same_roots(what + ": the poles", grade::complex_vector(grade::get(got, "poles"), "poles"), Tm.den, 1e-8)) return false;
  const VectorXcd z = ctl::roots(Tm.den);
  const bool stable = z.real().maxCoeff() < 0.0;
  const json& verdict = grade::get(got, "stable");
  if (!verdict.is_boolean() || verdict.get<bool>() != stable)
    return grade::wrong(what + ": stable must be " + std::string(stable ? "true" : "false"));
  const ctl::StateSpace sys = ctl::tf2ss(Tm);
  VectorXd y(times.size());
  for (Eigen::Index k = 0; k < times.size(); ++k) y(k) = (sys.C * grade::step_state(sys.A, sys.B, times(k)))(0) + sys.D(0, 0);
  const double scale = std::max(1.0, y.cwiseAbs().maxCoeff());
  if (!grade::close(what + ": y at the sample times", grade::vector(grade::get(got, "y"), "y"), y, 0.0, 1e-6 * scale)) return false;
  if (!grade::close(what + ": e = r - y at the sample times", grade::vector(grade::get(got, "e"), "e"), VectorXd::Ones(y.size()) - y,
                    0.0, 1e-6 * scale))
    return false;
  const double e = grade::number(grade::get(got, "steady_state_error"));
  if (!stable) {
    if (std::isfinite(e)) return grade::wrong(what + ": the loop is unstable, there is no steady-state error (expected NaN)");
    return true;
  }
  return grade::close(what + ": the steady-state error 1 - T(0)", e, 1.0 - Tm.num(Tm.num.size() - 1) / Tm.den(Tm.den.size() - 1), 0.0,
                      1e-9);
}

TEST(ex06, item1_static_feedback) {
  GRADE(2, "演習6-1: for each K, the loop of u = r - Ky around G: T = G/(1 + KG), its poles and stability, y and e = 1 - y "
           "of the unit step at the sample times, the steady-state error (NaN when unstable). Reread 6-1, 6-2 (6-3), "
           "(6-4); ctl::feedback, ctl::pole, ctl::step, ctl::dcgain.");
  grade::check_variants("1", ex06_lecture(), ex06_random, [](const grade::Variant& v, const json& a) {
    const json& loops = grade::get(a, "loops");
    if (!grade::is_list(loops, v.data["gains"].size(), v.label + ": expected one loop per K")) return false;
    const VectorXd nG = grade::vector(v.data["plant"]["num"], "num"), dG = grade::vector(v.data["plant"]["den"], "den");
    for (std::size_t k = 0; k < loops.size(); ++k) {
      const double K = v.data["gains"][k].get<double>();
      if (!ex06_check_loop(v.label + ", K = " + std::to_string(K), loops[k], {nG, ctl::polyadd(dG, K * nG)},
                           grade::vector(v.data["sample_times"], "sample_times")))
        return false;
    }
    return true;
  });
}

TEST(ex06, item2_pid_variations) {
  GRADE(3, "演習6-2: for each (K_P, K_I, K_D), the loop of 図 6-2 (plant G/(1 + K G), C = K_P + K_I/s + K_D s): T, its poles "
           "(no cancelled pairs), stability, y and e at the sample times, the steady-state error (6-8)-(6-10). Reread 6-3; "
           "ctl::feedback, ctl::series, ctl::minreal, ctl::step, ctl::dcgain.");
  grade::check_variants("2", ex06_lecture(), ex06_random, [](const grade::Variant& v, const json& a) {
    const json& loops = grade::get(a, "loops");
    if (!grade::is_list(loops, v.data["pid_sets"].size(), v.label + ": expected one loop per gain set")) return false;
    const VectorXd nG = grade::vector(v.data["plant"]["num"], "num"), dG = grade::vector(v.data["plant"]["den"], "den");
    for (std::size_t k = 0; k < loops.size(); ++k) {
      const VectorXd gains = grade::vector(v.data["pid_sets"][k], "gains");
      if (!ex06_check_loop(v.label + ", (K_P, K_I, K_D) = " + v.data["pid_sets"][k].dump(), loops[k],
                           ex06_pid_loop(nG, dG, v.data["inner_gain"].get<double>(), gains),
                           grade::vector(v.data["sample_times"], "sample_times")))
        return false;
    }
    return true;
  });
}

TEST(ex06, item3_pid_design) {
  GRADE(3, "演習6-3: Y(s)/R(s) of 図 6-2 with C = K_P + K_I/s + K_D s for the gains `pid`; then gains of your choice with "
           "zero steady-state error, a stable loop and a 2 % settling time <= settling_time, and that loop's poles. Reread "
           "6-3 (6-5)-(6-9); ctl::feedback, ctl::series, ctl::stepinfo, ctl::pole.");
  grade::check_variants("3", ex06_lecture(), ex06_random, [](const grade::Variant& v, const json& a) {
    const VectorXd nG = grade::vector(v.data["plant"]["num"], "num"), dG = grade::vector(v.data["plant"]["den"], "den");
    const double inner = v.data["inner_gain"].get<double>();
    const Ex06Tf T = ex06_pid_loop(nG, dG, inner, grade::vector(v.data["pid"], "pid"));
    if (!grade::same_values(v.label + ": Y(s)/R(s)", grade::tf_of(grade::get(a, "T"), "T"),
                            [&](std::complex<double> s) { return ctl::polyval(T.num, s) / ctl::polyval(T.den, s); }))
      return false;
    const json& tuned = grade::get(a, "tuned");
    const VectorXd k = grade::vector(grade::get(tuned, "gains"), "gains");
    if (k.size() != 3 || !k.allFinite()) {
      grade::wrong(v.label + ": the tuned gains must be three numbers (K_P, K_I, K_D)");
      return false;
    }
    const Ex06Tf Tt = ex06_pid_loop(nG, dG, inner, k);
    const ctl::TransferFunction Tm = ctl::minreal(ctl::tf(Tt.num, Tt.den));
    const std::string what = v.label + ", the tuned gains " + grade::to_json(k).dump();
    if (!grade::same_roots(what + ": the poles of the loop", grade::complex_vector(grade::get(tuned, "poles"), "poles"), Tm.den, 1e-7))
      return false;
    if (!(ctl::roots(Tm.den).real().maxCoeff() < 0.0)) {
      grade::wrong(what + ": the loop is unstable");
      return false;
    }
    if (!Tm.is_proper()) {
      grade::wrong(what + ": the loop is improper (1 + K_D·b = 0 for the plant b/(s + a)): no step response");
      return false;
    }
    if (!grade::close(what + ": the steady-state error 1 - T(0)", 1.0 - ctl::dcgain(Tm), 0.0, 0.0, 1e-9)) return false;
    const double ts = ctl::stepinfo(Tm).settling_time, target = v.data["settling_time"].get<double>();
    if (!(ts <= target)) {
      grade::wrong(what + ": the 2 % settling time is " + std::to_string(ts) + " s, more than " + std::to_string(target) + " s");
      return false;
    }
    return true;
  });
}

// Two margins agree: both infinite (no crossover), both NaN (no crossover frequency) or close.
bool ex06_same_margin(const std::string& what, const json& got, double want, double rtol) {
  const double x = grade::number(got);
  if (std::isinf(want)) return std::isinf(x) && x > 0 ? true : grade::wrong(what + ": expected Inf (no crossover), got " + got.dump());
  if (std::isnan(want)) return std::isnan(x) ? true : grade::wrong(what + ": expected NaN (no crossover), got " + got.dump());
  return grade::close(what, x, want, rtol, 1e-9);
}

// Every crossover of L (allmargin, sorted by frequency) and the stability of 1/(1 + L) (the roots of den + num).
bool ex06_same_crossovers(const std::string& what, const json& got, const VectorXd& num, const VectorXd& den) {
  const ctl::AllMargins all = ctl::allmargin(ctl::tf(num, den));
  if (!grade::close(what + ": every phase crossover frequency", grade::vector(grade::get(got, "gm_frequencies"), "gm_frequencies"),
                    all.gm_frequencies, 1e-6, 1e-9) ||
      !grade::close(what + ": the gain margin at each", grade::vector(grade::get(got, "gain_margins"), "gain_margins"), all.gain_margins,
                    1e-6, 1e-9) ||
      !grade::close(what + ": every gain crossover frequency", grade::vector(grade::get(got, "pm_frequencies"), "pm_frequencies"),
                    all.pm_frequencies, 1e-6, 1e-9) ||
      !grade::close(what + ": the phase margin at each [deg]", grade::vector(grade::get(got, "phase_margins"), "phase_margins"),
                    all.phase_margins, 1e-6, 1e-9))
    return false;
  const bool stable = ctl::roots(ctl::polyadd(den, num)).real().maxCoeff() < 0.0;
  const json& verdict = grade::get(got, "closed_loop_stable");
  if (!verdict.is_boolean() || verdict.get<bool>() != stable)
    return grade::wrong(what + ": closed_loop_stable must be " + std::string(stable ? "true" : "false") + " (the roots of den + num)");
  return true;
}

TEST(ex06, item4_bode) {
  GRADE(3, "演習6-4: for each L, 20 log10|L(jω)| [dB] and the phase of L(jω) [deg] (any branch) at the frequencies, whether "
           "L is proper, and for proper L the gain margin (absolute and dB), the phase margin and the crossover frequencies "
           "as MATLAB's margin reports them, every crossover as allmargin lists them and whether the closed loop 1/(1 + L) "
           "is stable. Reread 6-4, 6-5; ctl::bode, ctl::margin, ctl::allmargin.");
  grade::check_variants("4", ex06_lecture(), ex06_random, [](const grade::Variant& v, const json& a) {
    const json& systems = grade::get(a, "systems");
    if (!grade::is_list(systems, v.data["bode"].size(), v.label + ": expected one answer per transfer function")) return false;
    const VectorXd w = grade::vector(v.data["frequencies"], "frequencies");
    for (std::size_t i = 0; i < systems.size(); ++i) {
      const VectorXd num = grade::vector(v.data["bode"][i]["num"], "num"), den = grade::vector(v.data["bode"][i]["den"], "den");
      const std::string what = v.label + ", L = (" + program::format_polynomial(num) + ")/(" + program::format_polynomial(den) + ")";
      VectorXd mag(w.size()), phase_err(w.size());
      const VectorXd phase = grade::vector(grade::get(systems[i], "phase_deg"), "phase_deg");
      if (phase.size() != w.size()) {
        grade::wrong(what + ": expected one phase per frequency");
        return false;
      }
      for (Eigen::Index k = 0; k < w.size(); ++k) {
        const std::complex<double> L = ctl::polyval(num, {0.0, w(k)}) / ctl::polyval(den, {0.0, w(k)});
        mag(k) = 20.0 * std::log10(std::abs(L));
        const double d = phase(k) - std::arg(L) * 180.0 / M_PI;
        phase_err(k) = d - 360.0 * std::round(d / 360.0);  // the same angle on any branch
      }
      if (!grade::close(what + ": gain [dB]", grade::vector(grade::get(systems[i], "mag_db"), "mag_db"), mag, 0.0, 1e-8)) return false;
      if (!grade::close(what + ": phase [deg] (modulo 360)", phase_err, VectorXd::Zero(w.size()), 0.0, 1e-7)) return false;
      const bool proper = num.size() <= den.size();
      const json& got_proper = grade::get(systems[i], "proper");
      if (!got_proper.is_boolean() || got_proper.get<bool>() != proper) {
        grade::wrong(what + ": proper must be " + std::string(proper ? "true" : "false"));
        return false;
      }
      if (!proper) continue;
      const ctl::Margins m = ctl::margin(ctl::tf(num, den));
      const json& got = grade::get(systems[i], "margins");
      if (!ex06_same_margin(what + ": gain margin", grade::get(got, "gm"), m.gm, 1e-6) ||
          !ex06_same_margin(what + ": gain margin [dB]", grade::get(got, "gm_db"), m.gm_db(), 1e-6) ||
          !ex06_same_margin(what + ": phase margin [deg]", grade::get(got, "pm"), m.pm, 1e-6) ||
          !ex06_same_margin(what + ": phase crossover frequency", grade::get(got, "wcg"), m.wcg, 1e-6) ||
          !ex06_same_margin(what + ": gain crossover frequency", grade::get(got, "wcp"), m.wcp, 1e-6) ||
          !ex06_same_crossovers(what + ", allmargin", grade::get(systems[i], "all_margins"), num, den))
        return false;
    }
    return true;
  });
}

}  // namespace
