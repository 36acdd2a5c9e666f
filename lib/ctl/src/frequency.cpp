#include "ctl/frequency.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "checks.hpp"
#include "ctl/errors.hpp"
#include "ctl/polynomial.hpp"

namespace ctl {

namespace {

using cd = std::complex<double>;
using cld = std::complex<long double>;
constexpr double kPi = 3.14159265358979323846;
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Checks the parts of a transfer function every function here relies on and returns it with
/// the exact leading zeros of num and den removed.
TransferFunction checked(const char* function, const char* argument, const TransferFunction& G) {
  check::transfer_function(function, argument, G);
  return TransferFunction{trim_leading_zeros(G.num), trim_leading_zeros(G.den), G.Ts};
}

void check_frequencies(const char* function, const Eigen::VectorXd& w) {
  check::finite(function, "w", w);
}

/// p(s) and p'(s) by Horner's rule in extended precision (the discrete loops evaluate near z = 1,
/// where the sum of the coefficients cancels).
struct PolyValue {
  cld value, derivative;
};
PolyValue horner(const Eigen::VectorXd& p, cld s) {
  cld v = 0.0L, d = 0.0L;
  for (Eigen::Index k = 0; k < p.size(); ++k) {
    d = d * s + v;
    v = v * s + static_cast<long double>(p(k));
  }
  return {v, d};
}

/// The point on the stability boundary at frequency ω: jω, or e^{jωTs} for discrete G.
cld boundary_point(double w, double Ts) {
  if (Ts == 0.0) return cld(0.0L, w);
  const long double theta = static_cast<long double>(w) * Ts;
  return cld(std::cos(theta), std::sin(theta));
}

/// ds/dω along the boundary: j, or jTs·e^{jωTs}.
cld boundary_slope(double w, double Ts) {
  if (Ts == 0.0) return cld(0.0L, 1.0L);
  return cld(0.0L, static_cast<long double>(Ts)) * boundary_point(w, Ts);
}

cd eval_tf(const TransferFunction& G, double w) {
  const cld s = boundary_point(w, G.Ts);
  const cld n = horner(G.num, s).value;
  const cld d = horner(G.den, s).value;
  if (d == 0.0L) return n == 0.0L ? cd(kNaN, kNaN) : cd(kInf, 0.0);
  const cld r = n / d;
  return cd(static_cast<double>(r.real()), static_cast<double>(r.imag()));
}

/// Coefficients of p(-s).
Eigen::VectorXd mirror(const Eigen::VectorXd& p) {
  Eigen::VectorXd q = p;
  const Eigen::Index n = p.size() - 1;
  for (Eigen::Index k = 0; k < p.size(); ++k)
    if ((n - k) % 2 == 1) q(k) = -q(k);
  return q;
}

/// From a polynomial c(s) (descending) keeps the powers s^(2i+parity) and returns the polynomial
/// in x = ω² with coefficients (-1)^i c_(2i+parity): for parity 0 this is c(jω) (c even), for
/// parity 1 it is Im c(jω)/ω. Coefficients below the rounding level of the products that formed
/// them (scale: the same products on |coefficients|) are set to zero, so that a leading or
/// trailing coefficient that cancels exactly in theory does not create a spurious root.
Eigen::VectorXd in_omega_squared(const Eigen::VectorXd& c, const Eigen::VectorXd& scale, int parity) {
  const Eigen::Index n = c.size() - 1;  // degree in s
  if (n < parity) return Eigen::VectorXd::Zero(1);
  const Eigen::Index m = (n - parity) / 2;  // degree in x
  Eigen::VectorXd q(m + 1);
  const double noise = 32.0 * kEps * static_cast<double>(n + 1);
  for (Eigen::Index i = 0; i <= m; ++i) {
    const Eigen::Index power = 2 * i + parity;
    const double v = c(n - power), sc = scale(n - power);
    q(m - i) = (std::abs(v) <= noise * sc) ? 0.0 : ((i % 2 == 0) ? v : -v);
  }
  return q;
}

/// Positive real roots x of q (x = ω²), loosely filtered: the caller refines and verifies each.
std::vector<double> positive_real_roots(const Eigen::VectorXd& q_in) {
  std::vector<double> out;
  const Eigen::VectorXd q = trim_leading_zeros(q_in);
  if (q.size() < 2) return out;  // constant (or identically zero): no isolated roots
  const Eigen::VectorXcd r = roots(q);
  for (Eigen::Index k = 0; k < r.size(); ++k) {
    const double re = r(k).real(), im = r(k).imag();
    if (re > 0.0 && std::abs(im) <= 1e-4 * std::abs(r(k))) out.push_back(re);
  }
  return out;
}

/// (1 - w)^n p((1 + w)/(1 - w)): the bilinear image of p(z), n >= deg p.
Eigen::VectorXd bilinear(const Eigen::VectorXd& p, Eigen::Index n) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(n + 1);
  const Eigen::Index deg = p.size() - 1;
  const Eigen::Vector2d plus(1.0, 1.0), minus(-1.0, 1.0);  // 1 + w and 1 - w, descending
  for (Eigen::Index k = 0; k <= deg; ++k) {
    const Eigen::Index power = deg - k;  // coefficient p(k) multiplies z^power
    Eigen::VectorXd term = Eigen::VectorXd::Constant(1, p(k));
    for (Eigen::Index i = 0; i < power; ++i) term = conv(term, plus);
    for (Eigen::Index i = power; i < n; ++i) term = conv(term, minus);
    out.tail(term.size()) += term;
  }
  return out;
}

/// d/dω log L(s(ω)) = (N'/N - D'/D)·ds/dω; its real part is d log|L|/dω, its imaginary part
/// d∠L/dω.
struct LoopValue {
  cld L, dlog;
  bool finite;
};
LoopValue loop_value(const TransferFunction& L, double w) {
  const cld s = boundary_point(w, L.Ts);
  const PolyValue n = horner(L.num, s), d = horner(L.den, s);
  if (n.value == 0.0L || d.value == 0.0L) return {cld(0.0L), cld(0.0L), false};
  const cld dlog = (n.derivative / n.value - d.derivative / d.value) * boundary_slope(w, L.Ts);
  return {n.value / d.value, dlog, true};
}

/// Newton's method on e(ω) (log|L| for gain crossovers, ∠(-L) for phase crossovers) from the
/// root-finding estimate; keeps ω inside (0, wmax). Returns NaN when the iteration fails.
template <class Residual>
double newton(const TransferFunction& L, double w, double wmax, Residual residual) {
  for (int it = 0; it < 60; ++it) {
    const LoopValue v = loop_value(L, w);
    if (!v.finite) return kNaN;
    double e = 0.0, de = 0.0;
    residual(v, e, de);
    if (de == 0.0 || !std::isfinite(de)) return w;
    double step = e / de;
    if (w - step <= 0.0) step = 0.5 * w;
    if (w - step >= wmax) step = 0.5 * (w - wmax);
    w -= step;
    if (std::abs(step) <= 4.0 * kEps * w) break;
  }
  return w;
}

void gain_residual(const LoopValue& v, double& e, double& de) {
  e = static_cast<double>(std::log(std::abs(v.L)));
  de = static_cast<double>(v.dlog.real());
}

void phase_residual(const LoopValue& v, double& e, double& de) {
  e = static_cast<double>(std::arg(-v.L));
  de = static_cast<double>(v.dlog.imag());
}

std::vector<double> sorted_unique(std::vector<double> w) {
  std::sort(w.begin(), w.end());
  std::vector<double> out;
  for (double x : w)
    if (out.empty() || x - out.back() > 1e-8 * std::max(x, 1e-300)) out.push_back(x);
  return out;
}

Eigen::VectorXd to_vector(const std::vector<double>& v) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  for (std::size_t k = 0; k < v.size(); ++k) out(static_cast<Eigen::Index>(k)) = v[k];
  return out;
}

/// L's numerator and denominator as polynomials whose imaginary axis is L's stability boundary:
/// L's own (continuous), or their images under the bilinear map z = (1 + w)/(1 - w) (discrete),
/// which sends w = jν onto z = e^{jθ}, θ = 2·atan ν; omega() maps a root x = ν² back to ω.
struct AxisForm {
  Eigen::VectorXd num, den;
  double Ts;
  double omega(double x) const { return Ts == 0.0 ? std::sqrt(x) : 2.0 * std::atan(std::sqrt(x)) / Ts; }
  /// The largest frequency of the boundary: ∞, or the Nyquist frequency π/Ts.
  double wmax() const { return Ts == 0.0 ? kInf : kPi / Ts; }
};
AxisForm axis_form(const TransferFunction& L) {
  if (L.Ts == 0.0) return {L.num, L.den, 0.0};
  const Eigen::Index n = std::max(L.num.size(), L.den.size()) - 1;
  return {bilinear(L.num, n), bilinear(L.den, n), L.Ts};
}

/// |p(jν)|² as a polynomial in x = ν² (rounding-level coefficients set to zero).
Eigen::VectorXd squared_modulus(const Eigen::VectorXd& p) {
  const Eigen::VectorXd a = p.cwiseAbs();
  return in_omega_squared(conv(p, mirror(p)), conv(a, a), 0);
}

/// Phase margin of a gain crossover, MATLAB's range: 180° + ∠L wrapped into (-180°, 180°].
double phase_margin_deg(cd L) {
  double pm = 180.0 + std::arg(L) * 180.0 / kPi;  // arg in (-180°, 180°] → pm in (0°, 360°]
  if (pm > 180.0) pm -= 360.0;
  return pm;
}

/// Coefficients of p(1 + u) (descending in u): Taylor shift by repeated synthetic division.
Eigen::VectorXd taylor_shift_at_one(const Eigen::VectorXd& p) {
  Eigen::VectorXd a = p;
  const Eigen::Index n = p.size() - 1;
  for (Eigen::Index k = 0; k < n; ++k)
    for (Eigen::Index i = 1; i <= n - k; ++i) a(i) += a(i - 1);
  return a;
}

/// What the continuous phase of one polynomial factor needs: p(s) = c·(s - s₀)^k·∏(1 - s/rᵢ)
/// with s₀ = 0 (continuous) or c·(z - 1)^k·∏(z - rᵢ)/(1 - rᵢ) (discrete), c the lowest-order
/// nonzero coefficient about s₀.
struct PhaseFactors {
  int k = 0;
  double c = 0.0;
  Eigen::VectorXcd r;
};
PhaseFactors phase_factors(const Eigen::VectorXd& p, double Ts) {
  PhaseFactors f;
  Eigen::VectorXd q = p;
  if (Ts == 0.0) {
    // Exact trailing zeros are roots at s = 0.
    Eigen::Index last = q.size() - 1;
    while (last > 0 && q(last) == 0.0) --last;
    f.k = static_cast<int>(q.size() - 1 - last);
    q = q.head(last + 1).eval();
    f.c = q(q.size() - 1);
  } else {
    // Roots at z = 1 (to rounding): leading zeros of the Taylor coefficients about 1.
    const Eigen::VectorXd t = taylor_shift_at_one(q);
    const double tol = 1e-10 * q.cwiseAbs().sum();
    Eigen::Index last = t.size() - 1;
    while (last > 0 && std::abs(t(last)) <= tol) --last;
    f.k = static_cast<int>(t.size() - 1 - last);
    f.c = t(last);
    for (int i = 0; i < f.k; ++i) q = deconv(q, Eigen::Vector2d(1.0, -1.0)).quotient;
  }
  if (q.size() > 1) f.r = roots(q);
  return f;
}

/// Phase (degrees) of one factor, continuous in ω >= 0 from its value 0 at ω = 0. Continuous:
/// Arg(1 - jω/r) never crosses the branch cut (the ray from 1 meets the negative axis only for
/// r on the positive imaginary axis, where the phase jumps anyway). Discrete: for |r| > 1 the
/// circle is seen from r within less than 180°, so the principal value is continuous; for
/// |r| <= 1 the phase increases monotonically with θ, so it lies in [0°, 360°) for θ <= π.
double factor_phase_deg(cd r, double w, double Ts) {
  if (Ts == 0.0) return std::arg(1.0 - cd(0.0, w) / r) * 180.0 / kPi;
  const cd z = std::polar(1.0, w * Ts);
  double a = std::arg((z - r) / (1.0 - r)) * 180.0 / kPi;
  if (std::abs(r) <= 1.0 && a < 0.0) a += 360.0;
  return a;
}

double factors_phase_deg(const PhaseFactors& f, double w, double Ts) {
  double phi = 0.0;
  for (Eigen::Index i = 0; i < f.r.size(); ++i) phi += factor_phase_deg(f.r(i), w, Ts);
  // (z - 1) on the unit circle: 2 sin(θ/2)·e^{j(θ/2 + 90°)}; s = jω: 90°.
  phi += f.k * (Ts == 0.0 ? 90.0 : 90.0 + 0.5 * w * Ts * 180.0 / kPi);
  return phi;
}

}  // namespace

Eigen::VectorXcd freqresp(const TransferFunction& G_in, const Eigen::VectorXd& w) {
  const TransferFunction G = checked("freqresp", "G", G_in);
  check_frequencies("freqresp", w);
  Eigen::VectorXcd out(w.size());
  for (Eigen::Index k = 0; k < w.size(); ++k) out(k) = eval_tf(G, w(k));
  return out;
}

Eigen::VectorXd logspace(double lo, double hi, int n) {
  if (!std::isfinite(lo) || !std::isfinite(hi))
    throw ValueError("logspace: lo and hi must be finite (got " + std::to_string(lo) + ", " + std::to_string(hi) + ")");
  if (n < 1) throw ValueError("logspace: n must be >= 1 (got " + std::to_string(n) + ")");
  Eigen::VectorXd w(n);
  if (n == 1) {
    w(0) = std::pow(10.0, hi);
    return w;
  }
  for (int k = 0; k < n; ++k) w(k) = std::pow(10.0, lo + (hi - lo) * k / (n - 1));
  return w;
}

BodeData bode(const TransferFunction& G_in, const Eigen::VectorXd& w_in) {
  const TransferFunction G = checked("bode", "G", G_in);
  check_frequencies("bode", w_in);
  const double Ts = G.Ts;
  const bool zero_gain = (G.num.array() == 0.0).all();
  PhaseFactors zf, pf = phase_factors(G.den, Ts);
  if (!zero_gain) zf = phase_factors(G.num, Ts);

  Eigen::VectorXd w = w_in;
  if (w.size() == 0) {
    // Grid: the decades of the (continuous-equivalent) pole and zero frequencies, ±2 decades.
    double wmin = kInf, wmax = 0.0;
    auto visit = [&](const Eigen::VectorXcd& r) {
      for (Eigen::Index i = 0; i < r.size(); ++i) {
        const double f = (Ts == 0.0) ? std::abs(r(i)) : (r(i) == 0.0 ? 0.0 : std::abs(std::log(r(i))) / Ts);
        if (f > 0.0 && std::isfinite(f)) {
          wmin = std::min(wmin, f);
          wmax = std::max(wmax, f);
        }
      }
    };
    visit(zf.r);
    visit(pf.r);
    double lo = -2.0, hi = 2.0;
    if (wmax > 0.0) {
      lo = std::floor(std::log10(wmin)) - 2.0;
      hi = std::ceil(std::log10(wmax)) + 2.0;
    }
    if (Ts > 0.0) {
      hi = std::min(hi, std::log10(kPi / Ts));
      lo = std::min(lo, hi - 2.0);
    }
    const int n = static_cast<int>(std::lround(50.0 * (hi - lo))) + 1;
    w = logspace(lo, hi, n);
  }
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    if (w(k) < 0.0)
      throw ValueError("bode: w must be >= 0 (got w(" + std::to_string(k) + ") = " + std::to_string(w(k)) + ")");
    if (Ts > 0.0 && w(k) > kPi / Ts * (1.0 + 1e-12))
      throw ValueError("bode: w must not exceed the Nyquist frequency pi/Ts = " + std::to_string(kPi / Ts) +
                       " (got " + std::to_string(w(k)) + ")");
  }

  // Low-frequency branch (MATLAB): G ≈ (b_k/a_m)(s - s₀)^(k-m) as s → s₀ (s₀ = 0, or z = 1),
  // so the phase starts at (k - m)·90°, minus 180° when b_k/a_m < 0 (1/(s-1) starts at -180°).
  const double phi0 = zero_gain ? 0.0 : (zf.c / pf.c < 0.0 ? -180.0 : 0.0);

  BodeData b;
  b.w = w;
  b.mag_db.resize(w.size());
  b.phase_deg.resize(w.size());
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    const cd g = eval_tf(G, w(k));
    b.mag_db(k) = 20.0 * std::log10(std::abs(g));
    if (zero_gain) {
      b.phase_deg(k) = 0.0;
      continue;
    }
    // The per-factor phases sum to a phase continuous in ω from the low-frequency branch;
    // the accurate value is the principal arg of G(jω) moved to the nearest such branch.
    const double guide = phi0 + factors_phase_deg(zf, w(k), Ts) - factors_phase_deg(pf, w(k), Ts);
    if (!std::isfinite(g.real()) || !std::isfinite(g.imag()) || g == 0.0) {
      b.phase_deg(k) = guide;
      continue;
    }
    const double principal = std::arg(g) * 180.0 / kPi;
    b.phase_deg(k) = principal + 360.0 * std::round((guide - principal) / 360.0);
  }
  return b;
}

double Margins::gm_db() const { return 20.0 * std::log10(gm); }

namespace {

/// The local minima of |R(jω)| (R = 1 + L) on a logarithmic grid of 20 points a decade over the
/// decades of the roots of the axis form's polynomials (their frequencies ω), widened by 2 decades
/// each way and cut at the Nyquist frequency.
std::vector<double> grid_minima(const TransferFunction& R, const AxisForm& axis) {
  double lo = kInf, hi = 0.0;
  for (const Eigen::VectorXd* p : {&axis.num, &axis.den}) {
    const Eigen::VectorXd q = trim_leading_zeros(*p);
    if (q.size() < 2) continue;
    const Eigen::VectorXcd r = roots(q);
    for (Eigen::Index k = 0; k < r.size(); ++k) {
      const double nu = std::abs(r(k));
      if (nu > 0.0 && std::isfinite(nu)) {
        const double w = axis.omega(nu * nu);
        lo = std::min(lo, w);
        hi = std::max(hi, w);
      }
    }
  }
  if (!(hi > 0.0)) return {};
  const double top = std::min(std::log10(hi) + 2.0, std::log10(axis.wmax()));
  const double bottom = std::min(std::log10(lo) - 2.0, top - 1.0);
  const Eigen::VectorXd w = logspace(bottom, top, static_cast<int>(20.0 * (top - bottom)) + 2);
  Eigen::VectorXd d(w.size());
  for (Eigen::Index k = 0; k < w.size(); ++k) d(k) = std::abs(eval_tf(R, w(k)));
  std::vector<double> minima;
  for (Eigen::Index k = 1; k + 1 < w.size(); ++k)
    if (d(k) <= d(k - 1) && d(k) <= d(k + 1)) minima.push_back(w(k));
  return minima;
}

/// The smallest |1 + L| on the boundary and where it is attained (see allmargin's comment).
struct StabilityMargin {
  double sm, wms;
};
StabilityMargin stability_margin(const TransferFunction& L, const AxisForm& axis) {
  const TransferFunction return_difference{polyadd(L.den, L.num), L.den, L.Ts};  // 1 + L
  StabilityMargin best{kInf, kNaN};
  auto consider = [&](double w, double distance) {
    if (std::isfinite(distance) && distance < best.sm) best = {distance, w};
  };
  // The ends: ω = 0 where L(0) is finite; ω → ∞ (the limit 1 + L(∞)) or z = -1.
  consider(0.0, std::abs(eval_tf(return_difference, 0.0)));
  if (L.Ts == 0.0) {
    const double l_inf = L.num.size() == L.den.size() ? L.num(0) / L.den(0) : 0.0;
    consider(kInf, std::abs(1.0 + l_inf));
  } else {
    consider(axis.wmax(), std::abs(eval_tf(return_difference, axis.wmax())));
  }
  // Stationary points of P/Q = |D + N|²/|D|² in x = ω²: the roots of P'Q - PQ'. For high orders
  // these roots lose their accuracy (the coefficients span many decades), so the local minima of
  // |1 + L| on a logarithmic grid (20 points a decade over the decades of the poles and zeros of
  // the axis form, ±2 decades) are starting points as well.
  const Eigen::VectorXd P = squared_modulus(polyadd(axis.den, axis.num)), Q = squared_modulus(axis.den);
  const Eigen::VectorXd stationary = polyadd(conv(polyder(P), Q), -conv(P, polyder(Q)));
  std::vector<double> starts = grid_minima(return_difference, axis);
  for (double x : positive_real_roots(stationary)) starts.push_back(axis.omega(x));
  for (double start : starts) {
    double w = start;
    if (!(w < axis.wmax())) continue;
    // Secant steps on d log|1 + L|/dω from the root-finding estimate (kept only if no worse).
    auto slope = [&](double v) { return static_cast<double>(loop_value(return_difference, v).dlog.real()); };
    double w0 = w * (1.0 - 1e-6), g0 = slope(w0), g1 = slope(w);
    for (int it = 0; it < 30 && std::isfinite(g1) && g1 != g0; ++it) {
      const double next = w - g1 * (w - w0) / (g1 - g0);
      if (!(next > 0.0 && next < axis.wmax())) break;
      w0 = w;
      g0 = g1;
      w = next;
      g1 = slope(w);
      if (std::abs(w - w0) <= 4.0 * kEps * w) break;
    }
    const double refined = std::abs(eval_tf(return_difference, w));
    const double estimate = std::abs(eval_tf(return_difference, start));
    if (refined <= estimate) {
      consider(w, refined);
    } else {
      consider(start, estimate);
    }
  }
  return best;
}

AllMargins all_margins(const char* function, const TransferFunction& L_in) {
  const TransferFunction L = checked(function, "L", L_in);
  if (L.num.size() > L.den.size())
    throw ValueError(std::string(function) + ": L must be proper (deg num = " + std::to_string(L.num.size() - 1) +
                     " > deg den = " + std::to_string(L.den.size() - 1) + ")");
  const double Ts = L.Ts;
  // Root finding on the imaginary axis (continuous) or its bilinear image (discrete).
  const AxisForm axis = axis_form(L);
  const double wmax = axis.wmax();
  const Eigen::VectorXd &N = axis.num, &D = axis.den;
  auto to_omega = [&](double x) { return axis.omega(x); };
  const Eigen::VectorXd Na = N.cwiseAbs(), Da = D.cwiseAbs();

  // Gain crossovers: |N(jν)|² - |D(jν)|² = [N(s)N(-s) - D(s)D(-s)] at s = jν, even in ν.
  const Eigen::VectorXd gain_poly = polyadd(conv(N, mirror(N)), -conv(D, mirror(D)));
  const Eigen::VectorXd gain_scale = polyadd(conv(Na, Na), conv(Da, Da));
  std::vector<double> wc;
  for (double x : positive_real_roots(in_omega_squared(gain_poly, gain_scale, 0))) {
    const double w = newton(L, to_omega(x), wmax, gain_residual);
    if (!std::isfinite(w) || w <= 0.0 || w >= wmax) continue;
    const LoopValue v = loop_value(L, w);
    if (v.finite && std::abs(std::log(std::abs(v.L))) <= 1e-9L) wc.push_back(w);
  }

  // Phase crossovers: Im N(jν)·conj D(jν) = Im [N(s)D(-s)]_(s=jν) = ν·R(ν²), with Re L < 0.
  const Eigen::VectorXd cross = conv(N, mirror(D));
  const Eigen::VectorXd cross_scale = conv(Na, Da);
  std::vector<double> wp;
  for (double x : positive_real_roots(in_omega_squared(cross, cross_scale, 1))) {
    const double w0 = to_omega(x);
    const LoopValue v0 = loop_value(L, w0);
    if (!v0.finite || v0.L.real() >= 0.0L) continue;  // a crossing of the positive real axis
    const double w = newton(L, w0, wmax, phase_residual);
    if (!std::isfinite(w) || w <= 0.0 || w >= wmax) continue;
    const LoopValue v = loop_value(L, w);
    if (v.finite && v.L.real() < 0.0L && std::abs(v.L.imag()) <= 1e-9L * std::abs(v.L)) wp.push_back(w);
  }
  // The ends of the axis, where L is real: ω = 0 (s = 0 or z = 1) and, discrete, the Nyquist
  // frequency (z = -1); crossovers when L is finite and negative there.
  auto real_end = [&](double w, long double s) {
    const long double d = horner(L.den, s).value.real(), n = horner(L.num, s).value.real();
    if (d != 0.0L && n / d < 0.0L) wp.push_back(w);
  };
  real_end(0.0, Ts == 0.0 ? 0.0L : 1.0L);
  if (Ts > 0.0) real_end(wmax, -1.0L);

  AllMargins m;
  const StabilityMargin sm = stability_margin(L, axis);
  m.sm = sm.sm;
  m.wms = sm.wms;
  wc = sorted_unique(wc);
  wp = sorted_unique(wp);
  m.pm_frequencies = to_vector(wc);
  m.phase_margins.resize(m.pm_frequencies.size());
  for (Eigen::Index k = 0; k < m.pm_frequencies.size(); ++k)
    m.phase_margins(k) = phase_margin_deg(eval_tf(L, m.pm_frequencies(k)));
  m.gm_frequencies = to_vector(wp);
  m.gain_margins.resize(m.gm_frequencies.size());
  for (Eigen::Index k = 0; k < m.gm_frequencies.size(); ++k)
    m.gain_margins(k) = 1.0 / std::abs(eval_tf(L, m.gm_frequencies(k)));

  // Closed loop 1/(1 + L): poles are the roots of D + N (leading coefficient cleaned of
  // cancellation noise).
  Eigen::VectorXd cl = polyadd(L.den, L.num);
  const Eigen::VectorXd cl_scale = polyadd(L.den.cwiseAbs(), L.num.cwiseAbs());
  for (Eigen::Index k = 0; k < cl.size(); ++k)
    if (std::abs(cl(k)) <= 4.0 * kEps * cl_scale(k)) cl(k) = 0.0;
  cl = trim_leading_zeros(cl);
  if (cl.size() == 1 && cl(0) == 0.0) {
    m.stable = false;  // L = -1: the loop is algebraic and singular
  } else {
    const Eigen::VectorXcd p = roots(cl);
    m.stable = true;
    for (Eigen::Index k = 0; k < p.size(); ++k)
      if (Ts == 0.0 ? !(p(k).real() < 0.0) : !(std::abs(p(k)) < 1.0)) m.stable = false;
  }
  return m;
}

}  // namespace

AllMargins allmargin(const TransferFunction& L) { return all_margins("allmargin", L); }

namespace {

/// MATLAB's choice among all crossovers: the gain margin closest to 0 dB, the phase margin
/// closest to 0° (the first on ties); the stability margin as it is.
Margins select_margins(const AllMargins& a) {
  Margins m{kInf, kInf, kNaN, kNaN};
  double best = kInf;
  for (Eigen::Index k = 0; k < a.gain_margins.size(); ++k) {
    const double d = std::abs(std::log(a.gain_margins(k)));
    if (d < best) {
      best = d;
      m.gm = a.gain_margins(k);
      m.wcg = a.gm_frequencies(k);
    }
  }
  best = kInf;
  for (Eigen::Index k = 0; k < a.phase_margins.size(); ++k) {
    if (std::abs(a.phase_margins(k)) < best) {
      best = std::abs(a.phase_margins(k));
      m.pm = a.phase_margins(k);
      m.wcp = a.pm_frequencies(k);
    }
  }
  m.sm = a.sm;
  m.wms = a.wms;
  return m;
}

void check_response_data(const Eigen::VectorXd& mag, const Eigen::VectorXd& phase, const Eigen::VectorXd& w) {
  const char* f = "margin";
  if (mag.size() != w.size() || phase.size() != w.size())
    throw DimensionError(std::string(f) + ": mag, phase and w must have the same length (got " +
                         std::to_string(mag.size()) + ", " + std::to_string(phase.size()) + ", " +
                         std::to_string(w.size()) + ")");
  if (w.size() < 2)
    throw DimensionError(std::string(f) + ": w must have at least 2 frequencies (got " + std::to_string(w.size()) + ")");
  check::finite(f, "mag", mag);
  check::finite(f, "phase", phase);
  check::finite(f, "w", w);
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    if (!(mag(k) > 0.0))
      throw ValueError(std::string(f) + ": mag must be > 0 (absolute gain; got mag(" + std::to_string(k) +
                       ") = " + std::to_string(mag(k)) + ")");
    if (w(k) < 0.0)
      throw ValueError(std::string(f) + ": w must be >= 0 (got w(" + std::to_string(k) + ") = " + std::to_string(w(k)) + ")");
    if (k > 0 && !(w(k) > w(k - 1)))
      throw ValueError(std::string(f) + ": w must be strictly increasing (w(" + std::to_string(k) + ") = " +
                       std::to_string(w(k)) + " after " + std::to_string(w(k - 1)) + ")");
  }
}

/// The frequency at the fraction t of the interval [a, b]: linear in log ω, or in ω when a = 0.
double interpolated_frequency(double a, double b, double t) {
  if (a == 0.0) return t * b;
  return std::exp(std::log(a) + t * (std::log(b) - std::log(a)));
}

}  // namespace

Margins margin(const TransferFunction& L) { return select_margins(all_margins("margin", L)); }

Margins margin(const Eigen::VectorXd& mag, const Eigen::VectorXd& phase, const Eigen::VectorXd& w) {
  check_response_data(mag, phase, w);
  const Eigen::VectorXd g = mag.array().log().matrix();
  std::vector<double> wc, pm, wp, gm;
  auto gain_crossover = [&](Eigen::Index k, double t) {
    wc.push_back(interpolated_frequency(w(k), w(k + 1), t));
    double margin_deg = 180.0 + phase(k) + t * (phase(k + 1) - phase(k));
    margin_deg -= 360.0 * std::ceil((margin_deg - 180.0) / 360.0);  // into (-180°, 180°]
    pm.push_back(margin_deg);
  };
  auto phase_crossover = [&](Eigen::Index k, double t) {
    wp.push_back(interpolated_frequency(w(k), w(k + 1), t));
    gm.push_back(std::exp(-(g(k) + t * (g(k + 1) - g(k)))));
  };
  const Eigen::Index last = w.size() - 1;
  for (Eigen::Index k = 0; k < last; ++k) {
    // A crossing at sample k counts there (t = 0); inside the interval only strictly between.
    if (g(k) == 0.0) gain_crossover(k, 0.0);
    if (g(k) * g(k + 1) < 0.0) gain_crossover(k, g(k) / (g(k) - g(k + 1)));
    const double lo = std::min(phase(k), phase(k + 1)), hi = std::max(phase(k), phase(k + 1));
    for (double c = -180.0 + 360.0 * std::ceil((lo + 180.0) / 360.0); c <= hi; c += 360.0) {
      if (c == phase(k)) {
        phase_crossover(k, 0.0);
      } else if (c != phase(k + 1)) {
        phase_crossover(k, (c - phase(k)) / (phase(k + 1) - phase(k)));
      }
    }
  }
  // The last sample, as a crossing at the end of the last interval.
  if (g(last) == 0.0) gain_crossover(last - 1, 1.0);
  if (std::remainder(phase(last) + 180.0, 360.0) == 0.0) phase_crossover(last - 1, 1.0);

  AllMargins a;
  a.pm_frequencies = to_vector(wc);
  a.phase_margins = to_vector(pm);
  a.gm_frequencies = to_vector(wp);
  a.gain_margins = to_vector(gm);
  a.sm = kInf;
  for (Eigen::Index k = 0; k <= last; ++k) {
    const double distance = std::abs(1.0 + std::polar(mag(k), phase(k) * kPi / 180.0));
    if (distance < a.sm) {
      a.sm = distance;
      a.wms = w(k);
    }
  }
  return select_margins(a);
}

double bandwidth(const TransferFunction& G_in, double dbdrop) {
  const TransferFunction G = checked("bandwidth", "G", G_in);
  if (!std::isfinite(dbdrop) || !(dbdrop < 0.0))
    throw ValueError("bandwidth: dbdrop must be a negative number of dB (got " + std::to_string(dbdrop) + ")");
  if (G.num.size() > G.den.size())
    throw ValueError("bandwidth: G must be proper (deg num = " + std::to_string(G.num.size() - 1) +
                     " > deg den = " + std::to_string(G.den.size() - 1) + ")");
  const double dc = dcgain(G);
  if (!std::isfinite(dc)) return kNaN;
  if (dc == 0.0) return kInf;
  const double level = std::pow(10.0, dbdrop / 20.0) * std::abs(dc);
  const AxisForm axis = axis_form(G);
  const Eigen::VectorXd crossing =
      polyadd(squared_modulus(axis.num), -level * level * squared_modulus(axis.den));
  const auto residual = [level](const LoopValue& v, double& e, double& de) {
    e = static_cast<double>(std::log(std::abs(v.L))) - std::log(level);
    de = static_cast<double>(v.dlog.real());
  };
  double first = kInf;
  for (double x : positive_real_roots(crossing)) {
    const double w = newton(G, axis.omega(x), axis.wmax(), residual);
    if (!(w > 0.0 && w < axis.wmax())) continue;
    const LoopValue v = loop_value(G, w);
    // A crossing downwards, not a touch: |G| = level to rounding, and falling.
    if (v.finite && std::abs(std::log(std::abs(v.L)) - std::log(level)) <= 1e-9L && v.dlog.real() < 0.0L)
      first = std::min(first, w);
  }
  return first;
}

double bandwidth(const StateSpace& sys, double dbdrop) {
  check::model("bandwidth", sys);
  if (sys.inputs() != 1 || sys.outputs() != 1)
    throw DimensionError("bandwidth: sys must have one input and one output (got " + std::to_string(sys.outputs()) +
                         " outputs, " + std::to_string(sys.inputs()) + " inputs)");
  return bandwidth(ss2tf(sys), dbdrop);
}

}  // namespace ctl
