#pragma once
/// \file optimize.hpp
/// Smooth nonlinear programs solved by Ipopt (Wächter & Biegler 2006, "On the implementation of an
/// interior-point filter line-search algorithm for large-scale nonlinear programming", Math.
/// Program. 106:25-57): a primal-dual interior-point method with a filter line search.
///
///     minimize f(x)  subject to  x_lower <= x <= x_upper,  g_lower <= g(x) <= g_upper
///
/// (an equality where g_lower(i) = g_upper(i); ±infinity for a missing bound). The problem is a
/// plain struct of std::functions (`Nlp`) with a sparse Jacobian in triplet form and, optionally,
/// the Hessian of the Lagrangian σ∇²f + Σλᵢ∇²gᵢ (lower triangle); without it Ipopt approximates
/// it by limited-memory BFGS. `autodiff_nlp` builds the whole struct from functions written once
/// as templates (generic lambdas), differentiated exactly by the dual numbers of autodiff.hpp.
///
/// Solver outcomes (infeasible, iteration limit, a throwing callback...) are reported in
/// `NlpResult::status`, never thrown; only an ill-formed problem throws. Ipopt itself stays an
/// implementation detail: this header includes no Ipopt header.
///
/// Multiplier signs are Ipopt's: at a solution ∇f + Jᵀλ - z_lower + z_upper = 0, so λᵢ > 0 at an
/// active upper bound g_upper(i) and λᵢ < 0 at an active lower bound; z_lower, z_upper >= 0.
#include <Eigen/Core>

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "ctl/autodiff.hpp"

namespace ctl {

/// A smooth NLP min f(x) s.t. x_lower <= x <= x_upper, g_lower <= g(x) <= g_upper in Ipopt's form.
struct Nlp {
  Eigen::VectorXd x0;                  ///< starting point (n > 0, finite)
  Eigen::VectorXd x_lower, x_upper;    ///< bounds on x (size n, ±infinity for none; empty: unbounded)
  Eigen::VectorXd g_lower, g_upper;    ///< bounds on g(x) (size m each; equal for an equality)

  std::function<double(const Eigen::VectorXd&)> f;                ///< objective
  std::function<Eigen::VectorXd(const Eigen::VectorXd&)> grad_f;  ///< ∇f(x), size n
  std::function<Eigen::VectorXd(const Eigen::VectorXd&)> g;       ///< constraints, size m (unused when m = 0)

  /// Jacobian ∂g/∂x in triplet form: entry k sits at (jac_rows[k], jac_cols[k]), 0-based;
  /// jac_values(x) returns the values in that order. Repeated positions are summed.
  std::vector<int> jac_rows, jac_cols;
  std::function<Eigen::VectorXd(const Eigen::VectorXd&)> jac_values;

  /// Optional Hessian of the Lagrangian σ∇²f(x) + Σᵢ λᵢ∇²gᵢ(x), lower triangle
  /// (hess_rows[k] >= hess_cols[k]); leave hess_values empty to let Ipopt use limited-memory BFGS.
  std::vector<int> hess_rows, hess_cols;
  std::function<Eigen::VectorXd(const Eigen::VectorXd& x, double sigma, const Eigen::VectorXd& lambda)> hess_values;
};

/// Which Hessian of the Lagrangian Ipopt uses.
enum class NlpHessian {
  automatic,       ///< exact when Nlp::hess_values is given, limited-memory BFGS otherwise
  exact,           ///< Nlp::hess_values (ValueError if it is missing)
  limited_memory,  ///< Ipopt's `hessian_approximation limited-memory` even when an exact one is given
};

/// Solver settings (Ipopt options `tol`, `max_iter`, `print_level`, `max_cpu_time`,
/// `hessian_approximation`).
struct NlpOptions {
  double tolerance = 1e-8;       ///< Ipopt `tol`: scaled KKT error to stop at
  int max_iterations = 3000;     ///< Ipopt `max_iter`
  int print_level = 0;           ///< Ipopt `print_level` 0..12; 0 prints nothing (not even the banner)
  double max_cpu_time = 1e6;     ///< Ipopt `max_cpu_time`, seconds
  NlpHessian hessian = NlpHessian::automatic;
  /// Compare ∇f, the Jacobian (and the Hessian if given) with central differences at x0 before
  /// solving; the largest error lands in NlpResult::derivative_error.
  bool derivative_check = false;
};

/// How the solve ended (Ipopt's ApplicationReturnStatus, grouped).
enum class NlpStatus {
  solved,                      ///< converged to `tolerance`
  solved_acceptable,           ///< converged to Ipopt's looser "acceptable" level
  infeasible,                  ///< converged to a point of local infeasibility
  max_iterations,              ///< stopped at `max_iterations`
  max_cpu_time,                ///< stopped at `max_cpu_time`
  diverging,                   ///< the iterates diverge (unbounded problem?)
  restoration_failed,          ///< the feasibility restoration phase failed
  search_direction_too_small,  ///< no progress possible (often: solved to the accuracy the data allow)
  callback_error,              ///< a user function threw (or returned a wrong size); see message
  invalid_number,              ///< a user function returned NaN or Inf
  too_few_degrees_of_freedom,  ///< more equality constraints than variables
  error,                       ///< any other Ipopt failure (step computation, memory, internal)
};

/// The name of a status, e.g. "max_iterations".
const char* status_name(NlpStatus status);

/// The outcome of solve_nlp.
struct NlpResult {
  NlpStatus status = NlpStatus::error;
  std::string message;                 ///< one line for a human: what happened and why
  Eigen::VectorXd x;                   ///< final iterate (x0 if Ipopt never started)
  double objective = std::numeric_limits<double>::quiet_NaN();  ///< f(x)
  /// max violation of all bounds (of x and of g(x)) at x, against the bounds as given. Ipopt
  /// relaxes inequality bounds by its bound_relax_factor 1e-8 (relative), so an active
  /// inequality may end up to 1e-8·max(1, |bound|) outside.
  double constraint_violation = std::numeric_limits<double>::quiet_NaN();
  int iterations = 0;                  ///< Ipopt iterations
  Eigen::VectorXd g;                   ///< g(x)
  Eigen::VectorXd lambda;              ///< constraint multipliers (Ipopt's sign, see the file comment)
  Eigen::VectorXd z_lower, z_upper;    ///< bound multipliers (>= 0)
  double solve_seconds = 0.0;          ///< wall-clock time of the solve
  double derivative_error = std::numeric_limits<double>::quiet_NaN();  ///< with derivative_check
  /// solved or solved_acceptable.
  bool success() const { return status == NlpStatus::solved || status == NlpStatus::solved_acceptable; }
};

/// Solves the NLP with Ipopt (primal-dual interior point with a filter line search, Wächter &
/// Biegler 2006; linear solver MUMPS; exact or limited-memory BFGS Hessian per options.hessian).
/// Infinite bounds become Ipopt's ±1e19. Exceptions thrown by the user's functions inside Ipopt
/// are caught (they never cross Ipopt) and end the solve with status callback_error.
/// Throws DimensionError (x0 empty, a bound, a function value or the triplet vectors of the
/// wrong size), ValueError (x0 not finite, a NaN bound, lower > upper, a missing function,
/// a Jacobian or Hessian index out of range or above the diagonal, exact Hessian requested
/// but not given).
NlpResult solve_nlp(const Nlp& problem, const NlpOptions& options = {});

/// An Nlp for min f(x) without constraints from f written once as a template (a generic lambda
/// taking an Eigen vector of any scalar S and returning S). ∇f is exact by forward dual numbers
/// (n sweeps), the Hessian exact by nested duals (n(n+1)/2 sweeps, dense: for small problems).
/// Set x_lower / x_upper on the result for bounds. Throws DimensionError if x0 is empty.
template <class F>
Nlp autodiff_nlp(F f, const Eigen::VectorXd& x0);

/// An Nlp for min f(x) s.t. g_lower <= g(x) <= g_upper from f and g written once as templates
/// (g returns Eigen::Matrix<S, Dynamic, 1>). ∇f and the dense Jacobian are exact by forward
/// duals; the Hessian of the Lagrangian σf + λ'g is exact by nested duals (dense lower
/// triangle). Throws DimensionError if x0 is empty or the bounds do not have the size of g(x0).
template <class F, class G>
Nlp autodiff_nlp(F f, G g, const Eigen::VectorXd& x0, const Eigen::VectorXd& g_lower, const Eigen::VectorXd& g_upper);

// ---------------------------------------------------------------------------------------------
namespace detail {
[[noreturn]] void throw_autodiff_nlp_size(Eigen::Index m, Eigen::Index lower, Eigen::Index upper);
[[noreturn]] void throw_autodiff_nlp_empty();

// Dense lower-triangle structure of an n x n matrix, row by row.
inline void dense_lower(int n, std::vector<int>& rows, std::vector<int>& cols) {
  rows.clear();
  cols.clear();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) {
      rows.push_back(i);
      cols.push_back(j);
    }
}
inline Eigen::VectorXd lower_values(const Eigen::MatrixXd& H) {
  const Eigen::Index n = H.rows();
  Eigen::VectorXd v(n * (n + 1) / 2);
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j <= i; ++j) v[k++] = H(i, j);
  return v;
}
}  // namespace detail

template <class F>
Nlp autodiff_nlp(F f, const Eigen::VectorXd& x0) {
  if (x0.size() == 0) detail::throw_autodiff_nlp_empty();
  Nlp p;
  p.x0 = x0;
  p.f = [f](const Eigen::VectorXd& x) { return static_cast<double>(f(x)); };
  p.grad_f = [f](const Eigen::VectorXd& x) { return ctl::gradient(f, x); };
  detail::dense_lower(static_cast<int>(x0.size()), p.hess_rows, p.hess_cols);
  p.hess_values = [f](const Eigen::VectorXd& x, double sigma, const Eigen::VectorXd&) {
    return Eigen::VectorXd(sigma * detail::lower_values(ctl::hessian(f, x)));
  };
  return p;
}

template <class F, class G>
Nlp autodiff_nlp(F f, G g, const Eigen::VectorXd& x0, const Eigen::VectorXd& g_lower, const Eigen::VectorXd& g_upper) {
  Nlp p = autodiff_nlp(f, x0);
  const Eigen::VectorXd g0 = g(x0);
  const Eigen::Index m = g0.size(), n = x0.size();
  if (g_lower.size() != m || g_upper.size() != m) detail::throw_autodiff_nlp_size(m, g_lower.size(), g_upper.size());
  p.g_lower = g_lower;
  p.g_upper = g_upper;
  p.g = [g](const Eigen::VectorXd& x) { return Eigen::VectorXd(g(x)); };
  for (int i = 0; i < static_cast<int>(m); ++i)
    for (int j = 0; j < static_cast<int>(n); ++j) {
      p.jac_rows.push_back(i);
      p.jac_cols.push_back(j);
    }
  p.jac_values = [g, m](const Eigen::VectorXd& x) {  // one forward sweep per column, stored row by row
    using D = Dual<double>;
    const Eigen::Index nx = x.size();
    Eigen::Matrix<D, Eigen::Dynamic, 1> xd(nx);
    for (Eigen::Index j = 0; j < nx; ++j) xd[j] = D(x[j]);
    Eigen::VectorXd v(m * nx);
    for (Eigen::Index j = 0; j < nx; ++j) {
      xd[j].d = 1.0;
      const Eigen::Matrix<D, Eigen::Dynamic, 1> gx = g(xd);
      for (Eigen::Index i = 0; i < m; ++i) v[i * nx + j] = gx[i].d;
      xd[j].d = 0.0;
    }
    return v;
  };
  p.hess_values = [f, g](const Eigen::VectorXd& x, double sigma, const Eigen::VectorXd& lambda) {
    auto lagrangian = [&](const auto& y) {
      auto s = f(y);
      s *= sigma;
      const auto gy = g(y);
      for (Eigen::Index i = 0; i < gy.size(); ++i) s += lambda[i] * gy[i];
      return s;
    };
    return detail::lower_values(ctl::hessian(lagrangian, x));
  };
  return p;
}

}  // namespace ctl
