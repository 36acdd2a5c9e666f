#pragma once
/// \file zpk.hpp
/// The zero-pole-gain form G(s) = k·∏(s - zᵢ)/∏(s - pⱼ) of a SISO model (the factored form of
/// (3-8)), MATLAB's `zpk` and `zpkdata`.
#include <Eigen/Core>

#include "ctl/state_space.hpp"
#include "ctl/transfer_function.hpp"

namespace ctl {

/// Zeros z, poles p (each in ctl::sort_roots order) and gain k of G = k·∏(s - zᵢ)/∏(s - pⱼ);
/// Ts as the model's (discrete: the same product in z).
struct ZeroPoleGain {
  Eigen::VectorXcd z, p;
  double k = 0.0;
  double Ts = 0.0;
};

/// MATLAB `zpkdata(G)`: z = zero(G) (the roots of num), p = pole(G) (the roots of den), k = the
/// ratio of the leading coefficients of num and den (den is monic after tf()), 0 for G = 0 (then
/// z is empty). Throws as tf() for a malformed G.
ZeroPoleGain zpkdata(const TransferFunction& G);
/// The channel from input `input` to output `output`: zpkdata(ss2tf(sys, input, output)) (the
/// uncontrollable and unobservable modes stay as cancelling pairs, as in ss2tf). Throws as ss2tf.
ZeroPoleGain zpkdata(const StateSpace& sys, int input = 0, int output = 0);

/// MATLAB `zpk(z, p, k)` as a transfer function: num = k·poly(z), den = poly(p) (ctl::poly), so
/// complex zeros and poles must come in conjugate pairs. Empty z (no zeros) or p (no poles) are
/// allowed. Throws ValueError for NaN/Inf, unpaired complex roots (naming z or p) or Ts < 0.
TransferFunction zpk(const Eigen::VectorXcd& z, const Eigen::VectorXcd& p, double k, double Ts = 0.0);
/// The same from a ZeroPoleGain (zpk(zpkdata(G)) is G up to the rounding of the roots).
TransferFunction zpk(const ZeroPoleGain& zpk_data);

}  // namespace ctl
