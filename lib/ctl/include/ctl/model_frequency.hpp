#pragma once
/// \file model_frequency.hpp
/// Frequency response (section 6-4), steady-state gain and margins (section 6-5) of a state-space
/// model, every channel at once: G(s) = C(sI - A)⁻¹B + D (3-20) evaluated without forming a
/// transfer function.
#include <Eigen/Core>
#include <vector>

#include "ctl/frequency.hpp"
#include "ctl/state_space.hpp"

namespace ctl {

/// G(jω) = C(jωI - A)⁻¹B + D at each ω (discrete sys: z = e^{jωTs}), MATLAB `freqresp(sys, w)`:
/// one outputs x inputs complex matrix per frequency. Method (Laub 1981, "Efficient multivariable
/// frequency response computations", IEEE TAC 26): A = QHQᵀ is reduced once to upper Hessenberg
/// form H (orthogonal Q), and each point solves (sI - H)X = QᵀB by Gaussian elimination with
/// partial pivoting between adjacent rows, O(n²·inputs) instead of O(n³); G = (CQ)X + D. At a
/// pole on the axis the entries are the IEEE quotients (Inf or NaN), nothing is thrown. A static
/// gain gives D at every ω. Throws as ss() for a malformed model, ValueError for NaN/Inf in w.
std::vector<Eigen::MatrixXcd> freqresp(const StateSpace& sys, const Eigen::VectorXd& w);

/// Steady-state gains G(0) = D - CA⁻¹B (discrete G(1) = D + C(I - A)⁻¹B), MATLAB `dcgain(sys)`,
/// outputs x inputs, by one LU solve; used with the final-value theorem as in (6-4). When A (or
/// I - A) is singular to working precision (reciprocal condition below n·eps) the model has a
/// pole at s = 0 (z = 1) and each channel is taken as dcgain(minreal(ss2tf(sys, in, out))): ±Inf
/// where the pole is seen by that channel, the finite gain where it is cancelled. Throws as ss()
/// for a malformed model.
Eigen::MatrixXd dcgain(const StateSpace& sys);

/// Bode data of the channel from input `input` to output `output` (0-based), MATLAB
/// `bode(sys(output, input), w)`: bode(ss2tf(sys, input, output), w), with its phase branch and
/// automatic grid (frequency.hpp). Throws as ss2tf (DimensionError for an index out of range) and
/// as bode.
BodeData bode(const StateSpace& sys, const Eigen::VectorXd& w = {}, int input = 0, int output = 0);

/// Margins of a SISO loop given as a model, MATLAB `margin(sys)` / `allmargin(sys)`: those of
/// ss2tf(sys) (section 6-5; exact crossovers by polynomial roots, frequency.hpp). Throws
/// DimensionError unless sys has one input and one output, and as margin / allmargin.
Margins margin(const StateSpace& sys);
AllMargins allmargin(const StateSpace& sys);

}  // namespace ctl
