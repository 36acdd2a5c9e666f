// The items of 演習10, ex10::definition(): each reads its data, calls its function of ex10.hpp (the
// skeleton exercises/ex10.cpp or the solution solutions/ex10.cpp, whichever is linked) and writes
// the answers. The programs ex10 and ex10_solution run them; so does chapter 10 with solutions/ built.
#include <ctl/ctl.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "ex10.hpp"
#include "ex10_data.hpp"
#include "exercise_definitions.hpp"

using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;
using program::Report;
using exercise::json;

namespace {

std::string fmt(double x) { return program::format_number(x, 6); }

struct Plant {
  VectorXd num, den;
};
std::vector<Plant> plants(const json& d) {
  if (!d.contains("plants") || !d["plants"].is_array() || d["plants"].empty())
    throw ctl::ValueError("input: 'plants' must be a non-empty list of {num, den}");
  std::vector<Plant> out;
  for (const json& p : d["plants"]) {
    if (!p.is_object()) throw ctl::ValueError("input: every plant must be {\"num\": [...], \"den\": [...]}");
    Plant q{exercise::vector(p, "num"), exercise::vector(p, "den")};
    if (q.den.size() < 2 || q.den(0) == 0.0 || q.num.size() > q.den.size())
      throw ctl::ValueError("input: every plant must be proper with deg den >= 1 and a nonzero leading coefficient");
    out.push_back(q);
  }
  return out;
}

std::vector<ex10::Reference> references(const json& d) {
  if (!d.contains("references") || !d["references"].is_array() || d["references"].empty())
    throw ctl::ValueError("input: 'references' must be a non-empty list of {kind, amplitude[, omega]}");
  std::vector<ex10::Reference> out;
  for (const json& r : d["references"]) {
    if (!r.is_object() || !r.contains("kind") || !r["kind"].is_string())
      throw ctl::ValueError("input: every reference must be {\"kind\": \"step\" | \"ramp\" | \"sine\", \"amplitude\": a[, \"omega\": w]}");
    ex10::Reference ref{r["kind"].get<std::string>(), exercise::number(r, "amplitude"), 1.0};
    if (ref.kind == "sine") {
      ref.omega = exercise::number(r, "omega");
      if (!(ref.omega > 0)) throw ctl::ValueError("input: omega of a sine reference must be > 0");
    } else if (ref.kind != "step" && ref.kind != "ramp") {
      throw ctl::ValueError("input: unknown reference kind '" + ref.kind + "' (step, ramp, sine)");
    }
    out.push_back(ref);
  }
  return out;
}

// y_d(t) in words.
std::string describe(const ex10::Reference& r) {
  if (r.kind == "step") return "y_d = " + fmt(r.amplitude);
  if (r.kind == "ramp") return "y_d = " + fmt(r.amplitude) + " t";
  return "y_d = " + fmt(r.amplitude) + " sin " + fmt(r.omega) + "t";
}

Eigen::Index model_degree(const ex10::Reference& r) { return r.kind == "step" ? 1 : 2; }

// The first n + q of the data's poles.
VectorXcd design_poles(const json& d, Eigen::Index count) {
  const VectorXcd all = exercise::complex_vector(d.at("poles"), "'poles'");
  if (all.size() < count)
    throw ctl::DimensionError("input: 'poles' must have at least n + q = " + std::to_string(count) + " entries");
  return all.head(count);
}

// Calls f(i, j, poles) for every plant i and reference j with the poles of their design (item 2):
// the first n + q of the data's.
template <typename F>
void for_each_design(const json& d, const std::vector<Plant>& ps, const std::vector<ex10::Reference>& refs, F f) {
  for (std::size_t i = 0; i < ps.size(); ++i)
    for (std::size_t j = 0; j < refs.size(); ++j) f(i, j, design_poles(d, ps[i].den.size() - 1 + model_degree(refs[j])));
}

std::string plant_label(const Plant& p) {
  return program::format_polynomial(p.num) + " / (" + program::format_polynomial(p.den) + ")";
}

void item1(const json& d, program::Report& out) {
  json models = json::array();
  std::vector<std::vector<std::string>> rows;
  const std::vector<ex10::Reference> refs = references(d);
  for (std::size_t j = 0; j < refs.size(); ++j) {
    const VectorXd r = ex10::item1_internal_model(refs[j]);
    if (r.size() != model_degree(refs[j]) + 1)
      throw ctl::DimensionError("item 1: r(s) for " + describe(refs[j]) + " must have degree " + std::to_string(model_degree(refs[j])));
    models.push_back({{"reference", j}, {"model", program::to_json(r)}});
    rows.push_back({describe(refs[j]), program::format_polynomial(r)});
  }
  out.json("models", models);
  out.table({out.tr({"reference", "目標値"}), "r(s)"}, rows);
}

void item2(const json& d, program::Report& out) {
  json designs = json::array();
  std::vector<std::vector<std::string>> rows;
  const std::vector<ex10::Reference> refs = references(d);
  const std::vector<Plant> ps = plants(d);
  for_each_design(d, ps, refs, [&](std::size_t i, std::size_t j, const VectorXcd& poles) {
    const Eigen::Index nq = poles.size();
    const ex10::ServoAnswer a = ex10::item2_servo_design(ps[i].num, ps[i].den, refs[j], poles);
    if (a.K.rows() != 1 || a.K.cols() != nq)
      throw ctl::DimensionError("item 2: K must be 1 x (n + q) = 1 x " + std::to_string(nq));
    if (a.poles.size() != nq) throw ctl::DimensionError("item 2: n + q closed-loop poles expected");
    designs.push_back({{"plant", i}, {"reference", j}, {"K", program::to_json(a.K)}, {"poles", program::to_json(a.poles)}});
    rows.push_back({plant_label(ps[i]), describe(refs[j]), program::format_matrix(a.K, ""), program::format_matrix(MatrixXd(-a.K), "")});
    if (out.text_mode()) out.complex_vector("",
                                       {plant_label(ps[i]) + ", " + describe(refs[j]) + ": closed-loop poles", plant_label(ps[i]) + "、" + describe(refs[j]) + ": 閉ループ極"},
                                       a.poles);
  });
  out.json("designs", designs);
  out.table({out.tr({"plant", "制御対象"}), out.tr({"reference", "目標値"}), "K (u = -Kz)",
             out.tr({"lecture's K (u = Kz)", "講義の K (u = Kz)"})},
            rows);
}

// The simulation grid of items 3 and 4 and what they report of a run.
struct Grid {
  VectorXd t, times;
  double t_tail;
  Eigen::Index tail;
};
Grid grid(const json& d) {
  Grid g{ctl::time_grid(exercise::number(d, "t_end"), exercise::number(d, "dt")), exercise::vector(d, "sample_times"),
         exercise::number(d, "t_tail"), 0};
  g.tail = exercise::grid_index(g.t, g.t_tail);
  return g;
}

// A run of items 3 and 4: y and e at the sample times, e(t_end) and max |e| for t >= t_tail.
json run_json(const ex10::Tracking& r, const Grid& g, const std::string& what) {
  const VectorXd& t = g.t;
  if (r.y.size() != t.size() || r.e.size() != t.size())
    throw ctl::DimensionError(what + ": y and e must have one entry per time of t (" + std::to_string(t.size()) + ")");
  VectorXd ys(g.times.size()), es(g.times.size());
  for (Eigen::Index k = 0; k < g.times.size(); ++k) {
    const Eigen::Index at = exercise::grid_index(t, g.times(k));
    ys(k) = r.y(at);
    es(k) = r.e(at);
  }
  return {{"y", program::to_json(ys)}, {"e", program::to_json(es)}, {"final_error", program::to_json(r.e(t.size() - 1))},
          {"tail_error", program::to_json(r.e.tail(t.size() - g.tail).cwiseAbs().maxCoeff())}};
}

void item3(const json& d, program::Report& out) {
  const Grid g = grid(d);
  json runs = json::array();
  std::vector<std::vector<std::string>> rows;
  const std::vector<ex10::Reference> refs = references(d);
  const std::vector<Plant> ps = plants(d);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    std::vector<program::Axes> axes;
    for (std::size_t j = 0; j < refs.size(); ++j) {
      const Eigen::Index n = ps[i].den.size() - 1, q = model_degree(refs[j]);
      const ex10::Tracking r = ex10::item3_tracking(ps[i].num, ps[i].den, refs[j], design_poles(d, n + q), g.t);
      json run = run_json(r, g, "item 3");
      rows.push_back({plant_label(ps[i]), describe(refs[j]), fmt(run["final_error"].get<double>()), fmt(run["tail_error"].get<double>())});
      run["plant"] = i;
      run["reference"] = j;
      runs.push_back(run);
      program::Axes ax = program::time_axes(describe(refs[j]), "y");
      ax.plot("y", g.t, r.y);
      ax.plot("y_d", g.t, r.y + r.e);
      axes.push_back(ax);
    }
    out.figure(program::Figure{"ex10_plant_" + std::to_string(i + 1), "10 " + plant_label(ps[i]) + ": y and y_d", axes});
  }
  out.json("t", g.times);
  out.json("runs", runs);
  out.table({out.tr({"plant", "制御対象"}), out.tr({"reference", "目標値"}), "e(t_end)",
             "max |e| (t >= " + fmt(g.t_tail) + ")"},
            rows);
}

void item4(const json& d, program::Report& out) {
  const Grid g = grid(d);
  json runs = json::array();
  std::vector<std::vector<std::string>> rows;
  const std::vector<ex10::Reference> refs = references(d);
  const std::vector<Plant> ps = plants(d);
  for_each_design(d, ps, refs, [&](std::size_t i, std::size_t j, const VectorXcd& poles) {
    for (std::size_t k = 0; k < refs.size(); ++k) {
      const ex10::CrossAnswer a = ex10::item4_design_against_reference(ps[i].num, ps[i].den, refs[j], refs[k], poles, g.t);
      json run = run_json(a.tracking, g, "item 4");
      rows.push_back({plant_label(ps[i]), describe(refs[j]), describe(refs[k]), fmt(a.steady_state_error),
                      fmt(run["tail_error"].get<double>())});
      run["plant"] = i;
      run["design"] = j;
      run["reference"] = k;
      run["steady_state_error"] = program::to_json(a.steady_state_error);
      runs.push_back(run);
    }
  });
  out.text({"The design for each reference (its internal model) driven by each reference; the steady-state error is "
            "lim e(t) for a step or a ramp (inf: |e| grows) and the amplitude a|E(jω)| for a sine:",
            "各目標値の設計 (その内部モデル) を各目標値で駆動する。定常偏差はステップとランプでは lim e(t) (inf: |e| が増大)、"
            "正弦波では振幅 a|E(jω)|:"});
  out.json("t", g.times);
  out.json("runs", runs);
  out.table({out.tr({"plant", "制御対象"}), out.tr({"designed for", "設計した目標値"}), out.tr({"driven by", "入力した目標値"}),
             out.tr({"steady-state error", "定常偏差"}), "max |e| (t >= " + fmt(g.t_tail) + ")"},
            rows);
}

}  // namespace

exercise::Exercise ex10::definition() {
  exercise::Exercise ex;
  ex.info.name = "ex10";
  ex.info.title = {"Servo systems", "サーボ系"};
  ex.info.sections = "演習10-1, 10-2 (10-2, (10-5)-(10-7))";
  ex.info.json_keys = {
      {"items.1", "models [{reference, model}] (index into references; r(s) in descending powers)"},
      {"items.2", "designs [{plant, reference, K, poles}] (indices into plants and references; K for u = -Kz)"},
      {"items.3", "t (= sample_times), runs [{plant, reference, y, e, final_error, tail_error}]"},
      {"items.4", "t, runs [{plant, design, reference, y, e, final_error, tail_error, steady_state_error}]: the design for "
                  "references[design] driven by references[reference]; steady_state_error: lim e(t) (step, ramp; +inf when "
                  "|e| grows), a|E(jω)| (sine)"}};
  ex.data = ex10::data_json;  // exercises/data/ex10.json
  ex.items = {
      {"1", "演習10-1, 10-2", {"Internal models of y_d = 3, 2t, sin t", "目標値 3, 2t, sin t の内部モデル"}, item1},
      {"2", "演習10-1, 10-2", {"Servo designs: gains and closed-loop poles", "サーボ系の設計 (ゲイン, 閉ループ極)"}, item2},
      {"3", "演習10-1, 10-2", {"Tracking of y_d = 3, 2t, sin t", "目標値 3, 2t, sin t への追従"}, item3},
      {"4", "演習10-1, 10-2", {"Each design against each reference: the steady-state errors", "各設計を各目標値で駆動したときの定常偏差"}, item4}};
  return ex;
}
