#include "ctl/observer.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <string>

#include "ctl/analysis.hpp"
#include "checks.hpp"
#include "ctl/errors.hpp"
#include "ctl/linalg.hpp"
#include "ctl/placement.hpp"
#include "ctl/lyapunov.hpp"
#include "error_context.hpp"

namespace ctl {

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXcd;

void check_output_pair(const char* function, const MatrixXd& A, const MatrixXd& C) {
  check::square(function, "A", A);
  check::finite(function, "A", A);
  check::cols(function, "C", C, A.rows());
  if (C.rows() == 0)
    throw DimensionError(std::string(function) + ": C must have at least one row (got " + check::shape(C) + ")");
  check::finite(function, "C", C);
}

void check_observable(const char* function, const MatrixXd& A, const MatrixXd& C) {
  const int r = observable_rank(A, C);
  if (r < A.rows())
    throw StructureError(std::string(function) + ": (C, A) is not observable (rank " + std::to_string(r) + " < " +
                         std::to_string(A.rows()) + ")");
}

// Fills Psi, Theta ([C; V]⁻¹ by LU), the residual of (9-8) and cond [C; V]; throws when singular.
void finish(MinimalObserver& ob, const MatrixXd& A, const MatrixXd& B, const MatrixXd& C) {
  const Index n = A.rows(), p = C.rows();
  MatrixXd CV(n, n);
  CV << C, ob.V;
  ob.cond_CV = cond(CV);
  if (!(1.0 / ob.cond_CV > 1e-14))
    throw StructureError("minimal_observer: [C; V] is singular (rcond " + std::to_string(1.0 / ob.cond_CV) +
                         "), rank (9-6) fails: choose another (T, G)");
  const MatrixXd inv_blocks = CV.partialPivLu().solve(MatrixXd::Identity(n, n));
  ob.Psi = inv_blocks.leftCols(p);
  ob.Theta = inv_blocks.rightCols(n - p);
  ob.VB = ob.V * B;
  const double scale = ob.V.norm() * A.norm() + ob.T.norm() * ob.V.norm();
  ob.residual = (ob.V * (A - ob.L * C) - ob.T * ob.V).norm() / (scale > 0.0 ? scale : 1.0);
}

void check_minimal_sizes(const char* function, const MatrixXd& A, const MatrixXd& B, const MatrixXd& C) {
  check_output_pair(function, A, C);
  check::rows(function, "B", B, A.rows());
  check::finite(function, "B", B);
  if (C.rows() >= A.rows())
    throw DimensionError(std::string(function) + ": C must have fewer rows than states (got " + check::shape(C) +
                         " for n = " + std::to_string(A.rows()) + "; nothing is left to estimate)");
  if (rank(C) < C.rows())
    throw ValueError(std::string(function) + ": C must have full row rank (rank " + std::to_string(rank(C)) + " < " +
                     std::to_string(C.rows()) + "): remove the dependent outputs");
}

}  // namespace

Eigen::MatrixXd observer_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, const Eigen::VectorXcd& poles) {
  check_output_pair("observer_gain", A, C);
  check_observable("observer_gain", A, C);
  // (9-5): eig(A - LC) = eig(Aᵀ - CᵀLᵀ), a placement problem for the dual pair (7-21).
  return detail::in_context("observer_gain", [&] { return place(A.transpose(), C.transpose(), poles); }).transpose();
}

Eigen::MatrixXd observer_gain_acker(const Eigen::MatrixXd& A, const Eigen::MatrixXd& c,
                                    const Eigen::VectorXcd& poles) {
  check_output_pair("observer_gain_acker", A, c);
  if (c.rows() != 1)
    throw DimensionError("observer_gain_acker: c must have 1 row, use observer_gain for multi-output systems (got " +
                         check::shape(c) + ")");
  check_observable("observer_gain_acker", A, c);
  return acker(A.transpose(), c.transpose(), poles).transpose();
}

StateSpace full_order_observer(const StateSpace& plant, const Eigen::MatrixXd& L) {
  const StateSpace s = ss(plant.A, plant.B, plant.C, plant.D, plant.Ts);
  const Index n = s.states(), m = s.inputs(), p = s.outputs();
  check::size("full_order_observer", "L", L, n, p);
  check::finite("full_order_observer", "L", L);
  // (9-4) in MATLAB's sign: x̂' = (A - LC)x̂ + (B - LD)u + Ly.
  MatrixXd Bo(n, m + p);
  Bo << s.B - L * s.D, L;
  return ss(s.A - L * s.C, Bo, MatrixXd::Identity(n, n), MatrixXd::Zero(n, m + p), s.Ts);
}

StateSpace MinimalObserver::system() const {
  const Index q = T.rows(), m = VB.cols(), p = VL.cols(), n = Theta.rows();
  MatrixXd Bz(q, m + p), Dz = MatrixXd::Zero(n, m + p);
  Bz << VB, VL;
  Dz.rightCols(p) = Psi;
  return ss(T, Bz, Theta, Dz);
}

MinimalObserver minimal_observer(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                                 const Eigen::VectorXcd& poles) {
  check_minimal_sizes("minimal_observer", A, B, C);
  const Index n = A.rows(), p = C.rows(), q = n - p;
  if (poles.size() != q)
    throw DimensionError("minimal_observer: poles must have n - p = " + std::to_string(q) + " entries (got " +
                         std::to_string(poles.size()) + ")");
  check_observable("minimal_observer", A, C);
  // Cᵀ = Q[R; 0]: CQ = [Rᵀ 0], x = Q[w₁; w₂], y = Rᵀw₁.
  Eigen::HouseholderQR<MatrixXd> qr(C.transpose());
  const MatrixXd Q = qr.householderQ();
  const MatrixXd R = qr.matrixQR().topRows(p).triangularView<Eigen::Upper>();
  const MatrixXd Ab = Q.transpose() * A * Q;
  const MatrixXd A11 = Ab.topLeftCorner(p, p), A12 = Ab.topRightCorner(p, q);
  const MatrixXd A21 = Ab.bottomLeftCorner(q, p), A22 = Ab.bottomRightCorner(q, q);
  // Reduced observer for w₂ (Gopinath): eig(A₂₂ - L_r A₁₂) = poles; (A₂₂, A₁₂) is observable
  // because (C, A) is. z = w₂ - L_r w₁.
  const MatrixXd Lr = place(A22.transpose(), A12.transpose(), poles).transpose();
  MinimalObserver ob;
  ob.T = A22 - Lr * A12;
  MatrixXd W(q, n);
  W << -Lr, MatrixXd::Identity(q, q);
  ob.V = W * Q.transpose();
  // ż = Tz + (T L_r + A₂₁ - L_r A₁₁)w₁ + VBu with w₁ = R⁻ᵀy: VL = (T L_r + A₂₁ - L_r A₁₁)R⁻ᵀ.
  const MatrixXd Gw = ob.T * Lr + A21 - Lr * A11;  // q x p
  ob.VL = R.triangularView<Eigen::Upper>().transpose().solve<Eigen::OnTheRight>(Gw);
  MatrixXd Lw = MatrixXd::Zero(n, p);
  Lw.bottomRows(q) = ob.VL;
  ob.L = Q * Lw;  // V L = [-L_r I][0; VL] = VL, and V(A - LC) = VA - VL·C = TV (9-8)
  finish(ob, A, B, C);
  return ob;
}

MinimalObserver minimal_observer(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                                 const Eigen::MatrixXd& T, const Eigen::MatrixXd& G) {
  check_minimal_sizes("minimal_observer", A, B, C);
  const Index n = A.rows(), p = C.rows(), q = n - p;
  check::size("minimal_observer", "T", T, q, q);
  check::finite("minimal_observer", "T", T);
  check::size("minimal_observer", "G", G, q, p);
  check::finite("minimal_observer", "G", G);
  const VectorXcd ev = T.eigenvalues();
  for (Index i = 0; i < q; ++i)
    if (!(ev(i).real() < 0.0))
      throw ValueError("minimal_observer: T must be stable (eigenvalue " + std::to_string(ev(i).real()) +
                       (ev(i).imag() < 0 ? " - " : " + ") + std::to_string(std::abs(ev(i).imag())) + "i)");
  MinimalObserver ob;
  ob.T = T;
  ob.VL = G;
  // (9-8) with G = VL: VA - TV = GC, i.e. (-T)V + VA = GC.
  ob.V = sylvester(-T, A, G * C);
  MatrixXd CV(n, n);
  CV << C, ob.V;
  MatrixXd rhs = MatrixXd::Zero(n, p);
  rhs.bottomRows(q) = G;
  ob.L = CV.partialPivLu().solve(rhs);  // CL = 0, VL = G
  finish(ob, A, B, C);
  return ob;
}

StateSpace observer_regulator(const StateSpace& plant, const Eigen::MatrixXd& K, const Eigen::MatrixXd& L) {
  const StateSpace s = ss(plant.A, plant.B, plant.C, plant.D, plant.Ts);
  const Index n = s.states(), m = s.inputs(), p = s.outputs();
  check::size("observer_regulator", "K", K, m, n);
  check::finite("observer_regulator", "K", K);
  check::size("observer_regulator", "L", L, n, p);
  check::finite("observer_regulator", "L", L);
  // (9-15) in MATLAB's signs: u = -Kx̂ + v, x̂' = Ax̂ + Bu + L(y - Du - Cx̂) with y - Du = Cx.
  MatrixXd Acl(2 * n, 2 * n), Bcl(2 * n, m), Ccl(p, 2 * n);
  Acl << s.A, -s.B * K, L * s.C, s.A - s.B * K - L * s.C;
  Bcl << s.B, s.B;
  Ccl << s.C, -s.D * K;
  return ss(Acl, Bcl, Ccl, s.D, s.Ts);
}

}  // namespace ctl
