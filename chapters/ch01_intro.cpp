// Chapter 1 はじめに and section 0 数式処理ソフト: what the lecture shows with Mathematica, in C++
// terms: exact versus floating-point arithmetic (the (1/6)ⁿ·6ⁿ experiment); then 演習1 (ex01: exact
// and approximate values, Solve / NSolve, DSolve) through chapter_exercise.hpp.
#include <ctl/ctl.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "chapter_exercise.hpp"
#include "chapter_tools.hpp"

using chapter::sig;
using chapter::to_vector;
using program::Report;

namespace {

std::string fmt(double x, int digits = 6) { return program::format_number(x, digits); }

// (1/6)ⁿ · 6ⁿ as a calculator does it: n divisions by 6, then n multiplications by 6, each rounded
// to the precision of Real.
template <class Real>
Real sixths(int n) {
  Real x = 1;
  for (int i = 0; i < n; ++i) x /= Real(6);
  for (int i = 0; i < n; ++i) x *= Real(6);
  return x;
}

// The first n for which the rounded result is no longer exactly 1.
template <class Real>
int first_failure(int n_max) {
  for (int n = 1; n <= n_max; ++n)
    if (sixths<Real>(n) != Real(1)) return n;
  return -1;
}

void exact_and_rounded(Report& r) {
  r.section("0", {"Exact and floating-point arithmetic: (1/6)ⁿ × 6ⁿ", "厳密値と近似値: (1/6)ⁿ × 6ⁿ"});
  r.text({"The exact answer is 1 for every n. A computer, like a calculator, rounds 1/6 to a nearby binary fraction and "
          "every further product again; a computer-algebra system keeps 1/6 as the fraction it is. Here in double "
          "precision (53 bits, about 16 digits) and single precision (24 bits, about 7 digits):",
          "厳密解はどの n でも 1 である。コンピュータは電卓と同様に 1/6 を近い 2 進小数に丸め、以後の積も丸める。数式処理ソフトは "
          "1/6 を分数のまま保持する。倍精度 (53 ビット、約 16 桁) と単精度 (24 ビット、約 7 桁) では:"});
  std::vector<std::vector<std::string>> rows;
  std::vector<double> errors;
  for (int n : {1, 2, 3, 5, 10, 20, 50, 100, 200}) {
    const double d = sixths<double>(n);
    const float f = sixths<float>(n);
    rows.push_back({std::to_string(n), program::format_number(d, 17), program::format_number(f, 9), fmt(sig(std::abs(d - 1.0)), 2)});
  }
  for (int n = 1; n <= 60; ++n) errors.push_back(std::abs(sixths<double>(n) - 1.0));
  r.table({"n", "double", "float", "|double - 1|"}, rows);
  const int nd = first_failure<double>(1000), nf = first_failure<float>(1000);
  r.integer("sixths_first_n_double", {"first n where double precision does not give 1", "倍精度で 1 にならない最初の n"}, nd);
  r.integer("sixths_first_n_float", {"first n where single precision does not give 1", "単精度で 1 にならない最初の n"}, nf);
  r.json("sixths_error_n1_to_60", to_vector(errors));
  std::vector<double> ns, shown, bound;
  for (int n = 1; n <= 60; ++n) {
    ns.push_back(n);
    shown.push_back(std::max(errors[static_cast<std::size_t>(n - 1)], 1e-18));  // 0 cannot be drawn on a log axis
    bound.push_back(2 * n * std::ldexp(1.0, -53));
  }
  program::Axes ax{r.tr({"|(1/6)ⁿ·6ⁿ - 1| in double precision (exact zeros drawn at 1e-18)", "倍精度での |(1/6)ⁿ·6ⁿ - 1| (厳密に 0 の点は 1e-18 に描画)"}),
               "n", "|error|", false, true, false, {}, {}, {}, {}};
  ax.add("|(1/6)ⁿ·6ⁿ - 1|", to_vector(ns), to_vector(shown), "markers");
  ax.add(r.tr({"bound 2n·2^-53", "上界 2n·2^-53"}), to_vector(ns), to_vector(bound), "dashed");
  r.figure(program::Figure{"sec0_sixths", r.tr({"0 (1/6)ⁿ × 6ⁿ: rounding error", "0 (1/6)ⁿ × 6ⁿ: 丸め誤差"}), {ax}});
  r.value("unit_roundoff", {"unit roundoff of double, 2^-53", "倍精度の丸めの単位 2^-53"},
          std::numeric_limits<double>::epsilon() / 2);
  int underflow = 0;
  for (int n = 1; n <= 1000 && !underflow; ++n)
    if (sixths<float>(n) == 0.0f) underflow = n;
  r.integer("sixths_underflow_n_float",
            {"first n where single precision gives 0 ((1/6)ⁿ underflows)", "単精度で 0 になる最初の n ((1/6)ⁿ のアンダーフロー)"},
            underflow);
  r.conclusion({"each of the 2n roundings errs by at most 2^-53 relative, so the result stays within about 2n·2^-53 of 1 "
                "(observed far less: the errors partly cancel): not wrong, but not exact; and once (1/6)ⁿ is below the "
                "smallest number of the format the result is 0",
                "2n 回の丸めそれぞれの相対誤差は 2^-53 以下なので、結果と 1 の差は約 2n·2^-53 以内である (実際には誤差が打ち消し合い"
                "はるかに小さい)。誤りではないが厳密ではない。また (1/6)ⁿ がその形式の最小の数を下回ると結果は 0 になる"});
}

}  // namespace

int main(int argc, char** argv) {
  const program::ProgramInfo info{
      "ch01_intro",
      {"Introduction: exact and numerical computation", "はじめに: 厳密計算と数値計算"},
      "1-1, 1-2, 0 (数式処理ソフト), 演習1 (ex01)",
      {{"sixths_first_n_double, sixths_first_n_float", "first n with (1/6)^n 6^n != 1 in double / float"},
       {"sixths_error_n1_to_60", "|(1/6)^n 6^n - 1| in double for n = 1..60"},
       {"unit_roundoff", "2^-53"},
       {"sixths_underflow_n_float", "first n with (1/6)^n 6^n = 0 in float (underflow)"},
       {"exercise", "演習1 with solutions/ built: program (ex01_solution) and items {1, 2, 3} as ex01_solution --json "
                    "writes them; otherwise program (ex01) and reference: absent"}}};
  return program::run_program(argc, argv, info, [](Report& r) {
    r.chapter("1", {"Introduction", "はじめに"});
    r.text({"Control design software (MATLAB, 1984; Mathematica, 1988) made modern control practical. This workbench is "
            "the same idea in C++: a library (ctl) with MATLAB's names, and one program per chapter. The lecture ends "
            "with the design of a control law for an inverted pendulum: see capstone_inverted_pendulum.",
            "制御系設計支援ソフト (MATLAB 1984 年、Mathematica 1988 年) により現代制御が実用的になった。このワークベンチは同じ"
            "考え方を C++ で実現する: MATLAB と同じ名前のライブラリ (ctl) と、章ごとのプログラム。講義の最後には倒立振り子の"
            "制御則を設計する: capstone_inverted_pendulum を参照。"});
    exact_and_rounded(r);
    chapter::exercise_items(r, {"1", "2", "3"});
  });
}
