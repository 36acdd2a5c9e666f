// Chapter 7 可制御性・可観測性 (controllability and observability): the uncontrollable and
// unobservable example (7-1)-(7-4), the rank tests (7-5), (7-6), (7-12), (7-13), the canonical
// forms (7-7), (7-14), stabilizability (7-15)-(7-18), the dual system (7-19)-(7-21) and 演習7.
// A readable script over the ctl library: what a student would type in MATLAB, line by line.
#include <Eigen/Dense>
#include <ctl/ctl.hpp>

#include <cmath>
#include <cstdint>
#include <random>

#include "chapter_tools.hpp"

using chapter::chop;
using chapter::sig;
using ctl::vec;
using program::Report;
using program::Text;
using ctl::TransferFunction;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

MatrixXd zero11() { return MatrixXd::Zero(1, 1); }

Text yes_no(bool x, const Text& yes, const Text& no) { return x ? yes : no; }

// The controllable and observable part of a single-input single-output (A, b, c) (Kalman's
// decomposition, MATLAB's minreal on a state-space model): the staircase form keeps the
// controllable part, the staircase of its dual keeps the observable part of that. Its transfer
// function is c(sI - A)⁻¹b with every uncontrollable or unobservable mode removed.
struct MinimalPart {
  int order = 0;
  TransferFunction G;
  Eigen::VectorXcd poles;
};
MinimalPart minimal_part(const MatrixXd& A, const MatrixXd& B, const MatrixXd& C) {
  const ctl::ControllabilityStaircase sc = ctl::controllability_staircase(A, B);
  const int nc = sc.ncont;
  const MatrixXd Ac = sc.A.topLeftCorner(nc, nc), Bc = sc.B.topRows(nc), Cc = (C * sc.Tinv).leftCols(nc);
  MinimalPart out;
  out.G = ctl::tf(vec({0}), vec({1}));
  if (nc == 0) return out;
  const ctl::ControllabilityStaircase so = ctl::controllability_staircase(Ac.transpose(), Cc.transpose());
  out.order = so.ncont;
  if (out.order == 0) return out;
  const int n = out.order;
  const MatrixXd Ao = so.A.topLeftCorner(n, n), Co = so.B.topRows(n).transpose(),
                 Bo = (Bc.transpose() * so.Tinv).leftCols(n).transpose();
  const ctl::StateSpace m = ctl::ss(Ao.transpose(), Bo, Co, zero11());
  out.G = ctl::ss2tf(m);
  out.poles = ctl::pole(m);
  return out;
}

// PBH matrices of (7-6) and (7-13) at a point λ.
MatrixXd pbh_controllability(const MatrixXd& A, const MatrixXd& B, double lambda) {
  MatrixXd M(A.rows(), A.cols() + B.cols());
  M << lambda * MatrixXd::Identity(A.rows(), A.cols()) - A, B;
  return M;
}
MatrixXd pbh_observability(const MatrixXd& A, const MatrixXd& C, double lambda) {
  MatrixXd M(A.rows() + C.rows(), A.cols());
  M << lambda * MatrixXd::Identity(A.rows(), A.cols()) - A, C;
  return M;
}

// The lecture's example (7-1).
ctl::StateSpace example_7_1() {
  MatrixXd A(2, 2), B(2, 1), C(1, 2);
  A << 1, 1, 0, 2;
  B << 1, 0;
  C << 1, -1;
  return ctl::ss(A, B, C, zero11());
}

// (7-1)-(7-6), (7-12), (7-13): neither controllable nor observable.
void example_7_1_section(Report& r) {
  r.section("7-1", {"An uncontrollable, unobservable system (7-1)-(7-4)", "可制御性、可観測性 (不可制御、不可観測なシステム)"});
  const ctl::StateSpace sys = example_7_1();
  r.state_space("", "(7-1)", sys);
  r.text({"(7-2): ẋ₁ = x₁ + x₂ + u, ẋ₂ = 2 x₂ — no input reaches x₂. (7-3), (7-4): y = ẏ = ÿ = x₁ - x₂ (u = 0) — "
          "the output sees only the difference:",
          "(7-2): ẋ₁ = x₁ + x₂ + u, ẋ₂ = 2 x₂ — どの入力でも x₂ は操作できない。(7-3), (7-4): y = ẏ = ÿ = x₁ - x₂ (u = 0) — "
          "出力からは状態の差しかわからない:"});
  const MatrixXd Cc = ctl::ctrb(sys.A, sys.B);
  const MatrixXd Co = ctl::obsv(sys.A, sys.C);
  r.matrix("eq7_1_ctrb", {"(7-5) ctrb(A, b) = (b, Ab)", "(7-5) 可制御性行列 (b, Ab)"}, Cc);
  r.integer("eq7_1_ctrb_rank", {"rank", "ランク"}, ctl::rank(Cc));
  r.flag("eq7_1_controllable", {"controllable (7-5)", "可制御 (7-5)"}, ctl::is_controllable(sys.A, sys.B), {"yes", "可制御"},
         {"no (rank 1 < 2)", "不可制御 (ランク 1 < 2)"});
  r.matrix("eq7_1_obsv", {"(7-12) obsv(A, c) = (c; cA)", "(7-12) 可観測性行列 (c; cA)"}, Co);
  r.matrix("", {"c A² (the second derivative of y)", "c A² (y の 2 階微分)"}, sys.C * sys.A * sys.A);
  r.integer("eq7_1_obsv_rank", {"rank", "ランク"}, ctl::rank(Co));
  r.flag("eq7_1_observable", {"observable (7-12)", "可観測 (7-12)"}, ctl::is_observable(sys.A, sys.C), {"yes", "可観測"},
         {"no (rank 1 < 2)", "不可観測 (ランク 1 < 2)"});

  r.text({"The PBH tests (7-6), (7-13) only need the eigenvalues λ = 1, 2 of A (elsewhere λI - A has full rank):",
          "PBH 判定 (7-6), (7-13) は A の固有値 λ = 1, 2 だけ調べればよい (それ以外では λI - A が正則):"});
  std::vector<std::vector<std::string>> rows;
  VectorXd rc(2), ro(2);
  for (int k = 0; k < 2; ++k) {
    const double lambda = k + 1.0;
    rc(k) = ctl::rank(pbh_controllability(sys.A, sys.B, lambda));
    ro(k) = ctl::rank(pbh_observability(sys.A, sys.C, lambda));
    rows.push_back({program::format_number(lambda), program::format_number(rc(k)), program::format_number(ro(k)),
                    r.tr(rc(k) < 2 ? Text{"uncontrollable mode", "不可制御なモード"} : Text{"controllable", "可制御"}) +
                        ", " + r.tr(ro(k) < 2 ? Text{"unobservable mode", "不可観測なモード"} : Text{"observable", "可観測"})});
  }
  r.table({"λ", "rank(λI - A | b)", "rank(λI - A; c)", r.tr({"mode e^{λt}", "モード e^{λt}"})}, rows);
  r.json("eq7_6_pbh_ranks", rc);
  r.json("eq7_13_pbh_ranks", ro);
  const TransferFunction G = ctl::ss2tf(sys);
  r.transfer_function("eq7_1_G", {"c(sI - A)⁻¹b", "c(sI - A)⁻¹b"}, G);
  r.transfer_function("eq7_1_G_minreal", {"after minreal", "minreal (約分後)"}, ctl::minreal(G));
  r.conclusion({"the mode e^{2t} is neither controllable nor observable: it cancels from the transfer function, which "
                "shows only the pole 1",
                "モード e^{2t} は不可制御かつ不可観測: 伝達関数では約分されて極 1 しか現れない"});
}

// A reproducible random single-input single-output example with small integer entries.
ctl::StateSpace random_example() {
  std::mt19937 gen(2024);
  auto draw = [&] { return static_cast<double>(static_cast<int>(gen() % 7u) - 3); };
  for (;;) {
    MatrixXd A(3, 3), B(3, 1), C(1, 3);
    for (Eigen::Index i = 0; i < A.size(); ++i) A(i) = draw();
    for (Eigen::Index i = 0; i < 3; ++i) B(i) = draw();
    for (Eigen::Index i = 0; i < 3; ++i) C(i) = draw();
    if (ctl::is_controllable(A, B) && ctl::is_observable(A, C)) return ctl::ss(A, B, C, zero11());
  }
}

// 7-2, (7-5), (7-7)-(7-11): the controllable canonical form.
void controllable_canonical_section(Report& r) {
  r.section("7-2", {"Controllability and the controllable canonical form (7-5)-(7-11)", "可制御性と可制御正準形"});
  const ctl::StateSpace sys = random_example();
  r.text({"A random example (integers from -3 to 3, seed 2024), controllable and observable:",
          "乱数による例 (-3 から 3 の整数、シード 2024)。可制御かつ可観測:"});
  r.state_space("eq7_7_example", {"(A, b, c)", "(A, b, c)"}, sys);
  const MatrixXd Cc = ctl::ctrb(sys.A, sys.B);
  r.value("eq7_5_det", {"det ctrb(A, b)", "det 可制御性行列"}, sig(Cc.determinant(), 12));
  const ctl::CanonicalForm cf = ctl::controllable_canonical(sys);
  r.state_space("eq7_7", {"controllable canonical form (7-7)", "可制御正準形 (7-7)"},
                ctl::ss(chop(cf.sys.A), chop(cf.sys.B), chop(cf.sys.C), cf.sys.D));
  r.matrix("eq7_7_T", {"T (x̃ = T x)", "T (x̃ = T x)"}, chop(cf.T));
  const VectorXd p = ctl::charpoly(sys.A);
  r.polynomial("eq7_8_charpoly",
               {"(7-8) |sI - A| (last row of Ã is -a₀ ... -a₂)", "(7-8) |sI - A| (Ã の最下行が -a₀ ... -a₂)"}, chop(p));
  const TransferFunction G = ctl::ss2tf(sys), Gc = ctl::ss2tf(cf.sys);
  r.transfer_function("eq7_9_G", {"(7-9) G(s) of the original", "(7-9) 元のシステムの G(s)"},
                      ctl::tf(chapter::tidy(G.num), chapter::tidy(G.den)));
  r.transfer_function("eq7_9_G_canonical",
                      {"(7-9) G(s) of the canonical form (numerator = c̃ reversed)", "(7-9) 正準形の G(s) (分子 = c̃ の逆順)"},
                      ctl::tf(chapter::tidy(Gc.num), chapter::tidy(Gc.den)));
  const MatrixXd Cc_canon = ctl::ctrb(cf.sys.A, cf.sys.B);
  r.matrix("eq7_11_ctrb", {"(7-10), (7-11) ctrb(Ã, b̃)", "(7-10), (7-11) 正準形の可制御性行列"}, chop(Cc_canon));
  const double det = Cc_canon.determinant();
  r.value("eq7_11_det", {"its determinant", "その行列式"}, sig(det, 12));
  r.text({"Ones on the anti-diagonal and zeros above it: det = (-1)^(n(n-1)/2) = -1 for n = 3 (the lecture's "
          "\"determinant 1\" holds in absolute value), so the rank is n.",
          "反対角成分が 1、その上が 0: det = (-1)^(n(n-1)/2)、n = 3 では -1 (講義の「行列式が 1」は絶対値で成り立つ)。よってランク n。"});
  r.conclusion({"(7-7) is controllable for every a₀ ... aₙ₋₁; a controllable (A, b) can always be brought to it",
                "(7-7) は係数 a_i によらず可制御。可制御な (A, b) は必ずこの形に相似変換できる"});
}

// 7-3, (7-12)-(7-14): the observable canonical form.
void observable_canonical_section(Report& r) {
  r.section("7-3", {"Observability and the observable canonical form (7-12)-(7-14)", "可観測性と可観測正準形"});
  const ctl::StateSpace sys = random_example();
  r.value("eq7_12_det", {"det obsv(A, c) of the example of 7-2", "7-2 の例の可観測性行列の行列式"},
          sig(ctl::obsv(sys.A, sys.C).determinant(), 12));
  const ctl::CanonicalForm of = ctl::observable_canonical(sys);
  r.state_space("eq7_14", {"observable canonical form (7-14)", "可観測正準形 (7-14)"},
                ctl::ss(chop(of.sys.A), chop(of.sys.B), chop(of.sys.C), of.sys.D));
  const TransferFunction Go = ctl::ss2tf(of.sys);
  r.transfer_function("eq7_14_G", {"its G(s)", "その G(s)"}, ctl::tf(chapter::tidy(Go.num), chapter::tidy(Go.den)));
  r.conclusion({"the same characteristic polynomial (7-8) and transfer function (7-9) as (7-7): the last column of Ã "
                "holds -a₀ ... -aₙ₋₁",
                "特性多項式 (7-8) と伝達関数 (7-9) は (7-7) と等しい。Ã の最右列が -a₀ ... -aₙ₋₁"});
}

// 7-4, (7-15)-(7-18): stabilizable but not controllable.
void stabilizable_section(Report& r) {
  r.section("7-4", {"Stabilisability and detectability (7-15)-(7-18)", "可安定性、可検出性"});
  MatrixXd A(2, 2), B(2, 1);
  A << 1, 0, 0, -1;
  B << 1, 0;
  r.matrix("", "(7-15) A", A);
  r.matrix("", "b", B);
  const MatrixXd Cc = ctl::ctrb(A, B);
  r.matrix("eq7_16_ctrb", {"(7-16) (b, Ab)", "(7-16) (b, Ab)"}, Cc);
  r.integer("eq7_16_rank", {"rank", "ランク"}, ctl::rank(Cc));
  r.flag("eq7_15_controllable", {"controllable", "可制御"}, ctl::is_controllable(A, B), {"yes", "可制御"}, {"no", "不可制御"});
  r.flag("eq7_15_stabilizable", {"stabilizable (the uncontrollable mode -1 is stable)", "可安定 (不可制御なモード -1 は安定)"},
         ctl::is_stabilizable(A, B), {"yes", "可安定"}, {"no", "可安定でない"});
  const double k1 = 2.0;
  MatrixXd K(1, 2);
  K << k1, 0;
  r.text({"(7-17) u = -(k₁ 0) x with k₁ = 2 (u = -Kx, the sign of MATLAB's place/acker):",
          "(7-17) u = -(k₁ 0) x、k₁ = 2 (u = -Kx、MATLAB の place/acker と同じ符号):"});
  const MatrixXd Acl = A - B * K;
  r.matrix("eq7_18_A", {"(7-18) A - bK", "(7-18) A - bK"}, Acl);
  const Eigen::VectorXcd p = ctl::pole(ctl::ss(Acl, B, MatrixXd::Zero(1, 2), zero11()));
  r.string("", {"poles", "極"}, chapter::format_clusters(chapter::cluster_roots(p)));
  r.json("eq7_18_poles", chop(p));
  r.conclusion({"poles 1 - k₁ = -1 and -1: asymptotically stable although (A, b) is not controllable",
                "極は 1 - k₁ = -1 と -1: 可制御ではないが漸近安定にできる (可安定)"});
}

// 7-5, (7-19)-(7-21): the dual system.
void dual_section(Report& r) {
  r.section("7-5", {"The dual system (7-19)-(7-21)", "双対システム"});
  const ctl::StateSpace sys = random_example();
  const ctl::StateSpace d = ctl::dual(sys);
  r.text({"(7-21) for the example of 7-2: (Aᵀ, cᵀ, bᵀ).", "(7-21) 7-2 の例の双対システム (Aᵀ, cᵀ, bᵀ)。"});
  r.state_space("eq7_21_dual", {"dual system (7-21)", "双対システム (7-21)"}, d);
  const double diff = (ctl::ctrb(sys.A, sys.B).transpose() - ctl::obsv(sys.A.transpose(), sys.B.transpose())).cwiseAbs().maxCoeff();
  r.value("eq7_19_difference", {"(7-19) max |ctrb(A, b)ᵀ - obsv(Aᵀ, bᵀ)|", "(7-19) max |ctrb(A, b)ᵀ - obsv(Aᵀ, bᵀ)|"},
          diff);
  const ctl::StateSpace s1 = example_7_1();
  const ctl::StateSpace d1 = ctl::dual(s1);
  std::vector<std::vector<std::string>> rows;
  rows.push_back({r.tr({"7-2 example", "7-2 の例"}), std::to_string(ctl::is_controllable(sys.A, sys.B)),
                  std::to_string(ctl::is_observable(sys.A, sys.C)), std::to_string(ctl::is_controllable(d.A, d.B)),
                  std::to_string(ctl::is_observable(d.A, d.C))});
  rows.push_back({"(7-1)", std::to_string(ctl::is_controllable(s1.A, s1.B)), std::to_string(ctl::is_observable(s1.A, s1.C)),
                  std::to_string(ctl::is_controllable(d1.A, d1.B)), std::to_string(ctl::is_observable(d1.A, d1.C))});
  r.table({r.tr({"system", "システム"}), r.tr({"controllable", "可制御"}), r.tr({"observable", "可観測"}),
           r.tr({"dual controllable", "双対: 可制御"}), r.tr({"dual observable", "双対: 可観測"})},
          rows);
  r.json("eq7_21_dual_7_1_controllable", ctl::is_controllable(d1.A, d1.B));
  r.json("eq7_21_dual_7_1_observable", ctl::is_observable(d1.A, d1.C));
  r.conclusion({"(A, b) controllable ⇔ (bᵀ, Aᵀ) observable, (c, A) observable ⇔ (Aᵀ, cᵀ) controllable (1 = yes)",
                "(A, b) 可制御 ⇔ (bᵀ, Aᵀ) 可観測、(c, A) 可観測 ⇔ (Aᵀ, cᵀ) 可制御 (1 = はい)"});
}

// 演習7 1.-4.: the 4x4 A with b1 = e1, b2 = e3, c1 = e2ᵀ, c2 = e1ᵀ.
void exercise_7(Report& r) {
  r.section({"演習7"}, {"Controllability and observability of a 4-state system", "可制御性・可観測性"});
  MatrixXd A(4, 4);
  A << 0, 1, 3, -1, 0, -1, -2, 2, -1, 0, -2, -1, -1, 0, -3, 0;
  const MatrixXd I = MatrixXd::Identity(4, 4);
  const std::vector<MatrixXd> bs{I.col(0), I.col(2)};
  const std::vector<MatrixXd> cs{I.row(1), I.row(0)};
  r.matrix("", "A", A);
  r.text({"b1 = (1 0 0 0)ᵀ, b2 = (0 0 1 0)ᵀ, c1 = (0 1 0 0), c2 = (1 0 0 0)", "b1 = (1 0 0 0)ᵀ, b2 = (0 0 1 0)ᵀ, c1 = (0 1 0 0), c2 = (1 0 0 0)"});

  r.text({"1. Controllability (7-5):", "1. 可制御性 (7-5):"}, true);
  std::vector<std::vector<std::string>> rows;
  std::vector<bool> controllable, observable;
  for (std::size_t k = 0; k < bs.size(); ++k) {
    const MatrixXd Cc = ctl::ctrb(A, bs[k]);
    const bool ok = ctl::is_controllable(A, bs[k]);
    controllable.push_back(ok);
    const std::string key = "ex7_1_b" + std::to_string(k + 1);
    rows.push_back({"(A, b" + std::to_string(k + 1) + ")", std::to_string(ctl::rank(Cc)),
                    std::to_string(ctl::controllable_rank(A, bs[k])), r.tr(yes_no(ok, {"controllable", "可制御"}, {"not controllable", "不可制御"}))});
    r.json(key + "_rank", ctl::rank(Cc));
    r.json(key + "_controllable", ok);
    if (!r.options().brief) r.matrix("", "ctrb(A, b" + std::to_string(k + 1) + ")", chop(Cc));
  }
  r.table({r.tr({"pair", "組"}), "rank ctrb", r.tr({"staircase rank", "階段形のランク"}), r.tr({"verdict", "判定"})}, rows);

  r.text({"2. Observability (7-12):", "2. 可観測性 (7-12):"}, true);
  rows.clear();
  for (std::size_t k = 0; k < cs.size(); ++k) {
    const MatrixXd Co = ctl::obsv(A, cs[k]);
    const bool ok = ctl::is_observable(A, cs[k]);
    observable.push_back(ok);
    const std::string key = "ex7_2_c" + std::to_string(k + 1);
    rows.push_back({"(c" + std::to_string(k + 1) + ", A)", std::to_string(ctl::rank(Co)),
                    std::to_string(ctl::observable_rank(A, cs[k])), r.tr(yes_no(ok, {"observable", "可観測"}, {"not observable", "不可観測"}))});
    r.json(key + "_rank", ctl::rank(Co));
    r.json(key + "_observable", ok);
    if (!r.options().brief) r.matrix("", "obsv(A, c" + std::to_string(k + 1) + ")", chop(Co));
  }
  r.table({r.tr({"pair", "組"}), "rank obsv", r.tr({"staircase rank", "階段形のランク"}), r.tr({"verdict", "判定"})}, rows);

  r.text({"3. Transfer functions c(sI - A)⁻¹b (3-20) with the full denominator |sI - A|, and of the controllable and "
          "observable part (Kalman decomposition by the staircase forms, MATLAB's minreal of the state-space model), "
          "where the uncontrollable or unobservable modes have cancelled:",
          "3. 伝達関数 c(sI - A)⁻¹b (3-20) (分母 |sI - A|)、および可制御かつ可観測な部分 (階段形によるカルマン分解、"
          "状態空間モデルの minreal) の伝達関数。不可制御または不可観測なモードは約分される:"},
         true);
  const VectorXd p = ctl::charpoly(A);
  std::vector<Eigen::VectorXcd> tf_poles;
  rows.clear();
  for (std::size_t i = 0; i < cs.size(); ++i)
    for (std::size_t j = 0; j < bs.size(); ++j) {
      const std::string name = "(c" + std::to_string(i + 1) + ", A, b" + std::to_string(j + 1) + ")";
      const std::string key = "ex7_3_c" + std::to_string(i + 1) + "b" + std::to_string(j + 1);
      const TransferFunction G = ctl::ss2tf(ctl::ss(A, bs[j], cs[i], zero11()));
      const MinimalPart m = minimal_part(A, bs[j], cs[i]);
      const int order = m.order;
      const TransferFunction& Gm = m.G;
      const TransferFunction G_clean = ctl::tf(chapter::tidy(G.num), chapter::tidy(G.den));
      const TransferFunction Gm_clean = ctl::tf(chapter::tidy(Gm.num), chapter::tidy(Gm.den));
      r.transfer_function(key, name, G_clean);
      r.transfer_function(key + "_minreal", {"  minimal part", "  最小実現"}, Gm_clean);
      const Eigen::VectorXcd full = ctl::roots(G.den);
      const Eigen::VectorXcd& kept = m.poles;
      tf_poles.push_back(kept);
      const int cancelled = static_cast<int>(full.size() - kept.size());
      std::string why;
      if (cancelled > 0) {
        const bool unc = !controllable[j], uno = !observable[i];
        why = unc && uno ? r.tr({"b" + std::to_string(j + 1) + " uncontrollable and c" + std::to_string(i + 1) + " unobservable",
                                  "b" + std::to_string(j + 1) + " 不可制御かつ c" + std::to_string(i + 1) + " 不可観測"})
              : unc     ? r.tr({"(A, b" + std::to_string(j + 1) + ") uncontrollable", "(A, b" + std::to_string(j + 1) + ") が不可制御"})
              : uno     ? r.tr({"(c" + std::to_string(i + 1) + ", A) unobservable", "(c" + std::to_string(i + 1) + ", A) が不可観測"})
                        : r.tr({"(a cancellation in a minimal pair?)", "(最小実現なのに約分?)"});
      }
      rows.push_back({name, std::to_string(ctl::degree(G.den)), std::to_string(order),
                      chapter::format_clusters(chapter::cluster_roots(kept), 4),
                      cancelled > 0 ? std::to_string(cancelled) + " (" + why + ")" : r.tr({"none", "なし"})});
      r.json(key + "_order", order);
      r.json(key + "_poles", chop(chapter::expand(chapter::cluster_roots(kept))));
    }
  r.table({"(c, A, b)", r.tr({"deg |sI - A|", "|sI - A| の次数"}), r.tr({"order of the minimal part", "最小実現の次数"}),
           r.tr({"remaining poles", "残る極"}), r.tr({"cancelled", "約分された数"})},
          rows);

  r.text({"4. Poles:", "4. 極:"}, true);
  const auto eig = chapter::cluster_roots(ctl::roots(p));
  r.polynomial("ex7_4_charpoly", {"i) |sI - A|", "i) |sI - A|"}, chapter::tidy(p));
  r.string("", {"   roots of |sI - A| = 0", "   |sI - A| = 0 の根"}, chapter::format_clusters(eig));
  r.json("ex7_4_poles", chapter::expand(eig));
  Eigen::Index total = 0;
  for (const auto& q : tf_poles) total += q.size();
  Eigen::VectorXcd all(total);
  total = 0;
  for (const auto& q : tf_poles) {
    all.segment(total, q.size()) = q;
    total += q.size();
  }
  // Distinct values among the denominators' roots (each transfer function lists a pole once).
  std::vector<chapter::RootCluster> distinct = chapter::cluster_roots(all);
  for (auto& c : distinct) c.multiplicity = 1;
  r.string("", {"ii) roots of the denominators of 3. (distinct values)", "ii) 3. の伝達関数の分母 = 0 の根 (異なる値)"},
           chapter::format_clusters(distinct));
  r.text({"The repeated eigenvalue is printed once with its multiplicity (×2): the solver returns two values about 1e-8 "
          "apart, whose mean is exact to rounding.",
          "重複する固有値は重複度 (×2) とともに一度だけ示す: 数値計算では約 1e-8 離れた 2 つの値になり、その平均は丸め誤差の精度をもつ。"});
  r.conclusion({"every pole of A appears in some transfer function unless a mode is cancelled in all four; the poles "
                "from |sI - A| = 0 are the complete set",
                "モードが 4 つ全てで約分されない限り、A の極はどれかの伝達関数に現れる。|sI - A| = 0 から求めた極が全体"});
}

}  // namespace

int main(int argc, char** argv) {
  const program::ProgramInfo info{
      "ch07_controllability_observability",
      {"Controllability and observability", "可制御性・可観測性"},
      "7-1 .. 7-5, (7-1)-(7-21), 演習7",
      {{"eq7_1_ctrb, eq7_1_ctrb_rank, eq7_1_controllable", "(7-1): ctrb, its rank, verdict"},
       {"eq7_1_obsv, eq7_1_obsv_rank, eq7_1_observable", "(7-1): obsv, its rank, verdict"},
       {"eq7_6_pbh_ranks, eq7_13_pbh_ranks", "rank(λI-A | b) and rank(λI-A; c) at λ = 1, 2"},
       {"eq7_1_G, eq7_1_G_minreal", "c(sI-A)^-1 b of (7-1), before and after minreal"},
       {"eq7_7_example", "the random example of 7-2 (seed 2024): {A, B, C, D}"},
       {"eq7_5_det", "det ctrb(A, b) of the example"},
       {"eq7_7, eq7_7_T", "its controllable canonical form (7-7) and x~ = T x"},
       {"eq7_8_charpoly, eq7_9_G, eq7_9_G_canonical", "|sI - A|, G(s) of the example and of (7-7)"},
       {"eq7_11_ctrb, eq7_11_det", "ctrb of (7-7) and its determinant"},
       {"eq7_12_det, eq7_14, eq7_14_G", "det obsv(A, c), the observable canonical form (7-14), its G(s)"},
       {"eq7_16_ctrb, eq7_16_rank, eq7_15_controllable, eq7_15_stabilizable", "(7-15), (7-16)"},
       {"eq7_18_A, eq7_18_poles", "A - bK for K = (2 0) and its poles"},
       {"eq7_21_dual, eq7_19_difference", "dual of the 7-2 example; max |ctrb(A,b)^T - obsv(A^T,b^T)|"},
       {"eq7_21_dual_7_1_controllable, eq7_21_dual_7_1_observable", "the dual of (7-1)"},
       {"ex7_1_b<j>_rank, ex7_1_b<j>_controllable", "演習7 1.: rank ctrb(A, b_j) and verdict, j = 1, 2"},
       {"ex7_2_c<i>_rank, ex7_2_c<i>_observable", "演習7 2.: rank obsv(A, c_i) and verdict, i = 1, 2"},
       {"ex7_3_c<i>b<j>, ex7_3_c<i>b<j>_minreal", "演習7 3.: c_i(sI-A)^-1 b_j, and of its controllable and observable part"},
       {"ex7_3_c<i>b<j>_order, ex7_3_c<i>b<j>_poles", "order and poles of that part"},
       {"ex7_4_charpoly, ex7_4_poles", "演習7 4. i): |sI - A| and its roots (repeated root as its mean)"}}};
  return program::run_program(argc, argv, info, [](Report& r) {
    r.chapter("7", {"Controllability and observability", "可制御性・可観測性"});
    example_7_1_section(r);
    controllable_canonical_section(r);
    observable_canonical_section(r);
    stabilizable_section(r);
    dual_section(r);
    exercise_7(r);
  });
}
