// size(A, 1) for the number of rows.
// expect advice: a MATLAB function name
#include <Eigen/Core>
long rows_of(const Eigen::MatrixXd& A) { return size(A, 1); }
