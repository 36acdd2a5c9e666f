#include "answer_checks.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "json_values.hpp"

namespace ctl_test {

void expect_tf(const nlohmann::json& G, const std::vector<double>& n, const std::vector<double>& d, double tol) {
  ASSERT_TRUE(G.contains("num") && G.contains("den")) << G.dump();
  for (std::complex<double> s : {std::complex<double>(0.3, 0.7), std::complex<double>(-1.7, 2.1), std::complex<double>(2.5, -0.4)}) {
    const std::complex<double> want = polyval(n, s) / polyval(d, s), got = polyval(vec(G["num"]), s) / polyval(vec(G["den"]), s);
    EXPECT_NEAR(std::abs(got - want), 0.0, tol * std::max(1.0, std::abs(want))) << "at s = " << s << ": " << G.dump();
  }
}

void expect_same_set(std::vector<std::complex<double>> got, const std::vector<std::complex<double>>& want, double tol) {
  ASSERT_EQ(got.size(), want.size());
  for (const std::complex<double>& w : want) {
    const auto best = std::min_element(got.begin(), got.end(), [&](auto a, auto b) { return std::abs(a - w) < std::abs(b - w); });
    EXPECT_LE(std::abs(*best - w), tol) << "expected value " << w << " not found";
    got.erase(best);
  }
}

void expect_poly(const std::vector<double>& got, const std::vector<double>& want, double tol, const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t k = 0; k < want.size(); ++k)
    EXPECT_NEAR(got[k], want[k], tol * std::max(1.0, std::abs(want[k]))) << what << ", coefficient " << k;
}

std::complex<double> ss_value(const Eigen::MatrixXd& A, const Eigen::MatrixXd& b, const Eigen::MatrixXd& c, double d,
                              std::complex<double> s) {
  const Eigen::Index n = A.rows();
  const Eigen::MatrixXcd M = s * Eigen::MatrixXcd::Identity(n, n) - A.cast<std::complex<double>>();
  return (c.cast<std::complex<double>>() * M.partialPivLu().solve(b.cast<std::complex<double>>()))(0, 0) + d;
}

Eigen::MatrixXd krylov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& b) {
  Eigen::MatrixXd K(A.rows(), A.rows());
  Eigen::MatrixXd x = b;
  for (Eigen::Index k = 0; k < A.rows(); ++k) {
    K.col(k) = x;
    x = A * x;
  }
  return K;
}

int int_rank(const Eigen::MatrixXd& M) { return static_cast<int>(Eigen::FullPivLU<Eigen::MatrixXd>(M).rank()); }

std::vector<double> charpoly(const Eigen::MatrixXd& M) {
  const Eigen::Index n = M.rows();
  std::vector<double> c(static_cast<std::size_t>(n + 1), 0.0);
  c[0] = 1.0;
  Eigen::MatrixXd N = Eigen::MatrixXd::Identity(n, n);
  for (Eigen::Index k = 1; k <= n; ++k) {
    const Eigen::MatrixXd MN = M * N;
    c[static_cast<std::size_t>(k)] = -MN.trace() / static_cast<double>(k);
    N = MN + c[static_cast<std::size_t>(k)] * Eigen::MatrixXd::Identity(n, n);
  }
  return c;
}

std::vector<double> conv(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> out(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t k = 0; k < b.size(); ++k) out[i + k] += a[i] * b[k];
  return out;
}

std::vector<double> repeated_root(double p, int n) {
  std::vector<double> out{1.0};
  for (int k = 0; k < n; ++k) out = conv(out, {1.0, -p});
  return out;
}

Eigen::MatrixXd ackermann(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const std::vector<double>& poles) {
  const Eigen::Index n = A.rows();
  Eigen::MatrixXd phi = Eigen::MatrixXd::Identity(n, n);
  for (double p : poles) phi = phi * (A - p * Eigen::MatrixXd::Identity(n, n));
  return krylov(A, b).transpose().fullPivLu().solve(Eigen::VectorXd::Unit(n, n - 1)).transpose() * phi;
}

double quadratic_integral(const Eigen::MatrixXd& F, const Eigen::MatrixXd& W, const Eigen::VectorXd& x0) {
  const Eigen::Index n = F.rows();
  Eigen::MatrixXd Kr = Eigen::MatrixXd::Zero(n * n, n * n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index k = 0; k < n; ++k) {
      Kr.block(i * n, k * n, n, n) += (i == k ? 1.0 : 0.0) * F.transpose();
      Kr.block(i * n, k * n, n, n) += F(k, i) * Eigen::MatrixXd::Identity(n, n);
    }
  const Eigen::VectorXd w = Eigen::Map<const Eigen::VectorXd>(W.data(), n * n);
  const Eigen::VectorXd xv = Kr.fullPivLu().solve(-w);
  const Eigen::MatrixXd X = Eigen::Map<const Eigen::MatrixXd>(xv.data(), n, n);
  return x0.dot(X * x0);
}

std::vector<Eigen::VectorXd> trajectory(const Eigen::MatrixXd& F, const Eigen::VectorXd& x0, double t_end, double dt) {
  const Eigen::MatrixXd Phi = (F * dt).exp();
  std::vector<Eigen::VectorXd> xs{x0};
  const auto n = static_cast<int>(std::lround(t_end / dt));
  for (int k = 0; k < n; ++k) xs.push_back(Phi * xs.back());
  return xs;
}

}  // namespace ctl_test
