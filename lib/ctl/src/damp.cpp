#include "ctl/damp.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numeric>
#include <vector>

#include "ctl/analysis.hpp"
#include "error_context.hpp"

namespace ctl {

namespace {

/// wn, zeta of each pole through s = p or s = log(p)/Ts, sorted by wn (stable: pole()'s order
/// on ties).
Damping damping_of(const Eigen::VectorXcd& poles, double Ts) {
  const Eigen::Index n = poles.size();
  Eigen::VectorXd wn(n), zeta(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const std::complex<double> s = Ts > 0.0 ? std::log(poles(k)) / Ts : poles(k);
    wn(k) = std::abs(s);
    zeta(k) = -std::cos(std::arg(s));
  }
  std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return wn(a) < wn(b); });
  Damping d;
  d.wn.resize(n);
  d.zeta.resize(n);
  d.p.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Index i = order[static_cast<std::size_t>(k)];
    d.wn(k) = wn(i);
    d.zeta(k) = zeta(i);
    d.p(k) = poles(i);
  }
  return d;
}

}  // namespace

Damping damp(const StateSpace& sys) {
  return damping_of(detail::in_context("damp", [&] { return pole(sys); }), sys.Ts);
}

Damping damp(const TransferFunction& G) {
  return damping_of(detail::in_context("damp", [&] { return pole(G); }), G.Ts);
}

}  // namespace ctl
