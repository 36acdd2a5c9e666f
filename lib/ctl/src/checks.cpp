#include "checks.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "ctl/errors.hpp"
#include "ctl/state_space.hpp"
#include "ctl/transfer_function.hpp"
#include "number_text.hpp"

namespace ctl::check {

namespace {
std::string prefix(const char* function, const char* argument) {
  return std::string(function) + ": " + argument + " ";
}
}  // namespace

std::string shape(const Eigen::MatrixXd& M) {
  return std::to_string(M.rows()) + "x" + std::to_string(M.cols());
}

void finite(const char* function, const char* argument, const Eigen::MatrixXd& M) {
  if (!M.allFinite()) throw ValueError(prefix(function, argument) + "must be finite (contains NaN or Inf)");
}

void finite_complex(const char* function, const char* argument, const Eigen::MatrixXcd& M) {
  if (!M.allFinite()) throw ValueError(prefix(function, argument) + "must be finite (contains NaN or Inf)");
}

void nonempty(const char* function, const char* argument, const Eigen::MatrixXd& M) {
  if (M.size() == 0) throw DimensionError(prefix(function, argument) + "must not be empty (got " + shape(M) + ")");
}

void square(const char* function, const char* argument, const Eigen::MatrixXd& M) {
  nonempty(function, argument, M);
  if (M.rows() != M.cols()) throw DimensionError(prefix(function, argument) + "must be square (got " + shape(M) + ")");
}

void size(const char* function, const char* argument, const Eigen::MatrixXd& M, Eigen::Index r, Eigen::Index c) {
  if (M.rows() != r || M.cols() != c)
    throw DimensionError(prefix(function, argument) + "must be " + std::to_string(r) + "x" + std::to_string(c) +
                         " (got " + shape(M) + ")");
}

void rows(const char* function, const char* argument, const Eigen::MatrixXd& M, Eigen::Index r) {
  if (M.rows() != r)
    throw DimensionError(prefix(function, argument) + "must have " + std::to_string(r) + " rows (got " + shape(M) +
                         ")");
}

void cols(const char* function, const char* argument, const Eigen::MatrixXd& M, Eigen::Index c) {
  if (M.cols() != c)
    throw DimensionError(prefix(function, argument) + "must have " + std::to_string(c) + " columns (got " +
                         shape(M) + ")");
}

namespace {
std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}
}  // namespace

void finite_scalar(const char* function, const char* argument, double x) {
  if (!std::isfinite(x)) throw ValueError(prefix(function, argument) + "must be finite (got " + number(x) + ")");
}

void positive(const char* function, const char* argument, double x) {
  if (!(x > 0.0) || !std::isfinite(x))
    throw ValueError(prefix(function, argument) + "must be finite and > 0 (got " + number(x) + ")");
}

void nonnegative(const char* function, const char* argument, double x) {
  if (!(x >= 0.0) || !std::isfinite(x))
    throw ValueError(prefix(function, argument) + "must be finite and >= 0 (got " + number(x) + ")");
}

void model(const char* function, const StateSpace& sys) { model(function, "sys", sys); }

void model(const char* function, const std::string& argument, const StateSpace& sys) {
  const std::string A = argument + ".A", B = argument + ".B", C = argument + ".C", D = argument + ".D",
                    Ts = argument + ".Ts";
  const Eigen::Index n = sys.A.rows();
  if (sys.A.cols() != n) throw DimensionError(prefix(function, A.c_str()) + "must be square (got " + shape(sys.A) + ")");
  rows(function, B.c_str(), sys.B, n);
  cols(function, C.c_str(), sys.C, n);
  size(function, D.c_str(), sys.D, sys.C.rows(), sys.B.cols());
  finite(function, A.c_str(), sys.A);
  finite(function, B.c_str(), sys.B);
  finite(function, C.c_str(), sys.C);
  finite(function, D.c_str(), sys.D);
  nonnegative(function, Ts.c_str(), sys.Ts);
}

void transfer_function(const char* function, const char* argument, const TransferFunction& G) {
  const std::string num = std::string(argument) + ".num", den = std::string(argument) + ".den",
                    Ts = std::string(argument) + ".Ts";
  nonempty(function, num.c_str(), G.num);
  nonempty(function, den.c_str(), G.den);
  finite(function, num.c_str(), G.num);
  finite(function, den.c_str(), G.den);
  if ((G.den.array() == 0.0).all())
    throw ValueError(prefix(function, den.c_str()) + "must not be the zero polynomial (all " +
                     std::to_string(G.den.size()) + " coefficients are 0)");
  nonnegative(function, Ts.c_str(), G.Ts);
}

void same_sample_time(const char* function, double Ts1, double Ts2) {
  if (Ts1 != Ts2)
    throw ValueError(std::string(function) + ": the two systems must have the same sample time (got Ts = " + number(Ts1) +
                     " and " + number(Ts2) + ")");
}

void symmetric(const char* function, const char* argument, const Eigen::MatrixXd& M) {
  square(function, argument, M);
  const double scale = std::max(1.0, M.cwiseAbs().colwise().sum().maxCoeff());
  const double asym = (M - M.transpose()).cwiseAbs().maxCoeff();
  if (asym > 100 * std::numeric_limits<double>::epsilon() * scale)
    throw ValueError(prefix(function, argument) + "must be symmetric (max |M - M'| = " + std::to_string(asym) + ")");
}

}  // namespace ctl::check

namespace ctl::detail {

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

std::string complex_str(std::complex<double> z) {
  if (z.imag() == 0.0) return num(z.real());
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g%+.6gi", z.real(), z.imag());
  return buf;
}

std::string polynomial_str(const Eigen::VectorXd& p) {
  std::string out;
  const Eigen::Index n = p.size() - 1;
  for (Eigen::Index k = 0; k <= n; ++k) {
    const double c = p(k);
    if (c == 0.0) continue;
    const Eigen::Index power = n - k;
    std::string term = std::abs(c) != 1.0 || power == 0 ? num(std::abs(c)) : "";
    if (power >= 1) term += "s";
    if (power >= 2) term += "^" + std::to_string(power);
    out += out.empty() ? (c < 0 ? "-" : "") + term : (c < 0 ? " - " : " + ") + term;
  }
  return out.empty() ? "0" : out;
}

}  // namespace ctl::detail
