#pragma once
// Small presentation helpers shared by the chapter programs (not control mathematics: that lives
// in lib/, and so does ctl::vec for vectors from lists). Eigen vectors from std::vector, rounding
// of values that are zero up to rounding, and the grouping of computed roots that belong to one
// repeated root.
#include <ctl/ctl.hpp>
#include <program/program.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace chapter {

// A std::vector collected in a loop, as an Eigen vector.
inline Eigen::VectorXd to_vector(const std::vector<double>& xs) {
  return Eigen::Map<const Eigen::VectorXd>(xs.data(), static_cast<Eigen::Index>(xs.size()));
}

// Entries that are zero up to rounding are printed as the zeros they are: real entries with
// |m| <= tol·max(1, max|M|); complex entries part by part, relative to max(1, |z|).
template <typename Derived>
typename Derived::PlainObject chop(const Eigen::MatrixBase<Derived>& M_in, double tol = 1e-12) {
  typename Derived::PlainObject M = M_in;
  using Scalar = typename Derived::Scalar;
  if constexpr (std::is_same_v<Scalar, std::complex<double>>) {
    for (Eigen::Index i = 0; i < M.size(); ++i) {
      const double scale = std::max(1.0, std::abs(M(i)));
      const double re = std::abs(M(i).real()) <= tol * scale ? 0.0 : M(i).real();
      const double im = std::abs(M(i).imag()) <= tol * scale ? 0.0 : M(i).imag();
      M(i) = {re, im};
    }
  } else {
    const double scale = std::max(1.0, M.size() ? M.cwiseAbs().maxCoeff() : 0.0);
    for (Eigen::Index i = 0; i < M.size(); ++i)
      if (std::abs(M(i)) <= tol * scale) M(i) = 0.0;
  }
  return M;
}

// chop, and values within 1e-12 (relative) of an integer printed as that integer: coefficients
// of computed polynomials such as 0.9999999999999998 s read as s.
template <typename Derived>
typename Derived::PlainObject tidy(const Eigen::MatrixBase<Derived>& M_in, double tol = 1e-12) {
  typename Derived::PlainObject M = chop(M_in, tol);
  for (Eigen::Index i = 0; i < M.size(); ++i) {
    const double x = M(i), n = std::round(x);
    if (std::abs(x - n) <= tol * std::max(1.0, std::abs(x))) M(i) = n;
  }
  return M;
}

// num/den written inline: "1/(s^2 + s + 1)", "(s + 1)/(s^2 + s + 1)".
inline std::string ratio(const Eigen::VectorXd& num, const Eigen::VectorXd& den) {
  auto wrap = [](const Eigen::VectorXd& p) {
    const std::string s = program::format_polynomial(tidy(p));
    const bool sum = s.find(" + ") != std::string::npos || s.find(" - ") != std::string::npos;
    return sum ? "(" + s + ")" : s;
  };
  return wrap(num) + "/" + wrap(den);
}

// x to `digits` significant digits (for printing error sizes such as 2.2e-16 without noise).
inline double sig(double x, int digits = 2) {
  if (x == 0.0 || !std::isfinite(x)) return x;
  const double p = std::pow(10.0, digits - 1 - std::floor(std::log10(std::abs(x))));
  return std::round(x * p) / p;
}

using ctl::RootCluster;

// ctl::cluster_roots with each mean rounded to the digits its multiplicity leaves (16/k
// significant digits, at least 6), so a double root -1 prints as -1, not as -0.99999999 ± 1e-8j.
inline std::vector<RootCluster> cluster_roots(const Eigen::VectorXcd& r, double tol = 1e-4) {
  std::vector<RootCluster> out = ctl::cluster_roots(r, tol);
  for (auto& c : out) {
    const int digits = std::max(6, 16 / c.multiplicity);
    const double scale = std::max(1.0, std::abs(c.value));
    auto round_to = [&](double x) {
      if (std::abs(x) <= 1e-12 * scale) return 0.0;
      const double q = std::pow(10.0, digits - 1 - std::floor(std::log10(scale)));
      return std::round(x * q) / q;
    };
    c.value = {round_to(c.value.real()), round_to(c.value.imag())};
  }
  return out;
}

// "-1 (×2),  0.5 ± 0.866j" style list of clustered roots; conjugate pairs are written once with ±.
inline std::string format_clusters(const std::vector<RootCluster>& cs, int digits = 6) {
  std::string s;
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const RootCluster& c = cs[i];
    if (c.value.imag() < 0) continue;  // written with its conjugate
    std::string item;
    if (c.value.imag() > 0)
      item = (c.value.real() == 0.0 ? "±" : program::format_number(c.value.real(), digits) + " ± ") +
             program::format_number(c.value.imag(), digits) + "j";
    else
      item = program::format_number(c.value.real(), digits);
    if (c.multiplicity > 1) item += " (×" + std::to_string(c.multiplicity) + ")";
    s += (s.empty() ? "" : ",  ") + item;
  }
  return s.empty() ? "(none)" : s;
}

// The polynomial with these roots written as factors: (s - 1)(s + 1)^2(s^2 + s + 1).
inline std::string factored(const std::vector<RootCluster>& cs) {
  std::string s;
  for (const RootCluster& c : cs) {
    if (c.value.imag() < 0) continue;
    Eigen::VectorXd f;
    if (c.value.imag() > 0)
      f = ctl::vec({1.0, -2.0 * c.value.real(), std::norm(c.value)});
    else
      f = ctl::vec({1.0, -c.value.real()});
    std::string term = f(f.size() - 1) == 0.0 && f.size() == 2 ? "s" : "(" + program::format_polynomial(f) + ")";
    if (c.multiplicity > 1) term += "^" + std::to_string(c.multiplicity);
    s += term;
  }
  return s;
}

// Σ c e^{pt} for real poles and residues: "2 e^{-t} - e^{-2t}".
inline std::string sum_of_modes(const Eigen::VectorXcd& residues, const Eigen::VectorXcd& poles) {
  std::string s;
  for (Eigen::Index k = 0; k < residues.size(); ++k) {
    auto snap = [](double x) {
      const double n = std::round(x);
      return std::abs(x - n) <= 1e-12 * std::max(1.0, std::abs(x)) ? n : x;
    };
    const double c = snap(residues(k).real()), p = snap(poles(k).real());
    if (c == 0.0) continue;
    std::string mode = p == 0.0 ? "" : std::string("e^{") + (p == -1.0 ? "-" : p == 1.0 ? "" : program::format_number(p, 4)) + "t}";
    std::string coef = program::format_number(std::abs(c), 4);
    std::string term = mode.empty() ? coef : (std::abs(c) == 1.0 ? mode : coef + " " + mode);
    s += s.empty() ? (c < 0 ? "-" + term : term) : (c < 0 ? " - " : " + ") + term;
  }
  return s.empty() ? "0" : s;
}

// The clustered roots expanded back to a vector (each mean repeated multiplicity times).
inline Eigen::VectorXcd expand(const std::vector<RootCluster>& cs) {
  int n = 0;
  for (const auto& c : cs) n += c.multiplicity;
  Eigen::VectorXcd out(n);
  int k = 0;
  for (const auto& c : cs)
    for (int m = 0; m < c.multiplicity; ++m) out(k++) = c.value;
  return out;
}

// Largest real part (the stability margin of a set of poles).
inline double max_real(const Eigen::VectorXcd& p) {
  double m = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < p.size(); ++i) m = std::max(m, p(i).real());
  return m;
}

// The last time at which s(t) is above `level` (linear interpolation to the crossing below it):
// the settling time of a decaying magnitude. NaN when the last sample is still above.
inline double settling_time(const Eigen::VectorXd& t, const Eigen::VectorXd& s, double level) {
  const Eigen::Index n = s.size();
  if (s(n - 1) > level) return std::numeric_limits<double>::quiet_NaN();
  for (Eigen::Index k = n - 1; k > 0; --k)
    if (s(k - 1) > level) return t(k - 1) + (t(k) - t(k - 1)) * (s(k - 1) - level) / (s(k - 1) - s(k));
  return t(0);
}

// Every column of X as one series "<prefix>1", "<prefix>2", ...
inline void add_columns(program::Axes& ax, const Eigen::VectorXd& t, const Eigen::MatrixXd& X, const std::string& prefix,
                        const std::string& style = "line") {
  for (Eigen::Index k = 0; k < X.cols(); ++k) ax.plot(prefix + std::to_string(k + 1), t, X.col(k), style);
}

}  // namespace chapter
