// Bad inputs of state_space.hpp, transfer_function.hpp and analysis.hpp.
#include <ctl/ctl.hpp>

#include "badinput_case.hpp"

namespace badinput {

std::vector<Case> model_cases() {
  using K = Kind;
  const Eigen::MatrixXd A = mat(2, 2, {0, 1, -2, -3}), B = mat(2, 1, {0, 1}), C = mat(1, 2, {1, 0}),
                        D = Eigen::MatrixXd::Zero(1, 1);
  const Eigen::MatrixXd nanA = mat(2, 2, {0, nan(), -2, -3}), rect = Eigen::MatrixXd::Ones(2, 3);
  const ctl::StateSpace sys{A, B, C, D};
  // An unchecked model whose B has the wrong number of rows (a struct filled by hand).
  const ctl::StateSpace mismatched{A, mat(3, 1, {0, 0, 1}), C, D};
  const ctl::StateSpace nan_model{nanA, B, C, D};
  // (A, b) with b along an eigenvector of A = diag(-1, -2): the mode -2 is not reached.
  const Eigen::MatrixXd Adiag = mat(2, 2, {-1, 0, 0, -2}), b_unc = mat(2, 1, {1, 0}), c_unobs = mat(1, 2, {1, 0});
  const ctl::TransferFunction G = ctl::tf(vec({1}), vec({1, 3, 2}));
  const ctl::TransferFunction Gd = ctl::tf(vec({1}), vec({1, -0.5}), 0.1);
  const ctl::TransferFunction improper = ctl::tf(vec({1, 0, 0}), vec({1, 1}));
  const ctl::TransferFunction zero_den{vec({1}), vec({0, 0}), 0.0};  // by hand: tf() would refuse
  const ctl::TransferFunction empty_den{vec({1}), Eigen::VectorXd(), 0.0};
  const ctl::TransferFunction nan_num{vec({nan()}), vec({1, 1}), 0.0};
  return {
      // state_space.hpp
      {"ss_A_not_square", K::Dimension, {"ss", "A", "square"}, [=] { ctl::ss(rect, B, C, D); }},
      {"ss_B_rows", K::Dimension, {"ss", "B"}, [=] { ctl::ss(A, mat(3, 1, {0, 0, 1}), C, D); }},
      {"ss_C_cols", K::Dimension, {"ss", "C"}, [=] { ctl::ss(A, B, mat(1, 3, {1, 0, 0}), D); }},
      {"ss_D_size", K::Dimension, {"ss", "D"}, [=] { ctl::ss(A, B, C, Eigen::MatrixXd::Zero(2, 2)); }},
      {"ss_A_nan", K::Value, {"ss", "A"}, [=] { ctl::ss(nanA, B, C, D); }},
      {"ss_B_inf", K::Value, {"ss", "B"}, [=] { ctl::ss(A, mat(2, 1, {inf(), 1}), C, D); }},
      {"ss_negative_Ts", K::Value, {"ss", "Ts"}, [=] { ctl::ss(A, B, C, D, -0.1); }},
      {"ss_nan_Ts", K::Value, {"ss", "Ts"}, [=] { ctl::ss(A, B, C, D, nan()); }},
      {"ss2ss_T_size", K::Dimension, {"ss2ss", "T"}, [=] { ctl::ss2ss(sys, Eigen::MatrixXd::Identity(3, 3)); }},
      {"ss2ss_T_singular", K::Value, {"ss2ss", "T", "singular"}, [=] { ctl::ss2ss(sys, mat(2, 2, {1, 2, 2, 4})); }},
      {"ss2ss_T_nan", K::Value, {"ss2ss", "T"}, [=] { ctl::ss2ss(sys, nanA); }},
      {"ss2ss_sys_mismatched", K::Dimension, {"ss2ss", "sys.B"},
       [=] { ctl::ss2ss(mismatched, Eigen::MatrixXd::Identity(2, 2)); }},
      {"controllable_canonical_two_inputs", K::Dimension, {"controllable_canonical", "B"},
       [=] { ctl::controllable_canonical(ctl::ss(A, Eigen::MatrixXd::Identity(2, 2), C, Eigen::MatrixXd::Zero(1, 2))); }},
      {"controllable_canonical_uncontrollable", K::Structure, {"controllable_canonical", "not controllable"},
       [=] { ctl::controllable_canonical(ctl::ss(Adiag, b_unc, C, D)); }},
      {"observable_canonical_two_outputs", K::Dimension, {"observable_canonical", "C"},
       [=] { ctl::observable_canonical(ctl::ss(A, B, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Zero(2, 1))); }},
      {"observable_canonical_unobservable", K::Structure, {"observable_canonical", "not observable"},
       [=] { ctl::observable_canonical(ctl::ss(Adiag, B, c_unobs, D)); }},
      {"dual_mismatched", K::Dimension, {"dual", "sys.B"}, [=] { ctl::dual(mismatched); }},
      // transfer_function.hpp
      {"tf_empty_num", K::Dimension, {"tf", "num"}, [] { ctl::tf(Eigen::VectorXd(), vec({1, 1})); }},
      {"tf_empty_den", K::Dimension, {"tf", "den"}, [] { ctl::tf(vec({1}), Eigen::VectorXd()); }},
      {"tf_nan_num", K::Value, {"tf", "num"}, [] { ctl::tf(vec({nan()}), vec({1, 1})); }},
      {"tf_zero_den", K::Value, {"tf", "den"}, [] { ctl::tf(vec({1}), vec({0, 0})); }},
      {"tf_negative_Ts", K::Value, {"tf", "Ts"}, [] { ctl::tf(vec({1}), vec({1, 1}), -1.0); }},
      {"series_sample_times", K::Value, {"series", "sample time"}, [=] { ctl::series(G, Gd); }},
      {"series_zero_den", K::Value, {"series", "G1.den"}, [=] { ctl::series(zero_den, G); }},
      {"parallel_sample_times", K::Value, {"parallel", "sample time"}, [=] { ctl::parallel(G, Gd); }},
      {"parallel_empty_den", K::Dimension, {"parallel", "G2.den"}, [=] { ctl::parallel(G, empty_den); }},
      {"feedback_sign", K::Value, {"feedback", "sign"}, [=] { ctl::feedback(G, G, 0); }},
      {"feedback_algebraic_loop", K::Value, {"feedback", "ill-posed"},
       [] { ctl::feedback(ctl::tf(vec({1}), vec({1})), ctl::tf(vec({-1}), vec({1}))); }},
      {"feedback_nan_H", K::Value, {"feedback", "H.num"}, [=] { ctl::feedback(G, nan_num); }},
      {"minreal_negative_tol", K::Value, {"minreal", "tol"}, [=] { ctl::minreal(G, -1e-6); }},
      {"minreal_nan_tol", K::Value, {"minreal", "tol"}, [=] { ctl::minreal(G, nan()); }},
      {"minreal_zero_den", K::Value, {"minreal", "G.den"}, [=] { ctl::minreal(zero_den); }},
      {"dcgain_empty_den", K::Dimension, {"dcgain", "G.den"}, [=] { ctl::dcgain(empty_den); }},
      {"dcgain_nan_num", K::Value, {"dcgain", "G.num"}, [=] { ctl::dcgain(nan_num); }},
      {"residue_zero_den", K::Value, {"residue", "den"}, [] { ctl::residue(vec({1}), vec({0})); }},
      {"residue_empty_num", K::Dimension, {"residue", "num"}, [] { ctl::residue(Eigen::VectorXd(), vec({1, 1})); }},
      {"impulse_from_residues_direct", K::Value, {"impulse_from_residues", "direct"},
       [] { ctl::impulse_from_residues(ctl::residue(vec({1, 2}), vec({1, 1})), vec({0, 1})); }},
      {"impulse_from_residues_negative_t", K::Value, {"impulse_from_residues", "t"},
       [] { ctl::impulse_from_residues(ctl::residue(vec({1}), vec({1, 1})), vec({-1, 0})); }},
      {"impulse_from_residues_lengths", K::Dimension, {"impulse_from_residues", "powers"},
       [] {
         ctl::Residue r = ctl::residue(vec({1}), vec({1, 1}));
         r.powers.push_back(1);
         ctl::impulse_from_residues(r, vec({0, 1}));
       }},
      {"impulse_from_residues_power_zero", K::Value, {"impulse_from_residues", "power"},
       [] {
         ctl::Residue r = ctl::residue(vec({1}), vec({1, 1}));
         r.powers[0] = 0;
         ctl::impulse_from_residues(r, vec({0, 1}));
       }},
      {"tf2ss_improper", K::Value, {"tf2ss", "proper"}, [=] { ctl::tf2ss(improper); }},
      {"tf2ss_zero_den", K::Value, {"tf2ss", "G.den"}, [=] { ctl::tf2ss(zero_den); }},
      {"ss2tf_input_range", K::Dimension, {"ss2tf", "input"}, [=] { ctl::ss2tf(sys, 1, 0); }},
      {"ss2tf_output_range", K::Dimension, {"ss2tf", "output"}, [=] { ctl::ss2tf(sys, 0, -1); }},
      {"ss2tf_nan", K::Value, {"ss2tf", "A"}, [=] { ctl::ss2tf(nan_model); }},
      {"ss2tf_mismatched", K::Dimension, {"ss2tf", "sys.B"}, [=] { ctl::ss2tf(mismatched); }},
      // analysis.hpp
      {"pole_nan", K::Value, {"pole", "A"}, [=] { ctl::pole(nan_model); }},
      {"pole_not_square", K::Dimension, {"pole", "A"},
       [=] { ctl::pole(ctl::StateSpace{rect, B, C, D}); }},
      {"pole_tf_zero_den", K::Value, {"pole", "G.den"}, [=] { ctl::pole(zero_den); }},
      {"pole_tf_empty_den", K::Dimension, {"pole", "G.den"}, [=] { ctl::pole(empty_den); }},
      {"zero_nan", K::Value, {"zero", "A"}, [=] { ctl::zero(nan_model); }},
      {"zero_mismatched", K::Dimension, {"zero", "sys.B"}, [=] { ctl::zero(mismatched); }},
      {"zero_tf_nan", K::Value, {"zero", "G.num"}, [=] { ctl::zero(nan_num); }},
      {"is_stable_tf_zero_den", K::Value, {"is_stable", "G.den"}, [=] { ctl::is_stable(zero_den); }},
      {"is_stable_nan", K::Value, {"is_stable", "A"}, [=] { ctl::is_stable(nan_model); }},
      {"ctrb_not_square", K::Dimension, {"ctrb", "A", "square"}, [=] { ctl::ctrb(rect, B); }},
      {"ctrb_B_rows", K::Dimension, {"ctrb", "B"}, [=] { ctl::ctrb(A, mat(3, 1, {1, 1, 1})); }},
      {"ctrb_B_no_columns", K::Dimension, {"ctrb", "B"}, [=] { ctl::ctrb(A, Eigen::MatrixXd(2, 0)); }},
      {"ctrb_nan", K::Value, {"ctrb", "A"}, [=] { ctl::ctrb(nanA, B); }},
      {"obsv_C_cols", K::Dimension, {"obsv", "C"}, [=] { ctl::obsv(A, mat(1, 3, {1, 0, 0})); }},
      {"obsv_C_no_rows", K::Dimension, {"obsv", "C"}, [=] { ctl::obsv(A, Eigen::MatrixXd(0, 2)); }},
      {"controllability_staircase_inf", K::Value, {"controllability_staircase", "B"},
       [=] { ctl::controllability_staircase(A, mat(2, 1, {inf(), 0})); }},
      {"is_controllable_B_rows", K::Dimension, {"is_controllable", "B"},
       [=] { ctl::is_controllable(A, mat(1, 1, {1})); }},
      {"is_observable_nan", K::Value, {"is_observable", "C"}, [=] { ctl::is_observable(A, mat(1, 2, {nan(), 0})); }},
      {"controllable_rank_not_square", K::Dimension, {"controllable_rank", "A"}, [=] { ctl::controllable_rank(rect, B); }},
      {"observable_rank_C_cols", K::Dimension, {"observable_rank", "C"}, [=] { ctl::observable_rank(A, B); }},
      {"is_stabilizable_nan", K::Value, {"is_stabilizable", "A"}, [=] { ctl::is_stabilizable(nanA, B); }},
      {"is_detectable_C_cols", K::Dimension, {"is_detectable", "C"}, [=] { ctl::is_detectable(A, B); }},
      {"is_stabilizable_sys_nan", K::Value, {"is_stabilizable", "sys.A"}, [=] { ctl::is_stabilizable(nan_model); }},
      {"is_detectable_sys_nan", K::Value, {"is_detectable", "sys.A"}, [=] { ctl::is_detectable(nan_model); }},
  };
}

}  // namespace badinput
