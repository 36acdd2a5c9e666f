#pragma once
/// \file pade.hpp
/// Rational approximation of a time delay e^{-sT} (the dead time of the quadcopter's sampled
/// loop), MATLAB `pade`.
#include "ctl/transfer_function.hpp"

namespace ctl {

/// The [n/n] Padé approximant of e^{-sT} (MATLAB `pade(T, n)`): num(s)/den(s) with
/// den(s) = Σₖ cₖ (sT)ᵏ, num(s) = den(-s), cₖ = (2n - k)!·n!/((2n)!·k!·(n - k)!) (closed form;
/// Baker and Graves-Morris, Padé Approximants, 1996), normalized to a monic den as MATLAB does.
/// It matches the Taylor series of e^{-sT} through the power s^(2n) and is all-pass
/// (|G(jω)| = 1: the zeros mirror the poles). T = 0 or n = 0 give G = 1. Throws ValueError for
/// T < 0 or not finite and for n < 0.
TransferFunction pade(double T, int n);

}  // namespace ctl
