// The LU, QR and Cholesky factorizations of ctl_eigen_instances.hpp, compiled once.
#include "ctl_eigen_instances.hpp"

template class Eigen::PartialPivLU<Eigen::MatrixXd>;
template class Eigen::PartialPivLU<Eigen::MatrixXcd>;
template class Eigen::FullPivLU<Eigen::MatrixXd>;
template class Eigen::HouseholderQR<Eigen::MatrixXd>;
template class Eigen::HouseholderQR<Eigen::MatrixXcd>;
template class Eigen::ColPivHouseholderQR<Eigen::MatrixXd>;
template class Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>;
template class Eigen::LLT<Eigen::MatrixXd>;
template CTL_EIGEN_COMPUTE(LLT, MatrixXd, );
template class Eigen::LDLT<Eigen::MatrixXd>;
template CTL_EIGEN_COMPUTE(LDLT, MatrixXd, );
