#include "ctl/polynomial.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "checks.hpp"
#include "ctl/errors.hpp"
#include "number_text.hpp"

namespace ctl {

namespace {
void check_poly(const char* function, const char* argument, const Eigen::VectorXd& p) {
  check::nonempty(function, argument, p);
  check::finite(function, argument, p);
}
}  // namespace

Eigen::VectorXd trim_leading_zeros(const Eigen::VectorXd& p, double tol) {
  check::nonnegative("trim_leading_zeros", "tol", tol);
  Eigen::Index first = 0;
  while (first < p.size() - 1 && std::abs(p(first)) <= tol) ++first;
  if (p.size() == 0) return Eigen::VectorXd::Zero(1);
  return p.tail(p.size() - first);
}

int degree(const Eigen::VectorXd& p) {
  check::finite("degree", "p", p);
  const Eigen::VectorXd q = trim_leading_zeros(p);
  if (q.size() == 1 && q(0) == 0.0) return -1;
  return static_cast<int>(q.size()) - 1;
}

Eigen::VectorXcd roots(const Eigen::VectorXd& p_in) {
  check_poly("roots", "p", p_in);
  const Eigen::VectorXd p = trim_leading_zeros(p_in);
  if (p.size() == 1 && p(0) == 0.0) throw ValueError("roots: p must not be the zero polynomial");
  // Trailing zeros are exact roots at the origin.
  Eigen::Index last = p.size() - 1;
  while (last > 0 && p(last) == 0.0) --last;
  const Eigen::Index zeros_at_origin = p.size() - 1 - last;
  const Eigen::Index n = last;  // degree of the remaining polynomial
  Eigen::VectorXcd r(n + zeros_at_origin);
  r.tail(zeros_at_origin).setZero();
  if (n > 0) {
    // Companion matrix (first row -p1/p0 ... -pn/p0), as MATLAB's roots; EigenSolver balances it.
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
    for (Eigen::Index j = 0; j < n; ++j) C(0, j) = -p(j + 1) / p(0);
    C.diagonal(-1).setOnes();
    Eigen::EigenSolver<Eigen::MatrixXd> es(C, false);
    if (es.info() != Eigen::Success) throw ConvergenceError("roots: the companion eigenvalue iteration failed");
    r.head(n) = es.eigenvalues();
  }
  return sort_roots(r);
}

Eigen::VectorXcd sort_roots(Eigen::VectorXcd r) {
  std::sort(r.data(), r.data() + r.size(), [](const std::complex<double>& a, const std::complex<double>& b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return r;
}

Eigen::VectorXd poly(const Eigen::VectorXcd& r) {
  check::finite_complex("poly", "r", r);
  Eigen::VectorXcd c = Eigen::VectorXcd::Zero(r.size() + 1);
  c(0) = 1.0;
  for (Eigen::Index k = 0; k < r.size(); ++k) {
    for (Eigen::Index j = k + 1; j >= 1; --j) c(j) -= r(k) * c(j - 1);
  }
  const double scale = std::max(1.0, c.cwiseAbs().maxCoeff());
  if (c.imag().cwiseAbs().maxCoeff() > 1e-8 * scale)
    throw ValueError("poly: r must contain complex roots in conjugate pairs (the product has complex coefficients)");
  return c.real();
}

Eigen::VectorXd charpoly(const Eigen::MatrixXd& A) {
  check::square("charpoly", "A", A);
  check::finite("charpoly", "A", A);
  Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
  if (es.info() != Eigen::Success) throw ConvergenceError("charpoly: the eigenvalue iteration failed");
  return poly(es.eigenvalues());
}

std::complex<double> polyval(const Eigen::VectorXd& p, std::complex<double> s) {
  check_poly("polyval", "p", p);
  if (!std::isfinite(s.real()) || !std::isfinite(s.imag()))
    check::finite_complex("polyval", "s", Eigen::MatrixXcd::Constant(1, 1, s));
  std::complex<double> v = 0.0;
  for (Eigen::Index k = 0; k < p.size(); ++k) v = v * s + p(k);
  return v;
}

double polyval(const Eigen::VectorXd& p, double s) {
  check_poly("polyval", "p", p);
  check::finite_scalar("polyval", "s", s);
  double v = 0.0;
  for (Eigen::Index k = 0; k < p.size(); ++k) v = v * s + p(k);
  return v;
}

Eigen::VectorXd conv(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  check_poly("conv", "a", a);
  check_poly("conv", "b", b);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(a.size() + b.size() - 1);
  for (Eigen::Index i = 0; i < a.size(); ++i)
    for (Eigen::Index j = 0; j < b.size(); ++j) c(i + j) += a(i) * b(j);
  return c;
}

PolyDivision deconv(const Eigen::VectorXd& a_in, const Eigen::VectorXd& b_in) {
  check_poly("deconv", "a", a_in);
  check_poly("deconv", "b", b_in);
  const Eigen::VectorXd b = trim_leading_zeros(b_in);
  if (b.size() == 1 && b(0) == 0.0) throw ValueError("deconv: b must not be the zero polynomial");
  const Eigen::VectorXd a = trim_leading_zeros(a_in);
  if (a.size() < b.size()) return {Eigen::VectorXd::Zero(1), a};
  Eigen::VectorXd r = a;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(a.size() - b.size() + 1);
  for (Eigen::Index k = 0; k < q.size(); ++k) {
    q(k) = r(k) / b(0);
    r.segment(k, b.size()) -= q(k) * b;
    r(k) = 0.0;
  }
  return {q, trim_leading_zeros(r)};
}

Eigen::VectorXd polyder(const Eigen::VectorXd& p_in) {
  check_poly("polyder", "p", p_in);
  const Eigen::VectorXd p = trim_leading_zeros(p_in);
  const Eigen::Index n = p.size() - 1;
  if (n == 0) return Eigen::VectorXd::Zero(1);
  Eigen::VectorXd d(n);
  for (Eigen::Index k = 0; k < n; ++k) d(k) = p(k) * static_cast<double>(n - k);
  return d;
}

Eigen::VectorXd polyadd(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  check_poly("polyadd", "a", a);
  check_poly("polyadd", "b", b);
  const Eigen::Index n = std::max(a.size(), b.size());
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n);
  c.tail(a.size()) += a;
  c.tail(b.size()) += b;
  return c;
}

RouthTable routh(const Eigen::VectorXd& p_in) {
  check_poly("routh", "p", p_in);
  const Eigen::VectorXd p = trim_leading_zeros(p_in);
  if (p.size() == 1 && p(0) == 0.0)
    throw ValueError("routh: p must not be the zero polynomial (all " + std::to_string(p_in.size()) +
                     " coefficients are 0)");
  const int n = static_cast<int>(p.size()) - 1;
  const double eps = std::numeric_limits<double>::epsilon();
  RouthTable T;
  T.rows.resize(static_cast<size_t>(n) + 1);
  auto& R = T.rows;
  // Row k is the s^(n-k) row and has floor((n-k)/2) + 1 entries; missing entries count as 0.
  for (int k = 0; k <= n; ++k) R[static_cast<size_t>(k)].assign(static_cast<size_t>((n - k) / 2 + 1), 0.0);
  for (int j = 0; j <= n; ++j) R[static_cast<size_t>(j % 2)][static_cast<size_t>(j / 2)] = p(j);
  auto at = [&](int k, int j) {
    const auto& row = R[static_cast<size_t>(k)];
    return j < static_cast<int>(row.size()) ? row[static_cast<size_t>(j)] : 0.0;
  };
  int aux_row = -1, aux_degree = 0;
  for (int k = 1; k <= n; ++k) {
    auto& row = R[static_cast<size_t>(k)];
    if (k >= 2) {
      // Routh's recurrence: r[k][j] = (r[k-1][0]·r[k-2][j+1] - r[k-2][0]·r[k-1][j+1]) / r[k-1][0].
      // A result within rounding of the cancellation, 1e3·eps·(|t1| + |t2|)/|r[k-1][0]|, is 0.
      const double a = at(k - 1, 0);
      for (int j = 0; j < static_cast<int>(row.size()); ++j) {
        const double t1 = a * at(k - 2, j + 1), t2 = at(k - 2, 0) * at(k - 1, j + 1);
        const double x = (t1 - t2) / a;
        row[static_cast<size_t>(j)] = std::abs(x) <= 1e3 * eps * (std::abs(t1) + std::abs(t2)) / std::abs(a) ? 0.0 : x;
      }
    }
    const bool all_zero = std::all_of(row.begin(), row.end(), [](double v) { return v == 0.0; });
    if (all_zero) {
      // Zero row: the row above gives the auxiliary polynomial A(s) = Σ r[k-1][j]·s^(m-2j),
      // m = n-k+1, a factor of p whose roots are symmetric about the origin; the row is replaced by
      // the coefficients of dA/ds.
      const int m = n - k + 1;
      if (aux_row < 0) {
        aux_row = k - 1;
        aux_degree = m;
        T.zero_row = true;
        T.auxiliary = Eigen::VectorXd::Zero(m + 1);
        for (int j = 0; 2 * j <= m; ++j) T.auxiliary(2 * j) = at(k - 1, j);
      }
      for (int j = 0; j < static_cast<int>(row.size()); ++j)
        row[static_cast<size_t>(j)] = at(k - 1, j) * static_cast<double>(m - 2 * j);
    } else if (row[0] == 0.0) {
      // Zero first element of a nonzero row: replaced by ε → 0⁺ (a small positive number).
      const double scale = std::abs(*std::max_element(row.begin(), row.end(), [](double u, double v) {
        return std::abs(u) < std::abs(v);
      }));
      row[0] = 1e-9 * scale;
      if (!T.epsilon_used) T.epsilon = row[0];
      T.epsilon_used = true;
    }
  }
  for (int k = 0; k <= n; ++k) T.first_column.push_back(at(k, 0));
  int below = 0;  // sign changes from the auxiliary row down: the RHP roots of A(s)
  for (int k = 1; k <= n; ++k) {
    const bool change = (T.first_column[static_cast<size_t>(k)] > 0) != (T.first_column[static_cast<size_t>(k - 1)] > 0);
    if (change) {
      ++T.sign_changes;
      if (aux_row >= 0 && k - 1 >= aux_row) ++below;
    }
  }
  // A(s) has as many roots in the left as in the right half plane; the rest are on the axis.
  if (aux_row >= 0) T.imaginary_axis_roots = aux_degree - 2 * below;
  T.stable = T.sign_changes == 0 && !T.zero_row && !T.epsilon_used;
  return T;
}

std::vector<RootCluster> cluster_roots(const Eigen::VectorXcd& r, double tol) {
  check::finite_complex("cluster_roots", "r", r);
  if (!(std::isfinite(tol) && tol > 0.0))
    throw ValueError("cluster_roots: tol must be finite and > 0 (got " + detail::num(tol) + ")");
  const Eigen::Index n = r.size();
  std::vector<int> group(static_cast<std::size_t>(n), -1);
  int groups = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (group[static_cast<std::size_t>(i)] >= 0) continue;
    group[static_cast<std::size_t>(i)] = groups;
    std::vector<Eigen::Index> stack{i};
    while (!stack.empty()) {
      const Eigen::Index a = stack.back();
      stack.pop_back();
      for (Eigen::Index b = 0; b < n; ++b)
        if (group[static_cast<std::size_t>(b)] < 0 && std::abs(r(a) - r(b)) <= tol * std::max(1.0, std::abs(r(a)))) {
          group[static_cast<std::size_t>(b)] = groups;
          stack.push_back(b);
        }
    }
    ++groups;
  }
  std::vector<RootCluster> out(static_cast<std::size_t>(groups));
  for (auto& c : out) c.multiplicity = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    RootCluster& c = out[static_cast<std::size_t>(group[static_cast<std::size_t>(i)])];
    c.value += r(i);
    ++c.multiplicity;
  }
  for (auto& c : out) c.value /= static_cast<double>(c.multiplicity);
  for (Eigen::Index i = 0; i < n; ++i) {
    RootCluster& c = out[static_cast<std::size_t>(group[static_cast<std::size_t>(i)])];
    c.spread = std::max(c.spread, std::abs(r(i) - c.value));
  }
  std::sort(out.begin(), out.end(), [](const RootCluster& a, const RootCluster& b) {
    return a.value.real() != b.value.real() ? a.value.real() < b.value.real() : a.value.imag() < b.value.imag();
  });
  return out;
}

}  // namespace ctl
