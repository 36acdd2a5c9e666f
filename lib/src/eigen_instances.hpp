#pragma once
// Build speed only: the Eigen decompositions this project uses, declared as explicit
// instantiations (extern template) so that a source file that uses one does not compile it
// again; eigen_instances.cpp compiles each once, into libctl.a. Measured with g++ 12 -O3: a
// file that constructs one BDCSVD<MatrixXd> takes 40 s to compile, 1.2 s with these
// declarations (EigenSolver 16 s → 1.3 s, GeneralizedEigenSolver 27 s → 1.3 s).
//
// It reaches every file through the precompiled headers (CMakeLists.txt: the library's, the
// programs' and the tests' header sets), never through #include: a build without precompiled
// headers (CTL_USE_PCH=OFF) or a project using the installed library compiles the templates as
// usual. Only the types and the compute(const MatrixXd&) members named here are shared; any
// other use (a fixed-size matrix, compute() of an expression) is compiled where it appears.
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#ifndef CTL_EIGEN_INSTANCE
#define CTL_EIGEN_INSTANCE extern template
#endif

// The decompositions with a non-template compute (or none): the class instance covers them.
CTL_EIGEN_INSTANCE class Eigen::BDCSVD<Eigen::MatrixXd>;
CTL_EIGEN_INSTANCE class Eigen::BDCSVD<Eigen::MatrixXcd>;
CTL_EIGEN_INSTANCE class Eigen::JacobiSVD<Eigen::MatrixXd>;
CTL_EIGEN_INSTANCE class Eigen::JacobiSVD<Eigen::MatrixXcd>;
CTL_EIGEN_INSTANCE class Eigen::GeneralizedEigenSolver<Eigen::MatrixXd>;
CTL_EIGEN_INSTANCE class Eigen::RealQZ<Eigen::MatrixXd>;
CTL_EIGEN_INSTANCE class Eigen::PartialPivLU<Eigen::MatrixXd>;
CTL_EIGEN_INSTANCE class Eigen::PartialPivLU<Eigen::MatrixXcd>;
CTL_EIGEN_INSTANCE class Eigen::FullPivLU<Eigen::MatrixXd>;
CTL_EIGEN_INSTANCE class Eigen::HouseholderQR<Eigen::MatrixXd>;
CTL_EIGEN_INSTANCE class Eigen::HouseholderQR<Eigen::MatrixXcd>;
CTL_EIGEN_INSTANCE class Eigen::ColPivHouseholderQR<Eigen::MatrixXd>;
CTL_EIGEN_INSTANCE class Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>;
CTL_EIGEN_INSTANCE class Eigen::HessenbergDecomposition<Eigen::MatrixXd>;

// The decompositions whose compute is a member template: the class and compute(const MatrixXd&).
#define CTL_EIGEN_SOLVER(Solver, Matrix, ...)            \
  CTL_EIGEN_INSTANCE class Eigen::Solver<Eigen::Matrix>; \
  CTL_EIGEN_INSTANCE Eigen::Solver<Eigen::Matrix>& Eigen::Solver<Eigen::Matrix>::compute( \
      const Eigen::EigenBase<Eigen::Matrix>& __VA_ARGS__)
CTL_EIGEN_SOLVER(EigenSolver, MatrixXd, , bool);
CTL_EIGEN_SOLVER(ComplexEigenSolver, MatrixXd, , bool);
CTL_EIGEN_SOLVER(ComplexEigenSolver, MatrixXcd, , bool);
CTL_EIGEN_SOLVER(RealSchur, MatrixXd, , bool);
CTL_EIGEN_SOLVER(ComplexSchur, MatrixXd, , bool);
CTL_EIGEN_SOLVER(ComplexSchur, MatrixXcd, , bool);
CTL_EIGEN_SOLVER(SelfAdjointEigenSolver, MatrixXd, , int);
CTL_EIGEN_SOLVER(SelfAdjointEigenSolver, MatrixXcd, , int);
CTL_EIGEN_SOLVER(LLT, MatrixXd, );
CTL_EIGEN_SOLVER(LDLT, MatrixXd, );
#undef CTL_EIGEN_SOLVER
