#pragma once
/// \file transfer_matrix.hpp
/// The transfer-function matrix G(s) = C(sI - A)⁻¹B + D of a MIMO model (3-20) as a matrix of SISO
/// transfer functions, with MATLAB's indexing G(out, in) (0-based here).
#include <Eigen/Core>
#include <complex>
#include <vector>

#include "ctl/state_space.hpp"
#include "ctl/transfer_function.hpp"

namespace ctl {

/// outputs x inputs SISO transfer functions of one sample time. G(out, in) is the channel from
/// input `in` to output `out`: MATLAB's G(i, j) is G(i - 1, j - 1) here, the same 0-based indices
/// as ss2tf(sys, input, output) (whose argument order, input first, is MATLAB's ss2tf(A,B,C,D,iu)).
/// Either size may be zero (a model with no inputs or no outputs).
class TransferMatrix {
 public:
  /// outputs x inputs zero transfer functions 0/1 of sample time Ts (fill them with G(out, in) =).
  /// Throws DimensionError for a negative size, ValueError for Ts < 0 or NaN.
  TransferMatrix(Eigen::Index outputs, Eigen::Index inputs, double Ts = 0.0);
  /// A matrix written by its rows, MATLAB's [G11 G12; G21 G22]: TransferMatrix({{G11, G12},
  /// {G21, G22}}). Each entry is validated as by tf() (messages name G(out, in)). Throws
  /// DimensionError for no rows or rows of different lengths, ValueError when the sample times
  /// differ.
  explicit TransferMatrix(const std::vector<std::vector<TransferFunction>>& rows);

  Eigen::Index outputs() const { return outputs_; }
  Eigen::Index inputs() const { return inputs_; }
  double Ts() const { return Ts_; }
  /// The channel from input `in` to output `out`. Throws DimensionError for an index out of range.
  const TransferFunction& operator()(Eigen::Index out, Eigen::Index in) const;
  /// Assignable channel; its sample time must stay Ts() (the functions below check it).
  TransferFunction& operator()(Eigen::Index out, Eigen::Index in);

 private:
  Eigen::Index outputs_, inputs_;
  double Ts_;
  std::vector<TransferFunction> entries_;  // row-major: entries_[out·inputs + in]
};

/// Every channel of sys, MATLAB's `tf(sys)`: G(out, in) = ss2tf(sys, in, out) (3-20), with
/// ss2tf's method and accuracy (not minimal: use minreal per channel). A static gain gives the
/// constants D(out, in). (ss2tf(sys) itself stays the SISO channel (0, 0).) Throws as ss2tf for a
/// malformed model.
TransferMatrix tf(const StateSpace& sys);

/// A minimal state-space realization of G (MATLAB `minreal(ss(G))`; ss(G) of a MIMO transfer
/// function). The channels are realized by tf2ss (controllable canonical form, (7-7)) and stacked
/// by columns, the channels of a column with equal denominators sharing one block, or dually by
/// rows (observable form), whichever has fewer states; then minreal (model_reduction.hpp) keeps
/// the controllable and observable part: as many states as G's McMillan degree, e.g. 1 for
/// [1/(s+1), 2/(s+1)], 2 for [1/(s+1) 1/(s+1); 0 1/(s+1)]. tf(tf2ss(G)) equals G channel by
/// channel (up to cancellations of common factors within a channel). No inputs or no outputs give
/// a model with no states and the empty D. Ts is carried over. Throws ValueError for an improper
/// channel ("tf2ss: G(out, in) must be proper ...") and as dcgain for the entries and sample times.
StateSpace tf2ss(const TransferMatrix& G);

/// Steady-state gains G(0) (discrete G(1)) of every channel (dcgain of each, ±Inf for a channel
/// with a pole there), outputs x inputs. Throws as dcgain for a malformed entry, ValueError when an
/// entry's sample time differs from G.Ts().
Eigen::MatrixXd dcgain(const TransferMatrix& G);
/// G(jω) (discrete G(e^{jωTs})) at each ω: one outputs x inputs complex matrix per frequency, each
/// entry as freqresp of the channel. Throws as freqresp, and as dcgain for the sample times.
std::vector<Eigen::MatrixXcd> freqresp(const TransferMatrix& G, const Eigen::VectorXd& w);

}  // namespace ctl
