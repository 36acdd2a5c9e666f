// The items of 演習3, ex03::definition(): each reads its data, calls its function of ex03.hpp (the
// skeleton exercises/ex03.cpp or the solution solutions/ex03.cpp, whichever is linked) and writes
// the answers. The programs ex03 and ex03_solution run them; so does chapter 3 with solutions/ built.
#include <ctl/ctl.hpp>

#include <string>
#include <vector>

#include "ex03.hpp"
#include "ex03_data.hpp"
#include "exercise_definitions.hpp"

using Eigen::MatrixXd;
using Eigen::VectorXd;
using program::Report;
using exercise::json;

namespace {

std::string fmt(double x) { return program::format_number(x, 6); }

// A list of {num, den}.
std::vector<ctl::TransferFunction> transfer_functions(const json& d, const std::string& key) {
  if (!d.contains(key) || !d[key].is_array()) throw ctl::ValueError("input: '" + key + "' must be a list of {num, den}");
  std::vector<ctl::TransferFunction> out;
  for (const json& j : d[key]) {
    if (!j.is_object()) throw ctl::ValueError("input: every entry of '" + key + "' must be {\"num\": [...], \"den\": [...]}");
    out.push_back(ctl::tf(exercise::vector(j, "num"), exercise::vector(j, "den")));
  }
  return out;
}

ex03::Signal signal(const json& j) {
  if (!j.is_object() || !j.contains("kind") || !j["kind"].is_string())
    throw ctl::ValueError("input: every function must be {\"kind\": ..., constants}");
  ex03::Signal f;
  f.kind = j["kind"].get<std::string>();
  const std::vector<std::pair<std::string, std::vector<const char*>>> kinds{
      {"step", {"k"}}, {"ramp", {"k"}}, {"sin", {"w"}}, {"cos", {"w"}}, {"exp", {"a"}}, {"t_exp", {"a"}}, {"exp_sin", {"a", "w"}}};
  for (const auto& [kind, constants] : kinds) {
    if (kind != f.kind) continue;
    for (const char* c : constants) {
      const double x = exercise::number(j, c);
      (c[0] == 'k' ? f.k : c[0] == 'a' ? f.a : f.w) = x;
    }
    return f;
  }
  throw ctl::ValueError("input: unknown kind '" + f.kind + "' (step, ramp, sin, cos, exp, t_exp, exp_sin)");
}

std::string signal_text(const ex03::Signal& f) {
  const std::string a = f.a == -1.0 ? "" : fmt(-f.a), w = fmt(f.w);
  if (f.kind == "step") return fmt(f.k);
  if (f.kind == "ramp") return f.k == 1.0 ? "t" : fmt(f.k) + " t";
  if (f.kind == "sin") return "sin " + w + "t";
  if (f.kind == "cos") return "cos " + w + "t";
  if (f.kind == "exp") return "e^{" + a + "t}";
  if (f.kind == "t_exp") return "t e^{" + a + "t}";
  return "e^{" + a + "t} sin " + w + "t";
}

void item1(const json& d, program::Report& out) {
  const VectorXd s = exercise::vector(d, "s_points");
  if (!d.contains("functions") || !d["functions"].is_array()) throw ctl::ValueError("input: 'functions' must be a list");
  json list = json::array();
  std::vector<std::vector<std::string>> rows;
  for (const json& j : d["functions"]) {
    const ex03::Signal f = signal(j);
    const ex03::LaplaceAnswer a = ex03::item1_laplace(f, s);
    if (a.numerical.size() != s.size()) throw ctl::DimensionError("item 1: one integral per s expected");
    json one = j;
    one["F"] = program::to_json(a.F);
    one["numerical"] = program::to_json(a.numerical);
    list.push_back(one);
    std::vector<std::string> row{signal_text(f), exercise::tf_text(a.F)};
    for (Eigen::Index k = 0; k < s.size(); ++k)
      row.push_back(program::format_number(a.numerical(k), 8) + " / " + program::format_number(a.F(s(k)).real(), 8));
    rows.push_back(row);
  }
  std::vector<std::string> header{"f(t)", "F(s)"};
  for (Eigen::Index k = 0; k < s.size(); ++k) header.push_back("s = " + fmt(s(k)) + out.tr({": integral / F(s)", ": 積分 / F(s)"}));
  out.table(header, rows);
  out.json("s", s);
  out.json("functions", list);
}

// (s - p) as s + 3, s - 2, s or s - (-0.5 + 0.866j).
std::string pole_factor(std::complex<double> p) {
  if (p.imag() != 0.0) return "(s - (" + program::format_complex(p, 4) + "))";
  if (p.real() == 0.0) return "s";
  return std::string(p.real() < 0 ? "(s + " : "(s - ") + program::format_number(std::abs(p.real()), 4) + ")";
}

void item2(const json& d, program::Report& out) {
  const VectorXd times = exercise::vector(d, "times");
  json list = json::array();
  std::vector<std::vector<std::string>> rows;
  for (const ctl::TransferFunction& F : transfer_functions(d, "transforms")) {
    const ex03::InverseAnswer a = ex03::item2_inverse_laplace(F, times);
    const ctl::Residue& r = a.fractions;
    if (r.poles.size() != r.residues.size() || static_cast<std::size_t>(r.poles.size()) != r.powers.size())
      throw ctl::DimensionError("item 2: residues, poles and powers must have the same length");
    if (a.f.size() != times.size()) throw ctl::DimensionError("item 2: one value of f per time expected");
    list.push_back({{"F", program::to_json(F)}, {"residues", program::to_json(r.residues)}, {"poles", program::to_json(r.poles)},
                    {"powers", r.powers}, {"direct", program::to_json(r.direct)}, {"f", program::to_json(a.f)}});
    std::string terms;
    for (Eigen::Index k = 0; k < r.poles.size(); ++k)
      terms += (k ? " + " : "") + program::format_complex(r.residues(k), 4) + "/" + pole_factor(r.poles(k)) +
               (r.powers[static_cast<std::size_t>(k)] > 1 ? "^" + std::to_string(r.powers[static_cast<std::size_t>(k)]) : "");
    if (r.direct.size() > 0) terms += (terms.empty() ? "" : " + ") + program::format_polynomial(r.direct) + out.tr({" (δ(t))", " (δ(t))"});
    std::string fs;
    for (Eigen::Index k = 0; k < times.size(); ++k) fs += (k ? ", " : "") + program::format_number(a.f(k), 6);
    rows.push_back({exercise::tf_text(F), terms, fs});
  }
  std::string ts;
  for (Eigen::Index k = 0; k < times.size(); ++k) ts += (k ? ", " : "") + fmt(times(k));
  out.table({"F(s)", out.tr({"partial fractions", "部分分数"}), "f(t), t = " + ts + " s"}, rows);
  out.json("t", times);
  out.json("transforms", list);
}

void item3(const json& d, program::Report& out) {
  json list = json::array();
  for (const ctl::TransferFunction& G : transfer_functions(d, "systems")) {
    if (!G.is_proper()) throw ctl::ValueError("input: every system must be proper");
    const ctl::StateSpace s = ex03::item3_state_equation(G);
    exercise::check_siso(s, G.order(), "item 3");
    out.text("G(s) = " + exercise::tf_text(G) + ":");
    out.matrix("", "A", s.A);
    out.matrix("", "B", s.B);
    out.matrix("", "C", s.C);
    out.matrix("", "D", s.D);
    json one = program::to_json(s);
    one["G"] = program::to_json(G);
    list.push_back(one);
  }
  out.json("systems", list);
}

void item4(const json& d, program::Report& out) {
  const double a = exercise::number(d, "a"), b = exercise::number(d, "b"), c = exercise::number(d, "c");
  const ex03::BackToG r = ex03::item4_back_to_transfer_function(a, b, c);
  exercise::check_siso(r.sys, 2, "item 4");
  out.text({"(3-17) for a = " + fmt(a) + ", b = " + fmt(b) + ", c = " + fmt(c) + ":",
            "(3-17)、a = " + fmt(a) + ", b = " + fmt(b) + ", c = " + fmt(c) + ":"});
  out.matrix("", "A", r.sys.A);
  out.matrix("", "B", r.sys.B);
  out.matrix("", "C", r.sys.C);
  out.json("state_space", r.sys);
  out.string("", "C(sI - A)⁻¹B", exercise::tf_text(r.G));
  out.json("G", r.G);
  out.string("", {"(3-12) c/(s² + as + b)", "(3-12) c/(s² + as + b)"},
             fmt(c) + "/(" + program::format_polynomial((VectorXd(3) << 1, a, b).finished()) + ")");
}

}  // namespace

exercise::Exercise ex03::definition() {
  exercise::Exercise ex;
  ex.info.name = "ex03";
  ex.info.title = {"Laplace and inverse Laplace transforms", "ラプラス変換，逆ラプラス変換をおこなう"};
  ex.info.sections = "演習3-1 .. 3-4 (3-1 .. 3-4, (3-5)-(3-20))";
  ex.info.json_keys = {{"items.1", "s, functions [{kind, k | a | w, F {num, den}, numerical}]"},
                       {"items.2", "t, transforms [{F, residues, poles, powers, direct, f}]"},
                       {"items.3", "systems [{G, A, B, C, D}]"},
                       {"items.4", "state_space {A, B, C, D} (3-17), G {num, den}"}};
  ex.data = ex03::data_json;  // exercises/data/ex03.json
  ex.items = {
      {"1", "演習3-1", {"Laplace transforms of the listed functions, checked by numerical integration", "ラプラス変換 (数値積分で確認)"}, item1},
      {"2", "演習3-2", {"Inverse transforms of 1, 1/s, K/(s + T), w/(s² + w²), 1/(s² + s + 1) by partial fractions", "逆ラプラス変換 (部分分数展開)"}, item2},
      {"3", "演習3-3", {"State equations of 1/(s³ + s² + s + 2) and (s + 1)/(s² + s + 1)", "状態方程式を求める"}, item3},
      {"4", "演習3-4", {"C(sI - A)⁻¹B of (3-17) gives back (3-12)", "(3-17) から (3-12) を求める"}, item4}};
  return ex;
}
