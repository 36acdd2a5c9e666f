#pragma once
/// \file mechanics.hpp
/// Lagrange's equations of motion (2-18) derived by automatic differentiation from a Lagrangian
/// written once:
///
///     d/dt ∂L/∂q̇ − ∂L/∂q + ∂D/∂q̇ = F,   L = T − U (2-11), D the dissipation function (2-19).
///
/// Expanding the time derivative gives M(q, q̇) q̈ + h(q, q̇) = F(q, q̇, u) with the mass matrix
/// M = ∂²L/∂q̇² and the bias terms h = (∂²L/∂q̇∂q) q̇ − ∂L/∂q + ∂D/∂q̇ (centrifugal, Coriolis,
/// gravity, friction: the M, h + Vq̇ + g of (10-8)). Every derivative is exact (nested dual
/// numbers of autodiff.hpp), so the equations agree with the ones derived by hand to rounding
/// error. A student writes
///
///     auto L = [m, g](const auto& q, const auto& qd) { return 0.5 * m * qd[0] * qd[0] - m * g * q[0]; };
///     auto F = [](const auto& q, const auto& qd, const auto& u) { auto f = ctl::zero_like(q); f[0] = u[0]; return f; };
///     auto mass = ctl::lagrangian_system(1, 1, L, F);       // the falling mass (2-20)-(2-25)
///
/// with math functions called unqualified after `using std::sin;` (see autodiff.hpp).
#include <Eigen/Core>
#include <cmath>
#include <type_traits>
#include <utility>

#include "ctl/autodiff.hpp"
#include "ctl/ode.hpp"
#include "ctl/state_space.hpp"

namespace ctl {

/// Largest number of generalized coordinates (and of inputs) of a LagrangianSystem: the
/// coordinate vectors live on the stack.
inline constexpr int kMaxDof = 16;

/// Coordinate and force vectors handed to a Lagrangian, a dissipation function and a force law.
template <class S>
using MechVector = Eigen::Matrix<S, Eigen::Dynamic, 1, 0, kMaxDof, 1>;

/// A zero vector of the size and scalar type of v (for writing force laws generically).
template <class V>
MechVector<typename V::Scalar> zero_like(const V& v) {
  return MechVector<typename V::Scalar>::Constant(v.size(), typename V::Scalar(0.0));
}

/// D = 0: no dissipation.
struct NoDissipation {
  template <class V>
  typename V::Scalar operator()(const V&, const V&) const { return typename V::Scalar(0.0); }
};
/// F = 0: no generalized forces (a conservative system; its inputs, if any, do nothing).
struct NoForces {
  template <class V, class U>
  MechVector<typename V::Scalar> operator()(const V& q, const V&, const U&) const { return zero_like(q); }
};

/// Linearisation x' ≈ f(x₀, u₀) + A (x − x₀) + B (u − u₀) of a model x' = f(x, u).
struct Jacobians {
  Eigen::MatrixXd A, B;
};

namespace detail {
/// Argument checks of LagrangianSystem's members (in mechanics.cpp, to keep this header light).
void check_mechanics_vector(const char* function, const char* argument, const Eigen::VectorXd& v,
                            Eigen::Index expected);
void check_mechanics_sizes(int dof, int inputs);
[[noreturn]] void throw_mass_not_positive(const char* function, const Eigen::VectorXd& q,
                                          const Eigen::VectorXd& qd);
[[noreturn]] void throw_forces_size(Eigen::Index given, int dof);
[[noreturn]] void throw_state_sizes(Eigen::Index x_size, Eigen::Index u_size, int states, int inputs);
[[noreturn]] void throw_not_equilibrium(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                        const Eigen::VectorXd& f, double tol);
[[noreturn]] void throw_linearize_without_inputs();

template <class S>
MechVector<S> lift(const Eigen::VectorXd& v) {
  MechVector<S> w(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) w[i] = S(v[i]);
  return w;
}

/// Solves M a = b for symmetric positive definite M by Cholesky, in any scalar type (so that
/// the solve itself can be differentiated). Returns false when a pivot is not positive.
template <class S>
bool cholesky_solve(Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDof, kMaxDof> M,
                    MechVector<S>& b) {
  using std::sqrt;
  const Eigen::Index n = M.rows();
  for (Eigen::Index j = 0; j < n; ++j) {
    S d = M(j, j);
    for (Eigen::Index k = 0; k < j; ++k) d -= M(j, k) * M(j, k);
    if (!(value_of(d) > 0.0)) return false;
    M(j, j) = sqrt(d);
    for (Eigen::Index i = j + 1; i < n; ++i) {
      S s = M(i, j);
      for (Eigen::Index k = 0; k < j; ++k) s -= M(i, k) * M(j, k);
      M(i, j) = s / M(j, j);
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {  // L y = b
    for (Eigen::Index k = 0; k < i; ++k) b[i] -= M(i, k) * b[k];
    b[i] /= M(i, i);
  }
  for (Eigen::Index i = n - 1; i >= 0; --i) {  // Lᵀ a = y
    for (Eigen::Index k = i + 1; k < n; ++k) b[i] -= M(k, i) * b[k];
    b[i] /= M(i, i);
  }
  return true;
}
}  // namespace detail

/// A mechanical system given by its Lagrangian L(q, q̇), dissipation function D(q, q̇) and
/// generalized forces F(q, q̇, u) (2-18), each a functor templated on the scalar (a generic
/// lambda) taking MechVector<S> arguments. State x = [q; q̇] (2n), input u (m).
template <class Lagrangian, class Forces = NoForces, class Dissipation = NoDissipation>
class LagrangianSystem {
 public:
  template <class S>
  using Matrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDof, kMaxDof>;

  /// dof generalized coordinates and `inputs` inputs. Throws ValueError unless
  /// 1 <= dof <= kMaxDof and 0 <= inputs <= kMaxDof.
  LagrangianSystem(int dof, int inputs, Lagrangian L, Forces F = {}, Dissipation D = {})
      : n_(dof), m_(inputs), L_(std::move(L)), F_(std::move(F)), D_(std::move(D)) {
    detail::check_mechanics_sizes(dof, inputs);
  }

  int dof() const { return n_; }
  int inputs() const { return m_; }
  int states() const { return 2 * n_; }

  /// L(q, q̇).
  double lagrangian(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
    check_q_qd("lagrangian", q, qd);
    return L_(detail::lift<double>(q), detail::lift<double>(qd));
  }
  /// Generalised momenta p = ∂L/∂q̇.
  Eigen::VectorXd momenta(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
    check_q_qd("momenta", q, qd);
    using D1 = Dual<double>;
    MechVector<D1> qs = detail::lift<D1>(q), qds = detail::lift<D1>(qd);
    Eigen::VectorXd p(n_);
    for (int i = 0; i < n_; ++i) {
      qds[i].d = 1.0;
      p[i] = L_(qs, qds).d;
      qds[i].d = 0.0;
    }
    return p;
  }
  /// Energy E = q̇ᵀ ∂L/∂q̇ − L (2-15), which is T + U (2-17) when T is quadratic in q̇ and U
  /// does not depend on q̇; conserved when D = 0 and F = 0.
  double energy(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
    return momenta(q, qd).dot(qd) - lagrangian(q, qd);
  }
  /// Mass (inertia) matrix M(q, q̇) = ∂²L/∂q̇² of (10-8), symmetric.
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
    check_q_qd("mass_matrix", q, qd);
    return terms<double>(detail::lift<double>(q), detail::lift<double>(qd)).M;
  }
  /// Bias terms h(q, q̇) = (∂²L/∂q̇∂q) q̇ − ∂L/∂q + ∂D/∂q̇, so that M q̈ + h = F.
  Eigen::VectorXd bias(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
    check_q_qd("bias", q, qd);
    return terms<double>(detail::lift<double>(q), detail::lift<double>(qd)).h;
  }
  /// Generalised forces F(q, q̇, u).
  Eigen::VectorXd forces(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& u) const {
    check_q_qd("forces", q, qd);
    detail::check_mechanics_vector("forces", "u", u, m_);
    return force<double>(detail::lift<double>(q), detail::lift<double>(qd), detail::lift<double>(u));
  }
  /// Forward dynamics q̈ = M⁻¹ (F − h) (2-18), M factored by Cholesky. Throws ValueError for
  /// wrong sizes or NaN/Inf, and when M(q, q̇) is not positive definite (a Lagrangian whose
  /// kinetic energy is not positive).
  Eigen::VectorXd accelerations(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& u) const {
    check_q_qd("accelerations", q, qd);
    detail::check_mechanics_vector("accelerations", "u", u, m_);
    MechVector<double> a = accel<double>(detail::lift<double>(q), detail::lift<double>(qd), detail::lift<double>(u));
    return a;
  }
  /// State derivative x' = f(x, u) = [q̇; q̈] with x = [q; q̇].
  Eigen::VectorXd derivative(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
    detail::check_mechanics_vector("derivative", "x", x, 2 * n_);
    Eigen::VectorXd dx(2 * n_);
    dx.head(n_) = x.tail(n_);
    dx.tail(n_) = accelerations(x.head(n_), x.tail(n_), u);
    return dx;
  }
  /// x' = f(x, u) = [q̇; q̈] in any scalar type (Eigen vectors of double or of dual numbers), so
  /// that optimizers differentiate through the model (collocation.hpp's solve_ocp takes it as its
  /// dynamics). Sizes are checked (DimensionError), values are not.
  template <class DerivedX, class DerivedU>
  Eigen::Matrix<typename DerivedX::Scalar, Eigen::Dynamic, 1> state_derivative(const Eigen::MatrixBase<DerivedX>& x,
                                                                               const Eigen::MatrixBase<DerivedU>& u) const {
    using S = typename DerivedX::Scalar;
    if (x.size() != 2 * n_ || u.size() != m_) detail::throw_state_sizes(x.size(), u.size(), 2 * n_, m_);
    MechVector<S> q(n_), qd(n_), uu(m_);
    for (int i = 0; i < n_; ++i) {
      q[i] = x(i);
      qd[i] = x(n_ + i);
    }
    for (int i = 0; i < m_; ++i) uu[i] = S(u(i));
    const MechVector<S> a = accel<S>(q, qd, uu);
    Eigen::Matrix<S, Eigen::Dynamic, 1> dx(2 * n_);
    for (int i = 0; i < n_; ++i) {
      dx[i] = qd[i];
      dx[n_ + i] = a[i];
    }
    return dx;
  }
  /// The model as a right-hand side f(t, x, u) for ctl::rk4 / ctl::dopri45 / close_loop.
  ControlledRhs rhs() const {
    return [self = *this](double, const Eigen::VectorXd& x, const Eigen::VectorXd& u) { return self.derivative(x, u); };
  }
  /// A = ∂f/∂x (2n x 2n) and B = ∂f/∂u (2n x m) at any (x, u), exact (one forward sweep of
  /// dual numbers per column, through the Cholesky solve).
  Jacobians jacobians(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
    detail::check_mechanics_vector("jacobians", "x", x, 2 * n_);
    detail::check_mechanics_vector("jacobians", "u", u, m_);
    using D1 = Dual<double>;
    MechVector<D1> q = detail::lift<D1>(x.head(n_)), qd = detail::lift<D1>(x.tail(n_)), uu = detail::lift<D1>(u);
    Jacobians J{Eigen::MatrixXd::Zero(2 * n_, 2 * n_), Eigen::MatrixXd::Zero(2 * n_, m_)};
    J.A.topRightCorner(n_, n_).setIdentity();
    auto column = [&](D1& seed, auto&& store) {
      seed.d = 1.0;
      const MechVector<D1> a = accel<D1>(q, qd, uu);
      for (int i = 0; i < n_; ++i) store(i, a[i].d);
      seed.d = 0.0;
    };
    for (int j = 0; j < n_; ++j) column(q[j], [&](int i, double v) { J.A(n_ + i, j) = v; });
    for (int j = 0; j < n_; ++j) column(qd[j], [&](int i, double v) { J.A(n_ + i, n_ + j) = v; });
    for (int j = 0; j < m_; ++j) column(uu[j], [&](int i, double v) { J.B(n_ + i, j) = v; });
    return J;
  }
  /// The linear model at an equilibrium (x₀, u₀): x̃' = A x̃ + B ũ, y = x̃ (C = I, D = 0), in the
  /// deviations x̃ = x − x₀, ũ = u − u₀. Throws ValueError when f(x₀, u₀) is not zero within
  /// tol (‖f‖∞ > tol): the point is not an equilibrium (a nonzero q̇, or unbalanced forces);
  /// DimensionError naming linearize for a system without inputs (a StateSpace needs one; use
  /// jacobians()).
  StateSpace linearize(const Eigen::VectorXd& x0, const Eigen::VectorXd& u0, double tol = 1e-9) const {
    if (m_ == 0) detail::throw_linearize_without_inputs();
    const Eigen::VectorXd f = derivative(x0, u0);
    if (!(f.lpNorm<Eigen::Infinity>() <= tol)) detail::throw_not_equilibrium(x0, u0, f, tol);
    const Jacobians J = jacobians(x0, u0);
    return ss(J.A, J.B, Eigen::MatrixXd::Identity(2 * n_, 2 * n_), Eigen::MatrixXd::Zero(2 * n_, m_));
  }

 private:
  template <class S>
  struct Terms {
    Matrix<S> M;
    MechVector<S> h;
  };

  void check_q_qd(const char* function, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
    detail::check_mechanics_vector(function, "q", q, n_);
    detail::check_mechanics_vector(function, "qd", qd, n_);
  }

  template <class S>
  MechVector<S> force(const MechVector<S>& q, const MechVector<S>& qd, const MechVector<S>& u) const {
    MechVector<S> f = F_(q, qd, u);
    if (f.size() != n_) detail::throw_forces_size(f.size(), n_);
    return f;
  }

  // M = ∂²L/∂q̇², h = (∂²L/∂q̇∂q) q̇ − ∂L/∂q + ∂D/∂q̇ by hyper-dual evaluations of L in the scalar
  // H = Dual<Dual<S>> (ε₁ on the inner level, ε₂ on the outer): n(n+1)/2 + 2n evaluations.
  template <class S>
  Terms<S> terms(const MechVector<S>& q, const MechVector<S>& qd) const {
    using H = Dual<Dual<S>>;
    MechVector<H> qh(n_), qdh(n_);
    for (int i = 0; i < n_; ++i) {
      qh[i] = H(Dual<S>(q[i], S(0.0)), Dual<S>(S(0.0), S(0.0)));
      qdh[i] = H(Dual<S>(qd[i], S(0.0)), Dual<S>(S(0.0), S(0.0)));
    }
    Terms<S> t{Matrix<S>(n_, n_), MechVector<S>(n_)};
    for (int i = 0; i < n_; ++i) {
      qdh[i].v.d = S(1.0);  // ε₁ along q̇_i
      for (int j = i; j < n_; ++j) {  // ε₂ along q̇_j: the ε₁ε₂ part is ∂²L/∂q̇_i∂q̇_j
        qdh[j].d.v = S(1.0);
        t.M(i, j) = L_(qh, qdh).d.d;
        if (j != i) t.M(j, i) = t.M(i, j);
        qdh[j].d.v = S(0.0);
      }
      for (int k = 0; k < n_; ++k) qh[k].d.v = qd[k];  // ε₂ along (q̇, 0): Σ_k ∂²L/∂q̇_i∂q_k q̇_k
      t.h[i] = L_(qh, qdh).d.d;
      for (int k = 0; k < n_; ++k) qh[k].d.v = S(0.0);
      qdh[i].v.d = S(0.0);
      qh[i].v.d = S(1.0);  // ε₁ along q_i: ∂L/∂q_i
      t.h[i] -= L_(qh, qdh).v.d;
      qh[i].v.d = S(0.0);
    }
    if constexpr (!std::is_same<Dissipation, NoDissipation>::value) {
      MechVector<Dual<S>> q1(n_), qd1(n_);
      for (int i = 0; i < n_; ++i) {
        q1[i] = Dual<S>(q[i], S(0.0));
        qd1[i] = Dual<S>(qd[i], S(0.0));
      }
      for (int i = 0; i < n_; ++i) {
        qd1[i].d = S(1.0);
        t.h[i] += D_(q1, qd1).d;
        qd1[i].d = S(0.0);
      }
    }
    return t;
  }

  // q̈ = M⁻¹ (F − h) in scalar S.
  template <class S>
  MechVector<S> accel(const MechVector<S>& q, const MechVector<S>& qd, const MechVector<S>& u) const {
    Terms<S> t = terms<S>(q, qd);
    MechVector<S> rhs = force<S>(q, qd, u);
    for (int i = 0; i < n_; ++i) rhs[i] -= t.h[i];
    if (!detail::cholesky_solve<S>(t.M, rhs)) {
      Eigen::VectorXd qv(n_), qdv(n_);
      for (int i = 0; i < n_; ++i) {
        qv[i] = value_of(q[i]);
        qdv[i] = value_of(qd[i]);
      }
      detail::throw_mass_not_positive("accelerations", qv, qdv);
    }
    return rhs;
  }

  int n_, m_;
  Lagrangian L_;
  Forces F_;
  Dissipation D_;
};

/// Builds a LagrangianSystem (template arguments deduced): dof coordinates, `inputs` inputs,
/// Lagrangian L(q, q̇), force law F(q, q̇, u) and dissipation D(q, q̇) (2-18), (2-19).
template <class Lagrangian, class Forces = NoForces, class Dissipation = NoDissipation>
LagrangianSystem<Lagrangian, Forces, Dissipation> lagrangian_system(int dof, int inputs, Lagrangian L,
                                                                    Forces F = {}, Dissipation D = {}) {
  return LagrangianSystem<Lagrangian, Forces, Dissipation>(dof, inputs, std::move(L), std::move(F), std::move(D));
}

}  // namespace ctl
