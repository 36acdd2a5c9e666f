#pragma once
/// \file damp.hpp
/// Natural frequencies and damping ratios of the poles (MATLAB `damp`): the quantities of the
/// second-order step response of lecture chapter 4 (s² + 2ζωₙs + ωₙ²) read off every pole.
#include <Eigen/Core>

#include "ctl/state_space.hpp"
#include "ctl/transfer_function.hpp"

namespace ctl {

/// Poles p with their natural frequencies wn = |s| and damping ratios zeta = -cos(arg s), where
/// s = p (continuous) or s = log(p)/Ts (discrete, the principal logarithm), sorted by increasing
/// wn (ties: pole()'s order). MATLAB's conventions: a pole at s = 0 has wn = 0 and zeta = -1
/// (arg 0 = 0), a discrete pole at z = 0 has wn = Inf and zeta = 1, an unstable pole a negative
/// zeta.
struct Damping {
  Eigen::VectorXd wn, zeta;
  Eigen::VectorXcd p;
};

/// damp of the eigenvalues of A (ctl::pole), in the model's time. Throws as pole(sys).
Damping damp(const StateSpace& sys);
/// damp of the roots of the denominator (ctl::pole(G)), in G's time. Throws as pole(G).
Damping damp(const TransferFunction& G);

}  // namespace ctl
