#pragma once
/// \file discretization.hpp
/// Conversions between continuous and discrete models, MATLAB's `c2d(sys, Ts, method)` and
/// `d2c(sysd, method)`: zero- and first-order hold (exact for those inputs, (4-8)), Tustin
/// (bilinear, optionally prewarped), matched pole-zero and impulse invariant.
#include "ctl/response.hpp"
#include "ctl/state_space.hpp"
#include "ctl/transfer_function.hpp"

namespace ctl {

/// The discretization methods of MATLAB's c2d/d2c ('zoh', 'foh', 'tustin', 'matched',
/// 'impulse'). ZOH and FOH are the holds of ctl::Hold (c2d(sys, Ts, Hold) in response.hpp).
enum class C2dMethod { ZOH, FOH, Tustin, Matched, Impulse };

/// Options of c2d/d2c (MATLAB's c2dOptions): prewarp is the Tustin prewarp frequency ω_p in
/// rad/s, 0 for none. With ω_p > 0, s = (ω_p/tan(ω_pTs/2))·(z - 1)/(z + 1), so the discrete
/// response at ω_p equals the continuous one exactly; it must lie in (0, π/Ts).
struct C2dOptions {
  double prewarp = 0.0;
};

/// Discretization with sample time Ts by `method`, MATLAB `c2d(sys, Ts, method)`:
/// - ZOH, FOH: the holds of c2d(sys, Ts, Hold) (Van Loan's augmented exponential, (4-8)).
/// - Tustin: s = α(z - 1)/(z + 1), α = 2/Ts (or ω_p/tan(ω_pTs/2) prewarped), realized with
///   T = 2/α and M = I - AT/2 as Ad = M⁻¹(I + AT/2), Bd = M⁻¹BT, Cd = CM⁻¹, Dd = D + CM⁻¹BT/2
///   (one LU of M; Franklin, Powell & Workman, Digital Control, sec. 6.3). ValueError when M is
///   singular (A has the eigenvalue α: a pole mapped to z = ∞).
/// - Matched (SISO): poles and finite zeros p ↦ e^{pTs}; of the r zeros at s = ∞ (r the
///   relative degree), r - 1 go to z = -1, so the result has one sample of delay (as MATLAB);
///   the gain matches the low-frequency asymptote, lim s^k G(s) = lim ((z - 1)/Ts)^k Gd(z) with
///   k the number of integrators (the DC gain when k = 0). The state-space overload goes through
///   ss2tf and tf2ss (the state coordinates are those of the controllable canonical form).
/// - Impulse (impulse invariant): the Kronecker-pulse response of the result is Ts·h(kTs), h the
///   impulse response C e^{At} B: Ad = e^{ATs}, Bd = Ad·B·Ts, Cd = C, Dd = CB·Ts (SciPy's
///   cont2discrete 'impulse'); D must be 0 (ValueError otherwise: a Dirac has no samples).
/// Throws ValueError for Ts <= 0 or not finite, a discrete sys, a prewarp outside [0, π/Ts) or
/// given for another method than Tustin; DimensionError for inconsistent sizes, and for Matched
/// when sys is not single-input single-output.
StateSpace c2d(const StateSpace& sys, double Ts, C2dMethod method, const C2dOptions& options = {});
/// c2d of a transfer function: Matched on its roots directly, the other methods through tf2ss,
/// the state-space c2d and ss2tf. Throws as the StateSpace overload, and ValueError when G is
/// improper.
TransferFunction c2d(const TransferFunction& G, double Ts, C2dMethod method = C2dMethod::ZOH,
                     const C2dOptions& options = {});

/// The continuous model whose c2d(·, sys.Ts, method) is sys, MATLAB `d2c(sysd, method)`:
/// - ZOH: [A B; 0 0] = logm([Ad Bd; 0 I])/Ts (the principal matrix logarithm, Eigen's
///   Schur-Parlett method with inverse scaling and squaring, Higham 2008 ch. 11).
/// - FOH: A = logm(Ad)/Ts, then with Ψ0, Ψ1 the FOH integrals of (A, I) (from c2d of (A, I, I, 0)),
///   B solves (Ψ0 + AdΨ1 - Ψ1)B = Bd and D = Dd - CΨ1B.
/// - Tustin: the inverse bilinear map, A = α(Ad - I)(Ad + I)⁻¹, B = (2/T)(Ad + I)⁻¹Bd,
///   C = 2Cd(Ad + I)⁻¹, D = Dd - Cd(Ad + I)⁻¹Bd (T = 2/α, prewarp as in c2d); ValueError when
///   Ad has the eigenvalue -1.
/// - Matched (SISO): roots q ↦ log(q)/Ts (principal branch), zeros at z = -1 return to s = ∞,
///   the gain matched as in c2d.
/// - Impulse: A = logm(Ad)/Ts, B = Ad⁻¹Bd/Ts, C = Cd, D = 0; ValueError unless Dd = Cd·Ad⁻¹·Bd
///   (relative 1e-8), the mark of an impulse-invariant model.
/// Throws ValueError for a continuous sys, when Ad (ZOH, FOH, Impulse, Matched: a pole) has an
/// eigenvalue on the closed negative real axis (no real logarithm) or for a bad prewarp;
/// DimensionError as c2d.
StateSpace d2c(const StateSpace& sys, C2dMethod method = C2dMethod::ZOH, const C2dOptions& options = {});
/// d2c of a transfer function (Matched on its roots, the others through tf2ss and ss2tf).
TransferFunction d2c(const TransferFunction& G, C2dMethod method = C2dMethod::ZOH, const C2dOptions& options = {});

}  // namespace ctl
