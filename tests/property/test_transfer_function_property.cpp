#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <ctl/ctl.hpp>
#include <Eigen/LU>
#include <random>

namespace {

using cd = std::complex<double>;

// ss2tf(tf2ss(g)) = g for seeded random proper g of order 1-8 (strictly proper and biproper),
// coefficients compared after normalization, relative to the coefficient scale.
TEST(TransferFunctionProperty, Ss2tfInvertsTf2ss) {
  std::mt19937 rng(7771);
  std::normal_distribution<double> coef(0.0, 1.0);
  std::uniform_int_distribution<int> deg(1, 8);
  double worst = 0.0;
  for (int trial = 0; trial < 1000; ++trial) {
    const int n = deg(rng);
    std::uniform_int_distribution<int> mdeg(0, n);
    const int m = mdeg(rng);
    Eigen::VectorXd num(m + 1), den(n + 1);
    for (int k = 0; k <= m; ++k) num(k) = coef(rng);
    for (int k = 0; k <= n; ++k) den(k) = coef(rng);
    const ctl::TransferFunction g = ctl::tf(num, den);
    const ctl::TransferFunction h = ctl::ss2tf(ctl::tf2ss(g));
    ASSERT_EQ(h.den.size(), g.den.size());
    ASSERT_EQ(h.num.size(), g.num.size()) << "g.num = " << g.num.transpose() << " h.num = " << h.num.transpose();
    const double scale = std::max({1.0, g.num.cwiseAbs().maxCoeff(), g.den.cwiseAbs().maxCoeff()});
    const double err = std::max((h.num - g.num).cwiseAbs().maxCoeff(), (h.den - g.den).cwiseAbs().maxCoeff()) / scale;
    worst = std::max(worst, err);
    EXPECT_LT(err, 1e-8) << "g.num = " << g.num.transpose() << "\ng.den = " << g.den.transpose();
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
  std::printf("ss2tf(tf2ss(g)): worst relative coefficient error %.3g\n", worst);
}

// residue(): Σ rᵢ/(s - pᵢ)^kᵢ + direct reproduces num/den at test points, for random
// denominators of degree <= 8 with poles of multiplicity 1-3 (real and complex) separated by at
// least 0.3.
TEST(TransferFunctionProperty, ResidueReconstructs) {
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  std::uniform_int_distribution<int> mult(1, 3), count(1, 3);
  double worst = 0.0;
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<cd> poles;
    std::vector<cd> distinct;
    const int groups = count(rng);
    for (int gi = 0; gi < groups; ++gi) {
      const bool complex = rng() % 2 == 0;
      cd p(u(rng), complex ? std::abs(u(rng)) + 0.3 : 0.0);
      bool far = true;
      for (cd q : distinct) far = far && std::abs(q - p) > 0.3 && std::abs(std::conj(q) - p) > 0.3;
      if (!far) continue;
      const int k = mult(rng);
      if (static_cast<int>(poles.size()) + k * (complex ? 2 : 1) > 8) continue;
      distinct.push_back(p);
      for (int j = 0; j < k; ++j) {
        poles.push_back(p);
        if (complex) poles.push_back(std::conj(p));
      }
    }
    Eigen::VectorXcd pr = Eigen::Map<Eigen::VectorXcd>(poles.data(), static_cast<Eigen::Index>(poles.size()));
    const Eigen::VectorXd den = ctl::poly(pr);
    const int n = static_cast<int>(den.size()) - 1;
    Eigen::VectorXd num(n + 1);  // proper: a direct term appears
    for (int k = 0; k <= n; ++k) num(k) = u(rng);
    const ctl::Residue r = ctl::residue(num, den);
    ASSERT_EQ(r.poles.size(), n);
    for (cd s : {cd(0.5, 4.0), cd(-4.0, 1.0), cd(4.5, -0.5)}) {
      cd v = ctl::polyval(r.direct, s);
      for (Eigen::Index i = 0; i < r.poles.size(); ++i) v += r.residues(i) / std::pow(s - r.poles(i), r.powers[static_cast<size_t>(i)]);
      const cd g = ctl::polyval(num, s) / ctl::polyval(den, s);
      const double err = std::abs(v - g) / std::max(1.0, std::abs(g));
      worst = std::max(worst, err);
      EXPECT_LT(err, 1e-7) << "den = " << den.transpose();
    }
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
  std::printf("residue reconstruction: worst relative error %.3g\n", worst);
}

// ss2tf(sys, i, o)(s) = C(sI - A)⁻¹B + D (3-20) at test points, for seeded random MIMO models of
// order 1-8 with 1-3 inputs and outputs (dense A, B, C, D), relative to |G(s)| + 1.
TEST(TransferFunctionProperty, Ss2tfMatchesResolventOnRandomModels) {
  std::mt19937 rng(9001);
  std::normal_distribution<double> x(0.0, 1.0);
  std::uniform_int_distribution<int> order(1, 8), io(1, 3);
  double worst = 0.0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = order(rng), m = io(rng), p = io(rng);
    Eigen::MatrixXd A(n, n), B(n, m), C(p, n), D(p, m);
    for (auto* M : {&A, &B, &C, &D})
      for (Eigen::Index k = 0; k < M->size(); ++k) M->data()[k] = x(rng);
    const ctl::StateSpace sys = ctl::ss(A, B, C, D);
    for (int i = 0; i < m; ++i)
      for (int o = 0; o < p; ++o) {
        const ctl::TransferFunction G = ctl::ss2tf(sys, i, o);
        for (cd s : {cd(0.1, 2.0), cd(-0.7, -1.3), cd(3.0, 0.5)}) {
          const Eigen::MatrixXcd R = s * Eigen::MatrixXcd::Identity(n, n) - A.cast<cd>();
          const cd ref = (C.row(o).cast<cd>() * R.partialPivLu().solve(B.col(i).cast<cd>()))(0) + D(o, i);
          const double err = std::abs(G(s) - ref) / (1.0 + std::abs(ref));
          worst = std::max(worst, err);
          EXPECT_LT(err, 1e-9) << "trial " << trial << " input " << i << " output " << o;
        }
      }
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
  std::printf("ss2tf vs resolvent: worst relative error %.3g\n", worst);
}

}  // namespace
