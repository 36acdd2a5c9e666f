#pragma once
/// \file lyapunov_function.hpp
/// Lyapunov functions along trajectories (11-8)-(11-15): V(x(t)) and its time derivative
/// V̇ = ∇V(x)·f(t, x), the gradient by automatic differentiation, so a student checks (11-9)
/// V̇ ≤ 0 on the computed motion rather than by hand.
#include <Eigen/Core>
#include <string>

#include "ctl/autodiff.hpp"
#include "ctl/errors.hpp"
#include "ctl/ode.hpp"

namespace ctl {

/// V and V̇ at the samples of a trajectory (row k at t(k)).
struct LyapunovTrace {
  Eigen::VectorXd V, Vdot;
  /// Largest V̇ over the samples (≤ 0 for a Lyapunov function along this motion, (11-9)).
  double max_Vdot() const { return Vdot.size() ? Vdot.maxCoeff() : 0.0; }
};

/// V(x(t_k)) and V̇(t_k) = ∇V(x(t_k))·f(t_k, x(t_k)) along `trajectory` of x' = f(t, x) (11-8).
/// V is a functor templated on the scalar, taking an Eigen vector (a generic lambda), e.g.
/// `[](const auto& x) { using std::sin; return 0.5 * sin(x[0]) * sin(x[0]); }` for (11-14).
/// ∇V is exact (dual numbers). Throws ValueError for an empty f or trajectory, DimensionError
/// when f returns a vector of another size than the state.
template <class Function>
LyapunovTrace lyapunov_trace(Function&& V, const OdeRhs& f, const Trajectory& trajectory) {
  if (!f) throw ValueError("lyapunov_trace: f must be a callable right-hand side f(t, x)");
  if (trajectory.t.size() == 0 || trajectory.x.rows() != trajectory.t.size()) {
    throw ValueError("lyapunov_trace: trajectory must have samples (t and one row of x per time)");
  }
  const Eigen::Index N = trajectory.t.size();
  LyapunovTrace out{Eigen::VectorXd(N), Eigen::VectorXd(N)};
  for (Eigen::Index k = 0; k < N; ++k) {
    const Eigen::VectorXd x = trajectory.x.row(k).transpose();
    const Eigen::VectorXd dx = f(trajectory.t[k], x);
    if (dx.size() != x.size()) {
      throw DimensionError("lyapunov_trace: f(t, x) must return " + std::to_string(x.size()) + " entries (got " +
                           std::to_string(dx.size()) + ")");
    }
    out.V[k] = V(x);
    out.Vdot[k] = gradient(V, x).dot(dx);
  }
  return out;
}

}  // namespace ctl
