// Bad inputs of response.hpp, frequency.hpp, ode.hpp and lyapunov_function.hpp.
#include <ctl/ctl.hpp>

#include <cmath>

#include "badinput_case.hpp"

namespace badinput {

std::vector<Case> response_cases() {
  using K = Kind;
  const Eigen::MatrixXd A = mat(2, 2, {0, 1, -2, -3}), B = mat(2, 1, {0, 1}), C = mat(1, 2, {1, 0}),
                        D = Eigen::MatrixXd::Zero(1, 1);
  const ctl::StateSpace sys = ctl::ss(A, B, C, D);
  const ctl::StateSpace discrete = ctl::ss(A, B, C, D, 0.1);
  const ctl::StateSpace mismatched{A, mat(3, 1, {0, 0, 1}), C, D};
  const ctl::TransferFunction G = ctl::tf(vec({1}), vec({1, 3, 2}));
  const ctl::TransferFunction improper = ctl::tf(vec({1, 0, 0}), vec({1, 1}));
  const ctl::TransferFunction zero_den{vec({1}), vec({0}), 0.0};
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(11, 0.0, 1.0);
  const Eigen::VectorXd t_back = Eigen::VectorXd::LinSpaced(11, 1.0, 0.0);
  const Eigen::VectorXd t_uneven = vec({0, 0.1, 0.3, 0.4});
  const Eigen::MatrixXd u = Eigen::MatrixXd::Ones(11, 1);
  const ctl::OdeRhs decay = [](double, const Eigen::VectorXd& x) { Eigen::VectorXd d = -x; return d; };
  const ctl::OdeRhs blow_up = [](double, const Eigen::VectorXd& x) { Eigen::VectorXd d = x.cwiseProduct(x); return d; };
  const Eigen::VectorXd x0 = vec({1});
  auto opts = [](auto set) {
    ctl::OdeOptions o;
    set(o);
    return o;
  };
  const ctl::Trajectory traj = ctl::rk4(decay, x0, 0.0, 1.0, 10);
  const auto V = [](const auto& x) { return x[0] * x[0]; };
  return {
      // response.hpp
      {"c2d_negative_Ts", K::Value, {"c2d", "Ts"}, [=] { ctl::c2d(sys, -0.1); }},
      {"c2d_zero_Ts", K::Value, {"c2d", "Ts"}, [=] { ctl::c2d(sys, 0.0); }},
      {"c2d_nan_Ts", K::Value, {"c2d", "Ts"}, [=] { ctl::c2d(sys, nan()); }},
      {"c2d_discrete_sys", K::Value, {"c2d", "continuous"}, [=] { ctl::c2d(discrete, 0.1); }},
      {"c2d_mismatched", K::Dimension, {"c2d", "sys.B"}, [=] { ctl::c2d(mismatched, 0.1); }},
      {"default_time_vector_mismatched", K::Dimension, {"default_time_vector", "sys.B"},
       [=] { ctl::default_time_vector(mismatched); }},
      {"initial_x0_size", K::Dimension, {"initial", "x0"}, [=] { ctl::initial(sys, vec({1, 2, 3}), t); }},
      {"initial_t_decreasing", K::Value, {"initial", "t"}, [=] { ctl::initial(sys, vec({1, 0}), t_back); }},
      {"initial_x0_nan", K::Value, {"initial", "x0"}, [=] { ctl::initial(sys, vec({nan(), 0}), t); }},
      {"step_t_not_uniform", K::Value, {"step", "t", "uniform"}, [=] { ctl::step(sys, t_uneven); }},
      {"step_t_one_sample", K::Dimension, {"step", "t"}, [=] { ctl::step(sys, vec({0})); }},
      {"step_t_nan", K::Value, {"step", "t"}, [=] { ctl::step(sys, vec({0, nan(), 0.2})); }},
      {"step_input_range", K::Dimension, {"step", "input"}, [=] { ctl::step(sys, t, 1); }},
      {"step_discrete_t_not_Ts", K::Value, {"step", "t", "sample time"}, [=] { ctl::step(discrete, t * 0.5); }},
      {"step_discrete_t_offset", K::Value, {"step", "t", "multiple"},
       [=] { ctl::step(discrete, Eigen::VectorXd(t.array() + 0.05)); }},
      {"impulse_discrete_t_not_Ts", K::Value, {"impulse", "t", "sample time"}, [=] { ctl::impulse(discrete, t * 2.0); }},
      {"initial_discrete_t_not_Ts", K::Value, {"initial", "t", "sample time"},
       [=] { ctl::initial(discrete, vec({1, 0}), t * 0.3); }},
      {"lsim_discrete_foh", K::Value, {"lsim", "hold", "ZOH"}, [=] { ctl::lsim(discrete, u, t, {}, ctl::Hold::FOH); }},
      {"stepinfo_discrete_unstable", K::Structure, {"stepinfo", "stable"},
       [] { ctl::stepinfo(ctl::tf(vec({1}), vec({1, -1.5}), 0.1)); }},
      // discretization.hpp
      {"c2d_method_zero_Ts", K::Value, {"c2d", "Ts"}, [=] { ctl::c2d(sys, 0.0, ctl::C2dMethod::Tustin); }},
      {"c2d_method_discrete_sys", K::Value, {"c2d", "continuous"},
       [=] { ctl::c2d(discrete, 0.1, ctl::C2dMethod::Tustin); }},
      {"c2d_method_mismatched", K::Dimension, {"c2d", "sys.B"}, [=] { ctl::c2d(mismatched, 0.1, ctl::C2dMethod::Tustin); }},
      {"c2d_prewarp_beyond_nyquist", K::Value, {"c2d", "options.prewarp"},
       [=] { ctl::c2d(sys, 0.1, ctl::C2dMethod::Tustin, ctl::C2dOptions{40.0}); }},
      {"c2d_prewarp_negative", K::Value, {"c2d", "options.prewarp"},
       [=] { ctl::c2d(sys, 0.1, ctl::C2dMethod::Tustin, ctl::C2dOptions{-1.0}); }},
      {"c2d_prewarp_not_tustin", K::Value, {"c2d", "options.prewarp", "Tustin"},
       [=] { ctl::c2d(sys, 0.1, ctl::C2dMethod::ZOH, ctl::C2dOptions{1.0}); }},
      {"c2d_tustin_pole_at_2_over_T", K::Value, {"c2d", "singular"},
       [] { ctl::c2d(ctl::ss(mat(1, 1, {20}), mat(1, 1, {1}), mat(1, 1, {1}), mat(1, 1, {0})), 0.1, ctl::C2dMethod::Tustin); }},
      {"c2d_impulse_with_D", K::Value, {"c2d", "D = 0"},
       [=] { ctl::c2d(ctl::ss(A, B, C, mat(1, 1, {1})), 0.1, ctl::C2dMethod::Impulse); }},
      {"c2d_matched_mimo", K::Dimension, {"c2d", "single-input"},
       [=] { ctl::c2d(ctl::ss(A, mat(2, 2, {0, 1, 1, 0}), C, mat(1, 2, {0, 0})), 0.1, ctl::C2dMethod::Matched); }},
      {"c2d_tf_improper", K::Value, {"c2d", "proper"}, [=] { ctl::c2d(improper, 0.1, ctl::C2dMethod::Tustin); }},
      {"c2d_tf_discrete", K::Value, {"c2d", "G", "continuous"},
       [=] { ctl::c2d(ctl::tf(vec({1}), vec({1, 0.5}), 0.1), 0.1, ctl::C2dMethod::Matched); }},
      {"c2d_tf_zero_den", K::Value, {"c2d", "G.den"}, [=] { ctl::c2d(zero_den, 0.1, ctl::C2dMethod::Matched); }},
      {"d2c_continuous_sys", K::Value, {"d2c", "discrete"}, [=] { ctl::d2c(sys); }},
      {"d2c_mismatched", K::Dimension, {"d2c", "sys.B"},
       [=] { ctl::d2c(ctl::StateSpace{A, mat(3, 1, {0, 0, 1}), C, D, 0.1}); }},
      {"d2c_negative_real_eigenvalue", K::Value, {"d2c", "sys.A", "negative real axis"},
       [] { ctl::d2c(ctl::ss(mat(1, 1, {-0.5}), mat(1, 1, {1}), mat(1, 1, {1}), mat(1, 1, {0}), 0.1)); }},
      {"d2c_tustin_eigenvalue_minus_one", K::Value, {"d2c", "Ad + I", "singular"},
       [] {
         ctl::d2c(ctl::ss(mat(1, 1, {-1}), mat(1, 1, {1}), mat(1, 1, {1}), mat(1, 1, {0}), 0.1), ctl::C2dMethod::Tustin);
       }},
      {"d2c_impulse_not_invariant", K::Value, {"d2c", "impulse invariant", "D"},
       [] {
         ctl::d2c(ctl::ss(mat(1, 1, {0.5}), mat(1, 1, {1}), mat(1, 1, {1}), mat(1, 1, {7}), 0.1), ctl::C2dMethod::Impulse);
       }},
      {"d2c_prewarp_beyond_nyquist", K::Value, {"d2c", "options.prewarp"},
       [=] { ctl::d2c(discrete, ctl::C2dMethod::Tustin, ctl::C2dOptions{100.0}); }},
      {"d2c_tf_continuous", K::Value, {"d2c", "G", "discrete"}, [=] { ctl::d2c(G, ctl::C2dMethod::Matched); }},
      {"d2c_tf_matched_negative_pole", K::Value, {"d2c", "root", "negative real axis"},
       [] { ctl::d2c(ctl::tf(vec({1}), vec({1, 0.5}), 0.1), ctl::C2dMethod::Matched); }},
      {"d2c_tf_improper", K::Value, {"d2c", "proper"},
       [] { ctl::d2c(ctl::tf(vec({1, 0, 0}), vec({1, 0.5}), 0.1)); }},
      {"step_tf_improper", K::Value, {"step", "proper"}, [=] { ctl::step(improper, t); }},
      {"step_tf_zero_den", K::Value, {"step", "G.den"}, [=] { ctl::step(zero_den, t); }},
      {"impulse_input_range", K::Dimension, {"impulse", "input"}, [=] { ctl::impulse(sys, t, -1); }},
      {"impulse_t_decreasing", K::Value, {"impulse", "t"}, [=] { ctl::impulse(sys, t_back); }},
      {"impulse_tf_improper", K::Value, {"impulse", "proper"}, [=] { ctl::impulse(improper, t); }},
      {"lsim_u_rows", K::Dimension, {"lsim", "u"}, [=] { ctl::lsim(sys, Eigen::MatrixXd::Ones(5, 1), t); }},
      {"lsim_u_cols", K::Dimension, {"lsim", "u"}, [=] { ctl::lsim(sys, Eigen::MatrixXd::Ones(11, 2), t); }},
      {"lsim_u_nan", K::Value, {"lsim", "u"},
       [=] {
         Eigen::MatrixXd v = u;
         v(3, 0) = nan();
         ctl::lsim(sys, v, t);
       }},
      {"lsim_x0_size", K::Dimension, {"lsim", "x0"}, [=] { ctl::lsim(sys, u, t, vec({1})); }},
      {"lsim_t_not_uniform", K::Value, {"lsim", "t"}, [=] { ctl::lsim(sys, Eigen::MatrixXd::Ones(4, 1), t_uneven); }},
      {"lsim_tf_u_size", K::Dimension, {"lsim", "u"}, [=] { ctl::lsim(G, Eigen::VectorXd::Ones(3), t); }},
      {"lsim_tf_improper", K::Value, {"lsim", "proper"}, [=] { ctl::lsim(improper, Eigen::VectorXd::Ones(11), t); }},
      {"stepinfo_yfinal_zero", K::Value, {"stepinfo", "yfinal"}, [=] { ctl::stepinfo(t, t, 0.0); }},
      {"stepinfo_yfinal_nan", K::Value, {"stepinfo", "yfinal"}, [=] { ctl::stepinfo(t, t, nan()); }},
      {"stepinfo_sizes", K::Dimension, {"stepinfo", "y"}, [=] { ctl::stepinfo(vec({1, 2}), t, 1.0); }},
      {"stepinfo_one_sample", K::Dimension, {"stepinfo", "t"}, [=] { ctl::stepinfo(vec({1}), vec({0}), 1.0); }},
      {"stepinfo_t_decreasing", K::Value, {"stepinfo", "t"}, [=] { ctl::stepinfo(t, t_back, 1.0); }},
      {"stepinfo_y_nan", K::Value, {"stepinfo", "y"}, [=] { ctl::stepinfo(vec({0, nan(), 1}), vec({0, 1, 2}), 1.0); }},
      {"stepinfo_tf_unstable", K::Structure, {"stepinfo", "stable"},
       [] { ctl::stepinfo(ctl::tf(vec({1}), vec({1, -1}))); }},
      {"stepinfo_tf_improper", K::Value, {"stepinfo", "proper"}, [=] { ctl::stepinfo(improper); }},
      {"stepinfo_tf_zero_dcgain", K::Value, {"stepinfo", "dcgain"},
       [] { ctl::stepinfo(ctl::tf(vec({1, 0}), vec({1, 2, 1}))); }},
      // frequency.hpp
      {"freqresp_w_nan", K::Value, {"freqresp", "w"}, [=] { ctl::freqresp(G, vec({1, nan()})); }},
      {"freqresp_zero_den", K::Value, {"freqresp", "G.den"}, [=] { ctl::freqresp(zero_den, vec({1})); }},
      {"bode_negative_w", K::Value, {"bode", "w"}, [=] { ctl::bode(G, vec({-1, 1})); }},
      {"bode_discrete_above_nyquist", K::Value, {"bode", "w"},
       [] { ctl::bode(ctl::tf(vec({1}), vec({1, -0.5}), 0.1), vec({1, 100})); }},
      {"bode_zero_den", K::Value, {"bode", "G.den"}, [=] { ctl::bode(zero_den); }},
      {"logspace_n_zero", K::Value, {"logspace", "n"}, [] { ctl::logspace(0, 1, 0); }},
      {"logspace_nan", K::Value, {"logspace", "lo"}, [] { ctl::logspace(nan(), 1, 10); }},
      {"allmargin_improper", K::Value, {"allmargin", "proper"}, [=] { ctl::allmargin(improper); }},
      {"margin_improper", K::Value, {"margin", "proper"}, [=] { ctl::margin(improper); }},
      {"margin_zero_den", K::Value, {"margin", "L.den"}, [=] { ctl::margin(zero_den); }},
      // ode.hpp
      {"rk4_zero_steps", K::Value, {"rk4", "steps"}, [=] { ctl::rk4(decay, x0, 0, 1, 0); }},
      {"rk4_step_zero_h", K::Value, {"rk4_step", "h"}, [=] { ctl::rk4_step(decay, 0, x0, 0); }},
      {"rk4_step_empty_x", K::Dimension, {"rk4_step", "x"}, [=] { ctl::rk4_step(decay, 0, Eigen::VectorXd(), 0.1); }},
      {"time_grid_not_a_multiple", K::Value, {"time_grid", "t_end", "dt"}, [=] { ctl::time_grid(1.0, 0.3); }},
      {"time_grid_nan_dt", K::Value, {"time_grid", "dt"}, [=] { ctl::time_grid(1.0, nan()); }},
      {"rk4_t1_before_t0", K::Value, {"rk4", "t1"}, [=] { ctl::rk4(decay, x0, 1, 0, 10); }},
      {"rk4_nan_time", K::Value, {"rk4", "t0"}, [=] { ctl::rk4(decay, x0, nan(), 1, 10); }},
      {"rk4_empty_f", K::Value, {"rk4", "f"}, [=] { ctl::rk4(ctl::OdeRhs(), x0, 0, 1, 10); }},
      {"rk4_empty_x0", K::Dimension, {"rk4", "x0"}, [=] { ctl::rk4(decay, Eigen::VectorXd(), 0, 1, 10); }},
      {"rk4_nan_x0", K::Value, {"rk4", "x0"}, [=] { ctl::rk4(decay, vec({nan()}), 0, 1, 10); }},
      {"rk4_f_wrong_size", K::Value, {"rk4", "f(t, x)"},
       [=] { ctl::rk4([](double, const Eigen::VectorXd&) { return Eigen::VectorXd(Eigen::VectorXd::Ones(2)); }, x0, 0, 1, 10); }},
      {"rk4_f_nan", K::Value, {"rk4", "f(t, x)"},
       [=] { ctl::rk4([](double, const Eigen::VectorXd&) { return Eigen::VectorXd(Eigen::VectorXd::Constant(1, nan())); }, x0, 0, 1, 10); }},
      {"dopri45_negative_rtol", K::Value, {"dopri45", "rtol"},
       [=] { ctl::dopri45(decay, x0, 0, 1, opts([](ctl::OdeOptions& o) { o.rtol = -1e-6; })); }},
      {"dopri45_zero_tolerances", K::Value, {"dopri45", "atol"},
       [=] { ctl::dopri45(decay, x0, 0, 1, opts([](ctl::OdeOptions& o) { o.rtol = 0; o.atol = 0; })); }},
      {"dopri45_nan_atol", K::Value, {"dopri45", "atol"},
       [=] { ctl::dopri45(decay, x0, 0, 1, opts([](ctl::OdeOptions& o) { o.atol = nan(); })); }},
      {"dopri45_negative_h0", K::Value, {"dopri45", "h0"},
       [=] { ctl::dopri45(decay, x0, 0, 1, opts([](ctl::OdeOptions& o) { o.h0 = -0.1; })); }},
      {"dopri45_negative_hmax", K::Value, {"dopri45", "hmax"},
       [=] { ctl::dopri45(decay, x0, 0, 1, opts([](ctl::OdeOptions& o) { o.hmax = -1; })); }},
      {"dopri45_max_steps_zero", K::Value, {"dopri45", "max_steps"},
       [=] { ctl::dopri45(decay, x0, 0, 1, opts([](ctl::OdeOptions& o) { o.max_steps = 0; })); }},
      {"dopri45_t_out_outside", K::Value, {"dopri45", "t_out"},
       [=] { ctl::dopri45(decay, x0, 0, 1, opts([](ctl::OdeOptions& o) { o.t_out = vec({0.5, 2}); })); }},
      {"dopri45_t_out_decreasing", K::Value, {"dopri45", "t_out"},
       [=] { ctl::dopri45(decay, x0, 0, 1, opts([](ctl::OdeOptions& o) { o.t_out = vec({0.5, 0.2}); })); }},
      {"dopri45_t1_before_t0", K::Value, {"dopri45", "t1"}, [=] { ctl::dopri45(decay, x0, 1, 0); }},
      {"dopri45_blow_up", K::Convergence, {"dopri45", "step size"}, [=] { ctl::dopri45(blow_up, x0, 0, 2); }},
      {"dopri45_max_steps_exceeded", K::Convergence, {"dopri45", "max_steps"},
       [=] { ctl::dopri45(decay, x0, 0, 100, opts([](ctl::OdeOptions& o) { o.max_steps = 3; })); }},
      {"close_loop_empty_f", K::Value, {"close_loop", "f"},
       [] { ctl::close_loop(ctl::ControlledRhs(), [](double, const Eigen::VectorXd& x) { return x; }); }},
      {"close_loop_empty_law", K::Value, {"close_loop", "law"},
       [] {
         ctl::close_loop([](double, const Eigen::VectorXd& x, const Eigen::VectorXd&) { return x; }, ctl::InputLaw());
       }},
      // lyapunov_function.hpp
      {"lyapunov_trace_empty_f", K::Value, {"lyapunov_trace", "f"}, [=] { ctl::lyapunov_trace(V, ctl::OdeRhs(), traj); }},
      {"lyapunov_trace_empty_trajectory", K::Value, {"lyapunov_trace", "trajectory"},
       [=] { ctl::lyapunov_trace(V, decay, ctl::Trajectory()); }},
      {"lyapunov_trace_f_size", K::Dimension, {"lyapunov_trace", "f(t, x)"},
       [=] {
         ctl::lyapunov_trace(V, [](double, const Eigen::VectorXd&) { return Eigen::VectorXd(Eigen::VectorXd::Ones(3)); }, traj);
       }},
  };
}

}  // namespace badinput
