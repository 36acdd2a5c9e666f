// 1 - y with a vector y (MATLAB's element-wise minus).
// expect advice: a matrix or vector and a number
#include <Eigen/Core>
Eigen::VectorXd error_of(const Eigen::VectorXd& y) { return 1.0 - y; }
