#include "ctl/discretization.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "checks.hpp"
#include "ctl/errors.hpp"
#include "ctl/expm.hpp"
#include "ctl/polynomial.hpp"
#include "error_context.hpp"
#include "number_text.hpp"

namespace ctl {

namespace {

using cd = std::complex<double>;
using detail::num;
using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;

constexpr double kPi = 3.14159265358979323846;

std::string name(const char* function) { return std::string(function) + ": "; }

void check_sample_time(const char* function, double Ts) {
  if (!(Ts > 0.0) || !std::isfinite(Ts)) throw ValueError(name(function) + "Ts must be positive and finite (got " + num(Ts) + ")");
}

// The model checks of c2d (continuous sys) and d2c (discrete sys).
void check_model(const char* function, const StateSpace& sys, bool discrete) {
  check::model(function, sys);
  if (sys.is_discrete() != discrete)
    throw ValueError(name(function) + "sys must be " + (discrete ? "discrete (Ts > 0)" : "continuous") + " (got Ts = " +
                     num(sys.Ts) + ")");
}

void check_siso(const char* function, const StateSpace& sys) {
  if (sys.inputs() != 1 || sys.outputs() != 1)
    throw DimensionError(name(function) + "the matched method needs a single-input single-output sys (got " +
                         std::to_string(sys.outputs()) + " outputs, " + std::to_string(sys.inputs()) + " inputs)");
}

// T = 2/α of the Tustin map s = α(z - 1)/(z + 1): Ts, or 2·tan(ω_pTs/2)/ω_p prewarped at ω_p.
double tustin_period(const char* function, double Ts, C2dMethod method, const C2dOptions& options) {
  const double wp = options.prewarp;
  if (wp == 0.0) return Ts;
  if (method != C2dMethod::Tustin)
    throw ValueError(name(function) + "options.prewarp applies to the Tustin method only (got " + num(wp) + ")");
  if (!(wp > 0.0 && wp < kPi / Ts))
    throw ValueError(name(function) + "options.prewarp must lie in (0, pi/Ts) = (0, " + num(kPi / Ts) + ") (got " +
                     num(wp) + ")");
  return 2.0 * std::tan(wp * Ts / 2.0) / wp;
}

// An LU of M, refused when M is singular to working precision.
Eigen::PartialPivLU<MatrixXd> invertible(const char* function, const MatrixXd& M, const char* what) {
  Eigen::PartialPivLU<MatrixXd> lu(M);
  if (!(lu.rcond() > 1e3 * std::numeric_limits<double>::epsilon()))
    throw ValueError(name(function) + what + " (reciprocal condition " + num(lu.rcond()) + ")");
  return lu;
}

// X·M⁻¹ (a solve with Mᵀ).
MatrixXd right_solve(const MatrixXd& X, const MatrixXd& M) {
  return Eigen::PartialPivLU<MatrixXd>(M.transpose()).solve(X.transpose()).transpose();
}

// The principal real logarithm of M; its eigenvalues must lie off the closed negative real axis.
MatrixXd real_log(const char* function, const MatrixXd& M, const char* argument) {
  const VectorXcd lambda = Eigen::EigenSolver<MatrixXd>(M, false).eigenvalues();
  for (Eigen::Index i = 0; i < lambda.size(); ++i)
    if (lambda(i).real() <= 0.0 && std::abs(lambda(i).imag()) <= 1e-12 * std::max(1.0, std::abs(lambda(i))))
      throw ValueError(name(function) + argument + " has the eigenvalue " + num(lambda(i).real()) +
                       " on the closed negative real axis: no real matrix logarithm (no continuous model)");
  return M.log();
}

// ---- Tustin (bilinear) --------------------------------------------------------------------

StateSpace tustin(const StateSpace& sys, double Ts, double T) {
  const Eigen::Index n = sys.states();
  const MatrixXd I = MatrixXd::Identity(n, n);
  const MatrixXd M = I - sys.A * (T / 2);
  const auto lu = invertible("c2d", M, "I - A·T/2 is singular: A has an eigenvalue at 2/T, mapped to z = inf");
  const MatrixXd Bd = lu.solve(sys.B * T);
  const MatrixXd Cd = right_solve(sys.C, M);
  return StateSpace{lu.solve(I + sys.A * (T / 2)), Bd, Cd, sys.D + Cd * sys.B * (T / 2), Ts};
}

StateSpace inverse_tustin(const StateSpace& sys, double T) {
  const Eigen::Index n = sys.states();
  const MatrixXd I = MatrixXd::Identity(n, n);
  const MatrixXd P = sys.A + I;
  const auto lu = invertible("d2c", P, "Ad + I is singular: Ad has the eigenvalue -1, mapped to s = inf");
  const MatrixXd B = lu.solve(sys.B) * (2.0 / T);
  return StateSpace{lu.solve(sys.A - I) * (2.0 / T), B, right_solve(sys.C, P) * 2.0, sys.D - sys.C * B * (T / 2), 0.0};
}

// ---- impulse invariant --------------------------------------------------------------------

StateSpace impulse_invariant(const StateSpace& sys, double Ts) {
  if (sys.D.size() > 0 && sys.D.cwiseAbs().maxCoeff() != 0.0)
    throw ValueError("c2d: the impulse-invariant method needs D = 0 (a Dirac impulse has no samples; got max |D| = " +
                     num(sys.D.cwiseAbs().maxCoeff()) + ")");
  const MatrixXd Phi = expm(sys.A * Ts);
  return StateSpace{Phi, Phi * sys.B * Ts, sys.C, sys.C * sys.B * Ts, Ts};
}

StateSpace inverse_impulse_invariant(const StateSpace& sys) {
  const double Ts = sys.Ts;
  const MatrixXd A = real_log("d2c", sys.A, "sys.A") / Ts;
  const MatrixXd PhiInvB = invertible("d2c", sys.A, "sys.A is singular").solve(sys.B);
  const MatrixXd direct = sys.C * PhiInvB;
  const double scale = std::max(1.0, direct.size() > 0 ? direct.cwiseAbs().maxCoeff() : 0.0);
  if (sys.D.size() > 0 && (sys.D - direct).cwiseAbs().maxCoeff() > 1e-8 * scale)
    throw ValueError("d2c: sys is not impulse invariant: D must equal C·A⁻¹·B (off by " +
                     num((sys.D - direct).cwiseAbs().maxCoeff()) + ")");
  return StateSpace{A, PhiInvB / Ts, sys.C, MatrixXd::Zero(sys.outputs(), sys.inputs()), 0.0};
}

// ---- zero- and first-order hold, inverted -------------------------------------------------

StateSpace inverse_zoh(const StateSpace& sys) {
  const Eigen::Index n = sys.states(), m = sys.inputs();
  MatrixXd M = MatrixXd::Identity(n + m, n + m);
  M.topLeftCorner(n, n) = sys.A;
  M.topRightCorner(n, m) = sys.B;
  const MatrixXd L = real_log("d2c", M, "sys.A") / sys.Ts;  // = [A B; 0 0]
  return StateSpace{L.topLeftCorner(n, n), L.topRightCorner(n, m), sys.C, sys.D, 0.0};
}

StateSpace inverse_foh(const StateSpace& sys) {
  const Eigen::Index n = sys.states();
  const MatrixXd I = MatrixXd::Identity(n, n);
  const MatrixXd A = real_log("d2c", sys.A, "sys.A") / sys.Ts;
  // c2d of (A, I, I, 0) with FOH: B = Ψ0 + ΦΨ1 - Ψ1, D = Ψ1 (the integrals for B = I).
  const StateSpace psi = c2d(StateSpace{A, I, I, MatrixXd::Zero(n, n), 0.0}, sys.Ts, Hold::FOH);
  const MatrixXd B = invertible("d2c", psi.B, "the FOH input map is singular").solve(sys.B);
  return StateSpace{A, B, sys.C, sys.D - sys.C * psi.D * B, 0.0};
}

// ---- matched pole-zero --------------------------------------------------------------------

// p with `count` exact factors (x - at) divided out (synthetic division while the remainder is
// at the rounding level of the coefficients, relative `tol`).
VectorXd divide_out(VectorXd p, double at, double tol, int& count) {
  count = 0;
  while (p.size() > 1 && std::abs(polyval(p, at)) <= tol * p.cwiseAbs().sum()) {
    p = deconv(p, Eigen::Vector2d(1.0, -at)).quotient;
    ++count;
  }
  return p;
}

template <class Map>
VectorXcd mapped_roots(const VectorXd& p, const Map& map) {
  VectorXcd r = p.size() > 1 ? roots(p) : VectorXcd();
  for (Eigen::Index i = 0; i < r.size(); ++i) r(i) = map(r(i));
  return r;
}

// Gd(z) = K·(z - 1)^{kn}·Nd(z)/((z - 1)^{kd}·Dd(z)) from G(s) = c·s^{kn}·N(s)/(s^{kd}·D(s)):
// roots p ↦ e^{pTs}, r - 1 zeros at z = -1, and lim s^k G = lim ((z - 1)/Ts)^k Gd, k = kd - kn.
TransferFunction matched(const TransferFunction& G, double Ts) {
  if (degree(G.num) < 0) return TransferFunction{VectorXd::Zero(1), VectorXd::Ones(1), Ts};
  int kn = 0, kd = 0;
  const VectorXd N = divide_out(G.num, 0.0, 0.0, kn), D = divide_out(G.den, 0.0, 0.0, kd);
  const auto to_z = [Ts](cd s) { return std::exp(s * Ts); };
  const Eigen::Index r = degree(G.den) - degree(G.num);
  VectorXd Nd = poly(mapped_roots(N, to_z));
  for (Eigen::Index i = 0; i + 1 < r; ++i) Nd = conv(Nd, Eigen::Vector2d(1.0, 1.0));
  const VectorXd Dd = poly(mapped_roots(D, to_z));
  const int k = kd - kn;
  const double low_c = N(N.size() - 1) / D(D.size() - 1);  // lim s^k G(s) = N(0)/D(0)
  const double K = low_c * std::pow(Ts, k) * polyval(Dd, 1.0) / polyval(Nd, 1.0);
  VectorXd num_d = Nd * K, den_d = Dd;
  for (int i = 0; i < kn; ++i) num_d = conv(num_d, Eigen::Vector2d(1.0, -1.0));
  for (int i = 0; i < kd; ++i) den_d = conv(den_d, Eigen::Vector2d(1.0, -1.0));
  return tf(num_d, den_d, Ts);
}

TransferFunction inverse_matched(const TransferFunction& G) {
  const double Ts = G.Ts;
  if (degree(G.num) < 0) return TransferFunction{VectorXd::Zero(1), VectorXd::Ones(1), 0.0};
  int kn = 0, kd = 0, minus_one = 0;
  VectorXd N = divide_out(G.num, 1.0, 1e-10, kn), D = divide_out(G.den, 1.0, 1e-10, kd);
  N = divide_out(N, -1.0, 1e-10, minus_one);  // zeros at z = -1 return to s = ∞
  const auto to_s = [Ts](cd z) {
    if (z.real() <= 0.0 && std::abs(z.imag()) <= 1e-12 * std::max(1.0, std::abs(z)))
      throw ValueError("d2c: G has a root at z = " + num(z.real()) +
                       " on the closed negative real axis: no continuous counterpart for the matched method");
    return std::log(z) / Ts;
  };
  const VectorXd Nc = poly(mapped_roots(N, to_s)), Dc = poly(mapped_roots(D, to_s));
  const int k = kd - kn;
  // lim ((z - 1)/Ts)^k Gd(z), with Gd = c·(z - 1)^{kn}·N·(z + 1)^{minus_one}/((z - 1)^{kd}·D).
  const double low_d = polyval(N, 1.0) * std::pow(2.0, minus_one) / polyval(D, 1.0) / std::pow(Ts, k);
  const double K = low_d * Dc(Dc.size() - 1) / Nc(Nc.size() - 1);
  VectorXd num_c = Nc * K, den_c = Dc;
  for (int i = 0; i < kn; ++i) num_c = conv(num_c, Eigen::Vector2d(1.0, 0.0));
  for (int i = 0; i < kd; ++i) den_c = conv(den_c, Eigen::Vector2d(1.0, 0.0));
  return tf(num_c, den_c, 0.0);
}

}  // namespace

StateSpace c2d(const StateSpace& sys, double Ts, C2dMethod method, const C2dOptions& options) {
  check_model("c2d", sys, false);
  check_sample_time("c2d", Ts);
  const double T = tustin_period("c2d", Ts, method, options);
  switch (method) {
    case C2dMethod::ZOH:
      return c2d(sys, Ts, Hold::ZOH);
    case C2dMethod::FOH:
      return c2d(sys, Ts, Hold::FOH);
    case C2dMethod::Tustin:
      return tustin(sys, Ts, T);
    case C2dMethod::Impulse:
      return impulse_invariant(sys, Ts);
    case C2dMethod::Matched:
      break;
  }
  check_siso("c2d", sys);
  return tf2ss(matched(ss2tf(sys), Ts));
}

TransferFunction c2d(const TransferFunction& G, double Ts, C2dMethod method, const C2dOptions& options) {
  const StateSpace sys = detail::in_context("c2d", [&] { return tf2ss(G); });
  if (sys.is_discrete()) throw ValueError("c2d: G must be continuous (got Ts = " + num(G.Ts) + ")");
  if (method != C2dMethod::Matched) return ss2tf(c2d(sys, Ts, method, options));
  check_sample_time("c2d", Ts);
  tustin_period("c2d", Ts, method, options);
  return matched(tf(G.num, G.den), Ts);
}

StateSpace d2c(const StateSpace& sys, C2dMethod method, const C2dOptions& options) {
  check_model("d2c", sys, true);
  const double T = tustin_period("d2c", sys.Ts, method, options);
  switch (method) {
    case C2dMethod::ZOH:
      return inverse_zoh(sys);
    case C2dMethod::FOH:
      return inverse_foh(sys);
    case C2dMethod::Tustin:
      return inverse_tustin(sys, T);
    case C2dMethod::Impulse:
      return inverse_impulse_invariant(sys);
    case C2dMethod::Matched:
      break;
  }
  check_siso("d2c", sys);
  return tf2ss(inverse_matched(ss2tf(sys)));
}

TransferFunction d2c(const TransferFunction& G, C2dMethod method, const C2dOptions& options) {
  const StateSpace sys = detail::in_context("d2c", [&] { return tf2ss(G); });
  if (!sys.is_discrete()) throw ValueError("d2c: G must be discrete (Ts > 0; got Ts = " + num(G.Ts) + ")");
  if (method != C2dMethod::Matched) return ss2tf(d2c(sys, method, options));
  tustin_period("d2c", G.Ts, method, options);
  return inverse_matched(tf(G.num, G.den, G.Ts));
}

}  // namespace ctl
