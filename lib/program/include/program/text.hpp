#pragma once
/// \file text.hpp
/// What the programs print, as text: phrases in English and Japanese, and numbers, complex
/// numbers, polynomials and matrices written as a student writes them.
#include <Eigen/Core>
#include <complex>
#include <string>

namespace program {

/// Output language of headings and labels.
enum class Lang { En, Ja };

/// A phrase in English and Japanese (the Japanese follows the lecture's wording). A single
/// string serves both languages (symbols, equation numbers).
struct Text {
  std::string en, ja;
  Text() = default;
  Text(const char* both) : en(both), ja(both) {}  // NOLINT: implicit on purpose
  Text(std::string both) : en(both), ja(std::move(both)) {}  // NOLINT
  Text(std::string english, std::string japanese) : en(std::move(english)), ja(std::move(japanese)) {}
  const std::string& in(Lang lang) const { return lang == Lang::Ja && !ja.empty() ? ja : en; }
};

/// x with `digits` significant digits; exact integers without a decimal point, -0 as 0, NaN, Inf.
std::string format_number(double x, int digits = 6);
/// a + bj / a - bj (j as in the lecture); parts below 1e-14·max(1, |z|) are dropped.
std::string format_complex(std::complex<double> z, int digits = 6);
/// s^3 + 2 s^2 - 0.5 s + 1 from descending coefficients; `var` is s or z.
std::string format_polynomial(const Eigen::VectorXd& p, const std::string& var = "s");
/// Rows of text with the columns right-aligned; no trailing newline.
std::string format_matrix(const Eigen::MatrixXd& M, const std::string& indent = "  ");
/// Terminal columns of UTF-8 text (East Asian wide characters count two).
std::size_t display_width(const std::string& s);

}  // namespace program
