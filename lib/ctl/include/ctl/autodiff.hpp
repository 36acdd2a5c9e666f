#pragma once
/// \file autodiff.hpp
/// Forward-mode automatic differentiation with dual numbers (演習2-1, 2-2; used by mechanics.hpp
/// for Lagrange's equations (2-18) and by optimize.hpp for exact gradients).
///
/// A dual number x = v + d·ε with ε² = 0 carries a value and one directional derivative; every
/// arithmetic operation applies the chain rule exactly, so f(t + ε) = f(t) + f'(t)·ε to rounding
/// error (no step size, no truncation error, unlike finite differences). Nesting gives higher
/// derivatives: with x = (t + ε₁) + ε₂ of type Dual<Dual<double>>, the ε₁ε₂ part of f(x) is f''(t)
/// (hyper-dual numbers, Fike & Alonso 2011).
///
/// Write the function once as a template (or a generic lambda) and call the math functions
/// unqualified after `using std::sin;` etc., so that doubles find std:: and duals find ctl::
/// by argument-dependent lookup:
///
///     auto f = [](auto t) { using std::sin; return t * t * sin(t); };
///     double df = ctl::derivative(f, 1.0);   // 2 sin 1 + cos 1
#include <Eigen/Core>
#include <cmath>
#include <type_traits>

namespace ctl {

template <class T>
struct Dual;

namespace detail {
template <class T>
struct is_dual : std::false_type {};
template <class T>
struct is_dual<Dual<T>> : std::true_type {};
template <class U>
using if_arithmetic = std::enable_if_t<std::is_arithmetic<U>::value, int>;
}  // namespace detail

/// v + d·ε with ε² = 0; T is double or, nested, another Dual.
template <class T>
struct Dual {
  T v{};  ///< value
  T d{};  ///< derivative along the seeded direction

  constexpr Dual() = default;
  constexpr Dual(T value, T derivative) : v(value), d(derivative) {}
  /// A constant (derivative 0), from any arithmetic type or from the inner type.
  template <class U, detail::if_arithmetic<U> = 0>
  constexpr Dual(U value) : v(T(value)), d(T(0)) {}  // NOLINT: implicit, as for double
  template <class U = T, std::enable_if_t<detail::is_dual<U>::value, int> = 0>
  constexpr Dual(const T& value) : v(value), d(T(0)) {}  // NOLINT

  Dual& operator+=(const Dual& y) { v += y.v; d += y.d; return *this; }
  Dual& operator-=(const Dual& y) { v -= y.v; d -= y.d; return *this; }
  Dual& operator*=(const Dual& y) { d = d * y.v + v * y.d; v *= y.v; return *this; }
  Dual& operator/=(const Dual& y) { v /= y.v; d = (d - v * y.d) / y.v; return *this; }
};

/// The value with every derivative part dropped (double for any nesting depth).
inline double value_of(double x) { return x; }
template <class T>
double value_of(const Dual<T>& x) { return value_of(x.v); }

template <class T> Dual<T> operator+(const Dual<T>& x) { return x; }
template <class T> Dual<T> operator-(const Dual<T>& x) { return {-x.v, -x.d}; }
template <class T> Dual<T> operator+(Dual<T> x, const Dual<T>& y) { return x += y; }
template <class T> Dual<T> operator-(Dual<T> x, const Dual<T>& y) { return x -= y; }
template <class T> Dual<T> operator*(Dual<T> x, const Dual<T>& y) { return x *= y; }
template <class T> Dual<T> operator/(Dual<T> x, const Dual<T>& y) { return x /= y; }

// Mixed with plain numbers (the constants of a student's Lagrangian).
template <class T, class U, detail::if_arithmetic<U> = 0>
Dual<T> operator+(const Dual<T>& x, U c) { return {x.v + c, x.d}; }
template <class T, class U, detail::if_arithmetic<U> = 0>
Dual<T> operator+(U c, const Dual<T>& x) { return {c + x.v, x.d}; }
template <class T, class U, detail::if_arithmetic<U> = 0>
Dual<T> operator-(const Dual<T>& x, U c) { return {x.v - c, x.d}; }
template <class T, class U, detail::if_arithmetic<U> = 0>
Dual<T> operator-(U c, const Dual<T>& x) { return {c - x.v, -x.d}; }
template <class T, class U, detail::if_arithmetic<U> = 0>
Dual<T> operator*(const Dual<T>& x, U c) { return {x.v * c, x.d * c}; }
template <class T, class U, detail::if_arithmetic<U> = 0>
Dual<T> operator*(U c, const Dual<T>& x) { return {c * x.v, c * x.d}; }
template <class T, class U, detail::if_arithmetic<U> = 0>
Dual<T> operator/(const Dual<T>& x, U c) { return {x.v / c, x.d / c}; }
template <class T, class U, detail::if_arithmetic<U> = 0>
Dual<T> operator/(U c, const Dual<T>& x) { return Dual<T>(c) / x; }

// Comparisons look at values only (branches in a model pick the same branch as for doubles).
#define CTL_DUAL_COMPARISON(op)                                                              \
  template <class T> bool operator op(const Dual<T>& x, const Dual<T>& y) { return value_of(x) op value_of(y); } \
  template <class T, class U, detail::if_arithmetic<U> = 0>                                  \
  bool operator op(const Dual<T>& x, U c) { return value_of(x) op c; }                       \
  template <class T, class U, detail::if_arithmetic<U> = 0>                                  \
  bool operator op(U c, const Dual<T>& x) { return c op value_of(x); }
CTL_DUAL_COMPARISON(<)
CTL_DUAL_COMPARISON(>)
CTL_DUAL_COMPARISON(<=)
CTL_DUAL_COMPARISON(>=)
CTL_DUAL_COMPARISON(==)
CTL_DUAL_COMPARISON(!=)
#undef CTL_DUAL_COMPARISON

// Elementary functions: f(v + dε) = f(v) + f'(v)·d·ε. Inner calls are unqualified so that
// nested duals recurse and doubles reach std::.
template <class T> Dual<T> sin(const Dual<T>& x) { using std::sin; using std::cos; return {sin(x.v), cos(x.v) * x.d}; }
template <class T> Dual<T> cos(const Dual<T>& x) { using std::sin; using std::cos; return {cos(x.v), -(sin(x.v) * x.d)}; }
template <class T> Dual<T> tan(const Dual<T>& x) {
  using std::tan;
  const T t = tan(x.v);
  return {t, (T(1) + t * t) * x.d};
}
template <class T> Dual<T> exp(const Dual<T>& x) { using std::exp; const T e = exp(x.v); return {e, e * x.d}; }
template <class T> Dual<T> log(const Dual<T>& x) { using std::log; return {log(x.v), x.d / x.v}; }
template <class T> Dual<T> sqrt(const Dual<T>& x) {
  using std::sqrt;
  const T r = sqrt(x.v);
  return {r, x.d / (2.0 * r)};
}
template <class T> Dual<T> sinh(const Dual<T>& x) { using std::sinh; using std::cosh; return {sinh(x.v), cosh(x.v) * x.d}; }
template <class T> Dual<T> cosh(const Dual<T>& x) { using std::sinh; using std::cosh; return {cosh(x.v), sinh(x.v) * x.d}; }
template <class T> Dual<T> tanh(const Dual<T>& x) {
  using std::tanh;
  const T t = tanh(x.v);
  return {t, (T(1) - t * t) * x.d};
}
template <class T> Dual<T> asin(const Dual<T>& x) { using std::asin; using std::sqrt; return {asin(x.v), x.d / sqrt(T(1) - x.v * x.v)}; }
template <class T> Dual<T> acos(const Dual<T>& x) { using std::acos; using std::sqrt; return {acos(x.v), -(x.d / sqrt(T(1) - x.v * x.v))}; }
template <class T> Dual<T> atan(const Dual<T>& x) { using std::atan; return {atan(x.v), x.d / (T(1) + x.v * x.v)}; }
/// atan2(y, x) with d = (x·dy - y·dx) / (x² + y²).
template <class T> Dual<T> atan2(const Dual<T>& y, const Dual<T>& x) {
  using std::atan2;
  return {atan2(y.v, x.v), (x.v * y.d - y.v * x.d) / (x.v * x.v + y.v * y.v)};
}
/// |x|; the derivative at 0 is taken as 0 (the subgradient nearest zero).
template <class T> Dual<T> abs(const Dual<T>& x) { return value_of(x) < 0 ? -x : x; }
/// x^p for a constant exponent: d = p·x^(p-1)·dx.
template <class T> Dual<T> pow(const Dual<T>& x, double p) {
  using std::pow;
  return {pow(x.v, p), p * pow(x.v, p - 1.0) * x.d};
}

}  // namespace ctl

namespace Eigen {
/// Lets Eigen matrices hold dual numbers (storage and arithmetic; no decompositions are used).
template <class T>
struct NumTraits<ctl::Dual<T>> : NumTraits<double> {
  using Real = ctl::Dual<T>;
  using NonInteger = ctl::Dual<T>;
  using Nested = ctl::Dual<T>;
  using Literal = ctl::Dual<T>;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1,
         ReadCost = 2 * NumTraits<T>::ReadCost, AddCost = 2 * NumTraits<T>::AddCost,
         MulCost = 3 * NumTraits<T>::MulCost };
};
template <class T, class BinaryOp>
struct ScalarBinaryOpTraits<ctl::Dual<T>, double, BinaryOp> { using ReturnType = ctl::Dual<T>; };
template <class T, class BinaryOp>
struct ScalarBinaryOpTraits<double, ctl::Dual<T>, BinaryOp> { using ReturnType = ctl::Dual<T>; };
}  // namespace Eigen

namespace ctl {

/// f'(t) of a scalar function written as a template (演習2-1).
template <class F>
double derivative(F&& f, double t) {
  return f(Dual<double>(t, 1.0)).d;
}

/// f''(t) by a nested dual (t + ε₁) + ε₂.
template <class F>
double second_derivative(F&& f, double t) {
  using D2 = Dual<Dual<double>>;
  return f(D2(Dual<double>(t, 1.0), Dual<double>(1.0, 0.0))).d.d;
}

/// ∇f(x) of f: Rⁿ → R written for Eigen vectors of any scalar (n evaluations, exact).
template <class F>
Eigen::VectorXd gradient(F&& f, const Eigen::VectorXd& x) {
  using D = Dual<double>;
  Eigen::Matrix<D, Eigen::Dynamic, 1> xd(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) xd[i] = D(x[i]);
  Eigen::VectorXd g(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    xd[i].d = 1.0;
    g[i] = f(xd).d;
    xd[i].d = 0.0;
  }
  return g;
}

/// Jacobian ∂f/∂x (m x n) of f: Rⁿ → Rᵐ, one forward sweep per column.
template <class F>
Eigen::MatrixXd jacobian(F&& f, const Eigen::VectorXd& x) {
  using D = Dual<double>;
  Eigen::Matrix<D, Eigen::Dynamic, 1> xd(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) xd[i] = D(x[i]);
  Eigen::MatrixXd J;
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    xd[j].d = 1.0;
    const auto fx = f(xd);
    if (j == 0) J.resize(fx.size(), x.size());
    for (Eigen::Index i = 0; i < fx.size(); ++i) J(i, j) = fx[i].d;
    xd[j].d = 0.0;
  }
  return J;
}

/// Hessian ∇²f(x) (n x n, symmetric) by nested duals, n(n+1)/2 evaluations.
template <class F>
Eigen::MatrixXd hessian(F&& f, const Eigen::VectorXd& x) {
  using D1 = Dual<double>;
  using D2 = Dual<D1>;
  const Eigen::Index n = x.size();
  Eigen::Matrix<D2, Eigen::Dynamic, 1> xd(n);
  for (Eigen::Index i = 0; i < n; ++i) xd[i] = D2(x[i]);
  Eigen::MatrixXd H(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = i; j < n; ++j) {
      xd[i].v.d = 1.0;
      xd[j].d.v = 1.0;
      H(i, j) = H(j, i) = f(xd).d.d;
      xd[i].v.d = 0.0;
      xd[j].d.v = 0.0;
    }
  }
  return H;
}

}  // namespace ctl
