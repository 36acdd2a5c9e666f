#pragma once
// 演習8「極と応答／レギュレータ」: the item functions, shared by the skeleton (exercises/ex08.cpp)
// and the reference solution (solutions/ex08.cpp). The program ex08 (or ex08_solution) reads the
// data (the lecture's, or --input FILE.json), calls these functions and prints their answers.
//
// Signs follow MATLAB (and ctl): a gain K is for u = -Kx (the lecture writes u = Kx, so its gain
// is -K: "符号に注意"). Responses are ctl::Response: row k of x, y, u at time t(k).
#include <ctl/response.hpp>

#include <Eigen/Core>
#include <vector>

namespace ex08 {

// 8-1: the poles of x' = Ax + bu, y = cx and its responses on the time grid t.
struct Item1Answer {
  Eigen::VectorXd charpoly;              // |sI - A|, descending powers (1, a_{n-1}, ..., a_0)
  Eigen::VectorXcd poles;                // the roots of |sI - A|
  std::vector<ctl::Response> initial;    // i) u = 0 from each x0 of x0s (x and y)
  ctl::Response step;                    // ii) u(t) = 1 from x(0) = 0
  ctl::Response sine;                    // ii) u(t) = amplitude sin(omega t) from x(0) = 0
};
Item1Answer item1_responses(const Eigen::MatrixXd& A, const Eigen::MatrixXd& b, const Eigen::MatrixXd& c,
                            const std::vector<Eigen::VectorXd>& x0s, double amplitude, double omega,
                            const Eigen::VectorXd& t);

// 8-2: the state feedback u = -Kx that places the poles of A - bK at `poles` (K is 1 x n).
Eigen::MatrixXd item2_pole_placement(const Eigen::MatrixXd& A, const Eigen::MatrixXd& b, const Eigen::VectorXcd& poles);

// 8-3: the regulated system with the gain of 8-2 for `poles`, from x0 on the grid t:
// x (N x n), y = cx (N x 1) and the input u = -Kx (N x 1).
ctl::Response item3_closed_loop_response(const Eigen::MatrixXd& A, const Eigen::MatrixXd& b, const Eigen::MatrixXd& c,
                                         const Eigen::VectorXcd& poles, const Eigen::VectorXd& x0,
                                         const Eigen::VectorXd& t);

// 8-4: the optimal regulator for J = ∫(x'Qx + u'Ru)dt (8-16): K (u = -Kx, (8-17)) and P, the
// positive definite solution of the Riccati equation (8-18).
struct LqrAnswer {
  Eigen::MatrixXd K, P;
};
LqrAnswer item4_lqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& b, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

// 8-5: the closed-loop poles (eigenvalues of A - bK) with the LQR gain of 8-4.
Eigen::VectorXcd item5_closed_loop_poles(const Eigen::MatrixXd& A, const Eigen::MatrixXd& b, const Eigen::MatrixXd& Q,
                                         const Eigen::MatrixXd& R);

// 8-6: the initial response of the LQR loop of 8-4 from x0 on the grid t: x, y = cx, u = -Kx.
ctl::Response item6_lqr_initial_response(const Eigen::MatrixXd& A, const Eigen::MatrixXd& b, const Eigen::MatrixXd& c,
                                         const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R, const Eigen::VectorXd& x0,
                                         const Eigen::VectorXd& t);

}  // namespace ex08
