// Bad inputs of placement.hpp, riccati.hpp, regulator.hpp, kalman.hpp, observer.hpp and servo.hpp.
#include <ctl/ctl.hpp>

#include "badinput_case.hpp"

namespace badinput {

std::vector<Case> design_cases() {
  using K = Kind;
  const Eigen::MatrixXd A = mat(2, 2, {0, 1, -2, -3}), B = mat(2, 1, {0, 1}), C = mat(1, 2, {1, 0}),
                        D = Eigen::MatrixXd::Zero(1, 1), I2 = Eigen::MatrixXd::Identity(2, 2), R1 = mat(1, 1, {1});
  const Eigen::MatrixXd nanA = mat(2, 2, {0, nan(), -2, -3}), rect = Eigen::MatrixXd::Ones(2, 3);
  // Unstable mode 1 that the input does not reach (not stabilizable) and that the output does
  // not see (not detectable).
  const Eigen::MatrixXd Au = mat(2, 2, {1, 0, 0, -1}), bu = mat(2, 1, {0, 1}), cu = mat(1, 2, {0, 1});
  const Eigen::VectorXcd p2 = cvec({-1, -2}), unpaired = cvec({{-1, 1}, {-2, 0}});
  const ctl::StateSpace plant = ctl::ss(A, B, C, D);
  const Eigen::MatrixXd indefinite = mat(2, 2, {1, 0, 0, -1}), nonsym = mat(2, 2, {1, 2, 0, 1});
  auto kalman_options = [](auto set) {
    ctl::KalmanSimulationOptions o;
    o.steps = 50;
    o.burn_in = 10;
    set(o);
    return o;
  };
  const ctl::StateSpace dplant = ctl::ss(mat(2, 2, {0.9, 0.1, 0, 0.8}), B, C, D, 0.1);
  const Eigen::MatrixXd A3 = mat(3, 3, {0, 1, 0, 0, 0, 1, -1, -3, -3}), B3 = mat(3, 1, {0, 0, 1}),
                        C3 = mat(1, 3, {1, 0, 0});
  const Eigen::VectorXd integrator = vec({1, 0});
  return {
      // placement.hpp
      {"acker_not_square", K::Dimension, {"acker", "A", "square"}, [=] { ctl::acker(rect, B, p2); }},
      {"acker_two_inputs", K::Dimension, {"acker", "b"}, [=] { ctl::acker(A, I2, p2); }},
      {"acker_poles_length", K::Dimension, {"acker", "poles"}, [=] { ctl::acker(A, B, cvec({-1})); }},
      {"acker_unpaired_complex", K::Value, {"acker", "poles", "conjugat"}, [=] { ctl::acker(A, B, unpaired); }},
      {"acker_nan_pole", K::Value, {"acker", "poles"}, [=] { ctl::acker(A, B, cvec({nan(), -1})); }},
      {"acker_nan_A", K::Value, {"acker", "A"}, [=] { ctl::acker(nanA, B, p2); }},
      {"acker_uncontrollable", K::Structure, {"acker", "not controllable"}, [=] { ctl::acker(Au, bu, p2); }},
      {"place_B_rows", K::Dimension, {"place", "B"}, [=] { ctl::place(A, mat(3, 1, {0, 0, 1}), p2); }},
      {"place_poles_length", K::Dimension, {"place", "poles"}, [=] { ctl::place(A, B, cvec({-1, -2, -3})); }},
      {"place_unpaired_complex", K::Value, {"place", "poles", "conjugat"}, [=] { ctl::place(A, I2, unpaired); }},
      {"place_uncontrollable", K::Structure, {"place", "not controllable"}, [=] { ctl::place(Au, bu, p2); }},
      {"place_inf_B", K::Value, {"place", "B"}, [=] { ctl::place(A, mat(2, 1, {inf(), 1}), p2); }},
      {"place_report_unpaired", K::Value, {"place_checked", "poles"}, [=] { ctl::place_checked(A, B, unpaired); }},
      {"placement_errors_K_size", K::Dimension, {"placement_errors", "K"},
       [=] { ctl::placement_errors(A, B, mat(1, 3, {1, 1, 1}), p2); }},
      {"placement_errors_K_nan", K::Value, {"placement_errors", "K"},
       [=] { ctl::placement_errors(A, B, mat(1, 2, {nan(), 1}), p2); }},
      // riccati.hpp
      {"care_Q_not_symmetric", K::Value, {"care", "Q", "symmetric"}, [=] { ctl::care(A, B, nonsym, R1); }},
      {"care_R_indefinite", K::Value, {"care", "R", "positive definite"}, [=] { ctl::care(A, B, I2, mat(1, 1, {-1})); }},
      {"care_R_size", K::Dimension, {"care", "R"}, [=] { ctl::care(A, B, I2, I2); }},
      {"care_Q_size", K::Dimension, {"care", "Q"}, [=] { ctl::care(A, B, R1, R1); }},
      {"care_nan_A", K::Value, {"care", "A"}, [=] { ctl::care(nanA, B, I2, R1); }},
      {"care_not_stabilizable", K::Structure, {"care", "stabilizable"}, [=] { ctl::care(Au, bu, I2, R1); }},
      {"care_hamiltonian_on_axis", K::Structure, {"care", "imaginary axis"},
       [] { ctl::care(mat(2, 2, {0, 1, -1, 0}), mat(2, 1, {0, 1}), Eigen::MatrixXd::Zero(2, 2), mat(1, 1, {1})); }},
      {"care_cross_term_indefinite", K::Value, {"care", "N"},
       [=] { ctl::care(A, B, I2, R1, mat(2, 1, {5, 5})); }},
      {"care_report_Q_not_symmetric", K::Value, {"care_checked", "Q"}, [=] { ctl::care_checked(A, B, nonsym, R1); }},
      {"care_residual_X_size", K::Dimension, {"care_residual", "X"}, [=] { ctl::care_residual(A, B, I2, R1, R1); }},
      {"care_residual_R_indefinite", K::Value, {"care_residual", "R"},
       [=] { ctl::care_residual(A, B, I2, mat(1, 1, {0}), I2); }},
      {"dare_R_indefinite", K::Value, {"dare", "R"}, [=] { ctl::dare(A, B, I2, mat(1, 1, {-1})); }},
      {"dare_Q_not_symmetric", K::Value, {"dare", "Q"}, [=] { ctl::dare(A, B, nonsym, R1); }},
      {"dare_not_stabilizable", K::Structure, {"dare", "stabilizable"},
       [=] { ctl::dare(mat(2, 2, {2, 0, 0, 0.5}), bu, I2, R1); }},
      {"dare_B_rows", K::Dimension, {"dare", "B"}, [=] { ctl::dare(A, R1, I2, R1); }},
      {"dare_report_nan_Q", K::Value, {"dare_checked", "Q"}, [=] { ctl::dare_checked(A, B, nanA, R1); }},
      {"lyap_not_square", K::Dimension, {"lyap", "A"}, [=] { ctl::lyap(rect, I2); }},
      {"lyap_Q_size", K::Dimension, {"lyap", "Q"}, [=] { ctl::lyap(A, R1); }},
      {"lyap_singular_operator", K::Structure, {"lyap", "unique"}, [=] { ctl::lyap(mat(2, 2, {0, 1, -1, 0}), I2); }},
      {"lyap_nan_Q", K::Value, {"lyap", "Q"}, [=] { ctl::lyap(A, nanA); }},
      {"sylvester_C_size", K::Dimension, {"sylvester", "C"}, [=] { ctl::sylvester(A, A, R1); }},
      {"sylvester_singular_operator", K::Structure, {"sylvester", "unique"}, [=] { ctl::sylvester(I2, -I2, I2); }},
      {"dlyap_singular_operator", K::Structure, {"dlyap", "unique"}, [=] { ctl::dlyap(I2, I2); }},
      {"dlyap_inf_A", K::Value, {"dlyap", "A"}, [=] { ctl::dlyap(mat(2, 2, {inf(), 0, 0, 0.5}), I2); }},
      {"gram_unstable", K::Structure, {"gram", "stable"}, [=] { ctl::gram(ctl::ss(Au, bu, cu, D), 'c'); }},
      {"gram_type", K::Value, {"gram", "type"}, [=] { ctl::gram(plant, 'x'); }},
      {"gram_BC_rows", K::Dimension, {"gram", "B"}, [=] { ctl::gram(A, R1, ctl::GramType::Controllability); }},
      // regulator.hpp
      {"lqr_Q_indefinite", K::Value, {"lqr", "Q"}, [=] { ctl::lqr(A, B, indefinite, R1); }},
      {"lqr_R_indefinite", K::Value, {"lqr", "R"}, [=] { ctl::lqr(A, B, I2, mat(1, 1, {-2})); }},
      {"lqr_not_stabilizable", K::Structure, {"lqr", "stabilizable"}, [=] { ctl::lqr(Au, bu, I2, R1); }},
      {"lqr_B_rows", K::Dimension, {"lqr", "B"}, [=] { ctl::lqr(A, R1, I2, R1); }},
      {"lqr_nan_R", K::Value, {"lqr", "R"}, [=] { ctl::lqr(A, B, I2, mat(1, 1, {nan()})); }},
      {"lqr_cross_term_size", K::Dimension, {"lqr", "N"}, [=] { ctl::lqr(A, B, I2, R1, I2); }},
      {"lqr_sys_Q_size", K::Dimension, {"lqr", "Q"}, [=] { ctl::lqr(plant, R1, R1); }},
      {"dlqr_R_indefinite", K::Value, {"dlqr", "R"}, [=] { ctl::dlqr(A, B, I2, mat(1, 1, {-1})); }},
      {"dlqr_sys_continuous", K::Value, {"dlqr", "sys", "discrete"}, [=] { ctl::dlqr(plant, I2, R1); }},
      {"dlqr_sys_R_indefinite", K::Value, {"dlqr", "R"}, [=] { ctl::dlqr(dplant, I2, mat(1, 1, {-1})); }},
      {"dlqr_not_stabilizable", K::Structure, {"dlqr", "stabilizable"},
       [=] { ctl::dlqr(mat(2, 2, {2, 0, 0, 0.5}), bu, I2, R1); }},
      {"lqe_R_indefinite", K::Value, {"lqe", "R"}, [=] { ctl::lqe(A, I2, C, I2, mat(1, 1, {-1})); }},
      {"lqe_not_detectable", K::Structure, {"lqe", "detectab"}, [=] { ctl::lqe(Au, I2, cu, I2, R1); }},
      {"lqe_G_rows", K::Dimension, {"lqe", "G"}, [=] { ctl::lqe(A, R1, C, R1, R1); }},
      {"lqe_Q_not_symmetric", K::Value, {"lqe", "Q"}, [=] { ctl::lqe(A, I2, C, nonsym, R1); }},
      {"dlqe_not_detectable", K::Structure, {"dlqe", "detectab"},
       [=] { ctl::dlqe(mat(2, 2, {2, 0, 0, 0.5}), I2, cu, I2, R1); }},
      {"dlqe_Q_size", K::Dimension, {"dlqe", "Q"}, [=] { ctl::dlqe(A, I2, C, R1, R1); }},
      // kalman.hpp
      {"simulate_kalman_continuous_plant", K::Value, {"simulate_kalman", "Ts"},
       [=] { ctl::simulate_kalman(plant, I2, I2, R1, kalman_options([](auto&) {})); }},
      {"simulate_kalman_zero_steps", K::Value, {"simulate_kalman", "steps"},
       [=] { ctl::simulate_kalman(dplant, I2, I2, R1, kalman_options([](auto& o) { o.steps = 0; })); }},
      {"simulate_kalman_burn_in", K::Value, {"simulate_kalman", "burn_in"},
       [=] { ctl::simulate_kalman(dplant, I2, I2, R1, kalman_options([](auto& o) { o.burn_in = 50; })); }},
      {"simulate_kalman_Q_indefinite", K::Value, {"simulate_kalman", "Q"},
       [=] { ctl::simulate_kalman(dplant, I2, indefinite, R1, kalman_options([](auto&) {})); }},
      {"simulate_kalman_G_size", K::Dimension, {"simulate_kalman", "G"},
       [=] { ctl::simulate_kalman(dplant, R1, I2, R1, kalman_options([](auto&) {})); }},
      {"simulate_kalman_x0_size", K::Dimension, {"simulate_kalman", "x0"},
       [=] { ctl::simulate_kalman(dplant, I2, I2, R1, kalman_options([](auto& o) { o.x0 = vec({1}); })); }},
      {"simulate_kalman_u_size", K::Dimension, {"simulate_kalman", "u"},
       [=] { ctl::simulate_kalman(dplant, I2, I2, R1, kalman_options([](auto& o) { o.u = Eigen::MatrixXd::Ones(1, 3); })); }},
      // observer.hpp
      {"observer_gain_unobservable", K::Structure, {"observer_gain", "not observable"},
       [=] { ctl::observer_gain(Au, cu, p2); }},
      {"observer_gain_poles_length", K::Dimension, {"observer_gain", "poles"}, [=] { ctl::observer_gain(A, C, cvec({-1})); }},
      {"observer_gain_C_cols", K::Dimension, {"observer_gain", "C"}, [=] { ctl::observer_gain(A, R1, p2); }},
      {"observer_gain_acker_two_outputs", K::Dimension, {"observer_gain_acker", "c"},
       [=] { ctl::observer_gain_acker(A, I2, p2); }},
      {"observer_gain_acker_unobservable", K::Structure, {"observer_gain_acker", "not observable"},
       [=] { ctl::observer_gain_acker(Au, cu, p2); }},
      {"full_order_observer_L_size", K::Dimension, {"full_order_observer", "L"},
       [=] { ctl::full_order_observer(plant, I2); }},
      {"full_order_observer_L_nan", K::Value, {"full_order_observer", "L"},
       [=] { ctl::full_order_observer(plant, mat(2, 1, {nan(), 1})); }},
      {"minimal_observer_p_equals_n", K::Dimension, {"minimal_observer", "C"},
       [=] { ctl::minimal_observer(A, B, I2, Eigen::VectorXcd()); }},
      {"minimal_observer_C_rank_deficient", K::Value, {"minimal_observer", "C", "rank"},
       [=] { ctl::minimal_observer(A3, B3, mat(2, 3, {1, 0, 0, 2, 0, 0}), cvec({-4})); }},
      {"minimal_observer_unobservable", K::Structure, {"minimal_observer", "not observable"},
       [=] { ctl::minimal_observer(Au, bu, cu, cvec({-3})); }},
      {"minimal_observer_poles_length", K::Dimension, {"minimal_observer", "poles"},
       [=] { ctl::minimal_observer(A3, B3, C3, cvec({-4})); }},
      {"minimal_observer_T_unstable", K::Value, {"minimal_observer", "T"},
       [=] { ctl::minimal_observer(A3, B3, C3, mat(2, 2, {1, 0, 0, -5}), mat(2, 1, {1, 1})); }},
      {"minimal_observer_T_size", K::Dimension, {"minimal_observer", "T"},
       [=] { ctl::minimal_observer(A3, B3, C3, mat(1, 1, {-1}), mat(1, 1, {1})); }},
      {"observer_regulator_K_size", K::Dimension, {"observer_regulator", "K"},
       [=] { ctl::observer_regulator(plant, R1, mat(2, 1, {1, 1})); }},
      {"observer_regulator_L_size", K::Dimension, {"observer_regulator", "L"},
       [=] { ctl::observer_regulator(plant, mat(1, 2, {1, 1}), R1); }},
      // servo.hpp
      {"system_type_discrete", K::Value, {"system_type", "continuous"},
       [] { ctl::system_type(ctl::tf(vec({1}), vec({1, -1}), 0.1)); }},
      {"system_type_zero_den", K::Value, {"system_type", "loop.den"},
       [] { ctl::system_type(ctl::TransferFunction{vec({1}), vec({0}), 0.0}); }},
      {"steady_state_error_unstable", K::Structure, {"steady_state_error", "stable"},
       [=] { ctl::steady_state_error(ctl::tf(vec({-2}), vec({1, 1})), vec({1}), integrator); }},
      {"steady_state_error_improper_reference", K::Value, {"steady_state_error", "reference"},
       [=] { ctl::steady_state_error(ctl::tf(vec({1}), vec({1, 1})), vec({1, 0, 0}), integrator); }},
      {"servo_augment_constant_reference", K::Value, {"servo_augment", "reference_den"},
       [=] { ctl::servo_augment(plant, vec({1})); }},
      {"servo_augment_discrete_plant", K::Value, {"servo_augment", "Ts"}, [=] { ctl::servo_augment(dplant, integrator); }},
      {"servo_augment_more_outputs", K::Structure, {"servo_augment", "inputs"},
       [=] { ctl::servo_augment(ctl::ss(A, B, I2, Eigen::MatrixXd::Zero(2, 1)), integrator); }},
      {"servo_augment_zero_at_reference", K::Structure, {"servo_augment", "zero"},
       [=] { ctl::servo_augment(ctl::ss(A, B, mat(1, 2, {0, 1}), D), integrator); }},
      {"servo_place_poles_length", K::Dimension, {"servo_place", "poles"},
       [=] { ctl::servo_place(plant, integrator, p2); }},
      {"servo_lqr_Q_size", K::Dimension, {"servo_lqr", "Q"}, [=] { ctl::servo_lqr(plant, integrator, I2, R1); }},
      {"servo_lqr_R_indefinite", K::Value, {"servo_lqr", "R"},
       [=] { ctl::servo_lqr(plant, integrator, Eigen::MatrixXd::Identity(3, 3), mat(1, 1, {-1})); }},
  };
}

}  // namespace badinput
