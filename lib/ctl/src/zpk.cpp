#include "ctl/zpk.hpp"

#include "checks.hpp"
#include "ctl/analysis.hpp"
#include "ctl/errors.hpp"
#include "ctl/polynomial.hpp"
#include "error_context.hpp"

namespace ctl {

ZeroPoleGain zpkdata(const TransferFunction& G_in) {
  const TransferFunction G = detail::in_context("zpkdata", [&] { return tf(G_in.num, G_in.den, G_in.Ts); });
  ZeroPoleGain out;
  out.k = G.num(0);  // den is monic; a zero num is the single coefficient 0
  out.z = out.k == 0.0 ? Eigen::VectorXcd(0) : zero(G);
  out.p = pole(G);
  out.Ts = G.Ts;
  return out;
}

ZeroPoleGain zpkdata(const StateSpace& sys, int input, int output) {
  return zpkdata(detail::in_context("zpkdata", [&] { return ss2tf(sys, input, output); }));
}

TransferFunction zpk(const Eigen::VectorXcd& z, const Eigen::VectorXcd& p, double k, double Ts) {
  check::finite_complex("zpk", "z", z);
  check::finite_complex("zpk", "p", p);
  check::finite_scalar("zpk", "k", k);
  check::nonnegative("zpk", "Ts", Ts);
  const Eigen::VectorXd num = detail::in_context("zpk: z", [&] { return poly(z); });
  const Eigen::VectorXd den = detail::in_context("zpk: p", [&] { return poly(p); });
  return tf(k * num, den, Ts);
}

TransferFunction zpk(const ZeroPoleGain& zpk_data) { return zpk(zpk_data.z, zpk_data.p, zpk_data.k, zpk_data.Ts); }

}  // namespace ctl
