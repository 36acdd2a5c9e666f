#pragma once
// Checks of the values a program prints under --json, shared by the program and exercise tests:
// a transfer function by its values, a set of complex numbers in any order, a polynomial
// coefficient by coefficient (each adds GoogleTest failures that name what differs); and the
// references they are checked against, computed with Eigen alone.
#include <Eigen/Core>
#include <complex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ctl_test {

// The JSON transfer function {num, den} equals n/d (descending powers) as a rational function:
// their values at a few complex points agree within tol (relative to max(1, |n/d|)).
void expect_tf(const nlohmann::json& G, const std::vector<double>& n, const std::vector<double>& d, double tol = 1e-9);

// got and want hold the same values in any order: each expected value is matched once, within tol.
void expect_same_set(std::vector<std::complex<double>> got, const std::vector<std::complex<double>>& want, double tol);

// Coefficient-wise comparison relative to max(1, |want_k|).
void expect_poly(const std::vector<double>& got, const std::vector<double>& want, double tol, const std::string& what);

// c(sI - A)⁻¹b + d at s, by a dense solve (one input, one output).
std::complex<double> ss_value(const Eigen::MatrixXd& A, const Eigen::MatrixXd& b, const Eigen::MatrixXd& c, double d,
                              std::complex<double> s);

// The Krylov matrix (b, Ab, ..., A^(n-1)b) of a column b: the controllability matrix (7-5).
Eigen::MatrixXd krylov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& b);

// Rank of a matrix with small integer entries by full pivoting (exact in floating point for these sizes).
int int_rank(const Eigen::MatrixXd& M);

// det(sI - M) in descending powers by the Faddeev-LeVerrier recursion
// N₁ = I, c_{n-k} = -tr(M N_k)/k, N_{k+1} = M N_k + c_{n-k} I.
std::vector<double> charpoly(const Eigen::MatrixXd& M);

// The product of two polynomials (descending powers), and (s - p)^n.
std::vector<double> conv(const std::vector<double>& a, const std::vector<double>& b);
std::vector<double> repeated_root(double p, int n);

// Ackermann's formula written out: K = e_nᵀ ctrb(A, b)⁻¹ ∏(A - pᵢI), the gain of u = -Kx placing
// the real poles pᵢ.
Eigen::MatrixXd ackermann(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const std::vector<double>& poles);

// ∫₀^∞ x'Wx dt along x' = Fx from x0 (F stable): x0'Xx0 with F'X + XF + W = 0, solved as the
// Kronecker system (I ⊗ F' + F' ⊗ I) vec X = -vec W.
double quadratic_integral(const Eigen::MatrixXd& F, const Eigen::MatrixXd& W, const Eigen::VectorXd& x0);

// Samples of e^{Ft}x0 on t = 0, dt, ..., t_end (by powers of e^{F dt}, Eigen's matrix exponential).
std::vector<Eigen::VectorXd> trajectory(const Eigen::MatrixXd& F, const Eigen::VectorXd& x0, double t_end, double dt);

}  // namespace ctl_test
