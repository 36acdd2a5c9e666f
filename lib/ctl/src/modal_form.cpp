#include "ctl/modal_form.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "checks.hpp"
#include "ctl/errors.hpp"
#include "ctl/polynomial.hpp"

namespace ctl {

namespace {

/// The eigenvector of the eigenvalue of es nearest to lambda among those not yet used (so that a
/// repeated eigenvalue takes each of its eigenvectors once).
Eigen::VectorXcd take_eigenvector(const Eigen::EigenSolver<Eigen::MatrixXd>& es, std::complex<double> lambda,
                                  std::vector<bool>& used) {
  Eigen::Index best = -1;
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) {
    if (used[static_cast<std::size_t>(i)]) continue;
    if (best < 0 || std::abs(es.eigenvalues()(i) - lambda) < std::abs(es.eigenvalues()(best) - lambda)) best = i;
  }
  used[static_cast<std::size_t>(best)] = true;
  return es.eigenvectors().col(best);
}

/// Re v and Im v of a complex eigenvector, turned by a unit phase so that they have equal norms
/// (‖Re(e^{jφ}v)‖² - ‖Im(e^{jφ}v)‖² = a·cos 2φ - b·sin 2φ, a = ‖Re v‖² - ‖Im v‖², b = 2 Re v·Im v)
/// and scaled to unit norm each.
void real_pair(const Eigen::VectorXcd& v_in, Eigen::Ref<Eigen::MatrixXd> columns) {
  const Eigen::VectorXd re = v_in.real(), im = v_in.imag();
  const double a = re.squaredNorm() - im.squaredNorm(), b = 2.0 * re.dot(im);
  const double phi = 0.5 * std::atan2(a, b);
  const Eigen::VectorXcd v = v_in * std::polar(1.0, phi);
  const double scale = v.real().norm();
  columns.col(0) = v.real() / scale;
  columns.col(1) = v.imag() / scale;
}

}  // namespace

CanonicalForm modal_form(const StateSpace& sys) {
  check::model("modal_form", sys);
  const Eigen::Index n = sys.states();
  if (n == 0) return {sys, Eigen::MatrixXd(0, 0)};
  const Eigen::EigenSolver<Eigen::MatrixXd> es(sys.A);
  if (es.info() != Eigen::Success)
    throw ConvergenceError("modal_form: the eigenvalues of A did not converge (QR iteration)");
  const Eigen::VectorXcd lambda = sort_roots(es.eigenvalues());
  Eigen::MatrixXd Tinv(n, n), blocks = Eigen::MatrixXd::Zero(n, n);
  std::vector<bool> used(static_cast<std::size_t>(n), false);
  Eigen::Index position = 0;
  for (Eigen::Index k = 0; k < n; ++k) {
    const std::complex<double> l = lambda(k);
    if (l.imag() < 0.0) {  // the pair is written once, at its member with Im > 0
      take_eigenvector(es, l, used);
      continue;
    }
    if (l.imag() == 0.0) {
      const Eigen::VectorXd v = take_eigenvector(es, l, used).real();
      Tinv.col(position) = v / v.norm();
      blocks(position, position) = l.real();
      position += 1;
      continue;
    }
    real_pair(take_eigenvector(es, l, used), Tinv.middleCols(position, 2));
    blocks.block(position, position, 2, 2) << l.real(), l.imag(), -l.imag(), l.real();
    position += 2;
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(Tinv);
  const double rcond = lu.rcond();
  if (!(rcond >= 1e-12))
    throw StructureError("modal_form: A is defective or nearly so (the modal basis has reciprocal condition " +
                         std::to_string(rcond) + " < 1e-12): no modal form");
  CanonicalForm out;
  out.T = lu.solve(Eigen::MatrixXd::Identity(n, n));
  out.sys.A = blocks;
  out.sys.B = out.T * sys.B;
  out.sys.C = sys.C * Tinv;
  out.sys.D = sys.D;
  out.sys.Ts = sys.Ts;
  return out;
}

}  // namespace ctl
