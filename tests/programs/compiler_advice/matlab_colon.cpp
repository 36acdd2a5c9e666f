// x(:, 1), MATLAB's first column.
// expect advice: x(:, 1) is MATLAB
#include <Eigen/Core>
Eigen::VectorXd first_column(const Eigen::MatrixXd& x) { return x(:, 1); }
