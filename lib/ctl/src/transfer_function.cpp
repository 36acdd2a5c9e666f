#include "ctl/transfer_function.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <string>

#include "checks.hpp"
#include "ctl/errors.hpp"
#include "ctl/linalg.hpp"
#include "ctl/polynomial.hpp"

namespace ctl {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

std::string num_str(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

// Validates and normalizes (num, den): exact leading zeros dropped, den monic (3-8).
TransferFunction normalize(const std::string& fn, const std::string& num_name, const std::string& den_name,
                           const Eigen::VectorXd& num, const Eigen::VectorXd& den, double Ts) {
  check::nonempty(fn.c_str(), num_name.c_str(), num);
  check::nonempty(fn.c_str(), den_name.c_str(), den);
  check::finite(fn.c_str(), num_name.c_str(), num);
  check::finite(fn.c_str(), den_name.c_str(), den);
  if (!std::isfinite(Ts) || Ts < 0.0)
    throw ValueError(fn + ": Ts must be 0 (continuous) or positive (got " + num_str(Ts) + ")");
  const Eigen::VectorXd d = trim_leading_zeros(den);
  if (d.size() == 1 && d(0) == 0.0)
    throw ValueError(fn + ": " + den_name + " must not be the zero polynomial (all " +
                     std::to_string(den.size()) + " coefficients are 0)");
  const Eigen::VectorXd n = trim_leading_zeros(num);
  return TransferFunction{n / d(0), d / d(0), Ts};
}

// A TransferFunction argument of `fn`, validated (it may have been built without tf()).
TransferFunction checked(const char* fn, const char* arg, const TransferFunction& G) {
  const std::string a(arg);
  return normalize(fn, a + ".num", a + ".den", G.num, G.den, G.Ts);
}

// a + b aligned at the constant term, with leading coefficients that cancel to rounding level
// (|cₖ| <= 64·eps·(|aₖ| + |bₖ|)) set to exact zeros and trimmed.
Eigen::VectorXd add_trim(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const Eigen::Index n = std::max(a.size(), b.size());
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n), mag = Eigen::VectorXd::Zero(n);
  c.tail(a.size()) += a;
  c.tail(b.size()) += b;
  mag.tail(a.size()) += a.cwiseAbs();
  mag.tail(b.size()) += b.cwiseAbs();
  Eigen::Index first = 0;
  while (first < n - 1 && std::abs(c(first)) <= 64 * kEps * mag(first)) ++first;
  if (first == n - 1 && std::abs(c(first)) <= 64 * kEps * mag(first)) return Eigen::VectorXd::Zero(1);
  return c.tail(n - first);
}

// Coefficients of p(z + h) in ascending powers of h, up to h^(m-1): p⁽ⁱ⁾(z)/i! by repeated
// synthetic division (Horner's scheme applied m times).
Eigen::VectorXcd taylor_at(const Eigen::VectorXd& p, std::complex<double> z, int m) {
  Eigen::VectorXcd c = p.cast<std::complex<double>>();
  Eigen::VectorXcd out = Eigen::VectorXcd::Zero(m);
  Eigen::Index len = c.size();
  for (int i = 0; i < m && len > 0; ++i) {
    // Divide c[0..len) by (s - z): quotient in c[0..len-1), remainder c[len-1].
    for (Eigen::Index k = 1; k < len; ++k) c(k) += z * c(k - 1);
    out(i) = c(len - 1);
    --len;
  }
  return out;
}

// Truncated power-series quotient a/b (ascending powers, b(0) != 0), m terms.
Eigen::VectorXcd series_divide(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b, int m) {
  Eigen::VectorXcd q = Eigen::VectorXcd::Zero(m);
  for (int k = 0; k < m; ++k) {
    std::complex<double> v = a(k);
    for (int j = 1; j <= k; ++j) v -= b(j) * q(k - j);
    q(k) = v / b(0);
  }
  return q;
}

double factorial(int k) {
  double f = 1.0;
  for (int i = 2; i <= k; ++i) f *= i;
  return f;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// TransferFunction members

std::complex<double> TransferFunction::operator()(std::complex<double> s) const {
  return polyval(num, s) / polyval(den, s);
}

int TransferFunction::order() const { return degree(den); }

bool TransferFunction::is_proper() const { return degree(num) <= degree(den); }

bool TransferFunction::is_strictly_proper() const { return degree(num) < degree(den); }

// ---------------------------------------------------------------------------------------------
// Construction and block-diagram algebra (3-8), (3-11)

TransferFunction tf(const Eigen::VectorXd& num, const Eigen::VectorXd& den) { return tf(num, den, 0.0); }

TransferFunction tf(const Eigen::VectorXd& num, const Eigen::VectorXd& den, double Ts) {
  return normalize("tf", "num", "den", num, den, Ts);
}

TransferFunction series(const TransferFunction& G1_in, const TransferFunction& G2_in) {
  const TransferFunction G1 = checked("series", "G1", G1_in), G2 = checked("series", "G2", G2_in);
  check::same_sample_time("series", G1.Ts, G2.Ts);
  return normalize("series", "num", "den", conv(G2.num, G1.num), conv(G2.den, G1.den), G1.Ts);
}

TransferFunction parallel(const TransferFunction& G1_in, const TransferFunction& G2_in) {
  const TransferFunction G1 = checked("parallel", "G1", G1_in), G2 = checked("parallel", "G2", G2_in);
  check::same_sample_time("parallel", G1.Ts, G2.Ts);
  // n1/d1 + n2/d2 = (n1·d2 + n2·d1)/(d1·d2)
  return normalize("parallel", "num", "den", add_trim(conv(G1.num, G2.den), conv(G2.num, G1.den)),
                   conv(G1.den, G2.den), G1.Ts);
}

TransferFunction feedback(const TransferFunction& G_in, const TransferFunction& H_in, int sign) {
  if (sign != -1 && sign != 1)
    throw ValueError("feedback: sign must be -1 (negative feedback) or +1 (got " + std::to_string(sign) + ")");
  const TransferFunction G = checked("feedback", "G", G_in), H = checked("feedback", "H", H_in);
  check::same_sample_time("feedback", G.Ts, H.Ts);
  // (3-11): Y/R = G/(1 - sign·HG) = nG·dH / (dG·dH - sign·nG·nH).
  const Eigen::VectorXd open_den = conv(G.den, H.den);
  const Eigen::VectorXd loop_num = conv(G.num, H.num);
  const Eigen::VectorXd den = add_trim(open_den, -static_cast<double>(sign) * loop_num);
  const Eigen::Index expected = std::max(degree(open_den), degree(loop_num));
  if (degree(den) < expected) {
    // The leading terms cancelled: 1 - sign·H(∞)G(∞) = 0, the loop is not well posed.
    throw ValueError(std::string("feedback: the loop (G, H) is algebraic and ill-posed: 1 ") +
                     (sign < 0 ? "+" : "-") + " H(∞)G(∞) = 0 (denominator degree drops from " +
                     std::to_string(expected) + " to " + std::to_string(std::max(degree(den), 0)) + ")");
  }
  return normalize("feedback", "num", "den", conv(G.num, H.den), den, G.Ts);
}

// ---------------------------------------------------------------------------------------------
// Minimal realization and gain

TransferFunction minreal(const TransferFunction& G_in, double tol) {
  const TransferFunction G = checked("minreal", "G", G_in);
  if (!std::isfinite(tol) || tol < 0.0)
    throw ValueError("minreal: tol must be finite and >= 0 (got " + num_str(tol) + ")");
  if (degree(G.num) < 0) return normalize("minreal", "num", "den", Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1), G.Ts);
  if (degree(G.num) == 0 || degree(G.den) <= 0) return G;
  const Eigen::VectorXcd z = roots(G.num), p = roots(G.den);
  // Candidate pairs within tolerance, accepted greedily by increasing distance. Conjugate pairs
  // have equal distances, so a complex pair is cancelled together and the coefficients stay real.
  struct Pair {
    double dist;
    Eigen::Index i, j;
  };
  std::vector<Pair> pairs;
  for (Eigen::Index i = 0; i < z.size(); ++i)
    for (Eigen::Index j = 0; j < p.size(); ++j) {
      const double d = std::abs(z(i) - p(j));
      if (d <= tol * std::max(1.0, std::abs(p(j)))) pairs.push_back({d, i, j});
    }
  if (pairs.empty()) return G;
  std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.dist < b.dist; });
  std::vector<bool> zused(static_cast<size_t>(z.size()), false), pused(static_cast<size_t>(p.size()), false);
  for (const Pair& pr : pairs) {
    if (zused[static_cast<size_t>(pr.i)] || pused[static_cast<size_t>(pr.j)]) continue;
    zused[static_cast<size_t>(pr.i)] = pused[static_cast<size_t>(pr.j)] = true;
  }
  std::vector<std::complex<double>> zk, pk;
  for (Eigen::Index i = 0; i < z.size(); ++i)
    if (!zused[static_cast<size_t>(i)]) zk.push_back(z(i));
  for (Eigen::Index j = 0; j < p.size(); ++j)
    if (!pused[static_cast<size_t>(j)]) pk.push_back(p(j));
  // A multiple real root is computed as a near-conjugate pair (spread ~eps^(1/m)); when one member
  // is cancelled, its partner is left without a conjugate. Roots within tol of the real axis are
  // real, so the rebuilt coefficients stay real.
  for (auto* roots_left : {&zk, &pk})
    for (auto& r : *roots_left)
      if (std::abs(r.imag()) <= tol * std::max(1.0, std::abs(r))) r = r.real();
  const Eigen::VectorXcd zr = Eigen::Map<Eigen::VectorXcd>(zk.data(), static_cast<Eigen::Index>(zk.size()));
  const Eigen::VectorXcd pr = Eigen::Map<Eigen::VectorXcd>(pk.data(), static_cast<Eigen::Index>(pk.size()));
  // G = k·∏(s - zᵢ)/∏(s - pⱼ) with the cancelled pairs removed; k is the numerator's leading
  // coefficient (den is monic).
  return normalize("minreal", "num", "den", G.num(0) * poly(zr), poly(pr), G.Ts);
}

double dcgain(const TransferFunction& G_in) {
  TransferFunction G = checked("dcgain", "G", G_in);
  if (G.Ts > 0.0) {
    // G(1): common factors (z - 1) are divided out exactly first.
    Eigen::VectorXd one(2);
    one << 1.0, -1.0;
    while (degree(G.num) >= 1 && degree(G.den) >= 1 && polyval(G.num, 1.0) == 0.0 && polyval(G.den, 1.0) == 0.0) {
      G.num = deconv(G.num, one).quotient;
      G.den = deconv(G.den, one).quotient;
    }
    return polyval(G.num, 1.0) / polyval(G.den, 1.0);
  }
  // G(0) = num(end)/den(end) after dividing out common factors s (exact trailing zeros).
  Eigen::Index nn = G.num.size(), nd = G.den.size();
  while (nn > 1 && nd > 1 && G.num(nn - 1) == 0.0 && G.den(nd - 1) == 0.0) {
    --nn;
    --nd;
  }
  return G.num(nn - 1) / G.den(nd - 1);  // ±Inf for a pole at s = 0
}

// ---------------------------------------------------------------------------------------------
// Partial fractions and the inverse Laplace transform (演習3-2)

Residue residue(const Eigen::VectorXd& num_in, const Eigen::VectorXd& den_in) {
  const TransferFunction G = normalize("residue", "num", "den", num_in, den_in, 0.0);
  Residue out;
  Eigen::VectorXd b = G.num;
  const Eigen::VectorXd& a = G.den;  // monic
  const int n = degree(a);
  if (degree(b) >= n) {
    const PolyDivision qr = deconv(b, a);
    out.direct = qr.quotient;
    b = qr.remainder;
  }
  if (n == 0) {
    out.residues.resize(0);
    out.poles.resize(0);
    return out;
  }
  // Cluster the computed roots (a root of multiplicity m is perturbed by ~eps^(1/m)): single
  // linkage within 1e-3·max(1,|p|) (MATLAB's mpoles tolerance); the cluster mean is accurate to
  // working precision because the sum of a cluster of roots is well conditioned.
  const Eigen::VectorXcd r = roots(a);
  std::vector<int> label(static_cast<size_t>(n), -1);
  std::vector<std::vector<Eigen::Index>> clusters;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (label[static_cast<size_t>(i)] >= 0) continue;
    const int c = static_cast<int>(clusters.size());
    clusters.push_back({i});
    label[static_cast<size_t>(i)] = c;
    for (size_t q = 0; q < clusters[static_cast<size_t>(c)].size(); ++q) {
      const std::complex<double> x = r(clusters[static_cast<size_t>(c)][q]);
      for (Eigen::Index j = 0; j < n; ++j) {
        if (label[static_cast<size_t>(j)] >= 0) continue;
        if (std::abs(r(j) - x) <= 1e-3 * std::max(1.0, std::abs(x))) {
          label[static_cast<size_t>(j)] = c;
          clusters[static_cast<size_t>(c)].push_back(j);
        }
      }
    }
  }
  std::vector<std::complex<double>> center;
  std::vector<int> mult;
  for (const auto& cl : clusters) {
    std::complex<double> s = 0.0;
    for (Eigen::Index i : cl) s += r(i);
    s /= static_cast<double>(cl.size());
    // A cluster this close to the real axis contains its own conjugates: its center is real.
    if (std::abs(s.imag()) <= 1e-3 * std::max(1.0, std::abs(s))) s = std::complex<double>(s.real(), 0.0);
    center.push_back(s);
    mult.push_back(static_cast<int>(cl.size()));
  }
  // Order: by decreasing modulus, then by decreasing imaginary part (MATLAB-like, deterministic).
  std::vector<size_t> order(center.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) {
    const double ax = std::abs(center[x]), ay = std::abs(center[y]);
    if (ax != ay) return ax > ay;
    return center[x].imag() > center[y].imag();
  });
  out.residues.resize(n);
  out.poles.resize(n);
  out.powers.clear();
  Eigen::Index pos = 0;
  for (size_t oi : order) {
    const std::complex<double> p = center[oi];
    const int m = mult[oi];
    // a(s) = (s - p)^m q(s). Taylor coefficients of q at p from its linear factors (the deflated
    // polynomial, never expanded), those of b by repeated Horner; then
    //   b/q = Σ cⱼ (s-p)ʲ  and  r_k (power k) = c_{m-k}  (the derivative formula).
    Eigen::VectorXcd qt = Eigen::VectorXcd::Zero(m);
    qt(0) = 1.0;
    for (size_t oj = 0; oj < center.size(); ++oj) {
      if (oj == oi) continue;
      const std::complex<double> delta = p - center[oj];
      for (int rep = 0; rep < mult[oj]; ++rep)
        for (int k = m - 1; k >= 0; --k) qt(k) = delta * qt(k) + (k > 0 ? qt(k - 1) : 0.0);
    }
    const Eigen::VectorXcd c = series_divide(taylor_at(b, p, m), qt, m);
    for (int k = 1; k <= m; ++k) {
      std::complex<double> rk = c(m - k);
      if (p.imag() == 0.0) rk = std::complex<double>(rk.real(), 0.0);
      out.residues(pos) = rk;
      out.poles(pos) = p;
      out.powers.push_back(k);
      ++pos;
    }
  }
  return out;
}

Eigen::VectorXd impulse_from_residues(const Residue& r, const Eigen::VectorXd& t) {
  const Eigen::Index n = r.poles.size();
  if (r.residues.size() != n || static_cast<Eigen::Index>(r.powers.size()) != n)
    throw DimensionError("impulse_from_residues: r.residues, r.poles and r.powers must have the same length (got " +
                         std::to_string(r.residues.size()) + ", " + std::to_string(n) + ", " +
                         std::to_string(r.powers.size()) + ")");
  check::finite_complex("impulse_from_residues", "r.residues", r.residues);
  check::finite_complex("impulse_from_residues", "r.poles", r.poles);
  check::finite("impulse_from_residues", "t", t);
  for (int k : r.powers)
    if (k < 1) throw ValueError("impulse_from_residues: r.powers must be >= 1 (got " + std::to_string(k) + ")");
  if (r.direct.size() > 0 && r.direct.cwiseAbs().maxCoeff() > 0.0)
    throw ValueError("impulse_from_residues: r.direct must be empty or zero (G is not strictly proper: "
                     "its impulse response has a Dirac part)");
  if (t.size() > 0 && t.minCoeff() < 0.0)
    throw ValueError("impulse_from_residues: t must be >= 0 (got " + num_str(t.minCoeff()) + ")");
  // r/(s-p)^k  ⟷  r·t^(k-1)·e^(pt)/(k-1)!
  Eigen::VectorXd g = Eigen::VectorXd::Zero(t.size());
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    std::complex<double> v = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      const int k = r.powers[static_cast<size_t>(j)];
      v += r.residues(j) * std::pow(t(i), k - 1) * std::exp(r.poles(j) * t(i)) / factorial(k - 1);
    }
    g(i) = v.real();
  }
  return g;
}

// ---------------------------------------------------------------------------------------------
// Realisations (3-17), (7-7) and (3-20)

StateSpace tf2ss(const TransferFunction& G_in) {
  const TransferFunction G = checked("tf2ss", "G", G_in);
  if (!G.is_proper())
    throw ValueError("tf2ss: G must be proper (deg num " + std::to_string(degree(G.num)) + " > deg den " +
                     std::to_string(degree(G.den)) + ")");
  const Eigen::Index n = G.den.size() - 1;
  // num padded to n+1 coefficients [bₙ ... b₀]; d = bₙ = G(∞).
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n + 1);
  b.tail(G.num.size()) = G.num;
  const double d = b(0);
  StateSpace sys;
  sys.Ts = G.Ts;
  sys.A = Eigen::MatrixXd::Zero(n, n);
  sys.B = Eigen::MatrixXd::Zero(n, 1);
  sys.C = Eigen::MatrixXd::Zero(1, n);
  sys.D = Eigen::MatrixXd::Constant(1, 1, d);
  if (n == 0) return sys;  // a static gain: no states
  // (7-7): x₁' = x₂, ..., xₙ' = -a₀x₁ - ... - aₙ₋₁xₙ + u;  y = Σ (bⱼ - d·aⱼ) xⱼ₊₁ + d·u.
  sys.A.diagonal(1).setOnes();
  for (Eigen::Index j = 0; j < n; ++j) {
    sys.A(n - 1, j) = -G.den(n - j);        // aⱼ is the coefficient of sʲ
    sys.C(0, j) = b(n - j) - d * G.den(n - j);
  }
  sys.B(n - 1, 0) = 1.0;
  return sys;
}

TransferFunction ss2tf(const StateSpace& sys, int input, int output) {
  check::model("ss2tf", sys);
  const Eigen::Index n = sys.A.rows();
  if (input < 0 || input >= sys.B.cols())
    throw DimensionError("ss2tf: input must be in [0, " + std::to_string(sys.B.cols()) + ") (got " +
                         std::to_string(input) + ")");
  if (output < 0 || output >= sys.C.rows())
    throw DimensionError("ss2tf: output must be in [0, " + std::to_string(sys.C.rows()) + ") (got " +
                         std::to_string(output) + ")");
  const Eigen::VectorXd b = sys.B.col(input);
  const Eigen::RowVectorXd c = sys.C.row(output);
  const double d = sys.D(output, input);
  if (n == 0) return normalize("ss2tf", "num", "den", Eigen::VectorXd::Constant(1, d), Eigen::VectorXd::Ones(1), sys.Ts);
  // det(sI - A) from the eigenvalues (balanced QR), and the "magnitude polynomial" ∏(s + |λᵢ|)
  // whose k-th coefficient is the natural size of the k-th coefficient (for the rounding test).
  auto eig = [](const Eigen::MatrixXd& M) {
    Eigen::EigenSolver<Eigen::MatrixXd> es(M, false);
    if (es.info() != Eigen::Success) throw ConvergenceError("ss2tf: the eigenvalue iteration on sys.A failed");
    return Eigen::VectorXcd(es.eigenvalues());
  };
  auto magnitude = [](const Eigen::VectorXcd& l) { return poly(Eigen::VectorXcd(-l.cwiseAbs().cast<std::complex<double>>())); };
  const Eigen::VectorXcd lA = eig(sys.A);
  const Eigen::VectorXd pA = poly(lA);  // det(sI - A), monic, n+1 coefficients
  const Eigen::MatrixXd bc = b * c;
  const double nbc = norm1(bc), nA = norm1(sys.A);
  Eigen::VectorXd num = d * pA;
  if (nbc > 0.0) {
    // Rank-one identity: det(sI - A + α·bc) = det(sI - A)·(1 + α·c(sI - A)⁻¹b), so
    // c(sI - A)⁻¹b = [det(sI - A + α·bc) - det(sI - A)]/(α·det(sI - A)). The scale α makes
    // ‖α·bc‖₁ = ‖A‖₁ (or 1 when A = 0) so that the difference of the two characteristic
    // polynomials is not swamped by rounding in the larger one.
    const double alpha = (nA > 0.0 ? nA : 1.0) / nbc;
    const Eigen::MatrixXd M = sys.A - alpha * bc;
    const Eigen::VectorXcd lM = eig(M);
    const Eigen::VectorXd pM = poly(lM);
    Eigen::VectorXd diff = (pM - pA) / alpha;
    diff(0) = 0.0;  // both monic
    // Leading coefficients of the strictly proper part that are rounding noise are set to 0: the
    // k-th coefficient computed from eigenvalues with backward error eps·‖·‖ carries an error of
    // about eps·(mₖ + ‖·‖·mₖ₋₁), mₖ the coefficients of the magnitude polynomial; the test uses
    // 100·n times that, for both polynomials, divided by α.
    const Eigen::VectorXd mA = magnitude(lA), mM = magnitude(lM);
    const double nM = norm1(M);
    for (Eigen::Index k = 1; k <= n; ++k) {
      const double tolk = 100.0 * static_cast<double>(n) * kEps *
                          (mA(k) + mM(k) + nA * mA(k - 1) + nM * mM(k - 1)) / alpha;
      if (std::abs(diff(k)) > tolk) break;
      diff(k) = 0.0;
    }
    num += diff;
  }
  return normalize("ss2tf", "num", "den", num, pA, sys.Ts);
}

}  // namespace ctl
