// Chapter 7 可制御性・可観測性 (controllability and observability): the uncontrollable and
// unobservable example (7-1)-(7-4), the rank tests (7-5), (7-6), (7-12), (7-13), the canonical
// forms (7-7), (7-14), stabilizability (7-15)-(7-18) and the dual system (7-19)-(7-21); 演習7 is
// walked through at the end, with the reference solution when solutions/ is built (chapter_exercise.hpp).
// A readable script over the ctl library: what a student would type in MATLAB, line by line.
#include <Eigen/Dense>
#include <ctl/ctl.hpp>

#include <cmath>
#include <cstdint>
#include <random>

#include "chapter_exercise.hpp"
#include "chapter_tools.hpp"

using chapter::chop;
using ctl::vec;
using program::Report;
using program::Text;
using ctl::TransferFunction;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

MatrixXd zero11() { return MatrixXd::Zero(1, 1); }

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
  r.value("eq7_5_det", {"det ctrb(A, b)", "det 可制御性行列"}, Cc.determinant());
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
  r.value("eq7_11_det", {"its determinant", "その行列式"}, det);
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
          ctl::obsv(sys.A, sys.C).determinant());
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

}  // namespace

int main(int argc, char** argv) {
  const program::ProgramInfo info{
      "ch07_controllability_observability",
      {"Controllability and observability", "可制御性・可観測性"},
      "7-1 .. 7-5, (7-1)-(7-21), 演習7 (with solutions/)",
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
       {"exercise", "演習7 walked through: {program, items {K: the items of ex07_solution}} with solutions/, "
                    "otherwise {program: ex07, reference: absent}"}}};
  return program::run_program(argc, argv, info, [](Report& r) {
    r.chapter("7", {"Controllability and observability", "可制御性・可観測性"});
    example_7_1_section(r);
    controllable_canonical_section(r);
    observable_canonical_section(r);
    stabilizable_section(r);
    dual_section(r);
    chapter::exercise_items(r, {"1", "2", "3", "4"});
  });
}
