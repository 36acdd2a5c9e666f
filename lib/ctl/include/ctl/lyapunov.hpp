#pragma once
/// \file lyapunov.hpp
/// Linear matrix equations of control: the continuous and discrete Lyapunov equations, the
/// Sylvester equation and the Gramians built on them (7-5), (7-12). MATLAB names throughout.
/// (Lyapunov functions of nonlinear systems, chapter 11: lyapunov_function.hpp.)
#include <Eigen/Core>

#include "ctl/state_space.hpp"

namespace ctl {

/// Continuous Lyapunov equation AX + XA' + Q = 0 (MATLAB `lyap(A, Q)`; with Q = BB' the
/// controllability Gramian of a stable A). Method: Bartels-Stewart (1972): real Schur form of A
/// (Eigen), the quasi-triangular equation by LAPACK dtrsyl, overflow scale undone. X is
/// symmetrised when Q is symmetric. Throws DimensionError, ValueError (NaN/Inf), StructureError
/// when λᵢ(A) + λⱼ(A) = 0 for some pair (to 100·eps·‖A‖), i.e. the solution is not unique.
Eigen::MatrixXd lyap(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q);

/// Sylvester equation AX + XB = C (MATLAB `sylvester(A, B, C)`), A n x n, B m x m, C n x m.
/// Method: Bartels-Stewart with real Schur forms of A and B and LAPACK dtrsyl. Throws
/// DimensionError, ValueError (NaN/Inf), StructureError when λᵢ(A) + λⱼ(B) = 0 (to
/// 100·eps·max(‖A‖, ‖B‖)): no unique solution.
Eigen::MatrixXd sylvester(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C);

/// Discrete Lyapunov (Stein) equation AXA' - X + Q = 0 (MATLAB `dlyap(A, Q)`). Method: complex
/// Schur form of A and the column-by-column triangular recursion (Barraud 1977). Throws
/// DimensionError, ValueError (NaN/Inf), StructureError when λᵢ(A)λⱼ(A) = 1 (no unique solution).
Eigen::MatrixXd dlyap(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q);

/// Which Gramian gram() computes.
enum class GramType { Controllability, Observability };

/// Gramians of a stable model (MATLAB `gram(sys, 'c')` / `gram(sys, 'o')`): continuous time
/// AWc + WcA' + BB' = 0 and A'Wo + WoA + C'C = 0 (by lyap); discrete time (Ts > 0)
/// AWcA' - Wc + BB' = 0 and A'WoA - Wo + C'C = 0 (by dlyap). Throws StructureError when A is not
/// stable (Re λ < 0, resp. |λ| < 1, with the margin 1e-10·max(1, |λ|) of is_stable).
Eigen::MatrixXd gram(const StateSpace& sys, GramType type);
/// `type` 'c' or 'o' as in MATLAB (ValueError otherwise).
Eigen::MatrixXd gram(const StateSpace& sys, char type);
/// Continuous-time Gramian from matrices: (A, B) for Controllability, (A, C) for Observability.
Eigen::MatrixXd gram(const Eigen::MatrixXd& A, const Eigen::MatrixXd& BC, GramType type);

}  // namespace ctl
