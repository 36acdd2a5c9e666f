#pragma once
// 演習4「システムの時間応答をみる」: the item functions, shared by the skeleton
// (exercises/ex04.cpp) and the reference solution (solutions/ex04.cpp). The program ex04 (or
// ex04_solution) reads the data (the lecture's, or --input FILE.json), calls these functions and
// prints their answers. Responses are given on a uniform time grid t (entry k at time t(k)).
#include <ctl/response.hpp>
#include <ctl/state_space.hpp>
#include <ctl/transfer_function.hpp>

#include <Eigen/Core>
#include <string>
#include <vector>

namespace ex04 {

// 4-1 1): e^{At} (4-3) at each time of `times` (one matrix per time; at t = 0 it is I, (4-4)).
std::vector<Eigen::MatrixXd> item1_exponential(const Eigen::MatrixXd& A, const Eigen::VectorXd& times);

// 4-1 2): the truncated series T_n = I + At/1! + ... + (At)ⁿ/n! (4-3) against e^{At} at time t.
// errors(n) = ‖T_n - e^{At}‖_F / ‖e^{At}‖_F (relative, Frobenius norm) and entry_errors(n) =
// max_ij |(T_n - e^{At})_ij| (absolute, the largest entry) for n = 0 .. max_order; order = the
// smallest n with errors(n) <= tolerance (-1 when none up to max_order).
struct TaylorAnswer {
  Eigen::VectorXd errors, entry_errors;
  int order = -1;
};
TaylorAnswer item2_taylor(const Eigen::MatrixXd& A, double t, int max_order, double tolerance);

// 4-1 3) - 5) at one time t: 3) (e^{At})⁻¹ and e^{-At} (4-5); 4) d/dt e^{At}, computed from
// e^{At} itself (e.g. a difference quotient), and A e^{At} (4-7); 5) the inverse Laplace transform
// of (sI - A)⁻¹ (entry by entry, by partial fractions) at t (4-6).
struct Identities {
  Eigen::MatrixXd inverse, exp_minus, derivative, A_exp, inverse_laplace;
};
std::vector<Identities> item3_identities(const Eigen::MatrixXd& A, const Eigen::VectorXd& times);

// 4-2: the response of ode(0)·ÿ + ode(1)·ẏ + ode(2)·y = u to the constant input u from
// y(0) = ẏ(0) = 0, on the grid t, three ways: i) solving the differential equation (homogeneous
// plus particular solution), ii) G(s) = Y(s)/U(s) and the inverse Laplace transform of G(s)·u/s,
// iii) a state equation (sys, any realization of G with y = Cx) and its solution (4-2).
struct ThreeWays {
  ctl::TransferFunction G;
  ctl::StateSpace sys;
  Eigen::VectorXd ode, laplace, state;
};
ThreeWays item4_three_ways(const Eigen::VectorXd& ode, double u, const Eigen::VectorXd& t);

// 4-3, 4-4: 1/(s² + as + b) (a, b > 0: stable): its two poles, their kind ("real": two distinct
// real poles, "double": a double pole, a² = 4b; "complex": a conjugate pair), the unit-step
// response y on t and its characteristics (MATLAB's stepinfo of the system, final value 1/b):
// rise time (10 → 90 %), settling time (2 %), overshoot [%], peak and peak time.
struct SecondOrder {
  Eigen::VectorXcd poles;
  std::string kind;
  Eigen::VectorXd step;
  ctl::StepInfo info;
};
SecondOrder item5_second_order(double a, double b, const Eigen::VectorXd& t);

}  // namespace ex04
