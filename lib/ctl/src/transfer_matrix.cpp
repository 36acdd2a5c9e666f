#include "ctl/transfer_matrix.hpp"

#include <string>

#include "checks.hpp"
#include "ctl/errors.hpp"
#include "ctl/frequency.hpp"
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
