// Servo systems (chapter 10): loop type and steady-state error (10-1)-(10-4), table 10-1, and the
// internal-model servo design (10-5)-(10-7). See servo.hpp for the contracts.
#include "ctl/servo.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "ctl/analysis.hpp"
#include "checks.hpp"
#include "ctl/errors.hpp"
#include "ctl/placement.hpp"
#include "ctl/polynomial.hpp"
#include "ctl/regulator.hpp"
#include "error_context.hpp"
#include "lapack_svd.hpp"
#include "number_text.hpp"

namespace ctl {
namespace {

using cd = std::complex<double>;

// Boundary of the stable region, as is_stable (analysis.hpp): Re p >= -1e-10·max(1, |p|) is not stable.
constexpr double kStableTol = 1e-10;
// Roots of r_d closer than this (relative to max(1, |p|)) are one repeated root.
constexpr double kClusterTol = 1e-6;
// A point p is a root of f when |f(p)| <= kRootTol·Σ|fᵢ||p|^i (the rounding scale of Horner's rule).
constexpr double kRootTol = 1e-9;
// Rosenbrock rank threshold of servo_augment, relative to σ₁.
constexpr double kZeroRankTol = 1e-10;

// Validates a polynomial argument: non-empty, finite and (unless may_be_zero) not all zero.
void checked_poly(const char* fn, const char* arg, const Eigen::VectorXd& p, bool may_be_zero) {
  check::nonempty(fn, arg, p);
  check::finite(fn, arg, p);
  if (!may_be_zero && (p.array() == 0.0).all())
    throw ValueError(std::string(fn) + ": " + arg + " must not be the zero polynomial");
}

// The loop validated and normalized as tf() does (den monic), with this function's name in messages.
TransferFunction checked_loop(const char* fn, const TransferFunction& L) {
  checked_poly(fn, "loop.num", L.num, true);
  checked_poly(fn, "loop.den", L.den, false);
  if (L.Ts != 0.0)
    throw ValueError(std::string(fn) + ": loop must be continuous (Ts = 0; got Ts = " + detail::num(L.Ts) +
                     "): the type counts poles at s = 0");
  return tf(L.num, L.den);
}

bool is_zero_poly(const Eigen::VectorXd& p) { return (p.array() == 0.0).all(); }

// Number of factors s of p: trailing coefficients with |p_k| <= kServoZeroTolerance·max|pᵢ|
// (the leading coefficient is never dropped). 0 for the zero polynomial.
int s_factors(const Eigen::VectorXd& p) {
  if (is_zero_poly(p)) return 0;
  const double tol = kServoZeroTolerance * p.cwiseAbs().maxCoeff();
  int k = 0;
  while (k < p.size() - 1 && std::abs(p(p.size() - 1 - k)) <= tol) ++k;
  return k;
}

// p / s^k (drops the k trailing coefficients).
Eigen::VectorXd drop_s(const Eigen::VectorXd& p, int k) { return p.head(p.size() - k); }

bool unstable(cd p) { return p.real() >= -kStableTol * std::max(1.0, std::abs(p)); }

// Distinct roots with multiplicities (clusters within kClusterTol·max(1, |p|), each its mean).
std::vector<RootCluster> cluster(const Eigen::VectorXcd& r) { return cluster_roots(r, kClusterTol); }

// Multiplicity (capped at `cap`) of p as a root of f: successive derivatives vanishing at p.
int multiplicity_at(Eigen::VectorXd f, cd p, int cap) {
  int j = 0;
  while (j < cap && !is_zero_poly(f)) {
    cd value = 0.0;
    double scale = 0.0;
    for (Eigen::Index i = 0; i < f.size(); ++i) {
      value = value * p + f(i);
      scale = scale * std::abs(p) + std::abs(f(i));
    }
    if (std::abs(value) > kRootTol * scale) break;
    ++j;
    f = polyder(f);
  }
  return j;
}

std::string root_text(cd p) {
  if (std::abs(p.imag()) <= 1e-12 * std::max(1.0, std::abs(p))) return detail::num(p.real());
  return detail::complex_str(p);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// 10-1: the type of the loop and the steady-state error (10-1)-(10-4), table 10-1

int system_type(const TransferFunction& loop_in) {
  const TransferFunction L = checked_loop("system_type", loop_in);
  if (is_zero_poly(L.num)) return 0;
  return std::max(0, s_factors(L.den) - s_factors(L.num));
}

double steady_state_error(const TransferFunction& loop_in, const Eigen::VectorXd& reference_num,
                          const Eigen::VectorXd& reference_den) {
  const char* fn = "steady_state_error";
  const TransferFunction L = checked_loop(fn, loop_in);
  checked_poly(fn, "reference_num", reference_num, true);
  checked_poly(fn, "reference_den", reference_den, false);
  const TransferFunction R = tf(reference_num, reference_den);
  if (!R.is_proper())
    throw ValueError(std::string(fn) + ": reference_num/reference_den must be proper (deg num <= deg den; got " +
                     std::to_string(degree(R.num)) + " > " + std::to_string(degree(R.den)) + ")");

  // Closed-loop characteristic polynomial d_L + n_L (the denominator of 1/(1 + L)).
  const Eigen::VectorXd& nL = L.num;
  const Eigen::VectorXd& dL = L.den;
  const Eigen::VectorXd cl_full = polyadd(dL, nL);
  if (degree(nL) == degree(dL)) {
    if (std::abs(cl_full(0)) <= 64.0 * std::numeric_limits<double>::epsilon() * (std::abs(dL(0)) + std::abs(nL(0))))
      throw ValueError(std::string(fn) + ": the loop is ill-posed: 1 + L(∞) = 0 (the leading terms of d_L + n_L cancel)");
  }
  const Eigen::VectorXd cl = trim_leading_zeros(cl_full);
  if (cl.size() > 1) {
    const Eigen::VectorXcd p = roots(cl);
    for (Eigen::Index i = 0; i < p.size(); ++i)
      if (unstable(p(i)))
        throw StructureError(std::string(fn) + ": the closed loop is not stable (1 + L(s) = 0 at s = " + root_text(p(i)) +
                             ", characteristic polynomial " + detail::polynomial_str(cl) +
                             "): the final value theorem (10-3) does not apply");
  }
  if (is_zero_poly(R.num)) return 0.0;

  // s·r_n·d_L / (r_d·cl): count and cancel the factors s, (10-3), (10-4).
  const int kn = 1 + s_factors(R.num) + s_factors(dL);
  const int kd = s_factors(R.den);
  const Eigen::VectorXd rn = drop_s(R.num, s_factors(R.num)), dn = drop_s(dL, s_factors(dL)),
                        rd = drop_s(R.den, kd);

  // The other reference modes: those with Re p >= 0 must be modes of the loop (10-7).
  bool grows = kn < kd;
  bool oscillates = false;
  cd oscillating_mode;
  if (rd.size() > 1)
    for (const RootCluster& c : cluster(roots(rd))) {
      if (!unstable(c.value)) continue;
      const int cancelled = multiplicity_at(dn, c.value, c.multiplicity) + multiplicity_at(rn, c.value, c.multiplicity);
      const int left = c.multiplicity - cancelled;
      if (left <= 0) continue;
      if (left > 1 || c.value.real() > kStableTol * std::max(1.0, std::abs(c.value))) {
        grows = true;
      } else {
        oscillates = true;
        oscillating_mode = c.value;
      }
    }
  if (grows) return std::numeric_limits<double>::infinity();
  if (oscillates)
    throw StructureError(std::string(fn) + ": the reference mode s = " + root_text(oscillating_mode) +
                         " is not a pole of the loop (the internal model principle (10-7)): e(t) keeps oscillating and "
                         "has no final value");
  if (kn > kd) return 0.0;
  return rn(rn.size() - 1) * dn(dn.size() - 1) / (rd(rd.size() - 1) * cl(cl.size() - 1));
}

// ---------------------------------------------------------------------------------------------
// 10-2: the internal model principle (10-5)-(10-7)

ServoPlant servo_augment(const StateSpace& plant, const Eigen::VectorXd& reference_den) {
  const char* fn = "servo_augment";
  check::square(fn, "plant.A", plant.A);
  const Eigen::Index n = plant.A.rows();
  check::rows(fn, "plant.B", plant.B, n);
  check::cols(fn, "plant.C", plant.C, n);
  if (plant.B.cols() == 0) throw DimensionError(std::string(fn) + ": plant.B must have at least one column (no input)");
  if (plant.C.rows() == 0) throw DimensionError(std::string(fn) + ": plant.C must have at least one row (no output)");
  const Eigen::Index m = plant.B.cols(), p = plant.C.rows();
  check::size(fn, "plant.D", plant.D, p, m);
  check::finite(fn, "plant.A", plant.A);
  check::finite(fn, "plant.B", plant.B);
  check::finite(fn, "plant.C", plant.C);
  check::finite(fn, "plant.D", plant.D);
  if (plant.Ts != 0.0)
    throw ValueError(std::string(fn) + ": plant must be continuous (Ts = 0; got Ts = " + detail::num(plant.Ts) + ")");

  check::nonempty(fn, "reference_den", reference_den);
  check::finite(fn, "reference_den", reference_den);
  if (reference_den(0) == 0.0)
    throw ValueError(std::string(fn) + ": reference_den must have a nonzero leading coefficient (got " +
                     detail::polynomial_str(reference_den) + " with leading 0)");
  if (reference_den.size() < 2)
    throw ValueError(std::string(fn) + ": reference_den must have degree >= 1 (a constant r(s) has no mode to follow)");
  const Eigen::VectorXd r = reference_den / reference_den(0);
  const Eigen::Index q = r.size() - 1;

  if (m < p)
    throw StructureError(std::string(fn) + ": the plant has " + std::to_string(m) + " input(s) for " + std::to_string(p) +
                         " outputs: p independent references need at least p inputs");

  // Zero condition of 10-2: no root λ of r(s) is a zero of the plant (rank [A - λI, B; C, D] = n + p).
  for (const RootCluster& c : cluster(roots(r))) {
    Eigen::MatrixXcd M(n + p, n + m);
    M.topLeftCorner(n, n) = plant.A.cast<cd>() - c.value * Eigen::MatrixXcd::Identity(n, n);
    M.topRightCorner(n, m) = plant.B.cast<cd>();
    M.bottomLeftCorner(p, n) = plant.C.cast<cd>();
    M.bottomRightCorner(p, m) = plant.D.cast<cd>();
    const Eigen::VectorXd sv = detail::singular_values(fn, M);
    if (sv(n + p - 1) <= kZeroRankTol * sv(0))
      throw StructureError(std::string(fn) + ": the plant has a zero (or an uncontrollable mode) at s = " + root_text(c.value) +
                           ", a root of r(s) = " + detail::polynomial_str(r) +
                           ": its numerator shares this root with the reference model (10-2), so the augmented pair "
                           "(A_a, B_a) is not controllable and y cannot follow this mode");
  }

  // Companion realization of 1/r(s), one copy per output.
  Eigen::MatrixXd Ar = Eigen::MatrixXd::Zero(q, q);
  if (q > 1) Ar.topRightCorner(q - 1, q - 1).setIdentity();
  Ar.row(q - 1) = -r.tail(q).reverse().transpose();
  Eigen::MatrixXd br = Eigen::MatrixXd::Zero(q, 1);
  br(q - 1, 0) = 1.0;
  const Eigen::Index nm = p * q;
  Eigen::MatrixXd Ma = Eigen::MatrixXd::Zero(nm, nm), Mb = Eigen::MatrixXd::Zero(nm, p);
  for (Eigen::Index i = 0; i < p; ++i) {
    Ma.block(i * q, i * q, q, q) = Ar;
    Mb.block(i * q, i, q, 1) = br;
  }

  ServoPlant out;
  out.plant = plant;
  out.reference_poly = r;
  out.plant_order = static_cast<int>(n);
  out.model_degree = static_cast<int>(q);
  out.model_order = static_cast<int>(nm);
  out.A_a = Eigen::MatrixXd::Zero(n + nm, n + nm);
  out.A_a.topLeftCorner(n, n) = plant.A;
  out.A_a.bottomLeftCorner(nm, n) = -Mb * plant.C;
  out.A_a.bottomRightCorner(nm, nm) = Ma;
  out.B_a.resize(n + nm, m);
  out.B_a << plant.B, -Mb * plant.D;
  out.B_r = Eigen::MatrixXd::Zero(n + nm, p);
  out.B_r.bottomRows(nm) = Mb;
  out.C_a = Eigen::MatrixXd::Zero(p, n + nm);
  out.C_a.leftCols(n) = plant.C;
  out.D_a = plant.D;

  if (!is_stabilizable(out.A_a, out.B_a))
    throw StructureError(std::string(fn) + ": the augmented pair (A_a, B_a) is not stabilizable: the plant has an unstable "
                         "mode that no input reaches (7-6)");
  return out;
}

namespace {

ServoDesign make_design(ServoPlant sp, const Eigen::MatrixXd& K) {
  ServoDesign d;
  const Eigen::Index n = sp.plant_order, nm = sp.model_order, p = sp.C_a.rows();
  d.K = K;
  d.Kx = K.leftCols(n);
  d.Kxi = K.rightCols(nm);
  const Eigen::MatrixXd Acl = sp.A_a - sp.B_a * K;
  const Eigen::MatrixXd Cy = sp.C_a - sp.D_a * K;
  Eigen::MatrixXd C(2 * p, n + nm), D(2 * p, p);
  C << Cy, -Cy;
  D << Eigen::MatrixXd::Zero(p, p), Eigen::MatrixXd::Identity(p, p);
  d.closed_loop = ss(Acl, sp.B_r, C, D);
  d.poles = pole(d.closed_loop);
  d.plant = std::move(sp);
  return d;
}

}  // namespace

ServoDesign servo_place(const StateSpace& plant, const Eigen::VectorXd& reference_den, const Eigen::VectorXcd& poles) {
  const char* fn = "servo_place";
  ServoPlant sp = servo_augment(plant, reference_den);
  const Eigen::Index N = sp.A_a.rows();
  if (poles.size() != N)
    throw DimensionError(std::string(fn) + ": poles must have n + pq = " + std::to_string(N) +
                         " entries (plant and internal-model states; got " + std::to_string(poles.size()) + ")");
  check::finite_complex(fn, "poles", poles);
  if (!is_controllable(sp.A_a, sp.B_a))
    throw StructureError(std::string(fn) + ": the augmented pair (A_a, B_a) is stabilizable but not controllable (rank " +
                         std::to_string(controllable_rank(sp.A_a, sp.B_a)) + " < " + std::to_string(N) +
                         "): its uncontrollable plant modes cannot be placed");
  const Eigen::MatrixXd K = detail::in_context(fn, [&] { return place(sp.A_a, sp.B_a, poles); });
  return make_design(std::move(sp), K);
}

ServoDesign servo_lqr(const StateSpace& plant, const Eigen::VectorXd& reference_den, const Eigen::MatrixXd& Q,
                      const Eigen::MatrixXd& R) {
  const char* fn = "servo_lqr";
  ServoPlant sp = servo_augment(plant, reference_den);
  const Eigen::Index N = sp.A_a.rows(), m = sp.B_a.cols();
  check::size(fn, "Q (weight on z = (x, ξ))", Q, N, N);
  check::size(fn, "R", R, m, m);
  const LqrResult res = detail::in_context(fn, [&] { return lqr(sp.A_a, sp.B_a, Q, R); });
  return make_design(std::move(sp), res.K);
}

}  // namespace ctl
