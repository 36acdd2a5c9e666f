#include "program/text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "ctl/polynomial.hpp"

namespace program {

std::string format_number(double x, int digits) {
  if (std::isnan(x)) return "NaN";
  if (std::isinf(x)) return x > 0 ? "Inf" : "-Inf";
  if (x == 0.0) return "0";  // also -0
  if (std::abs(x) < 1e15 && x == std::round(x)) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", x);
    return buf;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

std::string format_complex(std::complex<double> z, int digits) {
  const double scale = std::max(1.0, std::abs(z));
  const double re = std::abs(z.real()) < 1e-14 * scale ? 0.0 : z.real();
  const double im = std::abs(z.imag()) < 1e-14 * scale ? 0.0 : z.imag();
  if (im == 0.0) return format_number(re, digits);
  const std::string imag = format_number(std::abs(im), digits) + "j";
  if (re == 0.0) return (im < 0 ? "-" : "") + imag;
  return format_number(re, digits) + (im < 0 ? " - " : " + ") + imag;
}

std::string format_polynomial(const Eigen::VectorXd& p_in, const std::string& var) {
  const Eigen::VectorXd p = ctl::trim_leading_zeros(p_in);
  const Eigen::Index n = p.size() - 1;
  std::string out;
  for (Eigen::Index k = 0; k <= n; ++k) {
    const double c = p(k);
    if (c == 0.0 && !(n == 0)) continue;
    const Eigen::Index power = n - k;
    const double mag = std::abs(c);
    std::string term;
    if (mag != 1.0 || power == 0) term = format_number(mag);
    if (power >= 1) term += (term.empty() ? "" : " ") + var;
    if (power >= 2) term += "^" + std::to_string(power);
    if (out.empty())
      out = (c < 0 ? "-" : "") + term;
    else
      out += (c < 0 ? " - " : " + ") + term;
  }
  return out.empty() ? "0" : out;
}

std::string format_matrix(const Eigen::MatrixXd& M, const std::string& indent) {
  std::vector<std::vector<std::string>> cells(M.rows(), std::vector<std::string>(M.cols()));
  std::vector<std::size_t> width(M.cols(), 0);
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < M.cols(); ++j) {
      cells[i][j] = format_number(M(i, j));
      width[j] = std::max(width[j], cells[i][j].size());
    }
  std::string out;
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    if (i) out += "\n";
    out += indent + "[";
    for (Eigen::Index j = 0; j < M.cols(); ++j)
      out += std::string(width[j] - cells[i][j].size() + 2, ' ') + cells[i][j];
    out += " ]";
  }
  return out;
}

std::size_t display_width(const std::string& s) {
  std::size_t width = 0;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const int len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : 4;
    char32_t cp = len == 1 ? c : len == 2 ? (c & 0x1F) : len == 3 ? (c & 0x0F) : (c & 0x07);
    for (int k = 1; k < len && i + k < s.size(); ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    i += static_cast<std::size_t>(len);
    // East Asian wide and fullwidth ranges take two terminal columns (kana, kanji, fullwidth forms).
    const bool wide = (cp >= 0x1100 && cp <= 0x115F) || (cp >= 0x2E80 && cp <= 0xA4CF) ||
                      (cp >= 0xAC00 && cp <= 0xD7A3) || (cp >= 0xF900 && cp <= 0xFAFF) ||
                      (cp >= 0xFE30 && cp <= 0xFE4F) || (cp >= 0xFF00 && cp <= 0xFF60) ||
                      (cp >= 0xFFE0 && cp <= 0xFFE6) || cp >= 0x20000;
    width += wide ? 2 : 1;
  }
  return width;
}

}  // namespace program
