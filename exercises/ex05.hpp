#pragma once
// 演習5「システムの極と時間応答をみる」: the item functions, shared by the skeleton
// (exercises/ex05.cpp) and the reference solution (solutions/ex05.cpp). The program ex05 (or
// ex05_solution) reads the data (the lecture's, or --input FILE.json), calls these functions and
// prints their answers.
#include <Eigen/Core>
#include <string>

namespace ex05 {

// 5-1: the poles of 1/den(s) (den in descending powers) and the verdict (5-1):
// "stable" (every pole with Re < 0), "marginal" (none with Re > 0, simple poles on the imaginary
// axis: an undamped oscillation or a constant) or "unstable" (a pole with Re > 0, or a repeated
// pole on the imaginary axis).
struct PoleAnswer {
  Eigen::VectorXcd poles;
  std::string verdict;
};
PoleAnswer item1_poles(const Eigen::VectorXd& den);

// 5-2: a characteristic equation p(s) = 0 (no roots on the imaginary axis): its roots, the number
// of roots with Re > 0 (the sign changes of the first column of the Routh array (5-3), or from the
// roots) and whether the system is stable.
struct StabilityAnswer {
  Eigen::VectorXcd roots;
  int right_half_plane = 0;
  bool stable = false;
};
StabilityAnswer item2_stability(const Eigen::VectorXd& p);

// 5-3: the poles of x' = Ax: |sI - A| (descending coefficients) and its roots.
struct MatrixPoles {
  Eigen::VectorXd charpoly;
  Eigen::VectorXcd poles;
};
MatrixPoles item3_matrix_poles(const Eigen::MatrixXd& A);

}  // namespace ex05
