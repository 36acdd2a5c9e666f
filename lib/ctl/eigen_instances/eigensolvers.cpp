// The eigenvalue solvers of ctl_eigen_instances.hpp, compiled once.
#include "ctl_eigen_instances.hpp"

template class Eigen::EigenSolver<Eigen::MatrixXd>;
template CTL_EIGEN_COMPUTE(EigenSolver, MatrixXd, , bool);
template class Eigen::ComplexEigenSolver<Eigen::MatrixXd>;
template CTL_EIGEN_COMPUTE(ComplexEigenSolver, MatrixXd, , bool);
template class Eigen::ComplexEigenSolver<Eigen::MatrixXcd>;
template CTL_EIGEN_COMPUTE(ComplexEigenSolver, MatrixXcd, , bool);
template class Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>;
template CTL_EIGEN_COMPUTE(SelfAdjointEigenSolver, MatrixXd, , int);
template class Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>;
template CTL_EIGEN_COMPUTE(SelfAdjointEigenSolver, MatrixXcd, , int);
