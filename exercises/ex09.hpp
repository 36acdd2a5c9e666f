#pragma once
// 演習9「オブザーバ」: the item functions, shared by the skeleton (exercises/ex09.cpp) and the
// reference solution (solutions/ex09.cpp). The program ex09 (or ex09_solution) reads the data (the
// lecture's: the system of 演習8-2, or --input FILE.json), calls these functions and prints their
// answers.
//
// Signs follow MATLAB (and ctl, observer.hpp): the observer is x̂' = Ax̂ + bu + L(y - cx̂), its
// error e = x - x̂ obeys e' = (A - Lc)e, and the regulator uses u = -Kx̂. The lecture writes
// x̂' = Ax̂ + bu - L(y - cx̂) (9-4) and u = Kx̂ (9-14): its L and K are the negatives of ours.
#include <ctl/response.hpp>

#include <Eigen/Core>

namespace ex09 {

// 9-1 (design): the observer gain L (n x 1) for x̂' = Ax̂ + bu + L(y - cx̂) such that A - Lc has
// exactly the poles `poles`.
Eigen::MatrixXd item1_observer_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& c, const Eigen::VectorXcd& poles);

// 9-1 (convergence): the estimation error e(t) = x(t) - x̂(t) (one row per time of t, n columns)
// of the observer of item 1 for `poles`, from x(0) = x0 and x̂(0) = xhat0 (whatever the input u,
// the same for the plant and the observer).
Eigen::MatrixXd item2_estimation_error(const Eigen::MatrixXd& A, const Eigen::MatrixXd& b, const Eigen::MatrixXd& c,
                                       const Eigen::VectorXcd& poles, const Eigen::VectorXd& x0,
                                       const Eigen::VectorXd& xhat0, const Eigen::VectorXd& t);

// 9-2: the observer-based regulator (9-14), (9-15): the state feedback of 演習8-2 placing the poles
// of A - bK at k_poles, applied to the estimate (u = -Kx̂) of the observer with poles l_poles.
// From x(0) = x0, x̂(0) = xhat0 on the grid t: x of the response holds [x, x̂] (N x 2n), y = cx
// (N x 1) and u = -Kx̂ (N x 1); and the characteristic polynomial |sI - M| of the loop (9-15)
// (descending powers, 2n + 1 coefficients), which is |sI - (A - bK)|·|sI - (A - Lc)| (9-16).
struct RegulatorAnswer {
  ctl::Response response;
  Eigen::VectorXd charpoly;
};
RegulatorAnswer item3_observer_regulator(const Eigen::MatrixXd& A, const Eigen::MatrixXd& b, const Eigen::MatrixXd& c,
                                         const Eigen::VectorXcd& k_poles, const Eigen::VectorXcd& l_poles,
                                         const Eigen::VectorXd& x0, const Eigen::VectorXd& xhat0, const Eigen::VectorXd& t);

// 9-4 (the Kalman filter (9-17)-(9-20) for the same system): process noise v with covariance
// Q = qI on every state and measurement noise w with variance r. P (n x n) is the positive definite
// solution of PA' + AP - Pc'r⁻¹cP + Q = 0 (9-20), L = Pc'/r (n x 1) the gain (9-19) of
// x̂' = Ax̂ + bu + L(y - cx̂) (the lecture's -L), and poles the n eigenvalues of A - Lc.
struct KalmanAnswer {
  Eigen::MatrixXd P, L;
  Eigen::VectorXcd poles;
};
KalmanAnswer item4_kalman_filter(const Eigen::MatrixXd& A, const Eigen::MatrixXd& c, double q, double r);

}  // namespace ex09
