#pragma once
// Hover equilibrium and the small-perturbation model (微小擾乱法による運動方程式等の線形化, (14)
// onward): ω0 and e0 from the balance equations, τ, Kw, Kp, Kq, Kr, the four plant transfer
// functions (マルチコプタの伝達関数（最終）), the lecture's linearized equations as matrices, and
// the same matrices from a numerical (central-difference) Jacobian of the nonlinear model.
#include <ctl/ctl.hpp>

#include <Eigen/Dense>

#include "model.hpp"

namespace quad {

// ω0 = ½ √(mg/C_T); e0 = (DR + K²)/(2K) √(mg/C_T) + C_Q R m g/(4 K C_T) + (R/K) Q_f.
struct Hover {
  double omega0, e0;
};
Hover hover(const Parameters& p);
// The hover state: at rest, level (q = (0, 0, 0, 1)), at the origin, every motor at ω0.
State hover_state(const Parameters& p);

// τ = JR/(DR + K² + 2RC_Qω0), Kw = 2C_Tω0K/((…)m), Kp = lC_Tω0K/((…)Ix), Kq = lC_Tω0K/((…)Iy),
// Kr = 2C_Qω0K/((…)Iz).
struct Gains {
  double tau, Kw, Kp, Kq, Kr;
};
Gains gains(const Parameters& p);

// K/(s(τs + 1)) with the sign of the plant: w/δT = -Kw/(s(τs + 1)), p/δa = Kp/(…), q/δe, r/δr.
ctl::TransferFunction rate_plant(double K, double tau);

// The linearized equations in x = (u, v, w, p, q, r, φ, θ, ψ, X, Y, Z, Δω_FR, Δω_FL, Δω_RR, Δω_RL)
// with inputs (Δe_FR, Δe_FL, Δe_RR, Δe_RL): 並進運動, 回転運動, オイラー角, 位置 and the motors
// J Δω̇ + (D + K²/R + 2C_Qω0) Δω = (K/R) Δe.
constexpr int kLinearStates = 16;
struct Linear {
  Eigen::MatrixXd A, B;
};
Linear lecture_linear_model(const Parameters& p);
// ∂ẋ/∂x and ∂ẋ/∂e of `derivative` at the hover by central differences of step h (relative to
// max(1, |x_i|)), mapped to the Euler-angle states by φ ≈ 2q1, θ ≈ 2q2, ψ ≈ 2q3 (q4 ≈ 1 drops out:
// its row and column vanish at the hover).
Linear numerical_linear_model(const Parameters& p, double h = 1e-6);

}  // namespace quad
