// The items of 演習7, ex07::definition(): each reads its data, calls its function of ex07.hpp (the
// skeleton exercises/ex07.cpp or the solution solutions/ex07.cpp, whichever is linked) and writes
// the answers. The programs ex07 and ex07_solution run them; so does chapter 7 with solutions/ built.
#include <ctl/ctl.hpp>

#include <string>
#include <vector>

#include "ex07.hpp"
#include "ex07_data.hpp"
#include "exercise_definitions.hpp"

using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;
using program::Report;
using exercise::json;

namespace {

struct Data {
  MatrixXd A;
  std::vector<MatrixXd> bs, cs;  // n x 1 columns, 1 x n rows
};
Data data(const json& d) {
  Data p{exercise::matrix(d, "A"), {}, {}};
  const Eigen::Index n = p.A.rows();
  if (p.A.cols() != n) throw ctl::DimensionError("input: A must be n x n");
  for (const VectorXd& b : exercise::vector_list(d, "bs")) {
    if (b.size() != n) throw ctl::DimensionError("input: every b of bs must have n entries");
    p.bs.push_back(b);
  }
  for (const VectorXd& c : exercise::vector_list(d, "cs")) {
    if (c.size() != n) throw ctl::DimensionError("input: every c of cs must have n entries");
    p.cs.push_back(c.transpose());
  }
  if (p.bs.empty() || p.cs.empty()) throw ctl::ValueError("input: bs and cs must not be empty");
  return p;
}

void item1(const json& d, program::Report& out) {
  const Data p = data(d);
  const Eigen::Index n = p.A.rows();
  json pairs = json::array();
  std::vector<std::vector<std::string>> rows;
  for (std::size_t j = 0; j < p.bs.size(); ++j) {
    const ex07::RankAnswer a = ex07::item1_controllability(p.A, p.bs[j]);
    if (a.matrix.rows() != n || a.matrix.cols() != n) throw ctl::DimensionError("item 1: the controllability matrix must be n x n");
    out.matrix("", "ctrb(A, b" + std::to_string(j + 1) + ")", a.matrix);
    pairs.push_back({{"b", j}, {"matrix", program::to_json(a.matrix)}, {"rank", a.rank}, {"controllable", a.full}});
    rows.push_back({"(A, b" + std::to_string(j + 1) + ")", std::to_string(a.rank),
                    out.tr({a.full ? "controllable" : "not controllable", a.full ? "可制御" : "不可制御"})});
  }
  out.json("pairs", pairs);
  out.table({out.tr({"pair", "組"}), "rank ctrb", out.tr({"verdict", "判定"})}, rows);
}

void item2(const json& d, program::Report& out) {
  const Data p = data(d);
  const Eigen::Index n = p.A.rows();
  json pairs = json::array();
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < p.cs.size(); ++i) {
    const ex07::RankAnswer a = ex07::item2_observability(p.A, p.cs[i]);
    if (a.matrix.rows() != n || a.matrix.cols() != n) throw ctl::DimensionError("item 2: the observability matrix must be n x n");
    out.matrix("", "obsv(A, c" + std::to_string(i + 1) + ")", a.matrix);
    pairs.push_back({{"c", i}, {"matrix", program::to_json(a.matrix)}, {"rank", a.rank}, {"observable", a.full}});
    rows.push_back({"(c" + std::to_string(i + 1) + ", A)", std::to_string(a.rank),
                    out.tr({a.full ? "observable" : "not observable", a.full ? "可観測" : "不可観測"})});
  }
  out.json("pairs", pairs);
  out.table({out.tr({"pair", "組"}), "rank obsv", out.tr({"verdict", "判定"})}, rows);
}


void item3(const json& d, program::Report& out) {
  const Data p = data(d);
  json pairs = json::array();
  for (std::size_t i = 0; i < p.cs.size(); ++i)
    for (std::size_t j = 0; j < p.bs.size(); ++j) {
      const ex07::TransferFunctions a = ex07::item3_transfer_functions(p.A, p.bs[j], p.cs[i]);
      const std::string name = "(c" + std::to_string(i + 1) + ", A, b" + std::to_string(j + 1) + ")";
      out.text(name + ":");
      out.string("", {"  c(sI - A)^-1 b", "  c(sI - A)^-1 b"},
                 program::format_polynomial(a.raw.num) + "  /  " + program::format_polynomial(a.raw.den));
      out.string("", {"  minimal", "  最小実現"},
                 program::format_polynomial(a.minimal.num) + "  /  " + program::format_polynomial(a.minimal.den));
      pairs.push_back({{"c", i}, {"b", j}, {"raw", program::to_json(a.raw)}, {"minimal", program::to_json(a.minimal)}});
    }
  out.json("pairs", pairs);
}

void item4(const json& d, program::Report& out) {
  const Data p = data(d);
  json pairs = json::array();
  for (std::size_t i = 0; i < p.cs.size(); ++i)
    for (std::size_t j = 0; j < p.bs.size(); ++j) {
      const ex07::Poles a = ex07::item4_poles(p.A, p.bs[j], p.cs[i]);
      if (a.charpoly.size() != p.A.rows() + 1 || a.from_A.size() != p.A.rows())
        throw ctl::DimensionError("item 4: |sI - A| has n + 1 coefficients and n roots");
      const std::string name = "(c" + std::to_string(i + 1) + ", A, b" + std::to_string(j + 1) + ")";
      if (i == 0 && j == 0) {
        out.polynomial("", "i) |sI - A|", a.charpoly);
        out.complex_vector("", {"i) roots of |sI - A| = 0", "i) |sI - A| = 0 の根"}, a.from_A);
      }
      out.complex_vector("", {"ii) poles of the minimal G " + name, "ii) 最小実現の伝達関数の極 " + name}, a.from_tf);
      pairs.push_back({{"c", i}, {"b", j}, {"charpoly", program::to_json(a.charpoly)}, {"from_A", program::to_json(a.from_A)},
                       {"from_tf", program::to_json(a.from_tf)}});
    }
  out.json("pairs", pairs);
}

}  // namespace

exercise::Exercise ex07::definition() {
  exercise::Exercise ex;
  ex.info.name = "ex07";
  ex.info.title = {"Controllability and observability", "可制御性・可観測性"};
  ex.info.sections = "演習7 1.-4. (7-5), (7-12), (3-20), 5-1";
  ex.info.json_keys = {
      {"items.1", "pairs [{b, matrix, rank, controllable}] (b: index into bs; matrix: (b, Ab, ..., A^(n-1)b))"},
      {"items.2", "pairs [{c, matrix, rank, observable}] (c: index into cs; matrix: (c; cA; ...; cA^(n-1)))"},
      {"items.3", "pairs [{c, b, raw {num, den}, minimal {num, den}}] for every c of cs and b of bs"},
      {"items.4", "pairs [{c, b, charpoly, from_A, from_tf}]: |sI - A|, its roots and the roots of the minimal denominator"}};
  ex.data = ex07::data_json;  // exercises/data/ex07.json
  ex.items = {
      {"1", "演習7-1", {"Controllability of (A, b1), (A, b2)", "可制御性 (A, b1), (A, b2)"}, item1},
      {"2", "演習7-2", {"Observability of (c1, A), (c2, A)", "可観測性 (c1, A), (c2, A)"}, item2},
      {"3", "演習7-3", {"The four transfer functions, raw and minimal", "4 つの伝達関数 (そのまま / 最小実現)"}, item3},
      {"4", "演習7-4", {"The poles from |sI - A| and from the transfer functions", "|sI - A| と伝達関数の分母からの極"}, item4}};
  return ex;
}
