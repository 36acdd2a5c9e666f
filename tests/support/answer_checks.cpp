#include "answer_checks.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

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

}  // namespace ctl_test
