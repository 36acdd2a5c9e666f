// The items of 演習2, ex02::definition(): each reads its data, calls its function of ex02.hpp (the
// skeleton exercises/ex02.cpp or the solution solutions/ex02.cpp, whichever is linked) and writes
// the answers. The programs ex02 and ex02_solution run them; so does chapter 2 with solutions/ built.
#include <ctl/ctl.hpp>

#include <string>
#include <vector>

#include "ex02.hpp"
#include "ex02_data.hpp"
#include "exercise_definitions.hpp"

using Eigen::VectorXd;
using program::Report;
using exercise::json;

namespace {

std::string fmt(double x) { return program::format_number(x, 6); }

ex02::Pendulum pendulum(const json& d) {
  const json& p = d.at("pendulum");
  ex02::Pendulum out{exercise::number(p, "m"), exercise::number(p, "l"), exercise::number(p, "g")};
  if (!(out.m > 0) || !(out.l > 0)) throw ctl::ValueError("input: pendulum m and l must be positive");
  return out;
}

// θ̈ at every (θ, θ̇) of the data by one of the two methods.
void accelerations(const json& d, program::Report& out, double (*method)(const ex02::Pendulum&, double, double)) {
  const ex02::Pendulum p = pendulum(d);
  const std::vector<VectorXd> states = exercise::vector_list(d, "states");
  VectorXd acc(static_cast<Eigen::Index>(states.size()));
  std::vector<std::vector<std::string>> rows;
  for (std::size_t k = 0; k < states.size(); ++k) {
    if (states[k].size() != 2) throw ctl::DimensionError("input: every state is [theta, theta_dot]");
    acc(static_cast<Eigen::Index>(k)) = method(p, states[k](0), states[k](1));
    rows.push_back({fmt(states[k](0)), fmt(states[k](1)), fmt(acc(static_cast<Eigen::Index>(k)))});
  }
  out.text("m = " + fmt(p.m) + ", l = " + fmt(p.l) + ", g = " + fmt(p.g) + ":");
  out.table({"θ [rad]", "θ̇ [rad/s]", "θ̈ [rad/s²]"}, rows);
  out.vector("theta_ddot", "", acc);
}

void item1(const json& d, program::Report& out) { accelerations(d, out, ex02::item1_newton); }
void item2(const json& d, program::Report& out) { accelerations(d, out, ex02::item2_lagrange); }

void item3(const json& d, program::Report& out) {
  const VectorXd times = exercise::vector(d, "times"), v = exercise::vector(d, "v");
  const double m = exercise::number(d, "mass");
  const Eigen::Index n = times.size();
  VectorXd t2(n), e(n), lg(n), inv(n), sn(n), kin(n);
  std::vector<std::vector<std::string>> rows;
  for (Eigen::Index k = 0; k < n; ++k) {
    if (!(times(k) > 0)) throw ctl::ValueError("input: times must be positive (log t)");
    const ex02::Derivatives r = ex02::item3_derivatives(times(k), m, v);
    t2(k) = r.t_squared, e(k) = r.exp, lg(k) = r.log, inv(k) = r.inverse, sn(k) = r.sin, kin(k) = r.kinetic;
    rows.push_back({fmt(times(k)), fmt(t2(k)), fmt(e(k)), fmt(lg(k)), fmt(inv(k)), fmt(sn(k)), fmt(kin(k))});
  }
  out.text("v(t) = " + program::format_polynomial(v, "t") + ", m = " + fmt(m) + ":");
  out.table({"t", "d t²/dt", "d eᵗ/dt", "d log t/dt", "d 1/(t+1)/dt", "d sin t/dt", "d ½mv²/dt"}, rows);
  out.json("t", times);
  out.json("t_squared", t2);
  out.json("exp", e);
  out.json("log", lg);
  out.json("inverse", inv);
  out.json("sin", sn);
  out.json("kinetic", kin);
}

void item4(const json& d, program::Report& out) {
  const VectorXd times = exercise::vector(d, "times"), x = exercise::vector(d, "x"), y = exercise::vector(d, "y");
  const double m = exercise::number(d, "mass");
  const Eigen::Index n = times.size();
  Eigen::MatrixXd g(n, 2), dg(n, 2);
  std::vector<std::vector<std::string>> rows;
  for (Eigen::Index k = 0; k < n; ++k) {
    const ex02::LagrangianPartials r = ex02::item4_lagrangian_partials(m, x, y, times(k));
    g.row(k) = r.dL_dqdot.transpose();
    dg.row(k) = r.ddt_dL_dqdot.transpose();
    rows.push_back({fmt(times(k)), fmt(g(k, 0)), fmt(g(k, 1)), fmt(dg(k, 0)), fmt(dg(k, 1))});
  }
  out.text("L = ½ m (ẋ + ẏ)², m = " + fmt(m) + ", x(t) = " + program::format_polynomial(x, "t") + ", y(t) = " +
           program::format_polynomial(y, "t") + ":");
  out.table({"t", "∂L/∂ẋ", "∂L/∂ẏ", "d/dt ∂L/∂ẋ", "d/dt ∂L/∂ẏ"}, rows);
  out.json("t", times);
  out.json("dL_dxdot", program::to_json(VectorXd(g.col(0))));
  out.json("dL_dydot", program::to_json(VectorXd(g.col(1))));
  out.json("ddt_dL_dxdot", program::to_json(VectorXd(dg.col(0))));
  out.json("ddt_dL_dydot", program::to_json(VectorXd(dg.col(1))));
  out.conclusion({"∂L/∂ẋ = ∂L/∂ẏ = m(ẋ + ẏ), and d/dt of both is m(ẍ + ÿ)", "∂L/∂ẋ = ∂L/∂ẏ = m(ẋ + ẏ)、その時間微分は m(ẍ + ÿ)"});
}

}  // namespace

exercise::Exercise ex02::definition() {
  exercise::Exercise ex;
  ex.info.name = "ex02";
  ex.info.title = {"Equations of motion", "運動方程式をたてる"};
  ex.info.sections = "演習2 1 (Newton, Lagrange), 2 (2-1, 2-2); sections 2-1 .. 2-3, (2-8), (2-11), (2-18)";
  ex.info.json_keys = {{"items.1, items.2", "theta_ddot: θ̈ at each state (Newton, Lagrange)"},
                       {"items.3", "t, t_squared, exp, log, inverse, sin, kinetic: the derivatives at each t"},
                       {"items.4", "t, dL_dxdot, dL_dydot, ddt_dL_dxdot, ddt_dL_dydot at each t"}};
  ex.data = ex02::data_json;  // exercises/data/ex02.json
  ex.items = {{"1", "演習2 1 ①", {"The pendulum by Newton's equation", "ニュートンの運動方程式"}, item1},
              {"2", "演習2 1 ②", {"The pendulum by Lagrange's equation", "ラグランジュの運動方程式"}, item2},
              {"3", "演習2 2-1", {"Derivatives", "微分"}, item3},
              {"4", "演習2 2-2", {"Partial derivatives of L = ½m(ẋ + ẏ)² and their time derivatives", "L の偏微分とその時間微分"}, item4}};
  return ex;
}
