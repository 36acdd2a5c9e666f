// optimize.hpp: the Ipopt TNLP behind solve_nlp. Only this file sees Ipopt's headers.
#include "ctl/optimize.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>
#include <utility>

#include "ctl/errors.hpp"
#include "../number_text.hpp"

namespace ctl {

namespace detail {
void throw_autodiff_nlp_size(Eigen::Index m, Eigen::Index lower, Eigen::Index upper) {
  std::ostringstream s;
  s << "autodiff_nlp: g(x0) has " << m << " components but g_lower has " << lower << " and g_upper " << upper;
  throw DimensionError(s.str());
}
void throw_autodiff_nlp_empty() { throw DimensionError("autodiff_nlp: x0 is empty"); }
}  // namespace detail

const char* status_name(NlpStatus status) {
  switch (status) {
    case NlpStatus::solved: return "solved";
    case NlpStatus::solved_acceptable: return "solved_acceptable";
    case NlpStatus::infeasible: return "infeasible";
    case NlpStatus::max_iterations: return "max_iterations";
    case NlpStatus::max_cpu_time: return "max_cpu_time";
    case NlpStatus::diverging: return "diverging";
    case NlpStatus::restoration_failed: return "restoration_failed";
    case NlpStatus::search_direction_too_small: return "search_direction_too_small";
    case NlpStatus::callback_error: return "callback_error";
    case NlpStatus::invalid_number: return "invalid_number";
    case NlpStatus::too_few_degrees_of_freedom: return "too_few_degrees_of_freedom";
    case NlpStatus::error: return "error";
  }
  return "error";
}

namespace {

constexpr double kIpoptInf = 1e19;  // Ipopt's nlp_lower_bound_inf / nlp_upper_bound_inf

double to_ipopt(double bound) { return std::max(-kIpoptInf, std::min(kIpoptInf, bound)); }

using detail::num;

[[noreturn]] void dimension(const std::string& what) { throw DimensionError("solve_nlp: " + what); }
[[noreturn]] void value(const std::string& what) { throw ValueError("solve_nlp: " + what); }

// Bounds of size n (empty: none), no NaN, lower <= upper.
void check_bounds(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, Eigen::Index n, const std::string& name) {
  if (lo.size() != n)
    dimension(name + "_lower has size " + std::to_string(lo.size()) + ", expected " + std::to_string(n));
  if (hi.size() != n)
    dimension(name + "_upper has size " + std::to_string(hi.size()) + ", expected " + std::to_string(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    if (std::isnan(lo[i]) || std::isnan(hi[i]))
      value(name + "_lower(" + std::to_string(i) + ") or " + name + "_upper(" + std::to_string(i) + ") is NaN");
    if (lo[i] > hi[i])
      value(name + "_lower(" + std::to_string(i) + ") = " + num(lo[i]) + " > " + name + "_upper(" + std::to_string(i) +
            ") = " + num(hi[i]));
  }
}

void check_triplets(const std::vector<int>& rows, const std::vector<int>& cols, int nrows, int ncols,
                    const std::string& name, bool lower) {
  if (rows.size() != cols.size())
    dimension(name + "_rows has " + std::to_string(rows.size()) + " entries but " + name + "_cols " +
              std::to_string(cols.size()));
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k] < 0 || rows[k] >= nrows || cols[k] < 0 || cols[k] >= ncols)
      value(name + " entry " + std::to_string(k) + " at (" + std::to_string(rows[k]) + ", " + std::to_string(cols[k]) +
            ") is outside the " + std::to_string(nrows) + " x " + std::to_string(ncols) + " matrix");
    if (lower && cols[k] > rows[k])
      value(name + " entry " + std::to_string(k) + " at (" + std::to_string(rows[k]) + ", " + std::to_string(cols[k]) +
            ") is above the diagonal (give the lower triangle)");
  }
}

// The largest amount by which x or g(x) leaves its bounds.
double violation(const Eigen::VectorXd& x, const Eigen::VectorXd& xl, const Eigen::VectorXd& xu,
                 const Eigen::VectorXd& g, const Eigen::VectorXd& gl, const Eigen::VectorXd& gu) {
  double v = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) v = std::max({v, xl[i] - x[i], x[i] - xu[i]});
  for (Eigen::Index i = 0; i < g.size(); ++i) v = std::max({v, gl[i] - g[i], g[i] - gu[i]});
  return v;
}

// Dense m x n Jacobian from its triplets (repeated positions summed).
Eigen::MatrixXd dense_jacobian(const Nlp& p, const Eigen::VectorXd& values, Eigen::Index m, Eigen::Index n) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, n);
  for (std::size_t k = 0; k < p.jac_rows.size(); ++k) J(p.jac_rows[k], p.jac_cols[k]) += values[static_cast<Eigen::Index>(k)];
  return J;
}

// max |analytic - central difference| / max(1, |difference|) for ∇f, the Jacobian and ∇²L(x0, 1, 1).
double derivative_error(const Nlp& p, const Eigen::VectorXd& x0, Eigen::Index m, bool hessian) {
  const Eigen::Index n = x0.size();
  auto rel = [](double a, double b) { return std::abs(a - b) / std::max(1.0, std::abs(b)); };
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(m);
  auto grad_lagrangian = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd gl = p.grad_f(x);
    if (m > 0) gl += dense_jacobian(p, p.jac_values(x), m, n).transpose() * ones;
    return gl;
  };
  const Eigen::VectorXd grad = p.grad_f(x0);
  const Eigen::MatrixXd J = m > 0 ? dense_jacobian(p, p.jac_values(x0), m, n) : Eigen::MatrixXd(0, n);
  Eigen::MatrixXd H;
  if (hessian) {
    const Eigen::VectorXd hv = p.hess_values(x0, 1.0, ones);
    H = Eigen::MatrixXd::Zero(n, n);
    for (std::size_t k = 0; k < p.hess_rows.size(); ++k) {
      H(p.hess_rows[k], p.hess_cols[k]) += hv[static_cast<Eigen::Index>(k)];
      if (p.hess_rows[k] != p.hess_cols[k]) H(p.hess_cols[k], p.hess_rows[k]) += hv[static_cast<Eigen::Index>(k)];
    }
  }
  double err = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double h = 6e-6 * std::max(1.0, std::abs(x0[j]));
    Eigen::VectorXd xp = x0, xm = x0;
    xp[j] += h;
    xm[j] -= h;
    err = std::max(err, rel(grad[j], (p.f(xp) - p.f(xm)) / (2 * h)));
    if (m > 0) {
      const Eigen::VectorXd dg = (p.g(xp) - p.g(xm)) / (2 * h);
      for (Eigen::Index i = 0; i < m; ++i) err = std::max(err, rel(J(i, j), dg[i]));
    }
    if (hessian) {
      const Eigen::VectorXd dl = (grad_lagrangian(xp) - grad_lagrangian(xm)) / (2 * h);
      for (Eigen::Index i = 0; i < n; ++i) err = std::max(err, rel(H(i, j), dl[i]));
    }
  }
  return err;
}

// The TNLP: copies of the problem's data, callbacks guarded so that no exception reaches Ipopt.
class Adapter : public Ipopt::TNLP {
 public:
  Adapter(const Nlp& p, const Eigen::VectorXd& xl, const Eigen::VectorXd& xu, bool exact)
      : p_(p), xl_(xl), xu_(xu), exact_(exact), n_(p.x0.size()), m_(p.g_lower.size()), x_(p.x0) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = static_cast<Ipopt::Index>(n_);
    m = static_cast<Ipopt::Index>(m_);
    nnz_jac = m_ > 0 ? static_cast<Ipopt::Index>(p_.jac_rows.size()) : 0;
    nnz_h = exact_ ? static_cast<Ipopt::Index>(p_.hess_rows.size()) : 0;
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override {
    for (Ipopt::Index i = 0; i < n; ++i) {
      x_l[i] = to_ipopt(xl_[i]);
      x_u[i] = to_ipopt(xu_[i]);
    }
    for (Ipopt::Index i = 0; i < m; ++i) {
      g_l[i] = to_ipopt(p_.g_lower[i]);
      g_u[i] = to_ipopt(p_.g_upper[i]);
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L,
                          Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) override {
    if (init_x)
      for (Ipopt::Index i = 0; i < n; ++i) x[i] = p_.x0[i];
    if (init_z)
      for (Ipopt::Index i = 0; i < n; ++i) z_L[i] = z_U[i] = 0.0;
    if (init_lambda)
      for (Ipopt::Index i = 0; i < m; ++i) lambda[i] = 0.0;
    return true;
  }

  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj) override {
    return guard("f", [&] { obj = p_.f(load(x)); });
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad) override {
    return guard("grad_f", [&] {
      const Eigen::VectorXd v = p_.grad_f(load(x));
      sized(v, n, "grad_f");
      std::copy(v.data(), v.data() + n, grad);
    });
  }

  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) override {
    if (m == 0) return true;
    return guard("g", [&] {
      const Eigen::VectorXd v = p_.g(load(x));
      sized(v, m, "g");
      std::copy(v.data(), v.data() + m, g);
    });
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index nele, Ipopt::Index* rows,
                  Ipopt::Index* cols, Ipopt::Number* values) override {
    if (nele == 0) return true;
    if (values == nullptr) {
      std::copy(p_.jac_rows.begin(), p_.jac_rows.end(), rows);
      std::copy(p_.jac_cols.begin(), p_.jac_cols.end(), cols);
      return true;
    }
    return guard("jac_values", [&] {
      const Eigen::VectorXd v = p_.jac_values(load(x));
      sized(v, nele, "jac_values");
      std::copy(v.data(), v.data() + nele, values);
    });
  }

  bool eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number sigma, Ipopt::Index m,
              const Ipopt::Number* lambda, bool, Ipopt::Index nele, Ipopt::Index* rows, Ipopt::Index* cols,
              Ipopt::Number* values) override {
    if (!exact_) return false;
    if (values == nullptr) {
      std::copy(p_.hess_rows.begin(), p_.hess_rows.end(), rows);
      std::copy(p_.hess_cols.begin(), p_.hess_cols.end(), cols);
      return true;
    }
    if (nele == 0) return true;
    return guard("hess_values", [&] {
      lambda_ = Eigen::Map<const Eigen::VectorXd>(lambda, m);
      const Eigen::VectorXd v = p_.hess_values(load(x), sigma, lambda_);
      sized(v, nele, "hess_values");
      std::copy(v.data(), v.data() + nele, values);
    });
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Index,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    return !failed_;  // a callback that threw stops the solve (User_Requested_Stop)
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number* z_L,
                         const Ipopt::Number* z_U, Ipopt::Index m, const Ipopt::Number* g,
                         const Ipopt::Number* lambda, Ipopt::Number obj, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    finalized_ = true;
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    z_lower_ = Eigen::Map<const Eigen::VectorXd>(z_L, n);
    z_upper_ = Eigen::Map<const Eigen::VectorXd>(z_U, n);
    g_ = m > 0 ? Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(g, m)) : Eigen::VectorXd(0);
    lambda_ = m > 0 ? Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(lambda, m)) : Eigen::VectorXd(0);
    objective_ = obj;
  }

  bool failed() const { return failed_; }
  bool finalized() const { return finalized_; }
  const std::string& failure() const { return failure_; }
  int iterations() const { return iterations_; }
  const Eigen::VectorXd& x() const { return x_; }
  const Eigen::VectorXd& g() const { return g_; }
  const Eigen::VectorXd& lambda() const { return lambda_; }
  const Eigen::VectorXd& z_lower() const { return z_lower_; }
  const Eigen::VectorXd& z_upper() const { return z_upper_; }
  double objective() const { return objective_; }

 private:
  const Eigen::VectorXd& load(const Ipopt::Number* x) {
    xbuf_ = Eigen::Map<const Eigen::VectorXd>(x, n_);
    return xbuf_;
  }
  static void sized(const Eigen::VectorXd& v, Ipopt::Index want, const char* name) {
    if (v.size() != want)
      throw DimensionError(std::string(name) + " returned " + std::to_string(v.size()) + " values, expected " +
                           std::to_string(want));
  }
  // Runs a user callback; an exception is recorded and turns into `false` (and stops the solve).
  template <class Fn>
  bool guard(const char* name, Fn&& fn) {
    if (failed_) return false;
    try {
      fn();
      return true;
    } catch (const std::exception& e) {
      failure_ = std::string(name) + " threw at iteration " + std::to_string(iterations_) + ": " + e.what();
    } catch (...) {
      failure_ = std::string(name) + " threw a non-standard exception at iteration " + std::to_string(iterations_);
    }
    failed_ = true;
    return false;
  }

  const Nlp& p_;
  Eigen::VectorXd xl_, xu_;
  bool exact_;
  Eigen::Index n_, m_;
  Eigen::VectorXd xbuf_, x_, g_, lambda_, z_lower_, z_upper_;
  double objective_ = std::numeric_limits<double>::quiet_NaN();
  int iterations_ = 0;
  bool failed_ = false, finalized_ = false;
  std::string failure_;
};

NlpStatus map_status(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return NlpStatus::solved;
    case Ipopt::Solved_To_Acceptable_Level:
    case Ipopt::Feasible_Point_Found: return NlpStatus::solved_acceptable;
    case Ipopt::Infeasible_Problem_Detected: return NlpStatus::infeasible;
    case Ipopt::Search_Direction_Becomes_Too_Small: return NlpStatus::search_direction_too_small;
    case Ipopt::Diverging_Iterates: return NlpStatus::diverging;
    case Ipopt::Maximum_Iterations_Exceeded: return NlpStatus::max_iterations;
    case Ipopt::Maximum_CpuTime_Exceeded: return NlpStatus::max_cpu_time;
    case Ipopt::Restoration_Failed: return NlpStatus::restoration_failed;
    case Ipopt::Invalid_Number_Detected: return NlpStatus::invalid_number;
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return NlpStatus::too_few_degrees_of_freedom;
    default: return NlpStatus::error;
  }
}

std::string describe(NlpStatus s, Ipopt::ApplicationReturnStatus raw, const NlpOptions& o) {
  switch (s) {
    case NlpStatus::solved: return "solved to tolerance " + num(o.tolerance);
    case NlpStatus::solved_acceptable:
      return raw == Ipopt::Feasible_Point_Found ? "a feasible point of the square system was found"
                                                : "solved to Ipopt's acceptable level only (not to tolerance " +
                                                      num(o.tolerance) + ")";
    case NlpStatus::infeasible: return "the problem is locally infeasible: Ipopt converged to a minimizer of the violation";
    case NlpStatus::max_iterations: return "stopped at the iteration limit " + std::to_string(o.max_iterations);
    case NlpStatus::max_cpu_time: return "stopped at the CPU time limit " + num(o.max_cpu_time) + " s";
    case NlpStatus::diverging: return "the iterates diverge (is the objective unbounded below?)";
    case NlpStatus::restoration_failed: return "the feasibility restoration phase failed";
    case NlpStatus::search_direction_too_small: return "the search direction became too small to make progress";
    case NlpStatus::invalid_number: return "a function returned NaN or Inf";
    case NlpStatus::too_few_degrees_of_freedom: return "more equality constraints than free variables";
    case NlpStatus::callback_error: return "a user function failed";
    case NlpStatus::error: break;
  }
  return "Ipopt failed (ApplicationReturnStatus " + std::to_string(static_cast<int>(raw)) + ")";
}

// x0 and the bounds of x with the empty ones made ±inf, after the checks of the problem's shape.
struct CheckedBounds {
  Eigen::VectorXd xl, xu;
};

// The checks of the problem: x0, the bounds, the functions and the Jacobian's structure.
CheckedBounds check_problem(const Nlp& p) {
  const Eigen::Index n = p.x0.size(), m = p.g_lower.size();
  if (n == 0) dimension("x0 is empty");
  for (Eigen::Index i = 0; i < n; ++i)
    if (!std::isfinite(p.x0[i])) value("x0(" + std::to_string(i) + ") = " + num(p.x0[i]) + " is not finite");
  const double inf = std::numeric_limits<double>::infinity();
  CheckedBounds b{p.x_lower.size() == 0 ? Eigen::VectorXd::Constant(n, -inf) : p.x_lower,
                  p.x_upper.size() == 0 ? Eigen::VectorXd::Constant(n, inf) : p.x_upper};
  check_bounds(b.xl, b.xu, n, "x");
  check_bounds(p.g_lower, p.g_upper, m, "g");
  if (!p.f) value("the objective f is empty");
  if (!p.grad_f) value("the gradient grad_f is empty");
  if (m > 0 && !p.g) value("g is empty but g_lower has " + std::to_string(m) + " entries");
  if (m > 0 && !p.jac_values) value("jac_values is empty but there are " + std::to_string(m) + " constraints");
  check_triplets(p.jac_rows, p.jac_cols, static_cast<int>(m), static_cast<int>(n), "jac", false);
  return b;
}

// The checks of the options; returns whether the Hessian is exact (its structure then checked).
bool check_options(const Nlp& p, const NlpOptions& o) {
  if (!(o.tolerance > 0)) value("options.tolerance = " + num(o.tolerance) + " must be > 0");
  if (o.max_iterations < 0) value("options.max_iterations = " + std::to_string(o.max_iterations) + " must be >= 0");
  if (o.print_level < 0 || o.print_level > 12)
    value("options.print_level = " + std::to_string(o.print_level) + " must be in 0..12");
  if (!(o.max_cpu_time > 0)) value("options.max_cpu_time = " + num(o.max_cpu_time) + " must be > 0");
  bool exact = false;
  switch (o.hessian) {
    case NlpHessian::automatic: exact = static_cast<bool>(p.hess_values); break;
    case NlpHessian::exact:
      if (!p.hess_values) value("options.hessian = exact but hess_values is empty");
      exact = true;
      break;
    case NlpHessian::limited_memory: exact = false; break;
  }
  const Eigen::Index n = p.x0.size();
  if (exact) check_triplets(p.hess_rows, p.hess_cols, static_cast<int>(n), static_cast<int>(n), "hess", true);
  return exact;
}

// The user's functions once at x0, outside Ipopt (sizes are part of the problem's shape), then
// with options.derivative_check the derivative check (its error into check_error). Returns
// "" or what threw ("grad_f threw at x0: ..."); throws DimensionError for a wrong size when
// nothing threw.
std::string evaluate_at_x0(const Nlp& p, bool exact, bool derivative_check, double& check_error) {
  const Eigen::Index n = p.x0.size(), m = p.g_lower.size();
  std::string stage, wrong;
  auto expect = [&](Eigen::Index got, Eigen::Index want) {
    if (got != want && wrong.empty())
      wrong = stage + "(x0) has " + std::to_string(got) + " values, expected " + std::to_string(want);
  };
  const auto threw = [&](const std::string& what) { return stage + " threw at x0: " + what; };
  try {
    stage = "f";
    (void)p.f(p.x0);
    stage = "grad_f";
    expect(p.grad_f(p.x0).size(), n);
    if (m > 0) {
      stage = "g";
      expect(p.g(p.x0).size(), m);
      stage = "jac_values";
      expect(p.jac_values(p.x0).size(), static_cast<Eigen::Index>(p.jac_rows.size()));
    }
    if (exact) {
      stage = "hess_values";
      expect(p.hess_values(p.x0, 1.0, Eigen::VectorXd::Zero(m)).size(), static_cast<Eigen::Index>(p.hess_rows.size()));
    }
  } catch (const std::exception& e) {
    return threw(e.what());
  } catch (...) {
    return threw("a non-standard exception");
  }
  if (!wrong.empty()) dimension(wrong);
  if (!derivative_check) return "";
  stage = "the derivative check";
  try {
    check_error = derivative_error(p, p.x0, m, exact);
  } catch (const std::exception& e) {
    return threw(e.what());
  } catch (...) {
    return threw("a non-standard exception");
  }
  return "";
}

// Ipopt with the options o on tnlp (no ipopt.opt file, no banner).
Ipopt::ApplicationReturnStatus run_ipopt(const NlpOptions& o, bool exact, const Ipopt::SmartPtr<Adapter>& tnlp) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::SmartPtr<Ipopt::OptionsList> opt = app->Options();
  opt->SetStringValue("sb", "yes");
  opt->SetIntegerValue("print_level", o.print_level);
  opt->SetNumericValue("tol", o.tolerance);
  opt->SetIntegerValue("max_iter", o.max_iterations);
  opt->SetNumericValue("max_cpu_time", o.max_cpu_time);
  opt->SetNumericValue("nlp_lower_bound_inf", -kIpoptInf);
  opt->SetNumericValue("nlp_upper_bound_inf", kIpoptInf);
  opt->SetStringValue("hessian_approximation", exact ? "exact" : "limited-memory");
  Ipopt::ApplicationReturnStatus raw = app->Initialize("");  // "": read no ipopt.opt file
  if (raw == Ipopt::Solve_Succeeded) raw = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp)));
  return raw;
}

// Ipopt's outcome into r: status, iterations, the point and multipliers (zeros when Ipopt gave
// none), f, g and the violation at the returned point, and the message.
void collect(NlpResult& r, const Adapter& tnlp, Ipopt::ApplicationReturnStatus raw, const Nlp& p, const CheckedBounds& b,
             const NlpOptions& o) {
  const Eigen::Index n = p.x0.size(), m = p.g_lower.size();
  r.status = tnlp.failed() ? NlpStatus::callback_error : map_status(raw);
  r.iterations = tnlp.iterations();
  if (tnlp.finalized()) {
    r.x = tnlp.x();
    r.objective = tnlp.objective();
    r.g = tnlp.g();
    r.lambda = tnlp.lambda();
    r.z_lower = tnlp.z_lower();
    r.z_upper = tnlp.z_upper();
  } else {
    r.lambda = Eigen::VectorXd::Zero(m);
    r.z_lower = r.z_upper = Eigen::VectorXd::Zero(n);
  }
  try {  // f and g at the returned point (they may be what failed)
    if (!tnlp.finalized()) r.objective = p.f(r.x);
    if (r.g.size() != m) r.g = m > 0 ? p.g(r.x) : Eigen::VectorXd(0);
    r.constraint_violation = violation(r.x, b.xl, b.xu, r.g, p.g_lower, p.g_upper);
  } catch (...) {  // the failure is already in the status; the violation stays NaN
  }
  r.message = "solve_nlp: " + describe(r.status, raw, o);
  if (r.status == NlpStatus::callback_error) r.message += ": " + tnlp.failure();
  r.message += " after " + std::to_string(r.iterations) + " iterations; f = " + num(r.objective) +
               ", max constraint violation " + num(r.constraint_violation);
}

}  // namespace

NlpResult solve_nlp(const Nlp& p, const NlpOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  const CheckedBounds b = check_problem(p);
  const bool exact = check_options(p, o);
  NlpResult r;
  r.x = p.x0;
  const std::string failure = evaluate_at_x0(p, exact, o.derivative_check, r.derivative_error);
  if (!failure.empty()) {
    r.status = NlpStatus::callback_error;
    r.message = "solve_nlp: " + failure;
    r.solve_seconds = seconds();
    return r;
  }
  Ipopt::SmartPtr<Adapter> tnlp = new Adapter(p, b.xl, b.xu, exact);
  const Ipopt::ApplicationReturnStatus raw = run_ipopt(o, exact, tnlp);
  collect(r, *tnlp, raw, p, b, o);
  r.solve_seconds = seconds();
  return r;
}

}  // namespace ctl
