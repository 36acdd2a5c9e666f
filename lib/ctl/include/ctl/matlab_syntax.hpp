#pragma once
/// \file matlab_syntax.hpp
/// Writing models as in MATLAB: braced lists for coefficients and matrices, the Laplace variable
/// s with + - * / on transfer functions and numbers, and feedback(L) with H = 1.
///
///   auto G = ctl::tf(1, {1, a, b});                   // tf(1, [1 a b])
///   auto s = ctl::tf_s();  auto H = 1 / (s * s + a * s + b);
///   auto T = ctl::feedback(K * G);                     // K G / (1 + K G)
///   auto r = ctl::roots({1, 0, 1});                    // roots([1 0 1])
///   auto sys = ctl::ss({{0, 1}, {-2, -3}}, {{0}, {1}}, {{1, 0}}, {{0}});
/// Each is the function of transfer_function.hpp, polynomial.hpp or state_space.hpp it names, with
/// that function's checks and errors.
#include <complex>
#include <initializer_list>

#include "ctl/state_space.hpp"
#include "ctl/transfer_function.hpp"

namespace ctl {

/// Coefficients in descending powers, as MATLAB's [1 a b].
using Coefficients = std::initializer_list<double>;
/// A matrix as its rows, as MATLAB's [0 1; -2 -3]: {{0, 1}, {-2, -3}}.
using Rows = std::initializer_list<std::initializer_list<double>>;

TransferFunction tf(Coefficients num, Coefficients den);
TransferFunction tf(Coefficients num, Coefficients den, double Ts);
/// A number as a polynomial of degree 0, as MATLAB's tf(1, [1 a b]) and tf(K, 1).
TransferFunction tf(double num, const Eigen::VectorXd& den);
TransferFunction tf(double num, Coefficients den);
TransferFunction tf(double num, double den);
TransferFunction tf(const Eigen::VectorXd& num, Coefficients den);
TransferFunction tf(Coefficients num, const Eigen::VectorXd& den);
Eigen::VectorXcd roots(Coefficients p);
Eigen::VectorXd poly(std::initializer_list<std::complex<double>> r);
/// Throws DimensionError when a matrix's rows differ in length (naming it), then as ss().
StateSpace ss(Rows A, Rows B, Rows C, Rows D);

/// MATLAB's s = tf('s'): G(s) = s.
TransferFunction tf_s();
/// G1 + G2 (parallel), G1 - G2, G1·G2 (series), G1/G2 = G1·(1/G2), -G, and the same with a number
/// k on either side (the constant k/1). No pole-zero cancellation (minreal does that). G1/G2
/// throws ValueError for G2 = 0; every one throws ValueError when the sample times differ.
TransferFunction operator+(const TransferFunction& G1, const TransferFunction& G2);
TransferFunction operator-(const TransferFunction& G1, const TransferFunction& G2);
TransferFunction operator*(const TransferFunction& G1, const TransferFunction& G2);
TransferFunction operator/(const TransferFunction& G1, const TransferFunction& G2);
TransferFunction operator-(const TransferFunction& G);
TransferFunction operator+(const TransferFunction& G, double k);
TransferFunction operator+(double k, const TransferFunction& G);
TransferFunction operator-(const TransferFunction& G, double k);
TransferFunction operator-(double k, const TransferFunction& G);
TransferFunction operator*(const TransferFunction& G, double k);
TransferFunction operator*(double k, const TransferFunction& G);
TransferFunction operator/(const TransferFunction& G, double k);
TransferFunction operator/(double k, const TransferFunction& G);
/// The unity negative feedback loop of (3-11) with H = 1: L/(1 + L), MATLAB's feedback(L, 1).
TransferFunction feedback(const TransferFunction& L);
/// A static gain H in the feedback path, MATLAB's feedback(G, 1) or feedback(G, 2): G/(1 + HG).
TransferFunction feedback(const TransferFunction& G, double H, int sign = -1);

}  // namespace ctl
