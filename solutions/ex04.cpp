// 演習4「システムの時間応答をみる」: the reference solution (the same functions as exercises/ex04.cpp).
#include "ex04.hpp"

#include <Eigen/Dense>
#include <ctl/ctl.hpp>

#include <cmath>
#include <complex>

namespace ex04 {

using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;

std::vector<MatrixXd> item1_exponential(const MatrixXd& A, const VectorXd& times) {
  std::vector<MatrixXd> out;
  for (Eigen::Index k = 0; k < times.size(); ++k) out.push_back(ctl::expm(A * times(k)));
  return out;
}

TaylorAnswer item2_taylor(const MatrixXd& A, double t, int max_order, double tolerance) {
  const MatrixXd E = ctl::expm(A * t);
  TaylorAnswer a{VectorXd(max_order + 1), VectorXd(max_order + 1), -1};
  for (int n = 0; n <= max_order; ++n) {
    const MatrixXd error = ctl::expm_taylor(A * t, n) - E;
    a.errors(n) = error.norm() / E.norm();
    a.entry_errors(n) = error.cwiseAbs().maxCoeff();
    if (a.order < 0 && a.errors(n) <= tolerance) a.order = n;
  }
  return a;
}

std::vector<Identities> item3_identities(const MatrixXd& A, const VectorXd& times) {
  const Eigen::Index n = A.rows();
  const MatrixXd I = MatrixXd::Identity(n, n);
  // (4-6): entry (i, j) of (sI - A)⁻¹ is e_iᵀ(sI - A)⁻¹e_j, inverted term by term.
  std::vector<ctl::Residue> entries;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      const ctl::TransferFunction G = ctl::ss2tf(ctl::ss(A, I.col(j), I.row(i), MatrixXd::Zero(1, 1)));
      entries.push_back(ctl::residue(G.num, G.den));
    }
  std::vector<Identities> out;
  const double h = 1e-5;  // central difference: truncation h²/6·‖A³e^{At}‖
  for (Eigen::Index k = 0; k < times.size(); ++k) {
    const double t = times(k);
    const MatrixXd E = ctl::expm(A * t);
    Identities a;
    a.inverse = E.partialPivLu().solve(I);
    a.exp_minus = ctl::expm(-A * t);
    a.derivative = (ctl::expm(A * (t + h)) - ctl::expm(A * (t - h))) / (2.0 * h);
    a.A_exp = A * E;
    a.inverse_laplace.resize(n, n);
    const VectorXd at = VectorXd::Constant(1, t);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j)
        a.inverse_laplace(i, j) = ctl::impulse_from_residues(entries[static_cast<std::size_t>(i * n + j)], at)(0);
    out.push_back(a);
  }
  return out;
}

ThreeWays item4_three_ways(const VectorXd& ode, double u, const VectorXd& t) {
  ThreeWays a;
  // i) particular solution u/a0 plus the homogeneous one through y(0) = ẏ(0) = 0.
  const double yp = u / ode(2);
  const VectorXcd r = ctl::roots(ode);
  a.ode.resize(t.size());
  if (std::abs(r(0) - r(1)) <= 1e-6 * std::max(1.0, std::abs(r(0)))) {
    const double s = 0.5 * (r(0) + r(1)).real();  // double root: y = yp + (C1 + C2 t)e^{st}
    for (Eigen::Index k = 0; k < t.size(); ++k) a.ode(k) = yp - yp * (1.0 - s * t(k)) * std::exp(s * t(k));
  } else {
    const std::complex<double> c1 = -yp * r(1) / (r(1) - r(0)), c2 = yp * r(0) / (r(1) - r(0));
    for (Eigen::Index k = 0; k < t.size(); ++k)
      a.ode(k) = yp + (c1 * std::exp(r(0) * t(k)) + c2 * std::exp(r(1) * t(k))).real();
  }
  // ii) Y(s) = G(s)·u/s by partial fractions.
  a.G = ctl::tf(VectorXd::Ones(1), ode);
  a.laplace = ctl::impulse_from_residues(ctl::residue(u * a.G.num, ctl::conv(a.G.den, (VectorXd(2) << 1, 0).finished())), t);
  // iii) the state equation and (4-2) with the constant input.
  a.sys = ctl::tf2ss(a.G);
  a.state = ctl::lsim(a.sys, MatrixXd::Constant(t.size(), 1, u), t).y.col(0);
  return a;
}

SecondOrder item5_second_order(double a, double b, const VectorXd& t) {
  const VectorXd den = (VectorXd(3) << 1, a, b).finished();
  const double disc = a * a - 4.0 * b;
  const std::string kind = std::abs(disc) <= 1e-9 * std::max(a * a, 4.0 * std::abs(b)) ? "double" : disc > 0 ? "real" : "complex";
  const ctl::TransferFunction G = ctl::tf(VectorXd::Ones(1), den);
  return {ctl::roots(den), kind, ctl::step(G, t).y.col(0), ctl::stepinfo(G)};
}

}  // namespace ex04
