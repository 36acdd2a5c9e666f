// The items of 演習1, ex01::definition(): each reads its data, calls its function of ex01.hpp (the
// skeleton exercises/ex01.cpp or the solution solutions/ex01.cpp, whichever is linked) and writes
// the answers. The programs ex01 and ex01_solution run them; so does chapter 1 with solutions/ built.
#include <ctl/ctl.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "ex01.hpp"
#include "ex01_data.hpp"
#include "exercise_definitions.hpp"

using Eigen::VectorXd;
using program::Report;
using exercise::json;

namespace {

void item1(const json& d, program::Report& out) {
  const int base = exercise::integer(d, "base"), exponent = exercise::integer(d, "exponent"), digits = exercise::integer(d, "digits"),
            divisor = exercise::integer(d, "pi_divisor");
  const std::complex<double> z = exercise::complex_number(d.at("z"), "'z'");
  const ex01::Values v = ex01::item1_exact_and_approximate(base, exponent, digits, divisor, z);
  const std::string p = std::to_string(base) + "^" + std::to_string(exponent);
  out.string("power_exact", p + " (exact)", v.power_exact);
  out.value("power", std::to_string(base) + ".^" + std::to_string(exponent), v.power);
  if (out.text_mode()) out.string("", std::to_string(base) + ".^" + std::to_string(exponent) + " to 17 digits",
                             program::format_number(v.power, 17));
  out.value("power_rounded", "N[" + p + ", " + std::to_string(digits) + "]", v.power_rounded);
  out.value("pi_over", "Pi/" + std::to_string(divisor) + ".", v.pi_over);
  out.complex("i_squared", "I*I", v.i_squared);
  out.complex("i_cubed", "I^3", v.i_cubed);
  out.complex("z_squared", "z^2 (z = " + program::format_complex(z) + ")", v.z_squared);
  out.conclusion({"the exact value has every digit; a double keeps about 16 significant digits",
                  "厳密値はすべての桁を持つ。double (近似値) は有効数字約 16 桁"});
}

void item2(const json& d, program::Report& out) {
  json roots = json::array();
  for (const VectorXd& p : exercise::vector_list(d, "polynomials")) {
    const Eigen::VectorXcd r = ex01::item2_roots(p);
    out.complex_vector("", "roots of " + program::format_polynomial(p, "x"), r);
    roots.push_back(program::to_json(r));
  }
  out.json("roots", roots);
}

void item3(const json& d, program::Report& out) {
  const json& o = d.at("ode");
  const ex01::OdeComparison c = ex01::item3_ode(exercise::number(o, "a"), exercise::number(o, "u"), exercise::number(o, "x0"),
                                                exercise::number(o, "t_end"), exercise::integer(o, "steps"));
  const int steps = exercise::integer(o, "steps");
  if (c.t.size() != steps + 1 || c.closed_form.size() != steps + 1 || c.rk4.size() != steps + 1)
    throw ctl::DimensionError("item 3: t, closed_form and rk4 must have steps + 1 entries");
  out.json("t", c.t);
  out.json("closed_form", c.closed_form);
  out.json("rk4", c.rk4);
  std::vector<std::vector<std::string>> rows;
  const int stride = std::max(1, steps / 10);
  for (int k = 0; k <= steps; k += stride)
    rows.push_back({program::format_number(c.t(k)), program::format_number(c.closed_form(k), 10), program::format_number(c.rk4(k), 10),
                    program::format_number(c.rk4(k) - c.closed_form(k), 3)});
  out.table({"t", out.tr({"closed form", "厳密解"}), "RK4", out.tr({"difference", "差"})}, rows);
  out.value("max_error", {"max |RK4 - closed form|", "max |RK4 - 厳密解|"}, c.max_error);
  program::Axes ax = program::time_axes("x' + a x = u", "x");
  ax.plot(out.tr({"closed form", "厳密解"}), c.t, c.closed_form);
  ax.add("RK4", c.t, c.rk4, "markers");
  out.figure(program::Figure{"ex1-2_dsolve", "x' + a x = u", {ax}});
}

}  // namespace

exercise::Exercise ex01::definition() {
  exercise::Exercise ex;
  ex.info.name = "ex01";
  ex.info.title = {"Exact and approximate values, equations (Mathematica in C++)", "数式処理ソフトを使ってみよう"};
  ex.info.sections = "演習1-1, 1-2";
  ex.info.json_keys = {{"items.1", "power_exact (string), power, power_rounded, pi_over, i_squared, i_cubed, z_squared ([re, im])"},
                       {"items.2", "roots: one list of [re, im] per polynomial"},
                       {"items.3", "t, closed_form, rk4, max_error"}};
  ex.data = ex01::data_json;  // exercises/data/ex01.json
  ex.items = {{"1", "演習1-1", {"Exact and approximate values", "厳密値と近似値"}, item1},
              {"2", "演習1-2", {"Roots of equations (Solve, NSolve)", "方程式を解く (Solve, NSolve)"}, item2},
              {"3", "演習1-2", {"x' + x = 1 in closed form and by RK4 (DSolve)", "微分方程式 (DSolve) と数値解"}, item3}};
  return ex;
}
