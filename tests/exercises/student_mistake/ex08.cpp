// A student's 演習8 with a size mistake, as MATLAB habits make it: item 2 answers A - K (4 x 4
// minus 1 x 4), which Eigen refuses only with its checks on (exercises/student_checks.hpp). The
// test workbench.student_size_mismatch expects item 2 to stop with "size mismatch" and the
// program to go on. Item 3 crashes (a null pointer): the test exercise.student_crash expects the
// item and the line of this file to be named. Every other item is left open.
#include "ex08.hpp"

#include <ctl/ctl.hpp>

namespace ex08 {

using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;

Item1Answer item1_responses(const MatrixXd&, const MatrixXd&, const MatrixXd&, const std::vector<VectorXd>&, double, double,
                            const VectorXd&) {
  throw ctl::NotImplemented("left open");
}

MatrixXd item2_pole_placement(const MatrixXd& A, const MatrixXd& b, const VectorXcd& poles) {
  const MatrixXd K = ctl::acker(A, b, poles);
  return A - K;  // the mistake: 4 x 4 minus 1 x 4
}

ctl::Response item3_closed_loop_response(const MatrixXd&, const MatrixXd&, const MatrixXd&, const VectorXcd&, const VectorXd&,
                                         const VectorXd& t) {
  ctl::Response* response = nullptr;  // the mistake: a pointer to nothing (a crash, not an exception)
  response->t = t;
  return *response;
}

LqrAnswer item4_lqr(const MatrixXd&, const MatrixXd&, const MatrixXd&, const MatrixXd&) { throw ctl::NotImplemented("left open"); }

VectorXcd item5_closed_loop_poles(const MatrixXd&, const MatrixXd&, const MatrixXd&, const MatrixXd&) {
  throw ctl::NotImplemented("left open");
}

ctl::Response item6_lqr_initial_response(const MatrixXd&, const MatrixXd&, const MatrixXd&, const MatrixXd&, const MatrixXd&,
                                         const VectorXd&, const VectorXd&) {
  throw ctl::NotImplemented("left open");
}

}  // namespace ex08
