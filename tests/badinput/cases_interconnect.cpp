// Bad inputs of interconnect.hpp, transfer_matrix.hpp, model_frequency.hpp and zpk.hpp.
#include <ctl/ctl.hpp>

#include "badinput_case.hpp"

namespace badinput {

std::vector<Case> interconnect_cases() {
  using K = Kind;
  const Eigen::MatrixXd A = mat(2, 2, {0, 1, -2, -3}), B = mat(2, 1, {0, 1}), C = mat(1, 2, {1, 0}),
                        D = Eigen::MatrixXd::Zero(1, 1);
  const ctl::StateSpace sys = ctl::ss(A, B, C, D), sysd = ctl::ss(A, B, C, D, 0.1);
  const ctl::StateSpace two_in = ctl::ss(A, Eigen::MatrixXd::Identity(2, 2), C, Eigen::MatrixXd::Zero(1, 2));
  const ctl::StateSpace nan_model{mat(2, 2, {0, nan(), -2, -3}), B, C, D};
  const ctl::StateSpace mismatched{A, mat(3, 1, {0, 0, 1}), C, D};
  const ctl::StateSpace unit = ctl::ss(Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 0), mat(1, 1, {1}));
  const ctl::StateSpace minus_unit = ctl::ss(Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 0), mat(1, 1, {-1}));
  const ctl::TransferFunction G = ctl::tf(vec({1}), vec({1, 1}));
  const ctl::TransferFunction Gd = ctl::tf(vec({1}), vec({1, -0.5}), 0.1);
  ctl::TransferMatrix nan_entry(1, 1);
  nan_entry(0, 0) = ctl::TransferFunction{vec({nan()}), vec({1, 1}), 0.0};
  ctl::TransferMatrix other_Ts(1, 2);
  other_Ts(0, 1) = Gd;
  return {
      // interconnect.hpp
      {"series_sizes", K::Dimension, {"series", "sys2", "inputs"}, [=] { ctl::series(sys, two_in); }},
      {"series_sample_times_ss", K::Value, {"series", "sample time"}, [=] { ctl::series(sys, sysd); }},
      {"series_nan_sys1", K::Value, {"series", "sys1.A"}, [=] { ctl::series(nan_model, sys); }},
      {"series_mismatched_sys2", K::Dimension, {"series", "sys2.B"}, [=] { ctl::series(sys, mismatched); }},
      {"parallel_sizes", K::Dimension, {"parallel", "sys2", "inputs"}, [=] { ctl::parallel(sys, two_in); }},
      {"parallel_sample_times_ss", K::Value, {"parallel", "sample time"}, [=] { ctl::parallel(sys, sysd); }},
      {"feedback_ss_sign", K::Value, {"feedback", "sign"}, [=] { ctl::feedback(sys, sys, 2); }},
      {"feedback_ss_ill_posed", K::Value, {"feedback", "ill-posed"}, [=] { ctl::feedback(unit, minus_unit); }},
      {"feedback_ss_sizes", K::Dimension, {"feedback", "sys2"}, [=] { ctl::feedback(sys, two_in); }},
      {"feedback_ss_sample_times", K::Value, {"feedback", "sample time"}, [=] { ctl::feedback(sys, sysd); }},
      {"feedback_gain_nan", K::Value, {"feedback", "K"}, [=] { ctl::feedback(sys, mat(1, 1, {nan()})); }},
      {"feedback_not_square", K::Dimension, {"feedback", "sys", "square"}, [=] { ctl::feedback(two_in); }},
      {"append_sample_times", K::Value, {"append", "sample time"}, [=] { ctl::append(sys, sysd); }},
      {"append_empty_list", K::Dimension, {"append", "systems"}, [] { ctl::append(std::vector<ctl::StateSpace>{}); }},
      {"append_list_mismatched", K::Dimension, {"append", "systems[1].B"},
       [=] { ctl::append(std::vector<ctl::StateSpace>{sys, mismatched}); }},
      {"connect_input_index", K::Dimension, {"connect", "Q input index 2"}, [=] { ctl::connect(sys, {{2, 1}}, {1}, {1}); }},
      {"connect_output_index", K::Dimension, {"connect", "Q output index -2"}, [=] { ctl::connect(sys, {{1, -2}}, {1}, {1}); }},
      {"connect_empty_row", K::Dimension, {"connect", "row of Q"}, [=] { ctl::connect(sys, {{}}, {1}, {1}); }},
      {"connect_two_rows", K::Value, {"connect", "two rows"}, [=] { ctl::connect(two_in, {{1, 1}, {1, -1}}, {1}, {1}); }},
      {"connect_inputs_zero", K::Dimension, {"connect", "inputs"}, [=] { ctl::connect(sys, {{1, -1}}, {0}, {1}); }},
      {"connect_outputs_range", K::Dimension, {"connect", "outputs index 3"}, [=] { ctl::connect(sys, {{1, -1}}, {1}, {3}); }},
      {"connect_ill_posed", K::Value, {"connect", "ill-posed"}, [=] { ctl::connect(unit, {{1, 1}}, {1}, {1}); }},
      {"operator_times_sizes", K::Dimension, {"series", "sys2"}, [=] { ctl::StateSpace r = two_in * two_in; }},
      {"operator_plus_sample_times", K::Value, {"parallel", "sample time"}, [=] { ctl::StateSpace r = sys + sysd; }},
      {"operator_minus_nan", K::Value, {"operator-", "sys.A"}, [=] { ctl::StateSpace r = -nan_model; }},
      // transfer_matrix.hpp
      {"TransferMatrix_negative_size", K::Dimension, {"TransferMatrix", "outputs"}, [] { ctl::TransferMatrix(-1, 2); }},
      {"TransferMatrix_negative_Ts", K::Value, {"TransferMatrix", "Ts"}, [] { ctl::TransferMatrix(1, 1, -0.1); }},
      {"TransferMatrix_index", K::Dimension, {"TransferMatrix", "index"}, [] { ctl::TransferMatrix(1, 1)(1, 0); }},
      {"tf_sys_mismatched", K::Dimension, {"tf", "sys.B"}, [=] { ctl::tf(mismatched); }},
      {"TransferMatrix_rows_ragged", K::Dimension, {"TransferMatrix", "rows"},
       [=] { ctl::TransferMatrix(std::vector<std::vector<ctl::TransferFunction>>{{G, G}, {G}}); }},
      {"TransferMatrix_rows_empty", K::Dimension, {"TransferMatrix", "rows"},
       [] { ctl::TransferMatrix(std::vector<std::vector<ctl::TransferFunction>>{}); }},
      {"TransferMatrix_rows_sample_times", K::Value, {"TransferMatrix", "G(0, 1).Ts"},
       [=] { ctl::TransferMatrix(std::vector<std::vector<ctl::TransferFunction>>{{G, Gd}}); }},
      {"dcgain_matrix_nan_entry", K::Value, {"dcgain", "G(0, 0).num"}, [=] { ctl::dcgain(nan_entry); }},
      {"dcgain_matrix_sample_time", K::Value, {"dcgain", "G(0, 1).Ts"}, [=] { ctl::dcgain(other_Ts); }},
      {"freqresp_matrix_nan_w", K::Value, {"freqresp", "w"}, [=] { ctl::freqresp(ctl::tf(sys), vec({nan()})); }},
      {"tf2ss_matrix_nan_entry", K::Value, {"tf2ss", "G(0, 0).num"}, [=] { ctl::tf2ss(nan_entry); }},
      {"tf2ss_matrix_sample_time", K::Value, {"tf2ss", "G(0, 1).Ts"}, [=] { ctl::tf2ss(other_Ts); }},
      {"tf2ss_matrix_improper", K::Value, {"tf2ss", "G(0, 0)", "proper"},
       [=] { ctl::tf2ss(ctl::TransferMatrix({{ctl::tf(vec({1, 0, 0}), vec({1, 1}))}})); }},
      // model_frequency.hpp
      {"freqresp_ss_nan_w", K::Value, {"freqresp", "w"}, [=] { ctl::freqresp(sys, vec({1, inf()})); }},
      {"freqresp_ss_mismatched", K::Dimension, {"freqresp", "sys.B"}, [=] { ctl::freqresp(mismatched, vec({1})); }},
      {"dcgain_ss_nan", K::Value, {"dcgain", "sys.A"}, [=] { ctl::dcgain(nan_model); }},
      {"bode_ss_input", K::Dimension, {"bode", "input"}, [=] { ctl::bode(sys, Eigen::VectorXd(), 1, 0); }},
      {"bode_ss_negative_w", K::Value, {"bode", "w"}, [=] { ctl::bode(sys, vec({-1.0})); }},
      {"margin_ss_mimo", K::Dimension, {"margin", "one input"}, [=] { ctl::margin(two_in); }},
      {"allmargin_ss_mismatched", K::Dimension, {"allmargin", "sys.B"}, [=] { ctl::allmargin(mismatched); }},
      // zpk.hpp
      {"zpk_unpaired_zero", K::Value, {"zpk", "z", "conjugate"}, [] { ctl::zpk(cvec({{1, 1}}), cvec({{-1, 0}}), 1.0); }},
      {"zpk_nan_pole", K::Value, {"zpk", "p"}, [] { ctl::zpk(cvec({}), cvec({{nan(), 0}}), 1.0); }},
      {"zpk_inf_gain", K::Value, {"zpk", "k"}, [] { ctl::zpk(cvec({}), cvec({{-1, 0}}), inf()); }},
      {"zpk_negative_Ts", K::Value, {"zpk", "Ts"}, [] { ctl::zpk(cvec({}), cvec({{-1, 0}}), 1.0, -1.0); }},
      {"zpkdata_zero_den", K::Value, {"zpkdata", "den"}, [] { ctl::zpkdata(ctl::TransferFunction{vec({1}), vec({0}), 0.0}); }},
      {"zpkdata_ss_output", K::Dimension, {"zpkdata", "output"}, [=] { ctl::zpkdata(sys, 0, 1); }},
  };
}

}  // namespace badinput
