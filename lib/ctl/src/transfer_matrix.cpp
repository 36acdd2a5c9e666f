#include "ctl/transfer_matrix.hpp"

#include <string>
#include <vector>

#include "checks.hpp"
#include "ctl/errors.hpp"
#include "ctl/frequency.hpp"
#include "ctl/model_reduction.hpp"
#include "ctl/polynomial.hpp"
#include "error_context.hpp"
#include "number_text.hpp"

namespace ctl {

namespace {

std::string entry_name(Eigen::Index out, Eigen::Index in) {
  return "G(" + std::to_string(out) + ", " + std::to_string(in) + ")";
}

// f(out, in, G(out, in)) for every channel, each entry checked first (messages name G(out, in))
// and required to have the matrix's sample time.
template <class F>
void for_each_channel(const char* function, const TransferMatrix& G, F&& f) {
  for (Eigen::Index out = 0; out < G.outputs(); ++out)
    for (Eigen::Index in = 0; in < G.inputs(); ++in) {
      const std::string name = entry_name(out, in);
      const TransferFunction& g = G(out, in);
      check::transfer_function(function, name.c_str(), g);
      if (g.Ts != G.Ts())
        throw ValueError(std::string(function) + ": " + name + ".Ts must be the matrix's sample time " +
                         detail::num(G.Ts()) + " (got " + detail::num(g.Ts) + ")");
      f(out, in, g);
    }
}

}  // namespace

TransferMatrix::TransferMatrix(Eigen::Index outputs, Eigen::Index inputs, double Ts)
    : outputs_(outputs), inputs_(inputs), Ts_(Ts) {
  if (outputs < 0 || inputs < 0)
    throw DimensionError("TransferMatrix: outputs and inputs must be >= 0 (got " + std::to_string(outputs) + " x " +
                         std::to_string(inputs) + ")");
  check::nonnegative("TransferMatrix", "Ts", Ts);
  entries_.assign(static_cast<std::size_t>(outputs * inputs),
                  TransferFunction{Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1), Ts});
}

TransferMatrix::TransferMatrix(const std::vector<std::vector<TransferFunction>>& rows) : TransferMatrix(0, 0) {
  if (rows.empty() || rows.front().empty())
    throw DimensionError("TransferMatrix: rows must hold at least one row of at least one transfer function");
  for (std::size_t out = 0; out < rows.size(); ++out)
    if (rows[out].size() != rows.front().size())
      throw DimensionError("TransferMatrix: the rows differ in length (row 0 has " + std::to_string(rows.front().size()) +
                           " entries, row " + std::to_string(out) + " has " + std::to_string(rows[out].size()) + ")");
  *this = TransferMatrix(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows.front().size()),
                         rows.front().front().Ts);
  for (Eigen::Index out = 0; out < outputs_; ++out)
    for (Eigen::Index in = 0; in < inputs_; ++in)
      (*this)(out, in) = rows[static_cast<std::size_t>(out)][static_cast<std::size_t>(in)];
  for_each_channel("TransferMatrix", *this, [&](Eigen::Index out, Eigen::Index in, const TransferFunction& g) {
    (*this)(out, in) = tf(g.num, g.den, g.Ts);
  });
}

const TransferFunction& TransferMatrix::operator()(Eigen::Index out, Eigen::Index in) const {
  if (out < 0 || out >= outputs_ || in < 0 || in >= inputs_)
    throw DimensionError("TransferMatrix: index " + entry_name(out, in) + " is out of range (the matrix is " +
                         std::to_string(outputs_) + " outputs x " + std::to_string(inputs_) + " inputs, 0-based)");
  return entries_[static_cast<std::size_t>(out * inputs_ + in)];
}

TransferFunction& TransferMatrix::operator()(Eigen::Index out, Eigen::Index in) {
  return const_cast<TransferFunction&>(static_cast<const TransferMatrix&>(*this)(out, in));
}

TransferMatrix tf(const StateSpace& sys) {
  check::model("tf", sys);
  TransferMatrix G(sys.outputs(), sys.inputs(), sys.Ts);
  for (Eigen::Index out = 0; out < sys.outputs(); ++out)
    for (Eigen::Index in = 0; in < sys.inputs(); ++in)
      G(out, in) = detail::in_context("tf", [&] { return ss2tf(sys, static_cast<int>(in), static_cast<int>(out)); });
  return G;
}

namespace {

// The channels' realizations (tf2ss, controllable canonical form) stacked column by column: in
// each column the channels of equal denominator share one block (the same companion A and
// B = eₙ; a row of C each), so a column of a model's tf(sys), whose channels all have
// det(sI - A), costs n states, not n per channel. Transposed (transpose = true) it stacks Gᵀ
// that way and returns the dual realization (Aᵀ, Cᵀ, Bᵀ, Dᵀ): rows share blocks instead.
StateSpace stacked_realization(const TransferMatrix& G, bool transpose) {
  const Eigen::Index outs = transpose ? G.inputs() : G.outputs(), ins = transpose ? G.outputs() : G.inputs();
  auto channel = [&](Eigen::Index out, Eigen::Index in) -> const TransferFunction& {
    return transpose ? G(in, out) : G(out, in);
  };
  struct Block {
    Eigen::MatrixXd A, B;
    Eigen::Index input;
    Eigen::MatrixXd C;  // outs x states
  };
  std::vector<Block> blocks;
  Eigen::MatrixXd D(outs, ins);
  for (Eigen::Index in = 0; in < ins; ++in) {
    const std::size_t first = blocks.size();
    for (Eigen::Index out = 0; out < outs; ++out) {
      const StateSpace r = tf2ss(channel(out, in));
      D(out, in) = r.D(0, 0);
      if (r.states() == 0) continue;
      std::size_t k = first;
      while (k < blocks.size() && !(blocks[k].A.rows() == r.A.rows() && blocks[k].A == r.A)) ++k;
      if (k == blocks.size()) blocks.push_back({r.A, r.B, in, Eigen::MatrixXd::Zero(outs, r.states())});
      blocks[k].C.row(out) = r.C;
    }
  }
  Eigen::Index n = 0;
  for (const Block& b : blocks) n += b.A.rows();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n), B = Eigen::MatrixXd::Zero(n, ins), C(outs, n);
  Eigen::Index offset = 0;
  for (const Block& b : blocks) {
    const Eigen::Index m = b.A.rows();
    A.block(offset, offset, m, m) = b.A;
    B.block(offset, b.input, m, 1) = b.B;
    C.middleCols(offset, m) = b.C;
    offset += m;
  }
  if (!transpose) return ss(A, B, C, D, G.Ts());
  return ss(A.transpose(), C.transpose(), B.transpose(), D.transpose(), G.Ts());
}

}  // namespace

StateSpace tf2ss(const TransferMatrix& G) {
  for_each_channel("tf2ss", G, [&](Eigen::Index out, Eigen::Index in, const TransferFunction& g) {
    if (!g.is_proper())
      throw ValueError("tf2ss: " + entry_name(out, in) + " must be proper (deg num " + std::to_string(degree(g.num)) +
                       " > deg den " + std::to_string(degree(g.den)) + ")");
  });
  const StateSpace by_columns = stacked_realization(G, false), by_rows = stacked_realization(G, true);
  return minreal(by_columns.states() <= by_rows.states() ? by_columns : by_rows);
}

Eigen::MatrixXd dcgain(const TransferMatrix& G) {
  Eigen::MatrixXd K(G.outputs(), G.inputs());
  for_each_channel("dcgain", G, [&](Eigen::Index out, Eigen::Index in, const TransferFunction& g) { K(out, in) = dcgain(g); });
  return K;
}

std::vector<Eigen::MatrixXcd> freqresp(const TransferMatrix& G, const Eigen::VectorXd& w) {
  check::finite("freqresp", "w", w);
  std::vector<Eigen::MatrixXcd> out(static_cast<std::size_t>(w.size()), Eigen::MatrixXcd(G.outputs(), G.inputs()));
  for_each_channel("freqresp", G, [&](Eigen::Index o, Eigen::Index i, const TransferFunction& g) {
    const Eigen::VectorXcd r = freqresp(g, w);
    for (Eigen::Index k = 0; k < w.size(); ++k) out[static_cast<std::size_t>(k)](o, i) = r(k);
  });
  return out;
}

}  // namespace ctl
