// The bad-input corpus (CTest label badinput): every public ctl:: function called with inputs a
// user can get wrong. Each row expects a ctl::Error of one kind whose message contains the
// function's name and the argument's; a wrong kind, a vague message, another exception, a crash,
// an abort or a returned answer fails the row. The rows live in cases_*.cpp, one file per group
// of headers; borderline inputs that are accepted on purpose are in test_borderline.cpp.
//
// Coverage, header by header (lib/include/ctl):
//   linalg.hpp        rank (both overloads), null_space, singular_values, cond, norm1, default_tolerance
//   polynomial.hpp    roots, poly, charpoly, polyval (real and complex), conv, deconv, polyder, polyadd,
//                     trim_leading_zeros, degree, routh
//   expm.hpp          expm, expm_taylor
//   state_space.hpp   ss (both overloads), ss2ss, controllable_canonical, observable_canonical, dual
//   transfer_function.hpp  tf, series, parallel, feedback, minreal, dcgain, residue,
//                     impulse_from_residues, tf2ss, ss2tf (TransferFunction::operator() returns the
//                     IEEE quotient at a pole by design: test_borderline.cpp)
//   analysis.hpp      pole, zero (model and G), is_stable (model and G), ctrb, obsv,
//                     controllability_staircase, is_controllable, is_observable, controllable_rank,
//                     observable_rank, is_stabilizable, is_detectable
//   response.hpp      c2d, default_time_vector, initial, step, impulse, lsim (model and G), stepinfo
//                     (samples and G)
//   frequency.hpp     freqresp, bode, logspace, allmargin, margin (loop and data), bandwidth (G and model)
//   damp.hpp          damp (model and G)
//   pade.hpp          pade
//   norms.hpp         h2norm, hinfnorm (model and G), sigma
//   model_reduction.hpp  minreal (model), hsvd, balreal, modred, balred
//   modal_form.hpp    modal_form
//   ode.hpp           rk4, dopri45, close_loop
//   lyapunov_function.hpp  lyapunov_trace
//   placement.hpp     acker, place, place_checked, placement_errors
//   riccati.hpp       care (with and without N), care_checked, care_residual, dare, dare_checked, lyap,
//                     sylvester, dlyap, gram (type enum, char, matrices)
//   regulator.hpp     lqr (matrices, N, model), dlqr, lqe, dlqe
//   kalman.hpp        simulate_kalman
//   observer.hpp      observer_gain, observer_gain_acker, full_order_observer, minimal_observer (both),
//                     observer_regulator
//   servo.hpp         system_type, steady_state_error, servo_augment, servo_place, servo_lqr
//   mechanics.hpp     lagrangian_system, mass_matrix, accelerations, derivative, linearize
//   optimize.hpp      solve_nlp, autodiff_nlp
//   collocation.hpp   solve_ocp, ocp_control
//   figure.hpp        Figure::write, Axes::add, bode_figure
// Not in the corpus: autodiff.hpp (Dual arithmetic and derivative/gradient/jacobian/hessian take any
// callable and any point: no argument can be wrong), checks.hpp (the checks themselves, exercised by
// every row), errors.hpp (the classes), report.hpp (console formatting; parse_options exits 2 on a
// bad option by design, tested by the program tests).
#include <gtest/gtest.h>

#include <ctl/ctl.hpp>
#include <ctl/collocation.hpp>

#include <cmath>
#include <limits>
#include <set>

#include "badinput_case.hpp"
#include "expect_error.hpp"

namespace badinput {

Eigen::MatrixXd mat(Eigen::Index rows, Eigen::Index cols, std::initializer_list<double> values) {
  Eigen::MatrixXd M(rows, cols);
  auto it = values.begin();
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j) M(i, j) = *it++;
  return M;
}

Eigen::VectorXcd cvec(std::initializer_list<std::complex<double>> values) {
  Eigen::VectorXcd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (std::complex<double> x : values) v(i++) = x;
  return v;
}

double nan() { return std::numeric_limits<double>::quiet_NaN(); }
double inf() { return std::numeric_limits<double>::infinity(); }

namespace {

// The row's call throws E whose message starts with the function (checks.hpp: "<function>:
// <argument> ...") and contains every word of the row.
template <class E>
void expect_row(const Case& c) {
  std::vector<std::string> parts = c.words;
  parts.push_back("^" + c.words.front() + ":");
  EXPECT_THROW_MESSAGE(c.call(), E, parts) << c.id;
}

std::vector<Case> all_cases() {
  std::vector<Case> all;
  for (auto group : {linalg_polynomial_expm_cases, model_cases, response_cases, design_cases, nonlinear_cases,
                     analysis_function_cases, interconnect_cases}) {
    std::vector<Case> g = group();
    all.insert(all.end(), g.begin(), g.end());
  }
  return all;
}

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, ThrowsTheRightKindNamingFunctionAndArgument) {
  const Case& c = GetParam();
  switch (c.kind) {
    case Kind::Dimension: return expect_row<ctl::DimensionError>(c);
    case Kind::Value: return expect_row<ctl::ValueError>(c);
    case Kind::Structure: return expect_row<ctl::StructureError>(c);
    case Kind::Convergence: return expect_row<ctl::ConvergenceError>(c);
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(all_cases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.id; });

TEST(BadInputCorpus, HasAtLeastOneHundredDistinctRows) {
  const std::vector<Case> all = all_cases();
  EXPECT_GE(all.size(), 100u);
  std::set<std::string> ids;
  for (const Case& c : all) ids.insert(c.id);
  EXPECT_EQ(ids.size(), all.size()) << "duplicate row ids";
}

}  // namespace
}  // namespace badinput
