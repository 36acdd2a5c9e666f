// The singular value decompositions of eigen_instances.hpp, compiled once.
#include "eigen_instances.hpp"

template class Eigen::BDCSVD<Eigen::MatrixXd>;
template class Eigen::BDCSVD<Eigen::MatrixXcd>;
template class Eigen::JacobiSVD<Eigen::MatrixXd>;
template class Eigen::JacobiSVD<Eigen::MatrixXcd>;
