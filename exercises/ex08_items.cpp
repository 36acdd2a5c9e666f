// The items of 演習8, ex08::definition(): each reads its data, calls its function of ex08.hpp (the
// skeleton exercises/ex08.cpp or the solution solutions/ex08.cpp, whichever is linked) and writes
// the answers. The programs ex08 and ex08_solution run them; so does chapter 8 with solutions/ built.
#include <ctl/ctl.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "ex08.hpp"
#include "ex08_data.hpp"
#include "exercise_definitions.hpp"

using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;
using program::Report;
using exercise::json;

namespace {

std::string fmt(double x) { return program::format_number(x, 6); }

// A response from a student's function: the sizes it must have on the grid t.
void check_response(const ctl::Response& r, const VectorXd& t, Eigen::Index states, bool with_u, const std::string& what) {
  auto bad = [&](const std::string& part, Eigen::Index rows, Eigen::Index cols, Eigen::Index want_cols) {
    throw ctl::DimensionError(what + ": " + part + " is " + std::to_string(rows) + " x " + std::to_string(cols) + ", expected " +
                              std::to_string(t.size()) + " x " + std::to_string(want_cols) + " (one row per time of t)");
  };
  if (r.x.rows() != t.size() || r.x.cols() != states) bad("x", r.x.rows(), r.x.cols(), states);
  if (r.y.rows() != t.size() || r.y.cols() != 1) bad("y", r.y.rows(), r.y.cols(), 1);
  if (with_u && (r.u.rows() != t.size() || r.u.cols() != 1)) bad("u", r.u.rows(), r.u.cols(), 1);
}

// x, y (and u) at the sample times, and the peaks of |y| (and |u|) over the whole grid.
json samples(const ctl::Response& r, const VectorXd& t, const VectorXd& times, bool with_u) {
  MatrixXd x(times.size(), r.x.cols());
  VectorXd y(times.size()), u(times.size());
  for (Eigen::Index k = 0; k < times.size(); ++k) {
    const Eigen::Index i = exercise::grid_index(t, times(k));
    x.row(k) = r.x.row(i);
    y(k) = r.y(i, 0);
    if (with_u) u(k) = r.u(i, 0);
  }
  json s{{"x", program::to_json(x)}, {"y", program::to_json(y)}, {"peak_y", program::to_json(r.y.cwiseAbs().maxCoeff())}};
  if (with_u) {
    s["u"] = program::to_json(u);
    s["peak_u"] = program::to_json(r.u.cwiseAbs().maxCoeff());
  }
  return s;
}

struct Plant {
  MatrixXd A, b, c;
};
Plant plant(const json& d, const std::string& suffix) {
  Plant p{exercise::matrix(d, "A" + suffix), exercise::column(d, "b" + suffix), exercise::row(d, "c" + suffix)};
  if (p.A.rows() != p.A.cols() || p.b.rows() != p.A.rows() || p.c.cols() != p.A.rows())
    throw ctl::DimensionError("input: A" + suffix + " must be n x n, b" + suffix + " n x 1, c" + suffix + " 1 x n");
  return p;
}

std::vector<VectorXcd> pole_sets(const json& d, Eigen::Index n) {
  if (!d.contains("pole_sets") || !d["pole_sets"].is_array()) throw ctl::ValueError("input: 'pole_sets' must be a list of pole lists");
  std::vector<VectorXcd> out;
  for (std::size_t i = 0; i < d["pole_sets"].size(); ++i) {
    out.push_back(exercise::complex_vector(d["pole_sets"][i], "'pole_sets'[" + std::to_string(i) + "]"));
    if (out.back().size() != n) throw ctl::DimensionError("input: every pole set must have n = " + std::to_string(n) + " poles");
  }
  return out;
}

struct Weight {
  double q, r;
};
std::vector<Weight> weights(const json& d) {
  std::vector<Weight> out;
  for (const VectorXd& w : exercise::vector_list(d, "weights")) {
    if (w.size() != 2 || !(w(0) > 0) || !(w(1) > 0)) throw ctl::ValueError("input: every weight must be [q, r] with q, r > 0");
    out.push_back({w(0), w(1)});
  }
  return out;
}

std::string weight_label(const Weight& w) { return "Q = " + fmt(w.q) + " I, r = " + fmt(w.r); }

void item1(const json& d, program::Report& out) {
  const Plant p = plant(d, "1");
  const std::vector<VectorXd> x0s = exercise::vector_list(d, "x0s1");
  const double amp = exercise::number(d, "sine_amplitude"), omega = exercise::number(d, "sine_omega");
  const VectorXd t = ctl::time_grid(exercise::number(d, "t_end1"), exercise::number(d, "dt1"));
  const VectorXd times = exercise::vector(d, "sample_times");
  for (const VectorXd& x0 : x0s)
    if (x0.size() != p.A.rows()) throw ctl::DimensionError("input: every x0 of x0s1 must have n entries");
  const ex08::Item1Answer a = ex08::item1_responses(p.A, p.b, p.c, x0s, amp, omega, t);
  const Eigen::Index n = p.A.rows();
  if (a.charpoly.size() != n + 1) throw ctl::DimensionError("item 1: charpoly must have n + 1 coefficients");
  if (a.initial.size() != x0s.size()) throw ctl::DimensionError("item 1: one initial response per x0 expected");
  for (const auto& r : a.initial) check_response(r, t, n, false, "item 1 initial response");
  check_response(a.step, t, n, false, "item 1 step response");
  check_response(a.sine, t, n, false, "item 1 sine response");
  out.polynomial("charpoly", "|sI - A|", a.charpoly);
  out.complex_vector("poles", {"poles", "極"}, a.poles);
  json initial = json::array();
  for (std::size_t k = 0; k < x0s.size(); ++k) {
    json s = samples(a.initial[k], t, times, false);
    s["x0"] = program::to_json(x0s[k]);
    initial.push_back(s);
  }
  out.json("t", times);
  out.json("initial", initial);
  out.json("step", samples(a.step, t, times, false));
  out.json("sine", samples(a.sine, t, times, false));
  std::vector<std::string> header{"t [s]"};
  for (std::size_t k = 0; k < x0s.size(); ++k) header.push_back("y (x0 #" + std::to_string(k + 1) + ")");
  header.push_back("y (u = 1)");
  header.push_back("y (u = " + fmt(amp) + " sin " + fmt(omega) + "t)");
  std::vector<std::vector<std::string>> rows;
  for (Eigen::Index k = 0; k < times.size(); ++k) {
    const Eigen::Index i = exercise::grid_index(t, times(k));
    std::vector<std::string> row{fmt(times(k))};
    for (const auto& r : a.initial) row.push_back(fmt(r.y(i, 0)));
    row.push_back(fmt(a.step.y(i, 0)));
    row.push_back(fmt(a.sine.y(i, 0)));
    rows.push_back(row);
  }
  out.table(header, rows);
  std::vector<std::pair<std::string, const ctl::Response*>> runs;
  for (std::size_t k = 0; k < a.initial.size(); ++k) runs.push_back({"ex8-1_initial_" + std::to_string(k + 1), &a.initial[k]});
  runs.push_back({"ex8-1_step", &a.step});
  runs.push_back({"ex8-1_sine", &a.sine});
  for (const auto& [name, r] : runs) {
    program::Axes xs = program::time_axes(out.tr({"states", "状態"}), "x"), ys = program::time_axes(out.tr({"output", "出力"}), "y");
    for (Eigen::Index j = 0; j < n; ++j) xs.plot("x" + std::to_string(j + 1), t, r->x.col(j));
    ys.plot("y", t, r->y.col(0));
    out.figure(program::Figure{name, name, {xs, ys}});
  }
}

void item2(const json& d, program::Report& out) {
  const Plant p = plant(d, "");
  json gains = json::array();
  for (const VectorXcd& poles : pole_sets(d, p.A.rows())) {
    const MatrixXd K = ex08::item2_pole_placement(p.A, p.b, poles);
    if (K.rows() != 1 || K.cols() != p.A.rows()) throw ctl::DimensionError("item 2: K must be 1 x n");
    out.complex_vector("", {"poles", "極"}, poles);
    out.matrix("", {"K (u = -Kx)", "K (u = -Kx)"}, K);
    const VectorXd charpoly = ctl::charpoly(p.A - p.b * K);
    out.polynomial("", "|sI - (A - bK)|", charpoly);
    gains.push_back({{"poles", program::to_json(poles)}, {"K", program::to_json(K)}, {"charpoly", program::to_json(charpoly)}});
  }
  out.json("gains", gains);
}

void item3(const json& d, program::Report& out) {
  const Plant p = plant(d, "");
  const VectorXd x0 = exercise::vector(d, "x0");
  if (x0.size() != p.A.rows()) throw ctl::DimensionError("input: x0 must have n entries");
  const VectorXd t = ctl::time_grid(exercise::number(d, "t_end"), exercise::number(d, "dt"));
  const VectorXd times = exercise::vector(d, "sample_times");
  json runs = json::array();
  std::vector<std::vector<std::string>> rows;
  for (const VectorXcd& poles : pole_sets(d, p.A.rows())) {
    const ctl::Response r = ex08::item3_closed_loop_response(p.A, p.b, p.c, poles, x0, t);
    check_response(r, t, p.A.rows(), true, "item 3 response");
    json s = samples(r, t, times, true);
    s["poles"] = program::to_json(poles);
    runs.push_back(s);
    rows.push_back({program::format_complex(poles(0)) + ", ...", fmt(s["peak_y"].get<double>()), fmt(s["peak_u"].get<double>())});
    program::Axes ys = program::time_axes(out.tr({"output y", "出力 y"}), "y"), us = program::time_axes(out.tr({"input u", "制御入力 u"}), "u"),
              xs = program::time_axes(out.tr({"states", "状態"}), "x");
    ys.plot("y", t, r.y.col(0));
    us.plot("u", t, r.u.col(0));
    for (Eigen::Index j = 0; j < r.x.cols(); ++j) xs.plot("x" + std::to_string(j + 1), t, r.x.col(j));
    out.figure(program::Figure{"ex8-3_poles_" + std::to_string(runs.size()), "8-3 poles " + program::format_complex(poles(0)), {ys, xs, us}});
  }
  out.json("t", times);
  out.json("runs", runs);
  out.table({out.tr({"poles", "極"}), "max |y|", "max |u|"}, rows);
}

void item4(const json& d, program::Report& out) {
  const Plant p = plant(d, "");
  const Eigen::Index n = p.A.rows();
  json designs = json::array();
  for (const Weight& w : weights(d)) {
    const ex08::LqrAnswer a = ex08::item4_lqr(p.A, p.b, w.q * MatrixXd::Identity(n, n), MatrixXd::Constant(1, 1, w.r));
    if (a.K.rows() != 1 || a.K.cols() != n || a.P.rows() != n || a.P.cols() != n)
      throw ctl::DimensionError("item 4: K must be 1 x n and P n x n");
    out.text(weight_label(w) + ":");
    out.matrix("", {"K (u = -Kx)", "K (u = -Kx)"}, a.K);
    out.matrix("", {"P (8-18)", "P (8-18)"}, a.P);
    designs.push_back({{"q", w.q}, {"r", w.r}, {"K", program::to_json(a.K)}, {"P", program::to_json(a.P)}});
  }
  out.json("designs", designs);
}

void item5(const json& d, program::Report& out) {
  const Plant p = plant(d, "");
  const Eigen::Index n = p.A.rows();
  json designs = json::array();
  for (const Weight& w : weights(d)) {
    const VectorXcd poles =
        ctl::sort_roots(ex08::item5_closed_loop_poles(p.A, p.b, w.q * MatrixXd::Identity(n, n), MatrixXd::Constant(1, 1, w.r)));
    if (poles.size() != n) throw ctl::DimensionError("item 5: n closed-loop poles expected");
    out.complex_vector("", weight_label(w), poles);
    designs.push_back({{"q", w.q}, {"r", w.r}, {"poles", program::to_json(poles)}});
  }
  out.json("designs", designs);
}

void item6(const json& d, program::Report& out) {
  const Plant p = plant(d, "");
  const Eigen::Index n = p.A.rows();
  const VectorXd x0 = exercise::vector(d, "x0");
  if (x0.size() != n) throw ctl::DimensionError("input: x0 must have n entries");
  const VectorXd t = ctl::time_grid(exercise::number(d, "t_end"), exercise::number(d, "dt"));
  const VectorXd times = exercise::vector(d, "sample_times");
  json runs = json::array();
  std::vector<std::vector<std::string>> rows;
  program::Axes ys = program::time_axes(out.tr({"output y", "出力 y"}), "y"), us = program::time_axes(out.tr({"input u", "制御入力 u"}), "u");
  for (const Weight& w : weights(d)) {
    const ctl::Response r =
        ex08::item6_lqr_initial_response(p.A, p.b, p.c, w.q * MatrixXd::Identity(n, n), MatrixXd::Constant(1, 1, w.r), x0, t);
    check_response(r, t, n, true, "item 6 response");
    json s = samples(r, t, times, true);
    s["q"] = w.q;
    s["r"] = w.r;
    runs.push_back(s);
    rows.push_back({weight_label(w), fmt(s["peak_y"].get<double>()), fmt(s["peak_u"].get<double>())});
    ys.plot(weight_label(w), t, r.y.col(0));
    us.plot(weight_label(w), t, r.u.col(0));
  }
  out.json("t", times);
  out.json("runs", runs);
  out.table({out.tr({"weights", "重み"}), "max |y|", "max |u|"}, rows);
  out.figure(program::Figure{"ex8-6_lqr_initial", "8-6 LQR initial responses", {ys, us}});
}

}  // namespace

exercise::Exercise ex08::definition() {
  exercise::Exercise ex;
  ex.info.name = "ex08";
  ex.info.title = {"Poles and responses / regulators", "極と応答／レギュレータ"};
  ex.info.sections = "演習8-1 .. 8-6 (8-1, 8-2, (8-1)-(8-19))";
  ex.info.json_keys = {
      {"items.1", "charpoly, poles, t (= sample_times), initial [{x0, x, y, peak_y}], step {x, y, peak_y}, sine {x, y, peak_y}"},
      {"items.2", "gains [{poles, K, charpoly}] (K for u = -Kx, one per pole set; charpoly: |sI - (A - bK)| of that K)"},
      {"items.3", "t, runs [{poles, x, y, u, peak_y, peak_u}] from x0"},
      {"items.4", "designs [{q, r, K, P}] (Q = qI, R = r)"},
      {"items.5", "designs [{q, r, poles}]"},
      {"items.6", "t, runs [{q, r, x, y, u, peak_y, peak_u}] from x0"}};
  ex.data = ex08::data_json;  // exercises/data/ex08.json
  ex.items = {
      {"1", "演習8-1", {"Poles and responses (initial, step, sine)", "極と応答 (初期値応答, ステップ, 正弦波)"}, item1},
      {"2", "演習8-2", {"Pole placement by state feedback", "極配置を行う状態フィードバック則"}, item2},
      {"3", "演習8-3", {"Responses with the pole-placement feedback", "極配置したフィードバック則での応答"}, item3},
      {"4", "演習8-4", {"Optimal regulators (LQR) for three weightings", "最適レギュレータ (3 通りの重み)"}, item4},
      {"5", "演習8-5", {"Closed-loop poles of the optimal regulators", "最適レギュレータの閉ループ系の極"}, item5},
      {"6", "演習8-6", {"Initial responses of the optimal regulators", "最適レギュレータの初期値応答"}, item6}};
  return ex;
}
