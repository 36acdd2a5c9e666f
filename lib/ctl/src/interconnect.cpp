#include "ctl/interconnect.hpp"

#include <Eigen/LU>
#include <limits>
#include <string>

#include "checks.hpp"
#include "ctl/errors.hpp"
#include "error_context.hpp"
#include "number_text.hpp"

namespace ctl {

namespace {

using Eigen::Index;
using Eigen::MatrixXd;

// Both models checked as ss() would, under the names sys1 and sys2, with one sample time.
void check_pair(const char* function, const StateSpace& sys1, const StateSpace& sys2) {
  check::model(function, "sys1", sys1);
  check::model(function, "sys2", sys2);
  check::same_sample_time(function, sys1.Ts, sys2.Ts);
}

void dimension_mismatch(const char* function, const std::string& what, Index expected, Index got) {
  if (expected != got)
    throw DimensionError(std::string(function) + ": " + what + " (expected " + std::to_string(expected) + ", got " +
                         std::to_string(got) + ")");
}

// The static gain y = Ku as a model with no states, in the sample time of the model it joins.
StateSpace gain(const MatrixXd& K, double Ts) {
  return StateSpace{MatrixXd(0, 0), MatrixXd(0, K.cols()), MatrixXd(K.rows(), 0), K, Ts};
}

// diag(M1, M2), for A, B, C and D of the block-diagonal union.
MatrixXd block_diagonal(const MatrixXd& M1, const MatrixXd& M2) {
  MatrixXd M = MatrixXd::Zero(M1.rows() + M2.rows(), M1.cols() + M2.cols());
  M.topLeftCorner(M1.rows(), M1.cols()) = M1;
  M.bottomRightCorner(M2.rows(), M2.cols()) = M2;
  return M;
}

// The union of two checked models: their states, inputs and outputs side by side.
StateSpace block_union(const StateSpace& sys1, const StateSpace& sys2) {
  return StateSpace{block_diagonal(sys1.A, sys2.A), block_diagonal(sys1.B, sys2.B), block_diagonal(sys1.C, sys2.C),
                    block_diagonal(sys1.D, sys2.D), sys1.Ts};
}

// A 1-based signed index of MATLAB's connect, checked against the count it indexes.
Index connect_index(int index, Index count, const char* what) {
  const Index i = index < 0 ? -static_cast<Index>(index) : static_cast<Index>(index);
  if (i < 1 || i > count)
    throw DimensionError(std::string("connect: ") + what + " index " + std::to_string(index) + " is out of range (sys has " +
                         std::to_string(count) + ", indices are 1-based)");
  return i - 1;
}

// Columns (rows when by_rows) of M at the 1-based indices, in their order.
MatrixXd pick(const MatrixXd& M, const std::vector<int>& indices, bool by_rows, const char* what) {
  const Index count = by_rows ? M.rows() : M.cols();
  MatrixXd out(by_rows ? static_cast<Index>(indices.size()) : M.rows(), by_rows ? M.cols() : static_cast<Index>(indices.size()));
  for (std::size_t k = 0; k < indices.size(); ++k) {
    if (indices[k] < 1) throw DimensionError(std::string("connect: ") + what + " must be positive 1-based indices (got " +
                                             std::to_string(indices[k]) + ")");
    const Index i = connect_index(indices[k], count, what);
    if (by_rows)
      out.row(static_cast<Index>(k)) = M.row(i);
    else
      out.col(static_cast<Index>(k)) = M.col(i);
  }
  return out;
}

}  // namespace

StateSpace series(const StateSpace& sys1, const StateSpace& sys2) {
  check_pair("series", sys1, sys2);
  dimension_mismatch("series", "sys2 must have as many inputs as sys1 has outputs", sys1.outputs(), sys2.inputs());
  const Index n1 = sys1.states(), n2 = sys2.states();
  StateSpace out{MatrixXd::Zero(n1 + n2, n1 + n2), MatrixXd(n1 + n2, sys1.inputs()), MatrixXd(sys2.outputs(), n1 + n2),
                 sys2.D * sys1.D, sys1.Ts};
  out.A.topLeftCorner(n1, n1) = sys1.A;
  out.A.bottomLeftCorner(n2, n1) = sys2.B * sys1.C;
  out.A.bottomRightCorner(n2, n2) = sys2.A;
  out.B.topRows(n1) = sys1.B;
  out.B.bottomRows(n2) = sys2.B * sys1.D;
  out.C.leftCols(n1) = sys2.D * sys1.C;
  out.C.rightCols(n2) = sys2.C;
  return out;
}

StateSpace parallel(const StateSpace& sys1, const StateSpace& sys2) {
  check_pair("parallel", sys1, sys2);
  dimension_mismatch("parallel", "sys2 must have as many inputs as sys1", sys1.inputs(), sys2.inputs());
  dimension_mismatch("parallel", "sys2 must have as many outputs as sys1", sys1.outputs(), sys2.outputs());
  const Index n1 = sys1.states(), n2 = sys2.states();
  StateSpace out{block_diagonal(sys1.A, sys2.A), MatrixXd(n1 + n2, sys1.inputs()), MatrixXd(sys1.outputs(), n1 + n2),
                 sys1.D + sys2.D, sys1.Ts};
  out.B.topRows(n1) = sys1.B;
  out.B.bottomRows(n2) = sys2.B;
  out.C.leftCols(n1) = sys1.C;
  out.C.rightCols(n2) = sys2.C;
  return out;
}

StateSpace feedback(const StateSpace& sys1, const StateSpace& sys2, int sign) {
  if (sign != -1 && sign != 1)
    throw ValueError("feedback: sign must be -1 (negative feedback) or +1 (got " + std::to_string(sign) + ")");
  check_pair("feedback", sys1, sys2);
  dimension_mismatch("feedback", "sys2 must have as many inputs as sys1 has outputs", sys1.outputs(), sys2.inputs());
  dimension_mismatch("feedback", "sys2 must have as many outputs as sys1 has inputs", sys1.inputs(), sys2.outputs());
  const Index n1 = sys1.states(), n2 = sys2.states(), p = sys1.outputs(), m = sys1.inputs();
  const double s = sign;
  // y = F·(C1·x1 + s·D1·C2·x2 + D1·u) with F = (I - s·D1·D2)⁻¹: solves with its LU.
  const MatrixXd loop = MatrixXd::Identity(p, p) - s * sys1.D * sys2.D;
  const Eigen::PartialPivLU<MatrixXd> lu(loop);
  if (p > 0 && !(lu.rcond() > static_cast<double>(p) * std::numeric_limits<double>::epsilon()))
    throw ValueError(std::string("feedback: the loop is algebraic and ill-posed: I ") + (sign < 0 ? "+" : "-") +
                     " D1·D2 is singular (reciprocal condition estimate " + detail::num(lu.rcond()) + ")");
  MatrixXd Cx(p, n1 + n2);
  Cx.leftCols(n1) = sys1.C;
  Cx.rightCols(n2) = s * sys1.D * sys2.C;
  // (Eigen's triangular solve reads the data of an empty right-hand side: skip those.)
  auto solve = [&lu](const MatrixXd& rhs) { return rhs.size() == 0 ? rhs : MatrixXd(lu.solve(rhs)); };
  const MatrixXd Cy = solve(Cx), Dy = solve(sys1.D);
  // u1 = (s·D2·Cy + [0 s·C2])·x + (I + s·D2·Dy)·u.
  MatrixXd Cu = s * sys2.D * Cy;
  Cu.rightCols(n2) += s * sys2.C;
  const MatrixXd Du = MatrixXd::Identity(m, m) + s * sys2.D * Dy;
  StateSpace out = block_union(sys1, sys2);
  out.A.topRows(n1) += sys1.B * Cu;
  out.A.bottomRows(n2) += sys2.B * Cy;
  out.B.resize(n1 + n2, m);
  out.B.topRows(n1) = sys1.B * Du;
  out.B.bottomRows(n2) = sys2.B * Dy;
  out.C = Cy;
  out.D = Dy;
  return out;
}

StateSpace feedback(const StateSpace& sys, const Eigen::MatrixXd& K, int sign) {
  check::finite("feedback", "K", K);
  return feedback(sys, gain(K, sys.Ts), sign);
}

StateSpace feedback(const StateSpace& sys) {
  check::model("feedback", sys);
  dimension_mismatch("feedback", "sys must be square for feedback(sys) with H = I (outputs and inputs)", sys.inputs(),
                     sys.outputs());
  return feedback(sys, MatrixXd::Identity(sys.inputs(), sys.inputs()), -1);
}

StateSpace append(const StateSpace& sys1, const StateSpace& sys2) {
  check_pair("append", sys1, sys2);
  return block_union(sys1, sys2);
}

StateSpace append(const std::vector<StateSpace>& systems) {
  if (systems.empty()) throw DimensionError("append: systems must hold at least one model (got none)");
  StateSpace out = systems.front();
  check::model("append", "systems[0]", out);
  for (std::size_t k = 1; k < systems.size(); ++k) {
    const std::string name = "systems[" + std::to_string(k) + "]";
    check::model("append", name, systems[k]);
    check::same_sample_time("append", out.Ts, systems[k].Ts);
    out = block_union(out, systems[k]);
  }
  return out;
}

StateSpace connect(const StateSpace& sys, const std::vector<std::vector<int>>& Q, const std::vector<int>& inputs,
                   const std::vector<int>& outputs) {
  check::model("connect", sys);
  MatrixXd K = MatrixXd::Zero(sys.inputs(), sys.outputs());
  std::vector<bool> fed(static_cast<std::size_t>(sys.inputs()), false);
  for (const std::vector<int>& row : Q) {
    if (row.empty() || row.front() < 1)
      throw DimensionError("connect: each row of Q must start with a positive 1-based input index (got " +
                           (row.empty() ? std::string("an empty row") : std::to_string(row.front())) + ")");
    const Index i = connect_index(row.front(), sys.inputs(), "Q input");
    if (fed[static_cast<std::size_t>(i)])
      throw ValueError("connect: Q has two rows for input " + std::to_string(row.front()) + " (give its outputs in one row)");
    fed[static_cast<std::size_t>(i)] = true;
    for (std::size_t k = 1; k < row.size(); ++k) {
      if (row[k] == 0) continue;  // padding of MATLAB's zero-filled matrix
      K(i, connect_index(row[k], sys.outputs(), "Q output")) += row[k] > 0 ? 1.0 : -1.0;
    }
  }
  const StateSpace closed = detail::in_context("connect", [&] { return feedback(sys, K, +1); });
  StateSpace out = closed;
  out.B = pick(closed.B, inputs, false, "inputs");
  out.C = pick(closed.C, outputs, true, "outputs");
  out.D = pick(pick(closed.D, inputs, false, "inputs"), outputs, true, "outputs");
  return out;
}

StateSpace operator+(const StateSpace& sys1, const StateSpace& sys2) { return parallel(sys1, sys2); }
StateSpace operator-(const StateSpace& sys1, const StateSpace& sys2) { return parallel(sys1, -sys2); }
StateSpace operator*(const StateSpace& sys1, const StateSpace& sys2) { return series(sys2, sys1); }
StateSpace operator-(const StateSpace& sys) {
  check::model("operator-", sys);
  StateSpace out = sys;
  out.C = -sys.C;
  out.D = -sys.D;
  return out;
}

StateSpace operator+(const StateSpace& sys, const Eigen::MatrixXd& K) { return parallel(sys, gain(K, sys.Ts)); }
StateSpace operator+(const Eigen::MatrixXd& K, const StateSpace& sys) { return parallel(gain(K, sys.Ts), sys); }
StateSpace operator-(const StateSpace& sys, const Eigen::MatrixXd& K) { return parallel(sys, gain(-K, sys.Ts)); }
StateSpace operator-(const Eigen::MatrixXd& K, const StateSpace& sys) { return parallel(gain(K, sys.Ts), -sys); }
StateSpace operator*(const StateSpace& sys, const Eigen::MatrixXd& K) { return series(gain(K, sys.Ts), sys); }
StateSpace operator*(const Eigen::MatrixXd& K, const StateSpace& sys) { return series(sys, gain(K, sys.Ts)); }
StateSpace operator+(const StateSpace& sys, double k) { return sys + MatrixXd::Constant(sys.outputs(), sys.inputs(), k); }
StateSpace operator+(double k, const StateSpace& sys) { return MatrixXd::Constant(sys.outputs(), sys.inputs(), k) + sys; }
StateSpace operator-(const StateSpace& sys, double k) { return sys - MatrixXd::Constant(sys.outputs(), sys.inputs(), k); }
StateSpace operator-(double k, const StateSpace& sys) { return MatrixXd::Constant(sys.outputs(), sys.inputs(), k) - sys; }
StateSpace operator*(const StateSpace& sys, double k) { return sys * MatrixXd(k * MatrixXd::Identity(sys.inputs(), sys.inputs())); }
StateSpace operator*(double k, const StateSpace& sys) { return MatrixXd(k * MatrixXd::Identity(sys.outputs(), sys.outputs())) * sys; }

}  // namespace ctl
