// Argument checks and error messages of LagrangianSystem (mechanics.hpp); the equations of
// motion themselves are templates in the header.
#include "ctl/mechanics.hpp"

#include <sstream>
#include <string>

#include "checks.hpp"
#include "ctl/errors.hpp"

namespace ctl::detail {

namespace {
std::string row(const Eigen::VectorXd& v) {
  std::ostringstream out;
  out << "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) out << (i ? ", " : "") << v[i];
  out << "]";
  return out.str();
}
}  // namespace

void check_mechanics_vector(const char* function, const char* argument, const Eigen::VectorXd& v,
                            Eigen::Index expected) {
  if (v.size() != expected) {
    throw DimensionError(std::string(function) + ": " + argument + " must have " + std::to_string(expected) +
                         " entries (got " + std::to_string(v.size()) + ")");
  }
  check::finite(function, argument, v);
}

void check_mechanics_sizes(int dof, int inputs) {
  if (dof < 1 || dof > kMaxDof) {
    throw ValueError("lagrangian_system: dof must be in 1.." + std::to_string(kMaxDof) + " (got " +
                     std::to_string(dof) + ")");
  }
  if (inputs < 0 || inputs > kMaxDof) {
    throw ValueError("lagrangian_system: inputs must be in 0.." + std::to_string(kMaxDof) + " (got " +
                     std::to_string(inputs) + ")");
  }
}

void throw_mass_not_positive(const char* function, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  throw ValueError(std::string(function) + ": the mass matrix M(q, qd) = d2L/dqd2 is not positive definite at q = " +
                   row(q) + ", qd = " + row(qd) + " (is the kinetic energy T positive and L = T - U?)");
}

void throw_forces_size(Eigen::Index given, int dof) {
  throw DimensionError("lagrangian_system: the force law F(q, qd, u) must return " + std::to_string(dof) +
                       " generalized forces (got " + std::to_string(given) + ")");
}

void throw_state_sizes(Eigen::Index x_size, Eigen::Index u_size, int states, int inputs) {
  throw DimensionError("state_derivative: x must have " + std::to_string(states) + " entries and u " +
                       std::to_string(inputs) + " (got " + std::to_string(x_size) + " and " + std::to_string(u_size) + ")");
}

void throw_not_equilibrium(const Eigen::VectorXd& x, const Eigen::VectorXd& u, const Eigen::VectorXd& f, double tol) {
  throw ValueError("linearize: (x0, u0) = (" + row(x) + ", " + row(u) + ") is not an equilibrium: f(x0, u0) = " +
                   row(f) + " exceeds tol = " + std::to_string(tol) + " (use jacobians() away from equilibria)");
}

void throw_linearize_without_inputs() {
  throw DimensionError("linearize: the system has no inputs (m = 0), and a StateSpace needs at least one: "
                       "use jacobians() for A alone");
}

}  // namespace ctl::detail
