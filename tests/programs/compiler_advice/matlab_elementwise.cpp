// y .* z, MATLAB's element-wise product.
// expect advice: .* ./ .^ are MATLAB
#include <Eigen/Core>
Eigen::VectorXd product(const Eigen::VectorXd& y, const Eigen::VectorXd& z) { return y .* z; }
