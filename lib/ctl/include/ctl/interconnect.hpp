#pragma once
/// \file interconnect.hpp
/// Block diagrams of state-space models (the MIMO form of (3-11)): series, parallel, feedback,
/// append and connect with MATLAB's names, argument order and sign, and the operators + - * of
/// MATLAB's model arithmetic. Every result is a realization with the states of the first model
/// first, then those of the second (no states are removed: use minreal on ss2tf's channels).
///
/// Every function checks its models as ss() does (messages name sys1.A ... sys2.Ts) and throws
/// ValueError when their sample times differ; a static gain given as a matrix takes the sample
/// time of the model it is joined with.
#include <Eigen/Core>
#include <vector>

#include "ctl/state_space.hpp"

namespace ctl {

/// Series connection y = sys2(sys1(u)), MATLAB `series(sys1, sys2)` = sys2·sys1: the outputs of
/// sys1 drive the inputs of sys2. With x = (x1, x2):
///   A = [A1 0; B2·C1 A2], B = [B1; B2·D1], C = [D2·C1 C2], D = D2·D1.
/// Throws DimensionError unless sys2 has as many inputs as sys1 has outputs.
StateSpace series(const StateSpace& sys1, const StateSpace& sys2);

/// Parallel connection y = sys1(u) + sys2(u), MATLAB `parallel`: A = diag(A1, A2),
/// B = [B1; B2], C = [C1 C2], D = D1 + D2. Throws DimensionError unless both have the same
/// numbers of inputs and outputs.
StateSpace parallel(const StateSpace& sys1, const StateSpace& sys2);

/// Closed loop of sys1 in the forward path and sys2 in the feedback path, MATLAB
/// `feedback(sys1, sys2, sign)`: u1 = u + sign·y2, y2 = sys2(y1), y = y1; sign = -1 (negative
/// feedback, the default) gives G/(1 + HG) for SISO models as (3-11). With
/// F = (I - sign·D1·D2)⁻¹ (an LU solve, never an inverse):
///   y = F·(C1·x1 + sign·D1·C2·x2 + D1·u),  u1 = u + sign·(C2·x2 + D2·y),
///   x1' = A1·x1 + B1·u1,  x2' = A2·x2 + B2·y.
/// Throws ValueError for another sign or an algebraic loop that is ill-posed (I - sign·D1·D2
/// singular: reciprocal condition estimate below n·eps), DimensionError unless sys2 has as many
/// inputs as sys1 has outputs and as many outputs as sys1 has inputs.
StateSpace feedback(const StateSpace& sys1, const StateSpace& sys2, int sign = -1);
/// Static feedback gain: u1 = u + sign·K·y1, MATLAB `feedback(sys, K, sign)` (K inputs x
/// outputs; u = -Ky + r for the default sign). Throws as feedback of two models.
StateSpace feedback(const StateSpace& sys, const Eigen::MatrixXd& K, int sign = -1);
/// Unit negative feedback, MATLAB `feedback(sys, eye(p))`: u1 = u - y. Throws DimensionError
/// unless sys is square (as many inputs as outputs), ValueError when I + D is singular.
StateSpace feedback(const StateSpace& sys);

/// Block-diagonal union, MATLAB `append(sys1, sys2)`: the inputs and the outputs of sys1 followed
/// by those of sys2, no coupling. Throws ValueError when the sample times differ.
StateSpace append(const StateSpace& sys1, const StateSpace& sys2);
/// append of every model of the list, in order. Throws DimensionError for an empty list.
StateSpace append(const std::vector<StateSpace>& systems);

/// MATLAB's index form `connect(sys, Q, inputs, outputs)`: sys is the unconnected block diagram
/// (usually an append of the blocks), and each row of Q is {i, j1, j2, ...}: input i of sys is fed
/// by the sum of the outputs ±jₖ (a negative index subtracts that output; zeros are padding, as in
/// MATLAB's zero-padded matrix). All indices are 1-based and signed, exactly as in MATLAB (a
/// 0-based index could not carry the sign of output 0). The external signals enter at the inputs
/// listed in `inputs` and leave at the outputs listed in `outputs` (1-based, in that order).
/// Method: the interconnection u = K·y + v (K(i, j) = ±1 from Q) is a positive feedback with the
/// static gain K, so the result is feedback(sys, K, +1) with the columns `inputs` of B, D and the
/// rows `outputs` of C, D. Throws DimensionError for an index out of range or a row of Q without
/// its input index, ValueError when the loop is ill-posed (as feedback) or an input appears in
/// two rows.
StateSpace connect(const StateSpace& sys, const std::vector<std::vector<int>>& Q, const std::vector<int>& inputs,
                   const std::vector<int>& outputs);

/// MATLAB's model arithmetic. sys1 + sys2 = parallel, sys1 - sys2 = parallel(sys1, -sys2),
/// sys1 * sys2 = series(sys2, sys1) (sys2 acts first, as in the product of transfer matrices),
/// -sys negates C and D. A matrix K is the static gain y = Ku (for * it must fit the model's
/// inputs (sys*K) or outputs (K*sys), for + and - the model's outputs x inputs); a number k is
/// k·I for * and the matrix of k's (MATLAB's scalar expansion) for + and -. Throws as series and
/// parallel (DimensionError for sizes that do not fit, ValueError for different sample times).
StateSpace operator+(const StateSpace& sys1, const StateSpace& sys2);
StateSpace operator-(const StateSpace& sys1, const StateSpace& sys2);
StateSpace operator*(const StateSpace& sys1, const StateSpace& sys2);
StateSpace operator-(const StateSpace& sys);
StateSpace operator+(const StateSpace& sys, const Eigen::MatrixXd& K);
StateSpace operator+(const Eigen::MatrixXd& K, const StateSpace& sys);
StateSpace operator-(const StateSpace& sys, const Eigen::MatrixXd& K);
StateSpace operator-(const Eigen::MatrixXd& K, const StateSpace& sys);
StateSpace operator*(const StateSpace& sys, const Eigen::MatrixXd& K);
StateSpace operator*(const Eigen::MatrixXd& K, const StateSpace& sys);
StateSpace operator+(const StateSpace& sys, double k);
StateSpace operator+(double k, const StateSpace& sys);
StateSpace operator-(const StateSpace& sys, double k);
StateSpace operator-(double k, const StateSpace& sys);
StateSpace operator*(const StateSpace& sys, double k);
StateSpace operator*(double k, const StateSpace& sys);

}  // namespace ctl
