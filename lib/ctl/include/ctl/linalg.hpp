#pragma once
/// \file linalg.hpp
/// Linear-algebra helpers and the one tolerance policy of ctl.
///
/// Tolerance policy (used by rank, null_space and every structural test built on them:
/// controllability, observability, minimal realization): a singular value σᵢ of M counts as
/// nonzero when σᵢ > tol, with the default tol = max(rows, cols) · eps · σ₁ — MATLAB's and
/// NumPy's `rank` default. Structural tests on (A, B) scale their matrices first so that the
/// decision does not depend on the units the student chose.
#include <Eigen/Core>

#include <initializer_list>

namespace ctl {

/// The column vector of the listed values, in order: vec({1, 2, 3}) (polynomial coefficients,
/// initial states, inline data). An empty list gives an empty vector; NaN and Inf are kept (the
/// functions that receive the vector check it). Throws nothing.
Eigen::VectorXd vec(std::initializer_list<double> values);

/// Default rank tolerance max(rows, cols)·eps·σ₁ for M (0 for an empty or zero matrix).
/// Throws ValueError on NaN/Inf.
double default_tolerance(const Eigen::MatrixXd& M);

/// Numerical rank of M by the SVD (LAPACK dgesvd): the number of singular values above tol.
/// tol < 0 selects default_tolerance(M). Throws ValueError on NaN/Inf in M or a NaN tol.
int rank(const Eigen::MatrixXd& M);
int rank(const Eigen::MatrixXd& M, double tol);

/// Orthonormal basis (columns) of the null space of M, by the SVD with the rank tolerance above.
/// Throws as rank.
Eigen::MatrixXd null_space(const Eigen::MatrixXd& M, double tol = -1);

/// Orthonormal basis (columns) of the range of M: its left singular vectors for the singular
/// values above tol (tol < 0: default_tolerance), MATLAB's `orth`. Throws as rank.
Eigen::MatrixXd orth(const Eigen::MatrixXd& M, double tol = -1);

/// Singular values of M in decreasing order (LAPACK dgesvd / zgesvd: Householder
/// bidiagonalization and implicit QR, backward stable). Throws ValueError on NaN/Inf.
Eigen::VectorXd singular_values(const Eigen::MatrixXd& M);

/// 2-norm condition number σ₁/σₙ of a square M (infinity when singular). Throws DimensionError
/// for an empty or non-square M, ValueError on NaN/Inf.
double cond(const Eigen::MatrixXd& M);

/// 1-norm ‖M‖₁ = max column sum of |mᵢⱼ| (0 for an empty M). Throws ValueError on NaN/Inf.
double norm1(const Eigen::MatrixXd& M);

}  // namespace ctl
