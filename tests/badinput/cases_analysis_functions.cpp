// Bad inputs of the analysis functions of issue 21: damp.hpp, pade.hpp, norms.hpp,
// model_reduction.hpp, modal_form.hpp and the margin extensions and bandwidth of frequency.hpp.
#include <ctl/ctl.hpp>
#include <ctl/damp.hpp>
#include <ctl/modal_form.hpp>
#include <ctl/model_reduction.hpp>
#include <ctl/norms.hpp>
#include <ctl/pade.hpp>

#include "badinput_case.hpp"

namespace badinput {

std::vector<Case> analysis_function_cases() {
  using K = Kind;
  const Eigen::MatrixXd A = mat(2, 2, {0, 1, -2, -3}), B = mat(2, 1, {0, 1}), C = mat(1, 2, {1, 0}),
                        D = Eigen::MatrixXd::Zero(1, 1);
  const ctl::StateSpace plant = ctl::ss(A, B, C, D);
  const ctl::StateSpace unstable = ctl::ss(mat(2, 2, {1, 0, 0, -1}), mat(2, 1, {1, 1}), mat(1, 2, {1, 1}), D);
  const ctl::StateSpace nonminimal = ctl::ss(mat(2, 2, {-1, 0, 0, -2}), mat(2, 1, {1, 0}), mat(1, 2, {1, 1}), D);
  const ctl::StateSpace jordan = ctl::ss(mat(2, 2, {-1, 1, 0, -1}), B, C, D);
  const ctl::StateSpace mimo = ctl::ss(A, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(2, 2),
                                       Eigen::MatrixXd::Zero(2, 2));
  ctl::StateSpace bad_sizes = plant;
  bad_sizes.B = mat(3, 1, {0, 1, 0});
  ctl::StateSpace nan_model = plant;
  nan_model.A(0, 1) = nan();
  const ctl::TransferFunction G = ctl::tf(vec({1}), vec({1, 1}));
  const ctl::TransferFunction improper = ctl::tf(vec({1, 0, 0}), vec({1, 1}));
  const ctl::TransferFunction empty_den{vec({1}), Eigen::VectorXd(0), 0.0};
  const Eigen::VectorXd w3 = vec({1, 2, 3}), mag3 = vec({2, 1, 0.5}), ph3 = vec({-90, -150, -200});
  return {
      // frequency.hpp: margin from data, bandwidth
      {"margin_data_lengths", K::Dimension, {"margin", "same length"}, [=] { ctl::margin(vec({2, 1}), ph3, w3); }},
      {"margin_data_one_point", K::Dimension, {"margin", "w"}, [=] { ctl::margin(vec({2}), vec({-90}), vec({1})); }},
      {"margin_data_mag_zero", K::Value, {"margin", "mag"}, [=] { ctl::margin(vec({2, 0, 1}), ph3, w3); }},
      {"margin_data_phase_nan", K::Value, {"margin", "phase"}, [=] { ctl::margin(mag3, vec({-90, nan(), 0}), w3); }},
      {"margin_data_w_not_increasing", K::Value, {"margin", "w", "increasing"},
       [=] { ctl::margin(mag3, ph3, vec({1, 3, 2})); }},
      {"margin_data_w_negative", K::Value, {"margin", "w"}, [=] { ctl::margin(mag3, ph3, vec({-1, 2, 3})); }},
      {"bandwidth_dbdrop_positive", K::Value, {"bandwidth", "dbdrop"}, [=] { ctl::bandwidth(G, 3.0); }},
      {"bandwidth_dbdrop_nan", K::Value, {"bandwidth", "dbdrop"}, [=] { ctl::bandwidth(G, nan()); }},
      {"bandwidth_improper", K::Value, {"bandwidth", "proper"}, [=] { ctl::bandwidth(improper); }},
      {"bandwidth_empty_den", K::Dimension, {"bandwidth", "G.den"}, [=] { ctl::bandwidth(empty_den); }},
      {"bandwidth_mimo", K::Dimension, {"bandwidth", "one input"}, [=] { ctl::bandwidth(mimo); }},
      {"bandwidth_model_sizes", K::Dimension, {"bandwidth", "sys.B"}, [=] { ctl::bandwidth(bad_sizes); }},
      // damp.hpp
      {"damp_nan_A", K::Value, {"damp", "A"}, [=] { ctl::damp(nan_model); }},
      {"damp_empty_den", K::Dimension, {"damp", "den"}, [=] { ctl::damp(empty_den); }},
      // pade.hpp
      {"pade_negative_delay", K::Value, {"pade", "T"}, [] { ctl::pade(-0.1, 2); }},
      {"pade_inf_delay", K::Value, {"pade", "T"}, [] { ctl::pade(inf(), 2); }},
      {"pade_negative_order", K::Value, {"pade", "n"}, [] { ctl::pade(0.1, -1); }},
      // norms.hpp
      {"h2norm_model_sizes", K::Dimension, {"h2norm", "sys.B"}, [=] { ctl::h2norm(bad_sizes); }},
      {"h2norm_improper", K::Value, {"h2norm", "proper"}, [=] { ctl::h2norm(improper); }},
      {"hinfnorm_tol_zero", K::Value, {"hinfnorm", "tol"}, [=] { ctl::hinfnorm(plant, 0.0); }},
      {"hinfnorm_nan_A", K::Value, {"hinfnorm", "A"}, [=] { ctl::hinfnorm(nan_model); }},
      {"hinfnorm_improper", K::Value, {"hinfnorm", "proper"}, [=] { ctl::hinfnorm(improper); }},
      {"sigma_negative_w", K::Value, {"sigma", "w"}, [=] { ctl::sigma(plant, vec({1, -1})); }},
      {"sigma_nan_w", K::Value, {"sigma", "w"}, [=] { ctl::sigma(plant, vec({nan()})); }},
      {"sigma_model_sizes", K::Dimension, {"sigma", "sys.B"}, [=] { ctl::sigma(bad_sizes, vec({1})); }},
      // model_reduction.hpp
      {"minreal_model_sizes", K::Dimension, {"minreal", "sys.B"}, [=] { ctl::minreal(bad_sizes); }},
      {"hsvd_unstable", K::Structure, {"hsvd", "stable"}, [=] { ctl::hsvd(unstable); }},
      {"balreal_not_minimal", K::Structure, {"balreal", "minimal"}, [=] { ctl::balreal(nonminimal); }},
      {"balreal_unstable", K::Structure, {"balreal", "stable"}, [=] { ctl::balreal(unstable); }},
      {"balred_order_too_large", K::Value, {"balred", "order"}, [=] { ctl::balred(plant, 3); }},
      {"balred_order_negative", K::Value, {"balred", "order"}, [=] { ctl::balred(plant, -1); }},
      {"balred_unstable", K::Structure, {"balred", "stable"}, [=] { ctl::balred(unstable, 1); }},
      {"modred_index_out_of_range", K::Value, {"modred", "elim"}, [=] { ctl::modred(plant, {2}); }},
      {"modred_index_repeated", K::Value, {"modred", "elim", "twice"}, [=] { ctl::modred(plant, {1, 1}); }},
      {"modred_singular_block", K::Structure, {"modred", "A22"},
       [=] { ctl::modred(ctl::ss(mat(2, 2, {-1, 0, 0, 0}), B, C, D), {1}); }},
      // modal_form.hpp
      {"modal_form_defective", K::Structure, {"modal_form", "defective"}, [=] { ctl::modal_form(jordan); }},
      {"modal_form_nan_A", K::Value, {"modal_form", "A"}, [=] { ctl::modal_form(nan_model); }},
  };
}

}  // namespace badinput
