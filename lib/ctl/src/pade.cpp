#include "ctl/pade.hpp"

#include <cmath>
#include <string>

#include "ctl/errors.hpp"

namespace ctl {

TransferFunction pade(double T, int n) {
  if (!std::isfinite(T) || T < 0.0)
    throw ValueError("pade: T must be a finite delay >= 0 (got " + std::to_string(T) + ")");
  if (n < 0) throw ValueError("pade: n must be >= 0 (got " + std::to_string(n) + ")");
  if (T == 0.0 || n == 0) return tf(Eigen::VectorXd::Ones(1), Eigen::VectorXd::Ones(1));
  // den(s) = Σ cₖ (sT)ᵏ with c₀ = 1, c₍ₖ₊₁₎ = cₖ·(n - k)/((2n - k)(k + 1)); num(s) = den(-s).
  Eigen::VectorXd num(n + 1), den(n + 1);
  double c = 1.0, Tk = 1.0;
  for (int k = 0; k <= n; ++k) {
    den(n - k) = c * Tk;
    num(n - k) = (k % 2 == 0 ? 1.0 : -1.0) * c * Tk;
    c *= static_cast<double>(n - k) / (static_cast<double>(2 * n - k) * static_cast<double>(k + 1));
    Tk *= T;
  }
  return tf(num, den);
}

}  // namespace ctl
