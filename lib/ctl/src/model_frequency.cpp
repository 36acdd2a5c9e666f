#include "ctl/model_frequency.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <complex>
#include <limits>
#include <string>

#include "checks.hpp"
#include "ctl/errors.hpp"
#include "ctl/transfer_function.hpp"
#include "error_context.hpp"

namespace ctl {

namespace {

using cd = std::complex<double>;
constexpr double kEps = std::numeric_limits<double>::epsilon();

// X = (sI - H)⁻¹R for upper Hessenberg H: Gaussian elimination with partial pivoting between rows
// k and k+1 (the only nonzero below the diagonal of column k), then back substitution.
Eigen::MatrixXcd hessenberg_solve(const Eigen::MatrixXd& H, cd s, Eigen::MatrixXcd X) {
  const Eigen::Index n = H.rows();
  Eigen::MatrixXcd M = -H.cast<cd>();
  M.diagonal().array() += s;
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    if (std::abs(M(k + 1, k)) > std::abs(M(k, k))) {
      M.row(k).tail(n - k).swap(M.row(k + 1).tail(n - k));
      X.row(k).swap(X.row(k + 1));
    }
    if (M(k + 1, k) == 0.0) continue;
    const cd l = M(k + 1, k) / M(k, k);
    M.row(k + 1).tail(n - k - 1) -= l * M.row(k).tail(n - k - 1);
    X.row(k + 1) -= l * X.row(k);
  }
  M.triangularView<Eigen::Upper>().solveInPlace(X);
  return X;
}

// The point of the stability boundary at ω: jω, or e^{jωTs} for a discrete model.
cd boundary_point(double w, double Ts) { return Ts > 0.0 ? std::polar(1.0, w * Ts) : cd(0.0, w); }

void require_siso(const char* function, const StateSpace& sys) {
  if (sys.inputs() != 1 || sys.outputs() != 1)
    throw DimensionError(std::string(function) + ": sys must have one input and one output (got " +
                         std::to_string(sys.outputs()) + " outputs x " + std::to_string(sys.inputs()) + " inputs)");
}

}  // namespace

std::vector<Eigen::MatrixXcd> freqresp(const StateSpace& sys, const Eigen::VectorXd& w) {
  check::model("freqresp", sys);
  check::finite("freqresp", "w", w);
  std::vector<Eigen::MatrixXcd> out(static_cast<std::size_t>(w.size()), sys.D.cast<cd>());
  if (sys.states() == 0 || sys.inputs() == 0) return out;  // D at every ω (no solve with an empty right-hand side)
  const Eigen::HessenbergDecomposition<Eigen::MatrixXd> hd(sys.A);
  const Eigen::MatrixXd H = hd.matrixH(), Q = hd.matrixQ();
  const Eigen::MatrixXcd QtB = (Q.transpose() * sys.B).cast<cd>(), CQ = (sys.C * Q).cast<cd>();
  for (Eigen::Index k = 0; k < w.size(); ++k)
    out[static_cast<std::size_t>(k)] += CQ * hessenberg_solve(H, boundary_point(w(k), sys.Ts), QtB);
  return out;
}

Eigen::MatrixXd dcgain(const StateSpace& sys) {
  check::model("dcgain", sys);
  const Eigen::Index n = sys.states();
  if (n == 0 || sys.inputs() == 0) return sys.D;  // no solve with an empty right-hand side
  // G(0) = D + C(0·I - A)⁻¹B; discrete G(1) = D + C(I - A)⁻¹B.
  Eigen::MatrixXd M = -sys.A;
  if (sys.is_discrete()) M.diagonal().array() += 1.0;
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(M);
  if (lu.rcond() > static_cast<double>(n) * kEps) return sys.D + sys.C * lu.solve(sys.B);
  Eigen::MatrixXd K(sys.outputs(), sys.inputs());
  for (Eigen::Index out = 0; out < sys.outputs(); ++out)
    for (Eigen::Index in = 0; in < sys.inputs(); ++in)
      K(out, in) = dcgain(minreal(ss2tf(sys, static_cast<int>(in), static_cast<int>(out))));
  return K;
}

BodeData bode(const StateSpace& sys, const Eigen::VectorXd& w, int input, int output) {
  const TransferFunction G = detail::in_context("bode", [&] { return ss2tf(sys, input, output); });
  return bode(G, w);
}

Margins margin(const StateSpace& sys) {
  check::model("margin", sys);
  require_siso("margin", sys);
  return margin(ss2tf(sys));
}

AllMargins allmargin(const StateSpace& sys) {
  check::model("allmargin", sys);
  require_siso("allmargin", sys);
  return allmargin(ss2tf(sys));
}

}  // namespace ctl
