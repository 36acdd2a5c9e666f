#pragma once
/// \file collocation.hpp
/// Optimal control by direct transcription (direct collocation): the continuous problem
///
///     minimize  ∫₀ᵀ l(x, u) dt + φ(x(T)) + w_T·T
///     subject to  x' = f(x, u),  x(0) = x0,  xf_lower <= x(T) <= xf_upper,
///                 x_lower <= x(t) <= x_upper,  u_lower <= u(t) <= u_upper,
///                 T fixed, or free in [T_min, T_max]
///
/// becomes a sparse NLP on a uniform grid t_k = kT/N (k = 0..N) solved by Ipopt (optimize.hpp).
/// Two transcriptions (Betts 2010, "Practical Methods for Optimal Control and Estimation Using
/// Nonlinear Programming", ch. 4; Kelly 2017, "An introduction to trajectory optimization",
/// SIAM Review 59(4)):
/// - trapezoidal: x_{k+1} - x_k = h/2 (f_k + f_{k+1}), cost h Σ (l_k + l_{k+1})/2; second order;
///   the control is piecewise linear between the nodes.
/// - Hermite-Simpson, separated form: the midpoint state x_m and control u_m of each interval
///   are variables, with the Hermite interpolation x_m = (x_k + x_{k+1})/2 + h/8 (f_k - f_{k+1})
///   and the Simpson defect x_{k+1} - x_k = h/6 (f_k + 4 f_m + f_{k+1}) as constraints, cost by
///   Simpson's rule; fourth order; the control is quadratic on each interval through u_k, u_m, u_{k+1}.
///
/// The dynamics, running cost and terminal cost are written once as templates (generic lambdas
/// taking Eigen vectors of any scalar S and returning Eigen::Matrix<S, Dynamic, 1> or S; use
/// `A.cast<S>()` for constant matrices and `.value()` for 1 x 1 products). Their derivatives at
/// each grid point come from forward dual numbers (autodiff.hpp): nx + nu sweeps per point give
/// the blocks ∂f/∂(x, u), from which the sparse Jacobian of the defects is assembled (each defect
/// depends only on its interval's points and T). The exact Hessian of the Lagrangian (optional,
/// nested duals per point) is block diagonal plus a row for T; by default Ipopt uses
/// limited-memory BFGS.
#include <Eigen/Core>

#include <functional>
#include <limits>

#include "ctl/autodiff.hpp"
#include "ctl/optimize.hpp"

namespace ctl {

/// The transcription of the dynamics.
enum class Collocation {
  trapezoidal,      ///< trapezoidal rule, O(h²)
  hermite_simpson,  ///< Hermite-Simpson, separated form (midpoint variables), O(h⁴)
};

/// An optimal-control problem on [0, T] (see the file comment). Empty bound vectors mean none.
struct OcpProblem {
  Eigen::VectorXd x0;                 ///< x(0), fixed (size nx >= 1)
  Eigen::Index nu = 1;                ///< number of inputs (>= 1)
  Eigen::VectorXd xf_lower, xf_upper; ///< bounds on x(T): equal for fixed, ±infinity for free (empty: free)
  Eigen::VectorXd x_lower, x_upper;   ///< path bounds on x(t) at every grid point (empty: none)
  Eigen::VectorXd u_lower, u_upper;   ///< bounds on u(t) at every grid point (empty: none)
  double T = 1.0;                     ///< the final time; with free_final_time its starting guess
  bool free_final_time = false;       ///< T is a variable in [T_min, T_max]
  double T_min = 0.0, T_max = std::numeric_limits<double>::infinity();  ///< 0 < T_min <= T <= T_max
  double time_weight = 0.0;           ///< w_T: adds w_T·T to the cost (1 with l = 0: minimum time)
  int N = 20;                         ///< number of intervals (>= 1)
  Collocation method = Collocation::trapezoidal;
  Eigen::MatrixXd X_guess;            ///< optional (N+1) x nx state guess at the nodes
  Eigen::MatrixXd U_guess;            ///< optional (N+1) x nu input guess at the nodes
  bool exact_hessian = false;         ///< exact Hessian of the Lagrangian by nested duals
  NlpOptions nlp;                     ///< Ipopt settings (options.hessian is set from exact_hessian)
};

/// A solved transcription.
struct OcpResult {
  Collocation method = Collocation::trapezoidal;
  int N = 0;
  double T = 0.0;                ///< final time (the fixed one or the optimal free one)
  double cost = 0.0;             ///< the discretized cost at the solution (the NLP objective)
  Eigen::VectorXd t;             ///< N+1 node times kT/N
  Eigen::MatrixXd X, U;          ///< (N+1) x nx states, (N+1) x nu inputs at the nodes
  Eigen::VectorXd t_mid;         ///< Hermite-Simpson: N midpoint times (empty for trapezoidal)
  Eigen::MatrixXd X_mid, U_mid;  ///< Hermite-Simpson: N x nx, N x nu at the midpoints
  int variables = 0, constraints = 0;                ///< size of the NLP
  int jacobian_nonzeros = 0, hessian_nonzeros = 0;   ///< sparsity (Hessian: when exact)
  NlpResult nlp;                 ///< Ipopt's outcome (status, iterations, multipliers...)
};

namespace detail {
template <class S>
using OcpVector = Eigen::Matrix<S, Eigen::Dynamic, 1>;
template <class S>
struct OcpFunctionsOf {
  std::function<OcpVector<S>(const OcpVector<S>&, const OcpVector<S>&)> f;
  std::function<S(const OcpVector<S>&, const OcpVector<S>&)> l;
  std::function<S(const OcpVector<S>&)> phi;  // empty: no terminal cost
};
// The user's templates instantiated for double, first- and second-order duals.
struct OcpFunctions {
  OcpFunctionsOf<double> d0;
  OcpFunctionsOf<Dual<double>> d1;
  OcpFunctionsOf<Dual<Dual<double>>> d2;
};
template <class S, class F, class L>
void bind_ocp(OcpFunctionsOf<S>& out, const F& f, const L& l) {
  out.f = [f](const OcpVector<S>& x, const OcpVector<S>& u) { return OcpVector<S>(f(x, u)); };
  out.l = [l](const OcpVector<S>& x, const OcpVector<S>& u) { return S(l(x, u)); };
}
template <class S, class Phi>
void bind_terminal(OcpFunctionsOf<S>& out, const Phi& phi) {
  out.phi = [phi](const OcpVector<S>& x) { return S(phi(x)); };
}
OcpResult solve_ocp(const OcpProblem& problem, const OcpFunctions& functions);
}  // namespace detail

/// Solves the optimal-control problem by direct transcription (trapezoidal or Hermite-Simpson
/// collocation on N uniform intervals, see the file comment) and Ipopt (interior point, Wächter &
/// Biegler 2006) with a sparse Jacobian from per-point dual-number derivatives. dynamics(x, u)
/// returns x' (size nx), running_cost(x, u) returns l. Starting guess: problem.X_guess /
/// U_guess, else x linear from x0 to the target of x(T) (the middle of its bounds, a finite
/// bound, or x0 for a free component) and u = 0 projected onto its bounds; midpoints averaged.
/// Solver failures are reported in result.nlp.status, not thrown. Throws DimensionError (x0
/// empty, nu < 1, bounds or guesses of the wrong size, dynamics returning a vector not of size
/// nx), ValueError (N < 1, T <= 0 or not finite, T outside [T_min, T_max] or T_min <= 0 for a
/// free final time, NaN bounds, lower > upper, x0 outside the path bounds, x(T) bounds that do
/// not meet the path bounds).
template <class F, class L>
OcpResult solve_ocp(const OcpProblem& problem, F dynamics, L running_cost) {
  detail::OcpFunctions fn;
  detail::bind_ocp(fn.d0, dynamics, running_cost);
  detail::bind_ocp(fn.d1, dynamics, running_cost);
  detail::bind_ocp(fn.d2, dynamics, running_cost);
  return detail::solve_ocp(problem, fn);
}

/// solve_ocp with a terminal cost φ(x(T)) (terminal_cost(x) returns S) added to the cost.
/// Throws as solve_ocp.
template <class F, class L, class Phi>
OcpResult solve_ocp(const OcpProblem& problem, F dynamics, L running_cost, Phi terminal_cost) {
  detail::OcpFunctions fn;
  detail::bind_ocp(fn.d0, dynamics, running_cost);
  detail::bind_ocp(fn.d1, dynamics, running_cost);
  detail::bind_ocp(fn.d2, dynamics, running_cost);
  detail::bind_terminal(fn.d0, terminal_cost);
  detail::bind_terminal(fn.d1, terminal_cost);
  detail::bind_terminal(fn.d2, terminal_cost);
  return detail::solve_ocp(problem, fn);
}

/// The transcription's control at time t in [0, T]: linear interpolation between the nodes
/// (trapezoidal) or the quadratic through u_k, u_mid, u_{k+1} on each interval
/// (Hermite-Simpson), as the method defines it. Throws ValueError for an empty result or t
/// outside [0, T] (or NaN).
Eigen::VectorXd ocp_control(const OcpResult& result, double t);

}  // namespace ctl
