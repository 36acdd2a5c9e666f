#include "ctl/norms.hpp"

#include "ctl/model_frequency.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "checks.hpp"
#include "ctl/analysis.hpp"
#include "ctl/errors.hpp"
#include "ctl/lyapunov.hpp"
#include "error_context.hpp"
#include "lapack_svd.hpp"

namespace ctl {

namespace {

using cd = std::complex<double>;
constexpr double kInf = std::numeric_limits<double>::infinity();

/// σ_max(G) (0 for a matrix with no rows or columns, Inf when G is not finite).
double largest_singular_value(const char* function, const Eigen::MatrixXcd& G) {
  if (!G.allFinite()) return kInf;
  const Eigen::VectorXd sv = detail::singular_values(function, G);
  return sv.size() == 0 ? 0.0 : sv(0);
}

/// The continuous model with the same H∞ norm under z = (1 + s)/(1 - s): Ac = (I + A)⁻¹(A - I),
/// Bc = √2(I + A)⁻¹B, Cc = √2·C(I + A)⁻¹, Dc = D - C(I + A)⁻¹B (needs no pole at z = -1).
StateSpace bilinear_to_continuous(const StateSpace& sys) {
  const Eigen::Index n = sys.states();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(I + sys.A);
  const Eigen::MatrixXd invB = lu.solve(sys.B);
  const Eigen::MatrixXd invT_Ct = lu.transpose().solve(sys.C.transpose());  // ((I + A)⁻¹)'C'
  StateSpace c;
  c.A = lu.solve(sys.A - I);
  c.B = std::sqrt(2.0) * invB;
  c.C = std::sqrt(2.0) * invT_Ct.transpose();
  c.D = sys.D - sys.C * invB;
  return c;
}

/// A pole on the boundary (|Re λ| or ||λ| - 1| within is_stable's 1e-10): its frequency, else -1.
double boundary_pole_frequency(const StateSpace& sys) {
  const Eigen::VectorXcd p = pole(sys);
  for (Eigen::Index k = 0; k < p.size(); ++k) {
    if (sys.Ts > 0.0) {
      if (std::abs(std::abs(p(k)) - 1.0) <= 1e-10) return std::abs(std::arg(p(k))) / sys.Ts;
    } else if (std::abs(p(k).real()) <= 1e-10 * std::max(1.0, std::abs(p(k)))) {
      return std::abs(p(k).imag());
    }
  }
  return -1.0;
}

/// The frequencies ω >= 0 where γ is a singular value of G(jω): the imaginary eigenvalues of the
/// Hamiltonian H(γ) (see norms.hpp), sorted.
std::vector<double> hamiltonian_crossings(const StateSpace& c, double gamma) {
  const Eigen::Index n = c.states(), m = c.inputs(), p = c.outputs();
  const Eigen::MatrixXd R = gamma * gamma * Eigen::MatrixXd::Identity(m, m) - c.D.transpose() * c.D;
  const Eigen::LLT<Eigen::MatrixXd> llt(R);
  const Eigen::MatrixXd RinvDtC = llt.solve(c.D.transpose() * c.C), RinvBt = llt.solve(c.B.transpose());
  const Eigen::MatrixXd Ah = c.A + c.B * RinvDtC;
  Eigen::MatrixXd H(2 * n, 2 * n);
  H << Ah, c.B * RinvBt,
      -c.C.transpose() * (Eigen::MatrixXd::Identity(p, p) + c.D * llt.solve(c.D.transpose())) * c.C, -Ah.transpose();
  const Eigen::EigenSolver<Eigen::MatrixXd> es(H, false);
  if (es.info() != Eigen::Success) throw ConvergenceError("hinfnorm: the Hamiltonian's eigenvalues did not converge");
  std::vector<double> w;
  for (Eigen::Index k = 0; k < es.eigenvalues().size(); ++k) {
    const cd l = es.eigenvalues()(k);
    if (l.imag() >= 0.0 && std::abs(l.real()) <= 1e-8 * std::max(1.0, std::abs(l))) w.push_back(l.imag());
  }
  std::sort(w.begin(), w.end());
  return w;
}

/// The two-step algorithm on a continuous model with no poles on the axis.
HinfNorm continuous_hinf(const StateSpace& c, double tol) {
  auto value_at = [&](double w) {
    return largest_singular_value("hinfnorm", std::isinf(w) ? Eigen::MatrixXcd(c.D.cast<cd>())
                                                            : freqresp(c, Eigen::VectorXd::Constant(1, w))[0]);
  };
  HinfNorm best{value_at(0.0), 0.0};
  auto try_frequency = [&](double w) {
    const double v = value_at(w);
    if (v > best.value) best = {v, w};
  };
  try_frequency(kInf);
  const Eigen::VectorXcd p = pole(c);
  for (Eigen::Index k = 0; k < p.size(); ++k) {
    try_frequency(std::abs(p(k)));
    if (p(k).imag() != 0.0) try_frequency(std::abs(p(k).imag()));
  }
  if (best.value == 0.0 || c.states() == 0) return best;  // G ≡ 0 at every test point, or static
  for (int iteration = 0; iteration < 100; ++iteration) {
    const std::vector<double> w = hamiltonian_crossings(c, (1.0 + 2.0 * tol) * best.value);
    if (w.empty()) break;
    const double before = best.value;
    if (w.size() == 1) try_frequency(w[0]);
    for (std::size_t i = 0; i + 1 < w.size(); ++i) try_frequency(0.5 * (w[i] + w[i + 1]));
    if (!(best.value > before)) break;  // crossings from rounding only: no interval above γ
  }
  return best;
}

}  // namespace

double h2norm(const StateSpace& sys) {
  check::model("h2norm", sys);
  const bool discrete = sys.is_discrete();
  const double direct = sys.D.squaredNorm();  // trace(DD')
  if (!discrete && direct != 0.0) return kInf;
  if (sys.states() == 0) return std::sqrt(discrete ? direct : 0.0);
  if (!is_stable(sys)) return kInf;
  const Eigen::MatrixXd Wc = detail::in_context("h2norm", [&] { return gram(sys, GramType::Controllability); });
  const double square = (sys.C * Wc * sys.C.transpose()).trace() + (discrete ? direct : 0.0);
  return std::sqrt(std::max(0.0, square));
}

double h2norm(const TransferFunction& G) {
  return h2norm(detail::in_context("h2norm", [&] { return tf2ss(G); }));
}

HinfNorm hinfnorm(const StateSpace& sys, double tol) {
  check::model("hinfnorm", sys);
  if (!std::isfinite(tol) || !(tol > 0.0))
    throw ValueError("hinfnorm: tol must be a finite relative tolerance > 0 (got " + std::to_string(tol) + ")");
  const double on_boundary = boundary_pole_frequency(sys);
  if (on_boundary >= 0.0) return {kInf, on_boundary};
  if (!sys.is_discrete()) return continuous_hinf(sys, tol);
  HinfNorm h = continuous_hinf(bilinear_to_continuous(sys), tol);
  h.fpeak = 2.0 * std::atan(h.fpeak) / sys.Ts;  // s = jν ⟺ θ = 2·atan ν (ν = ∞: θ = π)
  return h;
}

HinfNorm hinfnorm(const TransferFunction& G, double tol) {
  return hinfnorm(detail::in_context("hinfnorm", [&] { return tf2ss(G); }), tol);
}

SigmaData sigma(const StateSpace& sys, const Eigen::VectorXd& w) {
  check::model("sigma", sys);
  check::finite("sigma", "w", w);
  const Eigen::Index k = std::min(sys.inputs(), sys.outputs());
  SigmaData out{w, Eigen::MatrixXd(k, w.size())};
  for (Eigen::Index i = 0; i < w.size(); ++i)
    if (w(i) < 0.0)
      throw ValueError("sigma: w must be >= 0 (got w(" + std::to_string(i) + ") = " + std::to_string(w(i)) + ")");
  const std::vector<Eigen::MatrixXcd> response = freqresp(sys, w);  // z = e^{jωTs} for a discrete sys
  for (Eigen::Index i = 0; i < w.size(); ++i) {
    const Eigen::MatrixXcd& G = response[static_cast<std::size_t>(i)];
    if (G.allFinite()) {
      out.sv.col(i) = detail::singular_values("sigma", G);
    } else {
      out.sv.col(i).setConstant(kInf);
    }
  }
  return out;
}

}  // namespace ctl
