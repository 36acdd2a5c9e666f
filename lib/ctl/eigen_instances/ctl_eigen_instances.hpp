#pragma once
// Build speed only: the Eigen decompositions this project uses, declared as explicit
// instantiations (extern template) so that a source file that uses one does not compile it
// again; the files beside this one compile each once, into libctl.a. Measured with g++ 12
// -O3: a file that constructs one BDCSVD<MatrixXd> takes 40 s to compile, 1.2 s with these
// declarations (EigenSolver 16 s → 1.3 s, GeneralizedEigenSolver 27 s → 1.3 s).
//
// It reaches every file through the precompiled headers (CMakeLists.txt: the library's, the
// programs' and the tests' header sets), never through #include: a build without precompiled
// headers (CTL_USE_PCH=OFF) or a project using the installed library compiles the templates as
// usual. Only the types and the compute(const MatrixXd&) members named here are shared; any
// other use (a fixed-size matrix, compute() of an expression) is compiled where it appears.
// Each declaration here has its definition in one of the .cpp files of this folder (a missing
// one is a link error; the files are split so that both cores of a laptop compile them).
// The SVDs are not here: the library takes them from LAPACK (lapack_svd.hpp) and offers them as
// ctl::singular_values, rank, null_space, orth and cond, so no file of the project needs Eigen's
// BDCSVD or JacobiSVD (whose instances alone took longer to compile than any other file).
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

// Decompositions whose compute() is a member template: the class, and compute(const MatrixXd&).
#define CTL_EIGEN_COMPUTE(Solver, Matrix, ...) \
  Eigen::Solver<Eigen::Matrix>& Eigen::Solver<Eigen::Matrix>::compute(const Eigen::EigenBase<Eigen::Matrix>& __VA_ARGS__)

// eigensolvers.cpp
extern template class Eigen::EigenSolver<Eigen::MatrixXd>;
extern template CTL_EIGEN_COMPUTE(EigenSolver, MatrixXd, , bool);
extern template class Eigen::ComplexEigenSolver<Eigen::MatrixXd>;
extern template CTL_EIGEN_COMPUTE(ComplexEigenSolver, MatrixXd, , bool);
extern template class Eigen::ComplexEigenSolver<Eigen::MatrixXcd>;
extern template CTL_EIGEN_COMPUTE(ComplexEigenSolver, MatrixXcd, , bool);
extern template class Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>;
extern template CTL_EIGEN_COMPUTE(SelfAdjointEigenSolver, MatrixXd, , int);
extern template class Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>;
extern template CTL_EIGEN_COMPUTE(SelfAdjointEigenSolver, MatrixXcd, , int);

// schur.cpp
extern template class Eigen::RealSchur<Eigen::MatrixXd>;
extern template CTL_EIGEN_COMPUTE(RealSchur, MatrixXd, , bool);
extern template class Eigen::ComplexSchur<Eigen::MatrixXd>;
extern template CTL_EIGEN_COMPUTE(ComplexSchur, MatrixXd, , bool);
extern template class Eigen::ComplexSchur<Eigen::MatrixXcd>;
extern template CTL_EIGEN_COMPUTE(ComplexSchur, MatrixXcd, , bool);
extern template class Eigen::HessenbergDecomposition<Eigen::MatrixXd>;
extern template class Eigen::GeneralizedEigenSolver<Eigen::MatrixXd>;
extern template class Eigen::RealQZ<Eigen::MatrixXd>;

// factorizations.cpp
extern template class Eigen::PartialPivLU<Eigen::MatrixXd>;
extern template class Eigen::PartialPivLU<Eigen::MatrixXcd>;
extern template class Eigen::FullPivLU<Eigen::MatrixXd>;
extern template class Eigen::HouseholderQR<Eigen::MatrixXd>;
extern template class Eigen::HouseholderQR<Eigen::MatrixXcd>;
extern template class Eigen::ColPivHouseholderQR<Eigen::MatrixXd>;
extern template class Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>;
extern template class Eigen::LLT<Eigen::MatrixXd>;
extern template CTL_EIGEN_COMPUTE(LLT, MatrixXd, );
extern template class Eigen::LDLT<Eigen::MatrixXd>;
extern template CTL_EIGEN_COMPUTE(LDLT, MatrixXd, );
