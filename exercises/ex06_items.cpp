// The items of 演習6, ex06::definition(): each reads its data, calls its function of ex06.hpp (the
// skeleton exercises/ex06.cpp or the solution solutions/ex06.cpp, whichever is linked) and writes
// the answers. The programs ex06 and ex06_solution run them; so does chapter 6 with solutions/ built.
#include <ctl/ctl.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "ex06.hpp"
#include "ex06_data.hpp"
#include "exercise_definitions.hpp"

using Eigen::VectorXcd;
using Eigen::VectorXd;
using program::Report;
using program::Text;
using exercise::json;

namespace {

std::string fmt(double x) { return program::format_number(x, 6); }

std::string roots_text(const VectorXcd& p) {
  std::string s;
  for (Eigen::Index k = 0; k < p.size(); ++k) s += (k ? ", " : "") + program::format_complex(p(k), 4);
  return s;
}

// {num, den} (what: where it is, for the message).
ctl::TransferFunction tf_value(const json& j, const std::string& what) {
  if (!j.is_object()) throw ctl::ValueError("input: " + what + " must be {\"num\": [...], \"den\": [...]}");
  return ctl::tf(exercise::vector(j, "num"), exercise::vector(j, "den"));
}
ctl::TransferFunction transfer_function(const json& d, const std::string& key) {
  if (!d.contains(key)) throw ctl::ValueError("input: '" + key + "' is missing");
  return tf_value(d[key], "'" + key + "'");
}

struct Grid {
  VectorXd t, times;
};
Grid grid(const json& d) {
  return {ctl::time_grid(exercise::number(d, "t_end"), exercise::number(d, "dt")), exercise::vector(d, "sample_times")};
}

// A loop of items 1 and 2: its JSON (y and e at the sample times), a table row and a plotted run.
json loop_json(const ex06::Loop& L, const Grid& g, const std::string& what) {
  if (L.y.size() != g.t.size() || L.e.size() != g.t.size())
    throw ctl::DimensionError(what + ": y and e must have one value per time of the grid (" + std::to_string(g.t.size()) + ")");
  VectorXd y(g.times.size()), e(g.times.size());
  for (Eigen::Index k = 0; k < g.times.size(); ++k) {
    const Eigen::Index i = exercise::grid_index(g.t, g.times(k));
    y(k) = L.y(i);
    e(k) = L.e(i);
  }
  return {{"T", program::to_json(L.T)}, {"poles", program::to_json(L.poles)}, {"stable", L.stable}, {"y", program::to_json(y)},
          {"e", program::to_json(e)}, {"steady_state_error", program::to_json(L.steady_state_error)}};
}
std::vector<std::string> loop_row(const std::string& label, const ex06::Loop& L, const json& j) {
  std::string ys;
  for (const json& y : j["y"]) ys += (ys.empty() ? "" : ", ") + program::format_number(y.get<double>(), 4);
  return {label, exercise::tf_text(L.T), roots_text(L.poles), L.stable ? "yes" : "no", program::format_number(L.steady_state_error, 6), ys};
}
void loop_table(program::Report& out, const std::string& first, const Grid& g, const std::vector<std::vector<std::string>>& rows) {
  std::string ts;
  for (Eigen::Index k = 0; k < g.times.size(); ++k) ts += (k ? ", " : "") + fmt(g.times(k));
  out.table({first, "T(s) = Y(s)/R(s)", out.tr({"poles", "極"}), out.tr({"stable", "安定"}),
             out.tr({"steady-state error", "定常偏差"}), "y(t), t = " + ts + " s"},
            rows);
}

void item1(const json& d, program::Report& out) {
  const ctl::TransferFunction G = transfer_function(d, "plant");
  const VectorXd gains = exercise::vector(d, "gains");
  const Grid g = grid(d);
  json loops = json::array();
  std::vector<std::vector<std::string>> rows;
  program::Axes ys = program::time_axes(out.tr({"output y", "出力 y"}), "y"), es = program::time_axes(out.tr({"error r - y", "偏差 r - y"}), "e");
  for (Eigen::Index k = 0; k < gains.size(); ++k) {
    const ex06::Loop L = ex06::item1_static_feedback(G, gains(k), g.t);
    json j = loop_json(L, g, "item 1");
    j["K"] = gains(k);
    rows.push_back(loop_row("K = " + fmt(gains(k)), L, j));
    loops.push_back(j);
    ys.plot("K = " + fmt(gains(k)), g.t, L.y);
    es.plot("K = " + fmt(gains(k)), g.t, L.e);
  }
  out.text({"G(s) = " + exercise::tf_text(G) + ", u = r - Ky (6-2), r = 1:", "G(s) = " + exercise::tf_text(G) + "、u = r - Ky (6-2)、r = 1:"});
  loop_table(out, "K", g, rows);
  out.json("t", g.times);
  out.json("loops", loops);
  out.figure(program::Figure{"ex6-1_static_feedback", "6-1", {ys, es}});
}

std::vector<VectorXd> gain_sets(const json& d, const std::string& key) {
  const std::vector<VectorXd> sets = exercise::vector_list(d, key);
  for (const VectorXd& s : sets)
    if (s.size() != 3) throw ctl::ValueError("input: every entry of '" + key + "' must be [K_P, K_I, K_D]");
  return sets;
}
std::string gains_text(const VectorXd& k) { return "K_P = " + fmt(k(0)) + ", K_I = " + fmt(k(1)) + ", K_D = " + fmt(k(2)); }

void item2(const json& d, program::Report& out) {
  const ctl::TransferFunction G = transfer_function(d, "plant");
  const double inner = exercise::number(d, "inner_gain");
  const Grid g = grid(d);
  json loops = json::array();
  std::vector<std::vector<std::string>> rows;
  program::Axes ys = program::time_axes(out.tr({"output y", "出力 y"}), "y");
  for (const VectorXd& k : gain_sets(d, "pid_sets")) {
    const ex06::Loop L = ex06::item2_pid(G, inner, k, g.t);
    json j = loop_json(L, g, "item 2");
    j["gains"] = program::to_json(k);
    rows.push_back(loop_row(gains_text(k), L, j));
    loops.push_back(j);
    ys.plot(gains_text(k), g.t, L.y);
  }
  out.text({"図 6-2 with K = " + fmt(inner) + ", C(s) = K_P + K_I/s + K_D s, r = 1:",
            "図 6-2、K = " + fmt(inner) + "、C(s) = K_P + K_I/s + K_D s、r = 1:"});
  loop_table(out, "K_P, K_I, K_D", g, rows);
  out.json("t", g.times);
  out.json("loops", loops);
  out.figure(program::Figure{"ex6-2_pid", "6-2", {ys}});
}

void item3(const json& d, program::Report& out) {
  const ctl::TransferFunction G = transfer_function(d, "plant");
  const double inner = exercise::number(d, "inner_gain"), target = exercise::number(d, "settling_time");
  const VectorXd gains = exercise::vector(d, "pid");
  if (gains.size() != 3) throw ctl::ValueError("input: pid must be [K_P, K_I, K_D]");
  if (!(target > 0)) throw ctl::ValueError("input: settling_time must be > 0");
  const ex06::Tuning a = ex06::item3_pid_design(G, inner, gains, target);
  if (a.tuned_gains.size() != 3) throw ctl::DimensionError("item 3: the tuned gains must be (K_P, K_I, K_D)");
  out.string("", "Y(s)/R(s), " + gains_text(gains), exercise::tf_text(a.T));
  out.json("T", a.T);
  out.string("", {"tuned gains", "調整したゲイン"}, gains_text(a.tuned_gains));
  out.complex_vector("", {"poles of the tuned loop", "調整後の極"}, a.tuned_poles);
  json tuned{{"gains", program::to_json(a.tuned_gains)}, {"poles", program::to_json(a.tuned_poles)}};
  // what the tuned gains achieve, measured here
  const ctl::TransferFunction P = ctl::feedback(G, ctl::tf(VectorXd::Constant(1, inner), VectorXd::Ones(1)));
  const VectorXd& k = a.tuned_gains;
  const ctl::TransferFunction C = ctl::tf((VectorXd(3) << k(2), k(0), k(1)).finished(), (VectorXd(2) << 1, 0).finished());
  const ctl::TransferFunction T = ctl::minreal(ctl::feedback(ctl::series(C, P), ctl::tf(VectorXd::Ones(1), VectorXd::Ones(1))));
  tuned["stable"] = ctl::is_stable(T);
  if (!ctl::is_stable(T)) {
    out.conclusion({"the tuned loop is unstable", "調整後のループは不安定"});
  } else if (!T.is_proper() || ctl::dcgain(T) == 0.0) {
    out.conclusion({"the tuned loop has no step-response settling time (improper, or T(0) = 0)",
                    "調整後のループには整定時間がない (非プロパー、または T(0) = 0)"});
  } else {
    const ctl::StepInfo info = ctl::stepinfo(T);
    const double error = 1.0 - ctl::dcgain(T);
    tuned["steady_state_error"] = program::to_json(error);
    tuned["rise_time"] = program::to_json(info.rise_time);
    tuned["settling_time"] = program::to_json(info.settling_time);
    tuned["overshoot"] = program::to_json(info.overshoot);
    out.text({"The tuned loop: steady-state error " + program::format_number(error, 3) + ", rise time (10 → 90 %) " +
                  program::format_number(info.rise_time, 4) + " s, settling time (2 %) " + program::format_number(info.settling_time, 4) +
                  " s (target " + fmt(target) + " s), overshoot " + program::format_number(info.overshoot, 3) + " %",
              "調整後: 定常偏差 " + program::format_number(error, 3) + "、立ち上がり時間 (10 → 90 %) " +
                  program::format_number(info.rise_time, 4) + " s、整定時間 (2 %) " + program::format_number(info.settling_time, 4) +
                  " s (目標 " + fmt(target) + " s)、オーバーシュート " + program::format_number(info.overshoot, 3) + " %"});
  }
  out.json("tuned", tuned);
}

void item4(const json& d, program::Report& out) {
  const VectorXd w = exercise::vector(d, "frequencies");
  if (!d.contains("bode") || !d["bode"].is_array()) throw ctl::ValueError("input: 'bode' must be a list of {num, den}");
  json systems = json::array();
  std::vector<std::vector<std::string>> rows;
  std::vector<program::Axes> axes;
  program::Axes mag{out.tr({"gain", "ゲイン"}), "ω [rad/s]", "[dB]", true, false, false, {}, {}, {}, {}},
      phase{out.tr({"phase", "位相"}), "ω [rad/s]", "[deg]", true, false, false, {}, {}, {}, {}};
  const VectorXd grid = ctl::logspace(-2, 2, 400);
  for (std::size_t i = 0; i < d["bode"].size(); ++i) {
    const ctl::TransferFunction L = tf_value(d["bode"][i], "'bode'[" + std::to_string(i) + "]");
    const ex06::BodeAnswer a = ex06::item4_bode(L, w);
    if (a.mag_db.size() != w.size() || a.phase_deg.size() != w.size())
      throw ctl::DimensionError("item 4: one gain and one phase per frequency expected");
    json j = program::to_json(L);
    j["mag_db"] = program::to_json(a.mag_db);
    j["phase_deg"] = program::to_json(a.phase_deg);
    j["proper"] = a.proper;
    std::string m = "-";
    if (a.proper) {
      j["margins"] = {{"gm", program::to_json(a.margins.gm)}, {"gm_db", program::to_json(a.margins.gm_db())},
                      {"pm", program::to_json(a.margins.pm)}, {"wcg", program::to_json(a.margins.wcg)},
                      {"wcp", program::to_json(a.margins.wcp)}};
      j["all_margins"] = {{"gain_margins", program::to_json(a.all.gain_margins)}, {"gm_frequencies", program::to_json(a.all.gm_frequencies)},
                          {"phase_margins", program::to_json(a.all.phase_margins)}, {"pm_frequencies", program::to_json(a.all.pm_frequencies)},
                          {"closed_loop_stable", a.all.stable}};
      m = program::format_number(a.margins.gm_db(), 4) + " dB @ " + program::format_number(a.margins.wcg, 4) + ", " +
          program::format_number(a.margins.pm, 4) + "° @ " + program::format_number(a.margins.wcp, 4) + "; " +
          std::to_string(a.all.pm_frequencies.size()) + " / " + std::to_string(a.all.gm_frequencies.size()) + ", " +
          out.tr(a.all.stable ? Text{"stable", "安定"} : Text{"unstable", "不安定"});
    }
    systems.push_back(j);
    std::string g, p;
    for (Eigen::Index k = 0; k < w.size(); ++k) {
      g += (k ? ", " : "") + program::format_number(a.mag_db(k), 4);
      p += (k ? ", " : "") + program::format_number(a.phase_deg(k), 4);
    }
    rows.push_back({exercise::tf_text(L), g, p, m});
    const ctl::BodeData B = ctl::bode(L, grid);
    mag.add(exercise::tf_text(L), B.w, B.mag_db);
    phase.add(exercise::tf_text(L), B.w, B.phase_deg);
  }
  std::string ws;
  for (Eigen::Index k = 0; k < w.size(); ++k) ws += (k ? ", " : "") + fmt(w(k));
  out.text({"ω = " + ws + " rad/s; margins: gain margin [dB] @ ω_cg, phase margin [deg] @ ω_cp (MATLAB's margin; "
            "- for an improper L); then the numbers of gain and phase crossovers (allmargin) and the closed loop 1/(1 + L):",
            "ω = " + ws + " rad/s。余裕: ゲイン余裕 [dB] @ ω_cg、位相余裕 [deg] @ ω_cp (MATLAB の margin、非プロパーは -)。"
            "続いてゲイン交点と位相交点の数 (allmargin) と閉ループ 1/(1 + L) の安定性:"});
  out.table({"L(s)", out.tr({"gain [dB]", "ゲイン [dB]"}), out.tr({"phase [deg]", "位相 [deg]"}), out.tr({"margins", "余裕"})}, rows);
  out.json("w", w);
  out.json("systems", systems);
  out.figure(program::Figure{"ex6-4_bode", "6-4", {mag, phase}});
}

}  // namespace

exercise::Exercise ex06::definition() {
  exercise::Exercise ex;
  ex.info.name = "ex06";
  ex.info.title = {"Classical control", "古典制御"};
  ex.info.sections = "演習6-1 .. 6-4 (6-1 .. 6-5, (6-1)-(6-10), examples 6-1, 6-3)";
  ex.info.json_keys = {
      {"items.1", "t, loops [{K, T {num, den}, poles, stable, y, e, steady_state_error}]"},
      {"items.2", "t, loops [{gains, T, poles, stable, y, e, steady_state_error}]"},
      {"items.3", "T {num, den}, tuned {gains, poles, stable, and when it settles: steady_state_error, rise_time [s] "
                  "(10 -> 90 %), settling_time [s] (2 %), overshoot [%], measured by the program}"},
      {"items.4", "w, systems [{num, den, mag_db, phase_deg, proper, when proper margins {gm, gm_db, pm, wcg, wcp} and "
                  "all_margins {gain_margins, gm_frequencies, phase_margins, pm_frequencies, closed_loop_stable}}]"}};
  ex.data = ex06::data_json;  // exercises/data/ex06.json
  ex.items = {
      {"1", "演習6-1", {"Example 6-1: step responses and steady-state errors for several K", "例 6-1: ゲイン K による応答と定常偏差"}, item1},
      {"2", "演習6-2", {"Example 6-3: P, I, D and their combinations", "例 6-3: PID ゲインを変えた応答"}, item2},
      {"3", "演習6-3", {"Y(s)/R(s) with C(s) = K_P + K_I/s + K_D s, and tuned gains with their poles", "PID 制御の閉ループ伝達関数とゲイン調整"}, item3},
      {"4", "演習6-4", {"Bode data and margins of the listed transfer functions", "ボード線図と余裕"}, item4}};
  return ex;
}
