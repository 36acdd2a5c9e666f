#include "ctl/analysis.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "checks.hpp"
#include "ctl/errors.hpp"
#include "ctl/polynomial.hpp"
#include "balancing.hpp"
#include "lapack_svd.hpp"
#include "riccati_detail.hpp"

namespace ctl {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kBoundary = 1e-10;  // stability boundary tolerance of is_stable (analysis.hpp)
constexpr double kStaircaseRelTol = 200 * kEps;  // relative staircase rank threshold per state (analysis.hpp)

bool stable_point(std::complex<double> p, bool discrete) {
  if (discrete) return std::abs(p) < 1.0 - kBoundary;
  return p.real() < -kBoundary * std::max(1.0, std::abs(p));
}

bool all_stable(const Eigen::VectorXcd& p, bool discrete) {
  for (Eigen::Index i = 0; i < p.size(); ++i)
    if (!stable_point(p(i), discrete)) return false;
  return true;
}

// Absolute rank threshold of the policy in linalg.hpp: max(rows, cols)·eps·σ₁(M).
double policy_tolerance(const Eigen::MatrixXd& M) {
  if (M.size() == 0) return 0.0;
  return static_cast<double>(std::max(M.rows(), M.cols())) * kEps * detail::svd("policy_tolerance", M).s(0);
}

// Number of singular values above tol and the full left singular basis U (M = UΣVᵀ).
struct RowCompression {
  Eigen::MatrixXd U;
  Eigen::Index rank = 0;
};
RowCompression row_compress(const Eigen::MatrixXd& M, double tol) {
  RowCompression rc;
  if (M.cols() == 0 || M.rows() == 0) {
    rc.U = Eigen::MatrixXd::Identity(M.rows(), M.rows());
    return rc;
  }
  detail::Svd svd = detail::svd("row_compress", M, detail::SingularVectors::full_u);
  rc.U = std::move(svd.U);
  rc.rank = (svd.s.array() > tol).count();
  return rc;
}

void check_pair(const char* function, const char* bname, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                bool B_is_output) {
  check::square(function, "A", A);
  check::finite(function, "A", A);
  if (B_is_output) {
    check::cols(function, bname, B, A.rows());
    if (B.rows() == 0)
      throw DimensionError(std::string(function) + ": " + bname + " must have at least one row (got " +
                           check::shape(B) + ")");
  } else {
    check::rows(function, bname, B, A.rows());
    if (B.cols() == 0)
      throw DimensionError(std::string(function) + ": " + bname + " must have at least one column (got " +
                           check::shape(B) + ")");
  }
  check::finite(function, bname, B);
}

// Rank threshold of the staircase, relative to the balanced pair: 200·n·eps·‖[B A]‖_F
// (analysis.hpp says why not SLICOT's n²·eps·‖[B A]‖_F).
double staircase_tolerance(const Eigen::MatrixXd& BA) {
  return kStaircaseRelTol * static_cast<double>(BA.rows()) * BA.norm();
}

// The staircase reduction of a checked pair (Van Dooren 1981): balance, then at each step
// compress the rows of the current "input" block (B, then the newest subdiagonal block of Ã)
// by an SVD and apply the orthogonal factor to the remaining states.
ControllabilityStaircase staircase(const Eigen::MatrixXd& A_in, const Eigen::MatrixXd& B_in) {
  const Eigen::Index n = A_in.rows(), m = B_in.cols();
  Eigen::MatrixXd A = A_in, B = B_in, none(0, n);
  const Eigen::VectorXd d = detail::balance(A, B, none);
  Eigen::MatrixXd BA(n, m + n);
  BA << B, A;
  ControllabilityStaircase st;
  st.tol = staircase_tolerance(BA);
  Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(n, n);

  // Step 1: B = U [B_c; 0].
  RowCompression rc = row_compress(B, st.tol);
  Eigen::Index ncont = 0, prev = 0, rho = rc.rank;
  if (rho > 0) {
    A = rc.U.transpose() * A * rc.U;
    B = rc.U.transpose() * B;
    Q = rc.U;
    B.bottomRows(n - rho).setZero();
    st.blocks.push_back(static_cast<int>(rho));
    ncont = rho;
  }
  // Following steps: the block of Ã below the last staircase block, rows ncont..n-1.
  while (rho > 0 && ncont < n) {
    const Eigen::Index r = n - ncont;
    const Eigen::MatrixXd Z = A.block(ncont, prev, r, rho);
    rc = row_compress(Z, st.tol);
    if (rc.rank == 0) break;
    A.bottomRows(r) = rc.U.transpose() * A.bottomRows(r);
    A.rightCols(r) = A.rightCols(r) * rc.U;
    Q.rightCols(r) = Q.rightCols(r) * rc.U;
    A.block(ncont + rc.rank, prev, r - rc.rank, rho).setZero();
    prev = ncont;
    rho = rc.rank;
    ncont += rho;
    st.blocks.push_back(static_cast<int>(rho));
  }
  if (ncont == 0) B.setZero();  // every singular value of B was below the threshold
  if (ncont > 0 && ncont < n) A.bottomLeftCorner(n - ncont, ncont).setZero();
  st.A = A;
  st.B = B;
  st.ncont = static_cast<int>(ncont);
  // x̃ = Qᵀ x_b with x_b = D⁻¹ x.
  st.T = Q.transpose() * d.cwiseInverse().asDiagonal();
  st.Tinv = d.asDiagonal() * Q;
  return st;
}

Eigen::MatrixXd krylov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  const Eigen::Index n = A.rows(), m = B.cols();
  Eigen::MatrixXd K(n, n * m);
  K.leftCols(m) = B;
  for (Eigen::Index k = 1; k < n; ++k) K.middleCols(k * m, m) = A * K.middleCols((k - 1) * m, m);
  return K;
}

// A model (A, B, C, D) during the zero computation; sizes may shrink to zero.
struct Model {
  Eigen::MatrixXd A, B, C, D;
};

Model transposed(const Model& s) { return {s.A.transpose(), s.C.transpose(), s.B.transpose(), s.D.transpose()}; }

// One "reduce" procedure of Emami-Naeini and Van Dooren (1982), section 3: orthogonal
// transformations of the system pencil that keep its finite zeros and end with D of full row
// rank. Each pass: compress the rows of D, U D = [D₁; 0] (U[C D] = [C₁ D₁; C₂ 0]); compress the
// columns of C₂ by a state transformation V, C₂V = [0 Ĉ] with Ĉ of full column rank ρ; the ρ
// rows [0 Ĉ 0] and the ρ state columns then split off (Ĉ is invertible), leaving the model
// (A₁₁, B₁, [A₂₁; C₁₁], [B₂; D₁]) with n - ρ states.
void reduce(Model& s, double tol) {
  for (;;) {
    const Eigen::Index n = s.A.rows(), p = s.D.rows();
    if (p == 0) return;
    const RowCompression rd = row_compress(s.D, tol);
    const Eigen::Index sigma = rd.rank;
    if (sigma == p) return;
    s.C = rd.U.transpose() * s.C;
    s.D = rd.U.transpose() * s.D;
    s.D.bottomRows(p - sigma).setZero();
    const Eigen::MatrixXd C2 = s.C.bottomRows(p - sigma);
    const RowCompression rc = row_compress(C2.transpose(), tol);  // columns of C₂ = rows of C₂ᵀ
    const Eigen::Index rho = rc.rank;
    if (rho == 0) {  // rows [C₂ 0] are zero: drop them
      s.C = s.C.topRows(sigma).eval();
      s.D = s.D.topRows(sigma).eval();
      return;
    }
    // V with the range of C₂ᵀ in its last ρ columns.
    const Eigen::MatrixXd V = rc.U.rowwise().reverse();
    const Eigen::MatrixXd A = V.transpose() * s.A * V;
    const Eigen::MatrixXd B = V.transpose() * s.B;
    const Eigen::MatrixXd C1 = s.C.topRows(sigma) * V;
    const Eigen::Index k = n - rho;
    Model r;
    r.A = A.topLeftCorner(k, k);
    r.B = B.topRows(k);
    r.C.resize(rho + sigma, k);
    r.C << A.bottomLeftCorner(rho, k), C1.leftCols(k);
    r.D.resize(rho + sigma, s.D.cols());
    r.D << B.bottomRows(rho), s.D.topRows(sigma);
    s = r;
  }
}

}  // namespace

Eigen::VectorXcd pole(const StateSpace& sys) {
  check::square("pole", "sys.A", sys.A);
  check::finite("pole", "sys.A", sys.A);
  Eigen::MatrixXd A = sys.A, B(A.rows(), 0), C(0, A.rows());
  detail::balance(A, B, C);
  return sort_roots(detail::eigenvalues("pole", A));
}

Eigen::VectorXcd pole(const TransferFunction& G) {
  check::nonempty("pole", "G.den", G.den);
  check::finite("pole", "G.den", G.den);
  if (degree(G.den) < 0) throw ValueError("pole: G.den must not be the zero polynomial");
  return roots(G.den);
}

Eigen::VectorXcd zero(const StateSpace& sys) {
  check::nonempty("zero", "sys.A", sys.A);
  check::model("zero", sys);
  const Eigen::Index n = sys.A.rows();
  Model s{sys.A, sys.B, sys.C, sys.D};
  detail::balance(s.A, s.B, s.C);
  Eigen::MatrixXd S(n + s.C.rows(), n + s.B.cols());
  S << s.A, s.B, s.C, s.D;
  const double tol = policy_tolerance(S);
  // Reduce to D of full row rank, then (on the dual) of full column rank: D becomes square and
  // invertible, or no states remain.
  reduce(s, tol);
  s = transposed(s);
  reduce(s, tol);
  s = transposed(s);
  const Eigen::Index nf = s.A.rows(), mf = s.D.cols();
  if (nf == 0) return Eigen::VectorXcd();
  if (s.D.rows() != mf)
    throw ConvergenceError("zero: the pencil reduction did not reach a square invertible D (rank decisions at "
                           "tolerance " + std::to_string(tol) + " are inconsistent; the model is near-degenerate)");
  // Compress the columns of [C D]: [C D] W = [0 D̂] (W from the QR of [C D]ᵀ, last columns
  // span its null space); the finite zeros are those of [A B]N - s[I 0]N with N = W(:, mf:).
  Eigen::MatrixXd N;
  if (mf == 0) {
    N = Eigen::MatrixXd::Identity(nf, nf);
  } else {
    Eigen::MatrixXd CDt(nf + mf, mf);
    CDt << s.C.transpose(), s.D.transpose();
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(CDt);
    const Eigen::MatrixXd W = qr.householderQ();
    N = W.rightCols(nf);
  }
  Eigen::MatrixXd AB(nf, nf + mf);
  AB << s.A, s.B;
  const Eigen::MatrixXd Az = AB * N;
  const Eigen::MatrixXd Ez = N.topRows(nf);
  Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> ges(Az, Ez, false);
  if (ges.info() != Eigen::Success) throw ConvergenceError("zero: the QZ iteration did not converge");
  const double beta_tol = static_cast<double>(nf) * kEps * Ez.norm();
  Eigen::VectorXcd z(nf);
  Eigen::Index count = 0;
  for (Eigen::Index i = 0; i < nf; ++i)
    if (std::abs(ges.betas()(i)) > beta_tol) z(count++) = ges.alphas()(i) / ges.betas()(i);
  return sort_roots(z.head(count));
}

Eigen::VectorXcd zero(const TransferFunction& G) {
  check::nonempty("zero", "G.num", G.num);
  check::finite("zero", "G.num", G.num);
  if (degree(G.num) <= 0) return Eigen::VectorXcd();  // constant (or zero) numerator: no finite zeros
  return roots(G.num);
}

bool is_stable(const StateSpace& sys) {
  check::square("is_stable", "sys.A", sys.A);
  check::finite("is_stable", "sys.A", sys.A);
  return all_stable(pole(sys), sys.is_discrete());
}

bool is_stable(const TransferFunction& G) {
  check::nonempty("is_stable", "G.den", G.den);
  check::finite("is_stable", "G.den", G.den);
  if (degree(G.den) < 0) throw ValueError("is_stable: G.den must not be the zero polynomial");
  return all_stable(roots(G.den), G.Ts > 0.0);
}

// (7-5): (B, AB, ..., Aⁿ⁻¹B).
Eigen::MatrixXd ctrb(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  check_pair("ctrb", "B", A, B, false);
  return krylov(A, B);
}

// (7-12) = (7-19) transposed: (C; CA; ...; CAⁿ⁻¹) = ctrb(Aᵀ, Cᵀ)ᵀ.
Eigen::MatrixXd obsv(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C) {
  check_pair("obsv", "C", A, C, true);
  return krylov(A.transpose(), C.transpose()).transpose();
}

ControllabilityStaircase controllability_staircase(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  check_pair("controllability_staircase", "B", A, B, false);
  return staircase(A, B);
}

int controllable_rank(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  check_pair("controllable_rank", "B", A, B, false);
  return staircase(A, B).ncont;
}

int observable_rank(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C) {
  check_pair("observable_rank", "C", A, C, true);
  return staircase(A.transpose(), C.transpose()).ncont;  // duality (7-19), (7-21)
}

bool is_controllable(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  check_pair("is_controllable", "B", A, B, false);
  return staircase(A, B).ncont == A.rows();
}

bool is_observable(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C) {
  check_pair("is_observable", "C", A, C, true);
  return staircase(A.transpose(), C.transpose()).ncont == A.rows();
}

namespace {

// (7-6) on the closed unstable region: the uncontrollable modes are the eigenvalues of the block A_u.
bool uncontrollable_modes_stable(const char* fn, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, bool discrete) {
  const ControllabilityStaircase st = staircase(A, B);
  const Eigen::Index nu = A.rows() - st.ncont;
  return all_stable(detail::eigenvalues(fn, st.A.bottomRightCorner(nu, nu)), discrete);
}

}  // namespace

bool is_stabilizable(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  check_pair("is_stabilizable", "B", A, B, false);
  return uncontrollable_modes_stable("is_stabilizable", A, B, false);
}
bool is_stabilizable(const StateSpace& sys) {
  check::model("is_stabilizable", sys);
  check_pair("is_stabilizable", "sys.B", sys.A, sys.B, false);
  return uncontrollable_modes_stable("is_stabilizable", sys.A, sys.B, sys.is_discrete());
}

// (7-13) by duality: the unobservable modes of (C, A) are the uncontrollable ones of (Aᵀ, Cᵀ).
bool is_detectable(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C) {
  check_pair("is_detectable", "C", A, C, true);
  return uncontrollable_modes_stable("is_detectable", A.transpose(), C.transpose(), false);
}
bool is_detectable(const StateSpace& sys) {
  check::model("is_detectable", sys);
  check_pair("is_detectable", "sys.C", sys.A, sys.C, true);
  return uncontrollable_modes_stable("is_detectable", sys.A.transpose(), sys.C.transpose(), sys.is_discrete());
}

}  // namespace ctl
