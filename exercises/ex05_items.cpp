// The items of 演習5, ex05::definition(): each reads its data, calls its function of ex05.hpp (the
// skeleton exercises/ex05.cpp or the solution solutions/ex05.cpp, whichever is linked) and writes
// the answers. The programs ex05 and ex05_solution run them; so does chapter 5 with solutions/ built.
#include <ctl/ctl.hpp>

#include <string>
#include <vector>

#include "ex05.hpp"
#include "ex05_data.hpp"
#include "exercise_definitions.hpp"

using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;
using program::Report;
using exercise::json;

namespace {

std::vector<VectorXd> polynomials(const json& d, const std::string& key) {
  const std::vector<VectorXd> out = exercise::vector_list(d, key);
  for (const VectorXd& p : out)
    if (p.size() < 2 || p(0) == 0.0)
      throw ctl::ValueError("input: every polynomial of '" + key + "' must have degree >= 1 and a nonzero leading coefficient");
  return out;
}

void item1(const json& d, program::Report& out) {
  json list = json::array();
  std::vector<std::vector<std::string>> rows;
  for (const VectorXd& den : polynomials(d, "denominators")) {
    const ex05::PoleAnswer a = ex05::item1_poles(den);
    if (a.poles.size() != den.size() - 1) throw ctl::DimensionError("item 1: 1/den has deg den poles");
    if (a.verdict != "stable" && a.verdict != "marginal" && a.verdict != "unstable")
      throw ctl::ValueError("item 1: the verdict must be stable, marginal or unstable, not '" + a.verdict + "'");
    list.push_back({{"den", program::to_json(den)}, {"poles", program::to_json(a.poles)}, {"verdict", a.verdict}});
    std::string ps;
    for (Eigen::Index k = 0; k < a.poles.size(); ++k) ps += (k ? ", " : "") + program::format_complex(a.poles(k), 4);
    rows.push_back({"1/(" + program::format_polynomial(den) + ")", ps, a.verdict});
  }
  out.json("systems", list);
  out.table({"G(s)", out.tr({"poles", "極"}), out.tr({"verdict", "判定"})}, rows);
}

void item2(const json& d, program::Report& out) {
  json list = json::array();
  std::vector<std::vector<std::string>> rows;
  for (const VectorXd& p : polynomials(d, "characteristic")) {
    const ex05::StabilityAnswer a = ex05::item2_stability(p);
    if (a.roots.size() != p.size() - 1) throw ctl::DimensionError("item 2: p(s) = 0 has deg p roots");
    list.push_back({{"p", program::to_json(p)},
                    {"roots", program::to_json(a.roots)},
                    {"right_half_plane", a.right_half_plane},
                    {"stable", a.stable}});
    std::string rs;
    for (Eigen::Index k = 0; k < a.roots.size(); ++k) rs += (k ? ", " : "") + program::format_complex(a.roots(k), 4);
    rows.push_back({program::format_polynomial(p) + " = 0", rs, std::to_string(a.right_half_plane),
                    out.tr({a.stable ? "stable" : "unstable", a.stable ? "安定" : "不安定"})});
  }
  out.json("equations", list);
  out.table({out.tr({"characteristic equation", "特性方程式"}), out.tr({"roots", "根"}), "Re > 0", out.tr({"verdict", "判定"})}, rows);
}

void item3(const json& d, program::Report& out) {
  const MatrixXd A = exercise::matrix(d, "A");
  if (A.rows() != A.cols()) throw ctl::DimensionError("input: A must be square");
  const ex05::MatrixPoles a = ex05::item3_matrix_poles(A);
  if (a.charpoly.size() != A.rows() + 1 || a.poles.size() != A.rows())
    throw ctl::DimensionError("item 3: |sI - A| has n + 1 coefficients and n roots");
  out.polynomial("charpoly", "|sI - A|", a.charpoly);
  out.complex_vector("poles", {"poles", "極"}, a.poles);
}

}  // namespace

exercise::Exercise ex05::definition() {
  exercise::Exercise ex;
  ex.info.name = "ex05";
  ex.info.title = {"Poles and stability", "システムの極と時間応答をみる"};
  ex.info.sections = "演習5-1 .. 5-3 (5-1, 5-3)";
  ex.info.json_keys = {{"items.1", "systems [{den, poles, verdict}] (verdict: stable | marginal | unstable)"},
                       {"items.2", "equations [{p, roots, right_half_plane, stable}]"},
                       {"items.3", "charpoly, poles"}};
  ex.data = ex05::data_json;  // exercises/data/ex05.json
  ex.items = {
      {"1", "演習5-1", {"Poles of the transfer functions (1/(s + a), 1/(s² + as + b) for a few a, b)", "伝達関数の極"}, item1},
      {"2", "演習5-2", {"Stability of s³ + s² + s - 1 = 0 and s⁵ + ... + s + 1 = 0", "安定判別"}, item2},
      {"3", "演習5-3", {"Poles of x' = Ax from |sI - A| = 0", "|sI - A| = 0 を解いて極を求める"}, item3}};
  return ex;
}
