// An outside project using the installed ctl::optimize: min (x - 1)² + (y + 2)² from (0, 0)
// has its minimum at (1, -2).
#include <ctl/optimize.hpp>
#include <cmath>
#include <iostream>

int main() {
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(2);
  const ctl::Nlp nlp = ctl::autodiff_nlp([](const auto& x) { return (x(0) - 1.0) * (x(0) - 1.0) + (x(1) + 2.0) * (x(1) + 2.0); }, x0);
  ctl::NlpOptions options;
  options.print_level = 0;
  const ctl::NlpResult r = ctl::solve_nlp(nlp, options);
  const bool ok = r.success() && std::abs(r.x(0) - 1.0) < 1e-6 && std::abs(r.x(1) + 2.0) < 1e-6;
  std::cout << "consumer: ctl::optimize found (" << r.x(0) << ", " << r.x(1) << ") = " << ok << "\n";
  return ok ? 0 : 1;
}
