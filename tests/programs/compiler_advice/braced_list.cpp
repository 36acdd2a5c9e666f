// A braced list of three numbers where an Eigen vector is expected.
// expect advice: a braced list {...} is not an Eigen vector
#include <Eigen/Core>
double first(const Eigen::VectorXd& p) { return p(0); }
double f() { return first({1, 2, 3}); }
