// Unit tests of modal_form (modal_form.hpp): T·A·T⁻¹ against the block-diagonal form built from
// the eigenvalues (random models with real and complex poles, fixed seed), the transfer function
// kept, a repeated but diagonalizable eigenvalue, and a Jordan block refused.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <complex>
#include <random>

#include "ctl/analysis.hpp"
#include "ctl/errors.hpp"
#include "ctl/modal_form.hpp"
#include "ctl/state_space.hpp"

#include "expect_error.hpp"
#include "test_values.hpp"

namespace {

using Eigen::MatrixXd;
using ctl_test::m1;
using ctl_test::randn;
using cd = std::complex<double>;

TEST(ModalForm, BlockDiagonalSimilarityOfRandomModels) {
  std::mt19937 gen(2121);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 1 + trial % 8;
    const ctl::StateSpace sys = ctl::ss(randn(n, n, gen), randn(n, 2, gen), randn(1, n, gen), MatrixXd::Zero(1, 2));
    const ctl::CanonicalForm f = ctl::modal_form(sys);
    // T A T⁻¹ = Ã, computed independently of the returned Ã.
    const MatrixXd TATinv = f.T * sys.A * f.T.inverse();
    EXPECT_LE((TATinv - f.sys.A).norm(), 1e-10 * sys.A.norm()) << "trial " << trial;
    // Ã is block diagonal with the poles: 1 x 1 real, 2 x 2 [σ ω; -ω σ], in pole()'s order.
    const Eigen::VectorXcd p = ctl::pole(sys);
    Eigen::Index k = 0, i = 0;
    while (k < n) {
      if (p(i).imag() < 0) {
        ++i;
        continue;
      }
      if (p(i).imag() == 0) {
        EXPECT_NEAR(f.sys.A(k, k), p(i).real(), 1e-10 * (1 + std::abs(p(i))));
        k += 1;
      } else {
        EXPECT_NEAR(f.sys.A(k, k + 1), p(i).imag(), 1e-10 * (1 + std::abs(p(i))));
        EXPECT_EQ(f.sys.A(k, k + 1), -f.sys.A(k + 1, k));
        EXPECT_EQ(f.sys.A(k, k), f.sys.A(k + 1, k + 1));
        k += 2;
      }
      ++i;
    }
    MatrixXd offdiag = f.sys.A;
    for (Eigen::Index j = 0; j < n; ++j) {
      offdiag(j, j) = 0;
      if (j + 1 < n && f.sys.A(j, j + 1) != 0) offdiag(j, j + 1) = offdiag(j + 1, j) = 0;
    }
    EXPECT_EQ(offdiag.norm(), 0.0) << "trial " << trial;
    // Same transfer function at a random point.
    const cd s(0.3, 1.7);
    auto at = [&](const ctl::StateSpace& m) {
      const Eigen::MatrixXcd M = s * Eigen::MatrixXcd::Identity(n, n) - m.A.cast<cd>();
      return Eigen::MatrixXcd(m.C.cast<cd>() * M.partialPivLu().solve(m.B.cast<cd>()));
    };
    EXPECT_LE((at(f.sys) - at(sys)).norm(), 1e-9 * (1 + at(sys).norm())) << "trial " << trial;
  }
}

TEST(ModalForm, RepeatedDiagonalizableAndJordanBlock) {
  MatrixXd A(3, 3);
  A << 2, 0, 0, 0, 2, 0, 0, 0, -1;
  const ctl::CanonicalForm f = ctl::modal_form(ctl::ss(A, MatrixXd::Ones(3, 1), MatrixXd::Ones(1, 3), m1(0)));
  EXPECT_LE((f.sys.A - Eigen::Vector3d(-1, 2, 2).asDiagonal().toDenseMatrix()).norm(), 1e-14);
  MatrixXd J(2, 2);
  J << 1, 1, 0, 1;
  EXPECT_THROW_MESSAGE(ctl::modal_form(ctl::ss(J, MatrixXd::Ones(2, 1), MatrixXd::Ones(1, 2), m1(0))),
                       ctl::StructureError, "modal_form", "defective");
}

}  // namespace
