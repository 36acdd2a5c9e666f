// The items of 演習9, ex09::definition(): each reads its data, calls its function of ex09.hpp (the
// skeleton exercises/ex09.cpp or the solution solutions/ex09.cpp, whichever is linked) and writes
// the answers. The programs ex09 and ex09_solution run them; so does chapter 9 with solutions/ built.
#include <ctl/ctl.hpp>

#include <string>
#include <vector>

#include "ex09.hpp"
#include "ex09_data.hpp"
#include "exercise_definitions.hpp"

using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;
using program::Report;
using exercise::json;

namespace {

std::string fmt(double x) { return program::format_number(x, 6); }

struct Data {
  MatrixXd A, b, c;
  VectorXd x0, xhat0, t, times;
};
Data data(const json& d) {
  Data p{exercise::matrix(d, "A"), exercise::column(d, "b"), exercise::row(d, "c"), exercise::vector(d, "x0"),
         exercise::vector(d, "xhat0"), VectorXd(), exercise::vector(d, "sample_times")};
  const Eigen::Index n = p.A.rows();
  if (p.A.cols() != n || p.b.rows() != n || p.c.cols() != n) throw ctl::DimensionError("input: A must be n x n, b n x 1, c 1 x n");
  if (p.x0.size() != n || p.xhat0.size() != n) throw ctl::DimensionError("input: x0 and xhat0 must have n entries");
  p.t = ctl::time_grid(exercise::number(d, "t_end"), exercise::number(d, "dt"));
  for (Eigen::Index k = 0; k < p.times.size(); ++k) (void)exercise::grid_index(p.t, p.times(k));
  return p;
}

std::vector<VectorXcd> pole_sets(const json& d, const std::string& key, Eigen::Index n) {
  if (!d.contains(key) || !d[key].is_array()) throw ctl::ValueError("input: '" + key + "' must be a list of pole lists");
  std::vector<VectorXcd> out;
  for (std::size_t i = 0; i < d[key].size(); ++i) {
    out.push_back(exercise::complex_vector(d[key][i], "'" + key + "'[" + std::to_string(i) + "]"));
    if (out.back().size() != n) throw ctl::DimensionError("input: every set of '" + key + "' must have n = " + std::to_string(n) + " poles");
  }
  return out;
}

std::string label(const VectorXcd& poles) {
  std::string s;
  for (Eigen::Index k = 0; k < poles.size(); ++k) s += (k ? ", " : "") + program::format_complex(poles(k));
  return s;
}

void item1(const json& d, program::Report& out) {
  const Data p = data(d);
  json gains = json::array();
  for (const VectorXcd& poles : pole_sets(d, "observer_pole_sets", p.A.rows())) {
    const MatrixXd L = ex09::item1_observer_gain(p.A, p.c, poles);
    if (L.rows() != p.A.rows() || L.cols() != 1) throw ctl::DimensionError("item 1: L must be n x 1");
    out.complex_vector("", {"observer poles", "オブザーバの極"}, poles);
    out.matrix("", {"L (x̂' = Ax̂ + bu + L(y - cx̂))", "L (x̂' = Ax̂ + bu + L(y - cx̂)、講義の -L)"}, L);
    const VectorXd charpoly = ctl::charpoly(p.A - L * p.c);
    out.polynomial("", "|sI - (A - Lc)|", charpoly);
    gains.push_back({{"poles", program::to_json(poles)}, {"L", program::to_json(L)}, {"charpoly", program::to_json(charpoly)}});
  }
  out.json("gains", gains);
}

void item2(const json& d, program::Report& out) {
  const Data p = data(d);
  const Eigen::Index n = p.A.rows();
  json runs = json::array();
  std::vector<std::vector<std::string>> rows;
  program::Axes norms = program::time_axes(out.tr({"‖x - x̂‖", "‖x - x̂‖"}), "‖e‖");
  for (const VectorXcd& poles : pole_sets(d, "observer_pole_sets", n)) {
    const MatrixXd e = ex09::item2_estimation_error(p.A, p.b, p.c, poles, p.x0, p.xhat0, p.t);
    if (e.rows() != p.t.size() || e.cols() != n)
      throw ctl::DimensionError("item 2: e is " + std::to_string(e.rows()) + " x " + std::to_string(e.cols()) + ", expected " +
                                std::to_string(p.t.size()) + " x " + std::to_string(n) + " (one row per time of t)");
    MatrixXd at(p.times.size(), n);
    VectorXd nrm(p.times.size());
    std::vector<std::string> row{label(poles)};
    for (Eigen::Index k = 0; k < p.times.size(); ++k) {
      at.row(k) = e.row(exercise::grid_index(p.t, p.times(k)));
      nrm(k) = at.row(k).norm();
      row.push_back(fmt(nrm(k)));
    }
    rows.push_back(row);
    runs.push_back({{"poles", program::to_json(poles)}, {"e", program::to_json(at)}, {"error_norm", program::to_json(nrm)}});
    norms.plot(label(poles), p.t, e.rowwise().norm());
    program::Axes comp = program::time_axes(out.tr({"e = x - x̂, poles ", "e = x - x̂、極 "}) + label(poles), "e");
    for (Eigen::Index j = 0; j < n; ++j) comp.plot("e" + std::to_string(j + 1), p.t, e.col(j));
    out.figure(program::Figure{"ex9-1_error_" + std::to_string(runs.size()), "9-1 e = x - x̂, poles " + label(poles), {comp}});
  }
  out.json("t", p.times);
  out.json("runs", runs);
  std::vector<std::string> header{out.tr({"observer poles", "オブザーバの極"})};
  for (Eigen::Index k = 0; k < p.times.size(); ++k) header.push_back("‖e(" + fmt(p.times(k)) + ")‖");
  out.table(header, rows);
  out.figure(program::Figure{"ex9-1_error_norms", "9-1 ‖x - x̂‖", {norms}});
}

void item3(const json& d, program::Report& out) {
  const Data p = data(d);
  const Eigen::Index n = p.A.rows();
  json runs = json::array();
  std::vector<std::vector<std::string>> rows;
  for (const VectorXcd& kp : pole_sets(d, "pole_sets", n)) {
    program::Axes ys = program::time_axes(out.tr({"output y, regulator poles ", "出力 y、レギュレータの極 "}) + label(kp), "y"),
              us = program::time_axes(out.tr({"input u, regulator poles ", "制御入力 u、レギュレータの極 "}) + label(kp), "u");
    for (const VectorXcd& lp : pole_sets(d, "observer_pole_sets", n)) {
      const ex09::RegulatorAnswer a = ex09::item3_observer_regulator(p.A, p.b, p.c, kp, lp, p.x0, p.xhat0, p.t);
      const ctl::Response& r = a.response;
      const Eigen::Index N = p.t.size();
      if (r.x.rows() != N || r.x.cols() != 2 * n || r.y.rows() != N || r.y.cols() != 1 || r.u.rows() != N || r.u.cols() != 1)
        throw ctl::DimensionError("item 3: x must be N x 2n ([x, x̂]), y and u N x 1 (one row per time of t)");
      if (a.charpoly.size() != 2 * n + 1) throw ctl::DimensionError("item 3: |sI - (9-15)| has 2n + 1 coefficients");
      MatrixXd x(p.times.size(), 2 * n);
      VectorXd y(p.times.size()), u(p.times.size());
      for (Eigen::Index k = 0; k < p.times.size(); ++k) {
        const Eigen::Index i = exercise::grid_index(p.t, p.times(k));
        x.row(k) = r.x.row(i);
        y(k) = r.y(i, 0);
        u(k) = r.u(i, 0);
      }
      const double peak_y = r.y.cwiseAbs().maxCoeff(), peak_u = r.u.cwiseAbs().maxCoeff();
      runs.push_back({{"k_poles", program::to_json(kp)}, {"l_poles", program::to_json(lp)}, {"x", program::to_json(x)},
                      {"y", program::to_json(y)}, {"u", program::to_json(u)}, {"peak_y", program::to_json(peak_y)},
                      {"peak_u", program::to_json(peak_u)}, {"charpoly", program::to_json(a.charpoly)}});
      rows.push_back({label(kp), label(lp), fmt(peak_y), fmt(peak_u), program::format_polynomial(a.charpoly)});
      ys.plot(out.tr({"observer poles ", "オブザーバの極 "}) + label(lp), p.t, r.y.col(0));
      us.plot(out.tr({"observer poles ", "オブザーバの極 "}) + label(lp), p.t, r.u.col(0));
    }
    out.figure(program::Figure{"ex9-2_regulator_" + std::to_string(rows.size()), "9-2 regulator poles " + label(kp), {ys, us}});
  }
  out.json("t", p.times);
  out.json("runs", runs);
  out.table({out.tr({"regulator poles", "レギュレータの極"}), out.tr({"observer poles", "オブザーバの極"}), "max |y|", "max |u|",
             "|sI - (9-15)| (9-16)"},
            rows);
}

void item4(const json& d, program::Report& out) {
  const Data p = data(d);
  const Eigen::Index n = p.A.rows();
  const double q = exercise::number(d, "process_noise"), r = exercise::number(d, "measurement_noise");
  if (!(q > 0) || !(r > 0)) throw ctl::ValueError("input: process_noise and measurement_noise must be > 0");
  const ex09::KalmanAnswer a = ex09::item4_kalman_filter(p.A, p.c, q, r);
  if (a.P.rows() != n || a.P.cols() != n || a.L.rows() != n || a.L.cols() != 1 || a.poles.size() != n)
    throw ctl::DimensionError("item 4: P must be n x n, L n x 1, and n poles");
  out.text({"Q = " + fmt(q) + " I, r = " + fmt(r) + " (9-17):", "Q = " + fmt(q) + " I、r = " + fmt(r) + " (9-17):"});
  out.matrix("P", {"P (9-20)", "P (9-20)"}, a.P);
  out.matrix("L", {"L = Pc'/r (9-19)", "L = Pc'/r (9-19)"}, a.L);
  out.complex_vector("poles", {"poles of A - Lc", "A - Lc の極"}, ctl::sort_roots(a.poles));
}

}  // namespace

exercise::Exercise ex09::definition() {
  exercise::Exercise ex;
  ex.info.name = "ex09";
  ex.info.title = {"Observers", "オブザーバ"};
  ex.info.sections = "演習9-1, 9-2 (9-1, 9-3, 9-4, (9-1)-(9-5), (9-14)-(9-20))";
  ex.info.json_keys = {
      {"items.1", "gains [{poles, L, charpoly}] (L for x̂' = Ax̂ + bu + L(y - cx̂), one per observer pole set; "
                  "charpoly: |sI - (A - Lc)| of that L)"},
      {"items.2", "t (= sample_times), runs [{poles, e, error_norm}]: e = x - x̂ and ‖e‖ at t"},
      {"items.3", "t, runs [{k_poles, l_poles, x ([x, x̂] at t), y, u, peak_y, peak_u, charpoly (|sI - (9-15)|)}], every pairing"},
      {"items.4", "P, L, poles: the Kalman filter (9-19), (9-20) for Q = process_noise·I, R = measurement_noise"}};
  ex.data = ex09::data_json;  // exercises/data/ex09.json
  ex.items = {
      {"1", "演習9-1", {"Observer gains for poles -1 and -3", "オブザーバの設計 (極 -1, -3)"}, item1},
      {"2", "演習9-1", {"Convergence of the estimation error", "推定誤差の収束"}, item2},
      {"3", "演習9-2", {"Regulators with the observers (9-15)", "オブザーバを用いたレギュレータの応答"}, item3},
      {"4", "演習9 (9-4)", {"The Kalman filter for the same system (9-17)-(9-20)", "同じシステムのカルマンフィルタ"}, item4}};
  return ex;
}
