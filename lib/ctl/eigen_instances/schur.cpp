// The Schur, Hessenberg and QZ forms of ctl_eigen_instances.hpp, compiled once.
#include "ctl_eigen_instances.hpp"

template class Eigen::RealSchur<Eigen::MatrixXd>;
template CTL_EIGEN_COMPUTE(RealSchur, MatrixXd, , bool);
template class Eigen::ComplexSchur<Eigen::MatrixXd>;
template CTL_EIGEN_COMPUTE(ComplexSchur, MatrixXd, , bool);
template class Eigen::ComplexSchur<Eigen::MatrixXcd>;
template CTL_EIGEN_COMPUTE(ComplexSchur, MatrixXcd, , bool);
template class Eigen::HessenbergDecomposition<Eigen::MatrixXd>;
template class Eigen::GeneralizedEigenSolver<Eigen::MatrixXd>;
template class Eigen::RealQZ<Eigen::MatrixXd>;
