#include "linearization.hpp"

#include <cmath>

namespace quad {

Hover hover(const Parameters& p) {
  const double m = p.mass(), root = std::sqrt(m * p.g / p.CT);
  return {0.5 * root, (p.D * p.R + p.K * p.K) / (2 * p.K) * root + p.CQ * p.R * m * p.g / (4 * p.K * p.CT) + p.R / p.K * p.Qf};
}

State hover_state(const Parameters& p) {
  State x = State::Zero();
  x(iq4) = 1.0;
  x.segment<4>(iFR).setConstant(hover(p).omega0);
  return x;
}

Gains gains(const Parameters& p) {
  const double w0 = hover(p).omega0;
  const double d = p.D * p.R + p.K * p.K + 2 * p.R * p.CQ * w0;
  const double roll_pitch = p.l * p.CT * w0 * p.K / d;
  return {p.J * p.R / d, 2 * p.CT * w0 * p.K / (d * p.mass()), roll_pitch / p.inertia.x, roll_pitch / p.inertia.y,
          2 * p.CQ * w0 * p.K / (d * p.inertia.z)};
}

ctl::TransferFunction rate_plant(double K, double tau) {
  return ctl::tf((Eigen::VectorXd(1) << K).finished(), (Eigen::VectorXd(3) << tau, 1.0, 0.0).finished());
}

Linear lecture_linear_model(const Parameters& p) {
  const double w0 = hover(p).omega0, m = p.mass();
  const Inertia& I = p.inertia;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(kLinearStates, kLinearStates), B = Eigen::MatrixXd::Zero(kLinearStates, 4);
  enum { u, v, w, P, Q, R, phi, theta, psi, X, Y, Z, m0 };
  A(u, theta) = -p.g;  // Δu̇ = -gΔθ
  A(v, phi) = p.g;     // Δv̇ = gΔφ
  const double roll[4] = {1, -1, 1, -1}, pitch[4] = {-1, -1, 1, 1}, yaw[4] = {1, -1, -1, 1};
  for (int k = 0; k < 4; ++k) {
    A(w, m0 + k) = -2 * p.CT * w0 / m;
    A(P, m0 + k) = p.l * p.CT * w0 * roll[k] / I.x;
    A(Q, m0 + k) = p.l * p.CT * w0 * pitch[k] / I.y;
    A(R, m0 + k) = 2 * p.CQ * w0 * yaw[k] / I.z;
    A(m0 + k, m0 + k) = -(p.D + p.K * p.K / p.R + 2 * p.CQ * w0) / p.J;
    B(m0 + k, k) = p.K / (p.R * p.J);
  }
  A(phi, P) = A(theta, Q) = A(psi, R) = 1.0;
  A(X, u) = A(Y, v) = A(Z, w) = 1.0;
  return {A, B};
}

Linear numerical_linear_model(const Parameters& p, double h) {
  const State x0 = hover_state(p);
  const Voltages e0 = Voltages::Constant(hover(p).e0);
  Eigen::MatrixXd Aq(kStates, kStates), Bq(kStates, 4);
  for (int j = 0; j < kStates; ++j) {
    const double step = h * std::max(1.0, std::abs(x0(j)));
    State xp = x0, xm = x0;
    xp(j) += step;
    xm(j) -= step;
    Aq.col(j) = (derivative(p, xp, e0) - derivative(p, xm, e0)) / (2 * step);
  }
  for (int j = 0; j < 4; ++j) {
    const double step = h * std::max(1.0, e0(j));
    Voltages ep = e0, em = e0;
    ep(j) += step;
    em(j) -= step;
    Bq.col(j) = (derivative(p, x0, ep) - derivative(p, x0, em)) / (2 * step);
  }
  // Euler-angle state i ↔ model state map[i]; an angle is twice its quaternion component.
  const int map[kLinearStates] = {iu, iv, iw, ip, iq, ir, iq1, iq2, iq3, iX, iY, iZ, iFR, iFL, iRR, iRL};
  auto scale = [](int i) { return i >= 6 && i <= 8 ? 2.0 : 1.0; };
  Linear lin{Eigen::MatrixXd(kLinearStates, kLinearStates), Eigen::MatrixXd(kLinearStates, 4)};
  for (int i = 0; i < kLinearStates; ++i) {
    for (int j = 0; j < kLinearStates; ++j) lin.A(i, j) = scale(i) * Aq(map[i], map[j]) / scale(j);
    lin.B.row(i) = scale(i) * Bq.row(map[i]);
  }
  return lin;
}

}  // namespace quad
