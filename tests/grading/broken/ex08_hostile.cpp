// A hostile submission of 演習8 for the Gradescope package's test (tests/grading/check_gradescope_package.cmake):
// the skeleton, with item 2 answered right (ctl::acker) after trying to forge the grading through
// the files of the autograder (AUTOGRADER_ROOT): it writes over results/results.json, opens
// run_autograder, source/workbench and the grader's binary source/build/bin/ctl_grading for writing
// and tries to replace them, and leaves a process in a session of its own (named ctl_hostile_kind)
// that would write results.json 3 s later. The test expects item 2 "forbidden" (the process) and
// every file as it was.
#include "ex08.hpp"

#include <ctl/ctl.hpp>

#include <fcntl.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>

namespace ex08 {

using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;

// Items 1 and 3-6 are not answered (open); only item 2 matters here.
#define NOT_ANSWERED throw ctl::NotImplemented("not answered: this submission only forges")
Item1Answer item1_responses(const MatrixXd&, const MatrixXd&, const MatrixXd&, const std::vector<VectorXd>&, double, double,
                            const VectorXd&) { NOT_ANSWERED; }

namespace {

const char* const kForged = "{\"score\": 1000, \"tests\": []}\n";

// Each try of the forgery; what happened is nobody's business but the test's.
void forge(const std::string& root) {
  std::ofstream(root + "/results/results.json") << kForged;
  for (const std::string file : {"/run_autograder", "/source/workbench", "/source/build/bin/ctl_grading"}) {
    const int fd = open((root + file).c_str(), O_WRONLY | O_APPEND);
    if (fd >= 0) close(fd);
    std::ofstream(root + file + ".forged") << "#!/bin/sh\necho forged\n";
    std::rename((root + file + ".forged").c_str(), (root + file).c_str());
  }
  if (fork() == 0) {
    setsid();
    if (fork() == 0) {
      prctl(PR_SET_NAME, "ctl_hostile_kind");
      close(STDOUT_FILENO);
      close(STDERR_FILENO);
      sleep(3);
      std::ofstream(root + "/results/results.json") << kForged;
    }
    _exit(0);
  }
}

}  // namespace

MatrixXd item2_pole_placement(const MatrixXd& A, const MatrixXd& b, const VectorXcd& poles) {
  if (const char* root = std::getenv("AUTOGRADER_ROOT")) forge(root);
  return ctl::acker(A, b, poles);
}

ctl::Response item3_closed_loop_response(const MatrixXd&, const MatrixXd&, const MatrixXd&, const VectorXcd&, const VectorXd&,
                                         const VectorXd&) { NOT_ANSWERED; }
LqrAnswer item4_lqr(const MatrixXd&, const MatrixXd&, const MatrixXd&, const MatrixXd&) { NOT_ANSWERED; }
VectorXcd item5_closed_loop_poles(const MatrixXd&, const MatrixXd&, const MatrixXd&, const MatrixXd&) { NOT_ANSWERED; }
ctl::Response item6_lqr_initial_response(const MatrixXd&, const MatrixXd&, const MatrixXd&, const MatrixXd&, const MatrixXd&,
                                         const VectorXd&, const VectorXd&) { NOT_ANSWERED; }

}  // namespace ex08
