// The items of 演習4, ex04::definition(): each reads its data, calls its function of ex04.hpp (the
// skeleton exercises/ex04.cpp or the solution solutions/ex04.cpp, whichever is linked) and writes
// the answers. The programs ex04 and ex04_solution run them; so does chapter 4 with solutions/ built.
#include <ctl/ctl.hpp>

#include <string>
#include <vector>

#include "ex04.hpp"
#include "ex04_data.hpp"
#include "exercise_definitions.hpp"

using Eigen::MatrixXd;
using Eigen::VectorXd;
using program::Report;
using exercise::json;

namespace {

std::string fmt(double x) { return program::format_number(x, 6); }

MatrixXd square(const json& d) {
  const MatrixXd A = exercise::matrix(d, "A");
  if (A.rows() != A.cols() || A.rows() == 0) throw ctl::DimensionError("input: A must be square");
  return A;
}

// A student's response on the grid t: one value per time.
void check_length(const VectorXd& y, const VectorXd& t, const std::string& what) {
  if (y.size() != t.size())
    throw ctl::DimensionError(what + " has " + std::to_string(y.size()) + " values, expected " + std::to_string(t.size()) +
                              " (one per time of the grid)");
}

VectorXd at_times(const VectorXd& y, const VectorXd& t, const VectorXd& times) {
  VectorXd out(times.size());
  for (Eigen::Index k = 0; k < times.size(); ++k) out(k) = y(exercise::grid_index(t, times(k)));
  return out;
}


void item1(const json& d, program::Report& out) {
  const MatrixXd A = square(d);
  const VectorXd times = exercise::vector(d, "times");
  const std::vector<MatrixXd> E = ex04::item1_exponential(A, times);
  if (E.size() != static_cast<std::size_t>(times.size())) throw ctl::DimensionError("item 1: one e^{At} per time expected");
  json list = json::array();
  for (Eigen::Index k = 0; k < times.size(); ++k) {
    const MatrixXd& Ek = E[static_cast<std::size_t>(k)];
    if (Ek.rows() != A.rows() || Ek.cols() != A.cols()) throw ctl::DimensionError("item 1: e^{At} must be n x n");
    out.matrix("", "e^{At}, t = " + fmt(times(k)) + " s", Ek);
    list.push_back({{"t", times(k)}, {"expm", program::to_json(Ek)}});
  }
  out.json("exponentials", list);
}

void item2(const json& d, program::Report& out) {
  const MatrixXd A = square(d);
  const double t = exercise::number(d, "taylor_t"), tol = exercise::number(d, "taylor_tolerance");
  const int max_order = exercise::integer(d, "taylor_max_order");
  if (max_order < 0) throw ctl::ValueError("input: taylor_max_order must be >= 0");
  const ex04::TaylorAnswer a = ex04::item2_taylor(A, t, max_order, tol);
  if (a.errors.size() != max_order + 1 || a.entry_errors.size() != max_order + 1)
    throw ctl::DimensionError("item 2: one error and one entry error per order n = 0 .. taylor_max_order expected");
  std::vector<std::vector<std::string>> rows;
  for (Eigen::Index n = 0; n < a.errors.size(); ++n)
    rows.push_back({std::to_string(n), program::format_number(100.0 * a.errors(n), 4) + " %",
                    program::format_number(a.entry_errors(n), 4)});
  out.text({"t = " + fmt(t) + " s; error = ‖T_n - e^{At}‖_F / ‖e^{At}‖_F (Frobenius norm, relative), entry error = "
            "max |(T_n - e^{At})_ij| (absolute):",
            "t = " + fmt(t) + " s。誤差 = ‖T_n - e^{At}‖_F / ‖e^{At}‖_F (フロベニウスノルム、相対誤差)、要素の誤差 = "
            "max |(T_n - e^{At})_ij| (絶対誤差):"});
  out.table({"n", out.tr({"relative error", "相対誤差"}), out.tr({"largest entry error", "要素の最大誤差"})}, rows);
  out.json("errors", a.errors);
  out.json("entry_errors", a.entry_errors);
  out.json("norm", "frobenius");
  out.value("order",
            {"smallest n with error <= " + program::format_number(100.0 * tol, 3) + " %", "誤差が " + program::format_number(100.0 * tol, 3) + " % 以下となる最小の n"},
            a.order);
}

void item3(const json& d, program::Report& out) {
  const MatrixXd A = square(d);
  const VectorXd times = exercise::vector(d, "times");
  const std::vector<ex04::Identities> ids = ex04::item3_identities(A, times);
  if (ids.size() != static_cast<std::size_t>(times.size())) throw ctl::DimensionError("item 3: one answer per time expected");
  json list = json::array();
  std::vector<std::vector<std::string>> rows;
  for (Eigen::Index k = 0; k < times.size(); ++k) {
    const ex04::Identities& a = ids[static_cast<std::size_t>(k)];
    json one{{"t", times(k)}};
    for (const auto& [key, M] : {std::pair<std::string, const MatrixXd*>{"inverse", &a.inverse}, {"exp_minus", &a.exp_minus},
                                 {"derivative", &a.derivative}, {"A_exp", &a.A_exp}, {"inverse_laplace", &a.inverse_laplace}}) {
      if (M->rows() != A.rows() || M->cols() != A.cols()) throw ctl::DimensionError("item 3: " + key + " must be n x n");
      one[key] = program::to_json(*M);
    }
    list.push_back(one);
    const MatrixXd E = ctl::expm(A * times(k));
    rows.push_back({fmt(times(k)), program::format_number((a.inverse - a.exp_minus).cwiseAbs().maxCoeff(), 2),
                    program::format_number((a.derivative - a.A_exp).cwiseAbs().maxCoeff(), 2),
                    program::format_number((a.inverse_laplace - E).cwiseAbs().maxCoeff(), 2)});
    out.matrix("", "L⁻¹{(sI - A)⁻¹}, t = " + fmt(times(k)) + " s", a.inverse_laplace);
  }
  out.json("identities", list);
  out.text({"Largest entry of the differences (5): against ctl::expm):", "差の最大要素 (5) は ctl::expm と比較):"});
  out.table({"t [s]", "3) (e^{At})⁻¹ - e^{-At}", "4) d/dt e^{At} - Ae^{At}", "5) L⁻¹{(sI - A)⁻¹} - e^{At}"}, rows);
}

void item4(const json& d, program::Report& out) {
  const VectorXd ode = exercise::vector(d, "ode");
  if (ode.size() != 3 || ode(0) == 0.0 || ode(2) == 0.0)
    throw ctl::ValueError("input: ode must be [a2, a1, a0] of a2 y'' + a1 y' + a0 y = u with a2 != 0 and a0 != 0");
  const double u = exercise::number(d, "u");
  const VectorXd t = ctl::time_grid(exercise::number(d, "t_end"), exercise::number(d, "dt"));
  const VectorXd times = exercise::vector(d, "sample_times");
  const ex04::ThreeWays a = ex04::item4_three_ways(ode, u, t);
  check_length(a.ode, t, "item 4: i) y");
  check_length(a.laplace, t, "item 4: ii) y");
  check_length(a.state, t, "item 4: iii) y");
  const ctl::StateSpace& s = a.sys;
  exercise::check_siso(s, 2, "item 4: the state equation");
  out.string("", {"ii) G(s) = Y(s)/U(s)", "ii) 伝達関数 G(s)"},
             program::format_polynomial(a.G.num) + " / (" + program::format_polynomial(a.G.den) + ")");
  out.json("G", a.G);
  out.matrix("", {"iii) A", "iii) A"}, s.A);
  out.matrix("", "B", s.B);
  out.matrix("", "C", s.C);
  out.json("state_space", s);
  const VectorXd yo = at_times(a.ode, t, times), yl = at_times(a.laplace, t, times), ys = at_times(a.state, t, times);
  out.json("t", times);
  out.json("y_ode", yo);
  out.json("y_laplace", yl);
  out.json("y_state", ys);
  std::vector<std::vector<std::string>> rows;
  for (Eigen::Index k = 0; k < times.size(); ++k) rows.push_back({fmt(times(k)), fmt(yo(k)), fmt(yl(k)), fmt(ys(k))});
  out.table({"t [s]", out.tr({"i) ODE", "i) 微分方程式"}), out.tr({"ii) inverse Laplace", "ii) 逆ラプラス変換"}),
             out.tr({"iii) state equation", "iii) 状態方程式"})},
            rows);
  program::Axes ax = program::time_axes(out.tr({"4-2: three ways", "4-2: 3 種類の方法"}), "y");
  ax.plot("i)", t, a.ode);
  ax.plot("ii)", t, a.laplace);
  ax.plot("iii)", t, a.state);
  out.figure(program::Figure{"ex4-2_three_ways", "4-2", {ax}});
}

void item5(const json& d, program::Report& out) {
  const std::vector<VectorXd> cases = exercise::vector_list(d, "cases");
  const VectorXd t = ctl::time_grid(exercise::number(d, "t_end"), exercise::number(d, "dt"));
  const VectorXd times = exercise::vector(d, "sample_times");
  json list = json::array();
  std::vector<std::vector<std::string>> rows, info_rows;
  program::Axes ax = program::time_axes(out.tr({"4-3: step responses of 1/(s² + as + b)", "4-3: 二次系のステップ応答"}), "y");
  for (const VectorXd& c : cases) {
    if (c.size() != 2 || !(c(0) > 0) || !(c(1) > 0))
      throw ctl::ValueError("input: every case must be [a, b] with a > 0 and b > 0 (a stable system: stepinfo needs its final value 1/b)");
    const ex04::SecondOrder a = ex04::item5_second_order(c(0), c(1), t);
    if (a.poles.size() != 2) throw ctl::DimensionError("item 5: 1/(s^2 + as + b) has two poles");
    if (a.kind != "real" && a.kind != "double" && a.kind != "complex")
      throw ctl::ValueError("item 5: the kind must be real, double or complex, not '" + a.kind + "'");
    check_length(a.step, t, "item 5: the step response");
    const VectorXd y = at_times(a.step, t, times);
    const ctl::StepInfo& i = a.info;
    list.push_back({{"a", c(0)},
                    {"b", c(1)},
                    {"poles", program::to_json(a.poles)},
                    {"kind", a.kind},
                    {"y", program::to_json(y)},
                    {"step_info",
                     {{"rise_time", i.rise_time}, {"settling_time", i.settling_time}, {"overshoot", i.overshoot}, {"peak", i.peak},
                      {"peak_time", i.peak_time}}}});
    std::string ys;
    for (Eigen::Index k = 0; k < y.size(); ++k) ys += (k ? ", " : "") + program::format_number(y(k), 4);
    rows.push_back({fmt(c(0)) + ", " + fmt(c(1)), program::format_complex(a.poles(0), 4) + ", " + program::format_complex(a.poles(1), 4),
                    a.kind, ys});
    info_rows.push_back({fmt(c(0)) + ", " + fmt(c(1)), program::format_number(i.rise_time, 4) + " s",
                         program::format_number(i.settling_time, 4) + " s", program::format_number(i.overshoot, 4) + " %",
                         program::format_number(i.peak, 4), program::format_number(i.peak_time, 4) + " s"});
    ax.plot("a = " + fmt(c(0)) + ", b = " + fmt(c(1)), t, a.step);
  }
  out.json("t", times);
  out.json("cases", list);
  std::string ts;
  for (Eigen::Index k = 0; k < times.size(); ++k) ts += (k ? ", " : "") + fmt(times(k));
  out.table({"a, b", out.tr({"poles", "極"}), out.tr({"kind", "種類"}), "y(t), t = " + ts + " s"}, rows);
  out.text({"stepinfo: rise time 10 → 90 %, settling time to 2 %, overshoot above the final value 1/b:",
            "stepinfo: 立ち上がり時間 10 → 90 %、整定時間 2 %、最終値 1/b に対するオーバーシュート:"});
  out.table({"a, b", out.tr({"rise", "立ち上がり"}), out.tr({"settling", "整定"}), out.tr({"overshoot", "オーバーシュート"}),
             out.tr({"peak", "ピーク値"}), out.tr({"peak time", "ピーク時間"})},
            info_rows);
  out.figure(program::Figure{"ex4-3_step", "4-3", {ax}});
}

}  // namespace

exercise::Exercise ex04::definition() {
  exercise::Exercise ex;
  ex.info.name = "ex04";
  ex.info.title = {"Time responses", "システムの時間応答をみる"};
  ex.info.sections = "演習4-1 .. 4-4 (4-1 .. 4-3, (4-2)-(4-8), (4-17), (4-18))";
  ex.info.json_keys = {{"items.1", "exponentials [{t, expm}]"},
                       {"items.2", "errors (n = 0..max, relative Frobenius), entry_errors (largest absolute entry), norm, order"},
                       {"items.3", "identities [{t, inverse, exp_minus, derivative, A_exp, inverse_laplace}]"},
                       {"items.4", "G {num, den}, state_space {A, B, C, D}, t, y_ode, y_laplace, y_state"},
                       {"items.5", "t, cases [{a, b, poles, kind, y, step_info {rise_time, settling_time, overshoot, peak, "
                                   "peak_time}}] (kind: real | double | complex; s, s, %, value, s)"}};
  ex.data = ex04::data_json;  // exercises/data/ex04.json
  ex.items = {
      {"1", "演習4-1 1)", {"e^{At} for A = [0 1; -1 -1], and at t = 0", "e^{At} の計算と t = 0 での値"}, item1},
      {"2", "演習4-1 2)", {"The Taylor series (4-3) against e^{At} at t = 0.1: the order for 5 %", "テイラー級数との比較 (誤差 5 % 以下となる n)"}, item2},
      {"3", "演習4-1 3)-5)", {"(e^{At})⁻¹ = e^{-At}, d/dt e^{At} = Ae^{At}, L⁻¹{(sI - A)⁻¹} = e^{At}", "指数関数行列の性質の確認"}, item3},
      {"4", "演習4-2", {"ÿ + ẏ + y = u, u = 1: ODE, inverse Laplace, state equation", "3 種類の方法で応答を求める"}, item4},
      {"5", "演習4-3, 4-4", {"Poles and step responses of 1/(s² + as + b)", "極とステップ応答"}, item5}};
  return ex;
}
