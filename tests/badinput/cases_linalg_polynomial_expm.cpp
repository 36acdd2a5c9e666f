// Bad inputs of linalg.hpp, polynomial.hpp and expm.hpp.
#include <ctl/ctl.hpp>

#include "badinput_case.hpp"

namespace badinput {

std::vector<Case> linalg_polynomial_expm_cases() {
  using K = Kind;
  const Eigen::MatrixXd nanM = mat(2, 2, {1, nan(), 0, 1}), infM = mat(2, 2, {1, 0, inf(), 1});
  const Eigen::MatrixXd rect = Eigen::MatrixXd::Ones(2, 3), empty(0, 0);
  return {
      // linalg.hpp
      {"rank_nan", K::Value, {"rank", "M"}, [=] { ctl::rank(nanM); }},
      {"rank_tol_nan", K::Value, {"rank", "tol"}, [=] { ctl::rank(Eigen::MatrixXd::Identity(2, 2), nan()); }},
      {"null_space_inf", K::Value, {"null_space", "M"}, [=] { ctl::null_space(infM); }},
      {"null_space_tol_nan", K::Value, {"null_space", "tol"},
       [=] { ctl::null_space(Eigen::MatrixXd::Identity(2, 2), nan()); }},
      {"singular_values_nan", K::Value, {"singular_values", "M"}, [=] { ctl::singular_values(nanM); }},
      {"orth_nan", K::Value, {"orth", "M"}, [=] { ctl::orth(nanM); }},
      {"orth_tol_nan", K::Value, {"orth", "tol"}, [=] { ctl::orth(Eigen::MatrixXd::Identity(2, 2), nan()); }},
      {"cond_not_square", K::Dimension, {"cond", "M", "square"}, [=] { ctl::cond(rect); }},
      {"cond_empty", K::Dimension, {"cond", "M"}, [=] { ctl::cond(empty); }},
      {"cond_nan", K::Value, {"cond", "M"}, [=] { ctl::cond(nanM); }},
      {"norm1_nan", K::Value, {"norm1", "M"}, [=] { ctl::norm1(nanM); }},
      {"default_tolerance_inf", K::Value, {"default_tolerance", "M"}, [=] { ctl::default_tolerance(infM); }},
      // polynomial.hpp
      {"roots_empty", K::Dimension, {"roots", "p"}, [] { ctl::roots(Eigen::VectorXd()); }},
      {"roots_nan", K::Value, {"roots", "p"}, [] { ctl::roots(vec({1, nan(), 2})); }},
      {"roots_zero_polynomial", K::Value, {"roots", "p"}, [] { ctl::roots(vec({0, 0, 0})); }},
      {"cluster_roots_nan", K::Value, {"cluster_roots", "r"},
       [] { ctl::cluster_roots(Eigen::VectorXcd::Constant(2, std::complex<double>(nan(), 0))); }},
      {"cluster_roots_negative_tol", K::Value, {"cluster_roots", "tol"},
       [] { ctl::cluster_roots(Eigen::VectorXcd::Zero(2), -1.0); }},
      {"poly_unpaired_complex_root", K::Value, {"poly", "r", "conjugat"},
       [] { ctl::poly(cvec({{-1, 2}, {-3, 0}})); }},
      {"poly_nan_root", K::Value, {"poly", "r"}, [] { ctl::poly(cvec({{nan(), 0}})); }},
      {"charpoly_not_square", K::Dimension, {"charpoly", "A", "square"}, [=] { ctl::charpoly(rect); }},
      {"charpoly_empty", K::Dimension, {"charpoly", "A"}, [=] { ctl::charpoly(empty); }},
      {"charpoly_nan", K::Value, {"charpoly", "A"}, [=] { ctl::charpoly(nanM); }},
      {"polyval_empty", K::Dimension, {"polyval", "p"}, [] { ctl::polyval(Eigen::VectorXd(), 1.0); }},
      {"polyval_nan_coefficient", K::Value, {"polyval", "p"}, [] { ctl::polyval(vec({1, nan()}), 1.0); }},
      {"polyval_nan_argument", K::Value, {"polyval", "s"}, [] { ctl::polyval(vec({1, 1}), nan()); }},
      {"polyval_complex_inf_argument", K::Value, {"polyval", "s"},
       [] { ctl::polyval(vec({1, 1}), std::complex<double>(inf(), 0)); }},
      {"conv_empty", K::Dimension, {"conv", "a"}, [] { ctl::conv(Eigen::VectorXd(), vec({1})); }},
      {"conv_inf", K::Value, {"conv", "b"}, [] { ctl::conv(vec({1, 2}), vec({inf()})); }},
      {"deconv_zero_divisor", K::Value, {"deconv", "b"}, [] { ctl::deconv(vec({1, 2, 3}), vec({0, 0})); }},
      {"deconv_empty_divisor", K::Dimension, {"deconv", "b"}, [] { ctl::deconv(vec({1, 2}), Eigen::VectorXd()); }},
      {"deconv_nan_dividend", K::Value, {"deconv", "a"}, [] { ctl::deconv(vec({nan(), 2}), vec({1, 1})); }},
      {"polyder_empty", K::Dimension, {"polyder", "p"}, [] { ctl::polyder(Eigen::VectorXd()); }},
      {"polyder_nan", K::Value, {"polyder", "p"}, [] { ctl::polyder(vec({1, nan(), 1})); }},
      {"polyadd_empty", K::Dimension, {"polyadd", "b"}, [] { ctl::polyadd(vec({1}), Eigen::VectorXd()); }},
      {"polyadd_nan", K::Value, {"polyadd", "a"}, [] { ctl::polyadd(vec({nan()}), vec({1})); }},
      {"trim_leading_zeros_negative_tol", K::Value, {"trim_leading_zeros", "tol"},
       [] { ctl::trim_leading_zeros(vec({0, 1}), -1e-3); }},
      {"trim_leading_zeros_nan_tol", K::Value, {"trim_leading_zeros", "tol"},
       [] { ctl::trim_leading_zeros(vec({0, 1}), nan()); }},
      {"degree_nan", K::Value, {"degree", "p"}, [] { ctl::degree(vec({nan(), 1})); }},
      {"routh_empty", K::Dimension, {"routh", "p"}, [] { ctl::routh(Eigen::VectorXd()); }},
      {"routh_inf", K::Value, {"routh", "p"}, [] { ctl::routh(vec({1, inf(), 1})); }},
      {"routh_zero_polynomial", K::Value, {"routh", "p"}, [] { ctl::routh(vec({0, 0})); }},
      // expm.hpp
      {"expm_not_square", K::Dimension, {"expm", "A", "square"}, [=] { ctl::expm(rect); }},
      {"expm_empty", K::Dimension, {"expm", "A"}, [=] { ctl::expm(empty); }},
      {"expm_nan", K::Value, {"expm", "A"}, [=] { ctl::expm(nanM); }},
      {"expm_inf", K::Value, {"expm", "A"}, [=] { ctl::expm(infM); }},
      {"expm_taylor_not_square", K::Dimension, {"expm_taylor", "A"}, [=] { ctl::expm_taylor(rect, 3); }},
      {"expm_taylor_negative_order", K::Value, {"expm_taylor", "order"},
       [] { ctl::expm_taylor(Eigen::MatrixXd::Identity(2, 2), -1); }},
      {"expm_taylor_nan", K::Value, {"expm_taylor", "A"}, [=] { ctl::expm_taylor(nanM, 3); }},
  };
}

}  // namespace badinput
