// Chapter 1 はじめに and section 0 数式処理ソフト: what the lecture shows with Mathematica, in C++
// terms. Exact versus floating-point arithmetic (the (1/6)ⁿ·6ⁿ experiment), exact integers (2¹⁰⁰)
// next to doubles, complex arithmetic (I², I³, (1+I)²), and what a numerical library can and
// cannot do: the cubic has a closed form (Cardano), the quintic x⁵ + x² + 1 has none, yet both
// have numerical roots (演習1-1, 1-2 in spirit; the exercise program is ex01).
#include <ctl/ctl.hpp>

#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "chapter_tools.hpp"

using chapter::sig;
using chapter::to_vector;
using ctl::vec;
using program::Report;
using program::Text;
using Eigen::VectorXd;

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

// 2ⁿ exactly, as decimal digits (schoolbook doubling on a digit string: an exact integer, which a
// double is not in general).
std::string power_of_two(int n) {
  std::string digits = "1";  // least significant digit first
  for (int k = 0; k < n; ++k) {
    int carry = 0;
    for (char& c : digits) {
      const int d = (c - '0') * 2 + carry;
      c = static_cast<char>('0' + d % 10);
      carry = d / 10;
    }
    if (carry) digits.push_back(static_cast<char>('0' + carry));
  }
  return std::string(digits.rbegin(), digits.rend());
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

void integers_and_constants(Report& r) {
  r.section("演習1-1", {"2^100, π/2 and the imaginary unit", "2^100、π/2 と虚数単位"});
  const std::string exact = power_of_two(100);
  const double d = std::pow(2.0, 100);
  r.string("pow2_100_exact", {"2^100 exactly (Mathematica 2^100)", "2^100 の厳密値 (Mathematica 2^100)"}, exact);
  r.value("pow2_100_double", {"2.^100 as a double", "倍精度の 2.^100"}, d);
  r.string("", {"the same double to 31 digits", "同じ double を 31 桁で"}, program::format_number(d, 31));
  r.string("pow2_100_two_digits", {"N[2^100, 2]", "N[2^100, 2]"}, program::format_number(d, 2));
  r.text({"A power of two is one of the few large integers a double holds exactly (one significant bit); 3^100 it "
          "does not: its 48 digits do not fit in 53 bits.",
          "2 のべき乗は double が厳密に表せる数少ない大きな整数である (有効ビットが 1 つ)。3^100 の 48 桁は 53 ビットに"
          "収まらないので厳密には表せない。"},
         true);
  const double half_pi = std::acos(-1.0) / 2;
  r.value("half_pi", {"π/2 (N[Pi/2])", "π/2 (N[Pi/2])"}, half_pi);
  r.string("", {"π/2 to 17 digits: the double nearest π/2", "17 桁の π/2: π/2 に最も近い double"},
           program::format_number(half_pi, 17));
  const std::complex<double> I(0, 1);
  Eigen::VectorXcd z(3);
  z << I * I, I * I * I, (1.0 + I) * (1.0 + I);
  r.complex_vector("complex_powers", {"I·I, I³, (1 + I)²", "I·I、I³、(1 + I)²"}, z);
  r.conclusion({"I² = -1, I³ = -I, (1 + I)² = 2I: exact here, since every product involves only 0 and ±1",
                "I² = -1、I³ = -I、(1 + I)² = 2I: 積が 0 と ±1 だけなのでここでは厳密"});
}

// The real root of x³ + x² + 1 by Cardano's formula: with x = t - 1/3 the cubic becomes
// t³ + pt + q = 0, p = -1/3, q = 29/27, and t = ∛(-q/2 + √D) + ∛(-q/2 - √D), D = (q/2)² + (p/3)³ > 0.
double cardano_real_root() {
  const double p = -1.0 / 3.0, q = 29.0 / 27.0;
  const double D = q * q / 4 + p * p * p / 27;
  return std::cbrt(-q / 2 + std::sqrt(D)) + std::cbrt(-q / 2 - std::sqrt(D)) - 1.0 / 3.0;
}

void roots_section(Report& r) {
  r.section("演習1-2", {"Solving equations: closed form and numerical roots", "方程式を解く: 解の公式と数値解"});
  const VectorXd cubic = vec({1, 1, 0, 1}), quintic = vec({1, 0, 0, 1, 0, 1});
  const Eigen::VectorXcd rc = ctl::roots(cubic), rq = ctl::roots(quintic);
  r.complex_vector("cubic_roots", {"roots of x³ + x² + 1 (numerical, ctl::roots)", "x³ + x² + 1 の根 (数値解、ctl::roots)"},
                   rc);
  const double xr = cardano_real_root();
  r.value("cubic_cardano_real_root", {"its real root by Cardano's formula (Solve)", "カルダノの公式による実根 (Solve)"}, xr);
  r.complex_vector("quintic_roots",
                   {"roots of x⁵ + x² + 1 (NSolve; no general formula for degree 5)", "x⁵ + x² + 1 の根 (NSolve、5 次には一般的な解の公式がない)"},
                   rq);
  double residual = 0.0;
  for (Eigen::Index i = 0; i < rq.size(); ++i) residual = std::max(residual, std::abs(ctl::polyval(quintic, rq[i])));
  r.value("quintic_residual", {"max |p(r)| over the quintic's computed roots", "5 次式の計算された根での max |p(r)|"},
          sig(residual));
  r.conclusion({"Abel-Ruffini: from degree 5 on there is no general formula in radicals (Solve gives up), but the roots "
                "are the eigenvalues of the companion matrix, computed to rounding error (NSolve, MATLAB roots)",
                "アーベル・ルフィニの定理により 5 次以上には一般的な解の公式がない (Solve は解を返さない) が、根はコンパニオン行列の"
                "固有値として丸め誤差の精度で計算できる (NSolve、MATLAB の roots)"});
}

}  // namespace

int main(int argc, char** argv) {
  const program::ProgramInfo info{
      "ch01_intro",
      {"Introduction: exact and numerical computation", "はじめに: 厳密計算と数値計算"},
      "1-1, 1-2, 0 (数式処理ソフト), 演習1",
      {{"sixths_first_n_double, sixths_first_n_float", "first n with (1/6)^n 6^n != 1 in double / float"},
       {"sixths_error_n1_to_60", "|(1/6)^n 6^n - 1| in double for n = 1..60"},
       {"unit_roundoff", "2^-53"},
       {"sixths_underflow_n_float", "first n with (1/6)^n 6^n = 0 in float (underflow)"},
       {"pow2_100_exact, pow2_100_double, pow2_100_two_digits", "2^100 exactly (string), as a double, to 2 digits"},
       {"half_pi, complex_powers", "pi/2; I*I, I^3, (1+I)^2 as [re, im]"},
       {"cubic_roots, cubic_cardano_real_root", "roots of x^3 + x^2 + 1 and its real root by Cardano"},
       {"quintic_roots, quintic_residual", "roots of x^5 + x^2 + 1 and max |p(r)|"}}};
  return program::run_program(argc, argv, info, [](Report& r) {
    r.chapter("1", {"Introduction", "はじめに"});
    r.text({"Control design software (MATLAB, 1984; Mathematica, 1988) made modern control practical. This workbench is "
            "the same idea in C++: a library (ctl) with MATLAB's names, and one program per chapter. The lecture ends "
            "with the design of a control law for an inverted pendulum: see capstone_inverted_pendulum.",
            "制御系設計支援ソフト (MATLAB 1984 年、Mathematica 1988 年) により現代制御が実用的になった。このワークベンチは同じ"
            "考え方を C++ で実現する: MATLAB と同じ名前のライブラリ (ctl) と、章ごとのプログラム。講義の最後には倒立振り子の"
            "制御則を設計する: capstone_inverted_pendulum を参照。"});
    exact_and_rounded(r);
    integers_and_constants(r);
    roots_section(r);
  });
}
