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
/// - stable cluster at σ ± jω of multiplicity k: (7 + ln wᵢ + 2(k-1))/|σ| (settled to 0.1 % of
///   the largest mode), at most 50 periods for lightly damped modes; wᵢ <= 1 is its share, the
///   larger of its impulse and step residues relative to the largest ones (1 when the
///   eigenvectors are dependent), so the dominant mode counts 7/|σ| and a nearly cancelled slow
///   pole-zero pair whose tail is below e^{-7} ≈ 0.1 % sets no tfinal (python-control issue 440:
///   it made the grid coarser than the fast modes);
/// - undamped modes (|σ| <= 1e-9|λ|): 5 periods — they never decay and must not set tfinal
///   through 1/|σ| (python-control issue #384, where tfinal became 3e15 s); integrators
///   (|λ| <= 1e-10‖A‖₁) set no time scale;
/// - unstable modes: tfinal is the time the fastest of them grows by e³ (3/σ, at most 50 periods);
/// - otherwise tfinal = the largest of the above; 10 s when nothing sets a time scale.
/// dt gives 40 samples per period and 20 per time constant of every relevant mode; the number of
/// samples is clamped to [100, 10000] (stepinfo is not: it keeps the fine step). Discrete sys
/// (Ts > 0): the same from the modes s = log(λ)/Ts of the eigenvalues λ of A (λ = 0, a dead-beat
/// mode, sets n samples), on the grid k·Ts, k = 0..K with 19 <= K <= 99999 (100 samples when
/// nothing sets a time scale). Throws DimensionError for inconsistent sizes.
Eigen::VectorXd default_time_vector(const StateSpace& sys);

/// For initial, step, impulse and lsim: t must be uniform and increasing (relative 1e-6) with at
/// least 2 samples; t(0) is the instant of the initial state / step / impulse (it need not be 0).
/// Simulation is the exact discretization over dt = t(1) - t(0) (c2d) followed by the recursion
/// x[k+1] = Φx[k] + w[k] (ZOH is exact for a step). A discrete model (Ts > 0) runs its own
/// recursion x[k+1] = Ax[k] + Bu[k], y[k] = Cx[k] + Du[k] on t(k) = k·Ts (MATLAB's discrete
/// step, impulse, initial, lsim); a t given for it must be uniform with step Ts and start at a
/// multiple of Ts (relative 1e-6), ValueError otherwise. DimensionError for inconsistent sizes
/// or an input index out of range. A static gain (no states), a model with no outputs (y is
/// N x 0) and, for initial and lsim (u N x 0), a model with no inputs are simulated as any other;
/// step and impulse of a model with no inputs throw DimensionError (there is no input to apply).

/// Free response y = Ce^{At}x0 from x0 (the first term of (4-2)), MATLAB `initial`. t empty:
/// default_time_vector of (A, x0, C), the modes that x0 excites.
Response initial(const StateSpace& sys, const Eigen::VectorXd& x0, const Eigen::VectorXd& t = {});
/// Unit-step response from rest for input `input`, MATLAB `step`. t empty: automatic (the modes
/// seen from that input). The TF overload realizes G with tf2ss (ValueError when improper).
Response step(const StateSpace& sys, const Eigen::VectorXd& t = {}, int input = 0);
Response step(const TransferFunction& G, const Eigen::VectorXd& t = {});
/// Unit-impulse response: the free response from x(0⁺) = B e_input, MATLAB `impulse`. The Dirac
/// part Dδ(t) of a biproper model is not a sample and is omitted (u is reported as zeros).
/// Discrete sys: MATLAB's unit-area pulse u[0] = 1/Ts (u reports it), so the impulse response
/// of c2d(sys, Ts, C2dMethod::Impulse) is the continuous one sampled at kTs.
Response impulse(const StateSpace& sys, const Eigen::VectorXd& t = {}, int input = 0);
Response impulse(const TransferFunction& G, const Eigen::VectorXd& t = {});

/// Response to u (N x inputs, row k at t(k)) on a uniformly spaced t, by the exact discretization
/// (c2d) with the chosen hold, MATLAB `lsim`: ZOH holds u[k] over each step, FOH interpolates
/// linearly (exact for piecewise-linear inputs, second order in dt for smooth ones; the triangle-
/// hold recursion of c2d's doc, x reported unshifted). x0 empty means zero. Cost: one (n+m or
/// n+2m)-square expm, two products for the input terms, then one n x n product per sample
/// without allocation. Discrete sys: u[k] is the input sequence, hold must be ZOH. Throws
/// DimensionError when sizes disagree, ValueError when t is not increasing and uniform (relative
/// 1e-6; discrete: step Ts from a multiple of Ts), data are not finite or hold is FOH for a
/// discrete sys.
Response lsim(const StateSpace& sys, const Eigen::MatrixXd& u, const Eigen::VectorXd& t,
              const Eigen::VectorXd& x0 = {}, Hold hold = Hold::ZOH);
Response lsim(const TransferFunction& G, const Eigen::VectorXd& u, const Eigen::VectorXd& t,
              Hold hold = Hold::ZOH);

/// Step-response characteristics, MATLAB `stepinfo` conventions (yinit = 0, percentages of
/// yfinal): rise time from the first 10 % to the first following 90 % crossing of yfinal;
/// settling time = the last exit from the band |y - yfinal| <= 2 %·|yfinal| (NaN when the last
/// sample is still outside, t(0) when no sample ever is); settling_min/max = min/max of y from
/// the 90 % crossing on, extended by yfinal itself (the infimum and supremum of a response that
/// tends to yfinal: one approaching it from below has settling_max = yfinal, not its last
/// sample; NaN when never reached); overshoot = 100·max(0, max y/yfinal - 1),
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
/// From a stable model: simulates step() over the window of default_time_vector at the step its
/// modes ask for, not capped at 10000 samples (at least 2000 steps, at most 200000), the window
/// doubled, up to 8 times, until the response has settled into the 2 % band, and takes
/// yfinal = dcgain. A discrete G is simulated on its own samples k·Ts (not refined; crossing
/// times are interpolated between samples as for data). Throws StructureError when G is not
/// stable (no final value), ValueError when G is improper or dcgain(G) = 0.
StepInfo stepinfo(const TransferFunction& G);

}  // namespace ctl
