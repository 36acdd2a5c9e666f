#pragma once
/// \file response.hpp
/// Time responses of linear models (4-2): discretization, initial, step, impulse and arbitrary
/// input responses, and step-response characteristics.
#include <Eigen/Core>

#include "ctl/state_space.hpp"
#include "ctl/transfer_function.hpp"

namespace ctl {

/// Samples of a simulated response. t has N entries; y is N x outputs, x is N x states,
/// u is N x inputs (row k at time t(k)).
struct Response {
  Eigen::VectorXd t;
  Eigen::MatrixXd y, x, u;
};

/// How the input is held between samples in c2d and lsim.
enum class Hold { ZOH, FOH };

/// Exact discretization with sample time Ts, MATLAB `c2d`, (4-2), (4-8). Both holds come from
/// one matrix exponential (ctl::expm) of an augmented matrix (Van Loan 1978):
///   ZOH: e^{[A B; 0 0]Ts} = [Φ Γ0; 0 I] with Φ = e^{ATs}, Γ0 = ∫₀^Ts e^{Aτ}dτ B;
///        result (Φ, Γ0, C, D).
///   FOH (triangle hold, u linear between samples): e^{[A B 0; 0 0 I/Ts; 0 0 0]Ts} also gives
///        Γ1 = (1/Ts)∫₀^Ts e^{A(Ts-s)} s ds B, and x[k+1] = Φx[k] + (Γ0 - Γ1)u[k] + Γ1u[k+1].
///        Returned in MATLAB's causal form for the shifted state ξ = x - Γ1u:
///        (Φ, Γ0 + ΦΓ1 - Γ1, C, D + CΓ1) — the state differs from x and D changes, C does not.
///        (lsim with Hold::FOH runs the recursion above directly and reports x itself.)
/// Throws ValueError for Ts <= 0 or a discrete sys, DimensionError for inconsistent sizes.
StateSpace c2d(const StateSpace& sys, double Ts, Hold hold = Hold::ZOH);

/// The uniform time grid 0, dt, 2dt, ..., t_end for initial, step, impulse and lsim (MATLAB
/// `0:dt:t_end`): n + 1 samples with n = round(t_end / dt), the last exactly t_end.
/// Throws ValueError ("time_grid: t_end ..." / "time_grid: dt ...") unless t_end and dt are
/// finite and > 0, t_end is a multiple of dt (|n·dt - t_end| <= 1e-9·t_end) and n <= 1e6.
Eigen::VectorXd time_grid(double t_end, double dt);

/// A time vector 0:dt:tfinal (uniform, from 0) chosen from the modes that matter:
/// - the eigenvalues of A are grouped into clusters (within 1 % or eps^(1/4)·‖A‖₁ of each other,
///   the spread of a computed multiple eigenvalue); a cluster counts when the input-output map
///   sees it: its modal residue ‖Cvᵢ‖·‖wᵢᵀB‖ (or residue/|λ|, the step weight) exceeds 1e-8 of
///   the largest (all modes count when the eigenvectors are numerically dependent);
/// - stable cluster at σ ± jω of multiplicity k: (7 + 2(k-1))/|σ| (settled to 0.1 %), at most
///   50 periods for lightly damped modes;
/// - undamped modes (|σ| <= 1e-9|λ|): 5 periods — they never decay and must not set tfinal
///   through 1/|σ| (python-control issue #384, where tfinal became 3e15 s); integrators
///   (|λ| <= 1e-10‖A‖₁) set no time scale;
/// - unstable modes: tfinal is the time the fastest of them grows by e³ (3/σ, at most 50 periods);
/// - otherwise tfinal = the largest of the above; 10 s when nothing sets a time scale.
/// dt gives 40 samples per period and 20 per time constant of every relevant mode; the number of
/// samples is clamped to [100, 10000]. Continuous sys only (ValueError otherwise).
Eigen::VectorXd default_time_vector(const StateSpace& sys);

/// For initial, step, impulse and lsim: t must be uniform and increasing (relative 1e-6) with at
/// least 2 samples; t(0) is the instant of the initial state / step / impulse (it need not be 0).
/// Simulation is the exact discretization over dt = t(1) - t(0) (c2d) followed by the recursion
/// x[k+1] = Φx[k] + w[k] (ZOH is exact for a step). Continuous models only (ValueError
/// otherwise); DimensionError for inconsistent sizes or an input index out of range. A static
/// gain (no states), a model with no outputs (y is N x 0) and, for initial and lsim (u N x 0), a
/// model with no inputs are simulated as any other; step and impulse of a model with no inputs
/// throw DimensionError (there is no input to apply).

/// Free response y = Ce^{At}x0 from x0 (the first term of (4-2)), MATLAB `initial`. t empty:
/// default_time_vector of (A, x0, C), the modes that x0 excites.
Response initial(const StateSpace& sys, const Eigen::VectorXd& x0, const Eigen::VectorXd& t = {});
/// Unit-step response from rest for input `input`, MATLAB `step`. t empty: automatic (the modes
/// seen from that input). The TF overload realizes G with tf2ss (ValueError when improper).
Response step(const StateSpace& sys, const Eigen::VectorXd& t = {}, int input = 0);
Response step(const TransferFunction& G, const Eigen::VectorXd& t = {});
/// Unit-impulse response: the free response from x(0⁺) = B e_input, MATLAB `impulse`. The Dirac
/// part Dδ(t) of a biproper model is not a sample and is omitted (u is reported as zeros).
Response impulse(const StateSpace& sys, const Eigen::VectorXd& t = {}, int input = 0);
Response impulse(const TransferFunction& G, const Eigen::VectorXd& t = {});

/// Response to u (N x inputs, row k at t(k)) on a uniformly spaced t, by the exact discretization
/// (c2d) with the chosen hold, MATLAB `lsim`: ZOH holds u[k] over each step, FOH interpolates
/// linearly (exact for piecewise-linear inputs, second order in dt for smooth ones; the triangle-
/// hold recursion of c2d's doc, x reported unshifted). x0 empty means zero. Cost: one (n+m or
/// n+2m)-square expm, two products for the input terms, then one n x n product per sample
/// without allocation. Throws DimensionError when sizes disagree, ValueError when t is not
/// increasing and uniform (relative 1e-6) or data are not finite.
Response lsim(const StateSpace& sys, const Eigen::MatrixXd& u, const Eigen::VectorXd& t,
              const Eigen::VectorXd& x0 = {}, Hold hold = Hold::ZOH);
Response lsim(const TransferFunction& G, const Eigen::VectorXd& u, const Eigen::VectorXd& t,
              Hold hold = Hold::ZOH);

/// Step-response characteristics, MATLAB `stepinfo` conventions (yinit = 0, percentages of
/// yfinal): rise time from the first 10 % to the first following 90 % crossing of yfinal;
/// settling time = the last exit from the band |y - yfinal| <= 2 %·|yfinal| (NaN when the last
/// sample is still outside, t(0) when no sample ever is); settling_min/max = min/max of y from
/// the 90 % crossing on (NaN when never reached); overshoot = 100·max(0, max y/yfinal - 1),
/// undershoot = 100·max(0, -min y/yfinal); peak = max |y| at peak_time. Crossing times are
/// linearly interpolated between samples. One refinement over MATLAB (which reports the sample):
/// the peak, and the extremes behind overshoot/undershoot, are the vertex of the parabola
/// through the three samples around the extreme sample (interior extremes only).
struct StepInfo {
  double rise_time = 0, settling_time = 0, settling_min = 0, settling_max = 0;
  double overshoot = 0, undershoot = 0, peak = 0, peak_time = 0, final_value = 0;
};
/// From samples y(t) (t strictly increasing, the step at t = 0) with known final value yfinal.
/// Throws ValueError when yfinal is 0 or not finite (the percentages are then undefined) or t is
/// not increasing, DimensionError on size mismatch or fewer than 2 samples.
StepInfo stepinfo(const Eigen::VectorXd& y, const Eigen::VectorXd& t, double yfinal);
/// From a stable model: simulates step() on default_time_vector refined to at least 2000 steps
/// (and doubled, up to 8 times, until the response has settled into the 2 % band) and takes
/// yfinal = dcgain. Throws StructureError when G is not stable (no final value), ValueError when
/// G is improper or dcgain(G) = 0.
StepInfo stepinfo(const TransferFunction& G);

}  // namespace ctl
