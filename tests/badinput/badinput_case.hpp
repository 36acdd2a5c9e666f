#pragma once
// One row of the bad-input corpus: a call of a public ctl:: function with an argument a user can
// get wrong, the ctl::Error kind it must throw and the words its message must contain (the
// function's name and the argument's), and the small matrix builders the rows are written with.
#include <Eigen/Core>
#include <complex>
#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

#include <ctl/linalg.hpp>

namespace badinput {

/// The kinds of ctl::Error (errors.hpp).
enum class Kind { Dimension, Value, Structure, Convergence };

struct Case {
  std::string id;                  ///< function_what (a valid GoogleTest name)
  Kind kind;                       ///< the exception class expected
  std::vector<std::string> words;  ///< substrings of what(): the function, the argument
  std::function<void()> call;
};

/// The rows, grouped by header (one function per header file of the corpus).
std::vector<Case> linalg_polynomial_expm_cases();
std::vector<Case> model_cases();     // state_space.hpp, transfer_function.hpp, analysis.hpp
std::vector<Case> response_cases();  // response.hpp, frequency.hpp, ode.hpp, lyapunov_function.hpp
std::vector<Case> design_cases();    // placement, riccati, regulator, kalman, observer, servo
std::vector<Case> nonlinear_cases(); // mechanics, optimize, collocation, figure
std::vector<Case> analysis_function_cases();  // damp, pade, norms, model_reduction, modal_form, margins
std::vector<Case> interconnect_cases();  // interconnect, transfer_matrix, model_frequency, zpk

/// Row-major matrix from a list of values (rows x cols).
Eigen::MatrixXd mat(Eigen::Index rows, Eigen::Index cols, std::initializer_list<double> values);
/// Column vector from a list (the library's).
using ctl::vec;
/// Complex column vector.
Eigen::VectorXcd cvec(std::initializer_list<std::complex<double>> values);
/// NaN and +Inf.
double nan();
double inf();

}  // namespace badinput
