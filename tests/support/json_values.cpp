#include "json_values.hpp"

#include <cmath>
#include <string>

namespace ctl_test {

double num(const nlohmann::json& j) { return j.is_number() ? j.get<double>() : NAN; }

std::vector<double> vec(const nlohmann::json& j) {
  std::vector<double> out;
  for (const auto& x : j) out.push_back(num(x));
  return out;
}

std::vector<std::complex<double>> cvec(const nlohmann::json& j) {
  std::vector<std::complex<double>> out;
  for (const auto& x : j) out.emplace_back(num(x[0]), num(x[1]));
  return out;
}

Eigen::MatrixXd mat(const nlohmann::json& j) {
  Eigen::MatrixXd M(static_cast<Eigen::Index>(j.size()), j.empty() ? 0 : static_cast<Eigen::Index>(j[0].size()));
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index k = 0; k < M.cols(); ++k) M(i, k) = num(j[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)]);
  return M;
}

std::complex<double> polyval(const std::vector<double>& p, std::complex<double> s) {
  std::complex<double> y = 0.0;
  for (double c : p) y = y * s + c;
  return y;
}

}  // namespace ctl_test
