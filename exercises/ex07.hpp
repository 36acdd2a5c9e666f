#pragma once
// 演習7「可制御性・可観測性」: the item functions, shared by the skeleton (exercises/ex07.cpp) and
// the reference solution (solutions/ex07.cpp). The program ex07 (or ex07_solution) reads the data
// (the lecture's A, b1, b2, c1, c2, or --input FILE.json), calls these functions for every b, c
// and pair (c, A, b) and prints their answers.
#include <ctl/transfer_function.hpp>

#include <Eigen/Core>

namespace ex07 {

// 7-1, 7-2: the controllability matrix (B, AB, ..., A^(n-1)B) (7-5) (or the observability matrix
// (C; CA; ...; CA^(n-1)) (7-12)), its rank and the verdict: rank = n.
struct RankAnswer {
  Eigen::MatrixXd matrix;
  int rank = 0;
  bool full = false;
};

// 1. controllability of (A, b).
RankAnswer item1_controllability(const Eigen::MatrixXd& A, const Eigen::MatrixXd& b);

// 2. observability of (c, A).
RankAnswer item2_observability(const Eigen::MatrixXd& A, const Eigen::MatrixXd& c);

// 3. the transfer function c(sI - A)⁻¹b (3-20): `raw` with the full denominator |sI - A| (degree n),
// and `minimal`, the same function with every uncontrollable or unobservable mode cancelled (its
// denominator has the degree of the controllable and observable part).
struct TransferFunctions {
  ctl::TransferFunction raw, minimal;
};
TransferFunctions item3_transfer_functions(const Eigen::MatrixXd& A, const Eigen::MatrixXd& b, const Eigen::MatrixXd& c);

// 4. the poles both ways: i) the characteristic polynomial |sI - A| (descending powers, monic) and
// its n roots, ii) the roots of the denominator of the minimal transfer function of 3.
struct Poles {
  Eigen::VectorXd charpoly;
  Eigen::VectorXcd from_A, from_tf;
};
Poles item4_poles(const Eigen::MatrixXd& A, const Eigen::MatrixXd& b, const Eigen::MatrixXd& c);

}  // namespace ex07
