// 演習8「極と応答／レギュレータ」: the reference solution (the same functions as exercises/ex08.cpp).
#include "ex08.hpp"

#include <Eigen/Dense>
#include <ctl/ctl.hpp>

#include <cmath>

namespace ex08 {

using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;

namespace {
MatrixXd zero_d(const MatrixXd& b, const MatrixXd& c) { return MatrixXd::Zero(c.rows(), b.cols()); }

// x' = (A - bK)x from x0, with the input u = -Kx the state feedback applies.
ctl::Response regulated(const MatrixXd& A, const MatrixXd& b, const MatrixXd& c, const MatrixXd& K, const VectorXd& x0,
                        const VectorXd& t) {
  ctl::Response r = ctl::initial(ctl::ss(A - b * K, b, c, zero_d(b, c)), x0, t);
  r.u = -r.x * K.transpose();
  return r;
}
}  // namespace

Item1Answer item1_responses(const MatrixXd& A, const MatrixXd& b, const MatrixXd& c, const std::vector<VectorXd>& x0s,
                            double amplitude, double omega, const VectorXd& t) {
  const ctl::StateSpace sys = ctl::ss(A, b, c, zero_d(b, c));
  Item1Answer a;
  a.charpoly = ctl::charpoly(A);
  a.poles = ctl::pole(sys);
  for (const VectorXd& x0 : x0s) a.initial.push_back(ctl::initial(sys, x0, t));
  a.step = ctl::step(sys, t);
  const MatrixXd u = amplitude * (omega * t.array()).sin().matrix();
  // first-order hold: u is interpolated linearly between samples (second order in dt)
  a.sine = ctl::lsim(sys, u, t, VectorXd(), ctl::Hold::FOH);
  return a;
}

MatrixXd item2_pole_placement(const MatrixXd& A, const MatrixXd& b, const VectorXcd& poles) { return ctl::acker(A, b, poles); }

ctl::Response item3_closed_loop_response(const MatrixXd& A, const MatrixXd& b, const MatrixXd& c, const VectorXcd& poles,
                                         const VectorXd& x0, const VectorXd& t) {
  return regulated(A, b, c, item2_pole_placement(A, b, poles), x0, t);
}

LqrAnswer item4_lqr(const MatrixXd& A, const MatrixXd& b, const MatrixXd& Q, const MatrixXd& R) {
  const ctl::LqrResult d = ctl::lqr(A, b, Q, R);
  return {d.K, d.S};
}

VectorXcd item5_closed_loop_poles(const MatrixXd& A, const MatrixXd& b, const MatrixXd& Q, const MatrixXd& R) {
  const MatrixXd K = ctl::lqr(A, b, Q, R).K;
  return (A - b * K).eigenvalues();
}

ctl::Response item6_lqr_initial_response(const MatrixXd& A, const MatrixXd& b, const MatrixXd& c, const MatrixXd& Q,
                                         const MatrixXd& R, const VectorXd& x0, const VectorXd& t) {
  return regulated(A, b, c, ctl::lqr(A, b, Q, R).K, x0, t);
}

}  // namespace ex08
