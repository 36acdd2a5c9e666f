#pragma once
// What the exercises' graders (grading/exNN.cpp) share: random data for their variants, reference
// responses computed with ctl, and the checks of answers that several exercises ask for (transfer
// functions by their values, state equations, sampled runs and their peaks, gains that place poles).
#include <Eigen/Dense>
#include <complex>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "grader.hpp"

namespace grade {

// ---------------------------------------------------------------------------------------------
// Random data
// ---------------------------------------------------------------------------------------------

// An n x m matrix of entries uniform in [lo, hi], rounded to 0.01.
Eigen::MatrixXd random_matrix(std::mt19937_64& g, Eigen::Index n, Eigen::Index m, double lo = -2.0, double hi = 2.0);

// A random controllable (A, b) with n states, reasonably conditioned (the answers of any correct
// method then agree to far better than the tolerances).
void random_controllable(std::mt19937_64& g, Eigen::Index n, Eigen::MatrixXd& A, Eigen::MatrixXd& b);

// The real block-diagonal matrix of modes: the real ones, then the pair σ ± jω as [σ ω; -ω σ]
// (a random A = T J T⁻¹ has them as its eigenvalues).
Eigen::MatrixXd real_modes(const std::vector<double>& real, double sigma, double omega);

// x rounded to a multiple of step.
double round_to(double x, double step);

// ---------------------------------------------------------------------------------------------
// Reference responses (exact: matrix exponentials)
// ---------------------------------------------------------------------------------------------

// x(t) = e^{At} x0.
Eigen::VectorXd x_at(const Eigen::MatrixXd& A, const Eigen::VectorXd& x0, double t);

// x(t) of x' = Ax + b·1 from 0: the upper block of e^{[A b; 0 0]t}[0; 1].
Eigen::VectorXd step_state(const Eigen::MatrixXd& A, const Eigen::MatrixXd& b, double t);

// The states of x' = Fx from x0 at the sample times (one row per time).
Eigen::MatrixXd free_states(const Eigen::MatrixXd& F, const Eigen::VectorXd& x0, const Eigen::VectorXd& times);

// ---------------------------------------------------------------------------------------------
// Transfer functions compared by their values (independent of the form of the answer)
// ---------------------------------------------------------------------------------------------

using Tf = std::function<std::complex<double>(std::complex<double>)>;

// c(sI - A)⁻¹b + d at s.
std::complex<double> ss_value(const Eigen::MatrixXd& A, const Eigen::MatrixXd& b, const Eigen::MatrixXd& c, double d,
                              std::complex<double> s);

// The function num(s)/den(s) of an answer's {num, den}.
Tf tf_of(const json& tf, const std::string& what);

// got(s) against want(s) at a few complex points away from the poles of the exercises' systems.
bool same_values(const std::string& what, const Tf& got, const Tf& want);

// The state equation {A, B, C, D} of an answer (one input, one output) against the transfer function want.
bool same_realization(const std::string& what, const json& sys, const Tf& want, Eigen::Index order);

// ---------------------------------------------------------------------------------------------
// Runs and designs
// ---------------------------------------------------------------------------------------------

// The samples of a run in the answer, checked against states X (one row per sample time): x,
// y = cx and, with K, u = -Kx, each within rtol of its largest value (at least 1).
bool check_run(const std::string& what, const json& run, const Eigen::MatrixXd& X, const Eigen::MatrixXd& c,
               const Eigen::MatrixXd* K, double rtol);

// The peaks of |y| and |u| = |Kx| of x' = Fx, y = cx from x0 over the grid 0:dt:t_end of the data
// (ctl::initial on the same grid) against the run's peak_y and peak_u, within rtol.
bool check_peaks(const std::string& what, const json& run, const Eigen::MatrixXd& F, const Eigen::MatrixXd& b,
                 const Eigen::MatrixXd& c, const Eigen::MatrixXd& K, const Eigen::VectorXd& x0, const json& data, double rtol);

// A gain that places poles: |sI - F| of the closed loop F must be `want`, the polynomial of the
// poles. The coefficients are compared (not eigenvalues: a repeated pole's computed eigenvalues
// scatter by eps^(1/4)). When `flipped` (the loop with the gain's sign reversed) has the poles,
// the failure is `sign_hint`; otherwise `compared` names the polynomials compared.
bool places_poles(const std::string& what, const Eigen::MatrixXd& F, const Eigen::MatrixXd& flipped, const Eigen::VectorXd& want,
                  const std::string& sign_hint, const std::string& compared);

}  // namespace grade
