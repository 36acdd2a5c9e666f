// Bad inputs of mechanics.hpp, optimize.hpp, collocation.hpp and figure.hpp.
#include <ctl/ctl.hpp>
#include <ctl/collocation.hpp>
#include <program/program.hpp>

#include <filesystem>
#include <fstream>

#include "badinput_case.hpp"

namespace badinput {

namespace {

// A mass on a spring (2-22 style) and a Lagrangian whose kinetic energy is negative.
auto spring = [](const auto& q, const auto& qd) { return 0.5 * qd[0] * qd[0] - 0.5 * q[0] * q[0]; };
auto negative_mass = [](const auto& q, const auto& qd) { return -0.5 * qd[0] * qd[0] - 0.5 * q[0] * q[0]; };
auto push = [](const auto& q, const auto&, const auto& u) {
  auto F = ctl::zero_like(q);
  F[0] = u[0];
  return F;
};

ctl::Nlp quadratic() {
  ctl::Nlp p = ctl::autodiff_nlp([](const auto& x) { return x[0] * x[0]; }, vec({1}));
  return p;
}

ctl::OcpProblem rest_to_rest() {
  ctl::OcpProblem p;
  p.x0 = vec({0, 0});
  p.xf_lower = p.xf_upper = vec({1, 0});
  p.T = 1.0;
  p.N = 4;
  return p;
}

auto double_integrator = [](const auto& x, const auto& u) {
  using S = typename std::decay_t<decltype(x)>::Scalar;
  Eigen::Matrix<S, Eigen::Dynamic, 1> d(2);
  d << x[1], u[0];
  return d;
};
auto energy = [](const auto&, const auto& u) { return u[0] * u[0]; };

}  // namespace

std::vector<Case> nonlinear_cases() {
  using K = Kind;
  auto nlp = [](auto set) {
    ctl::Nlp p = quadratic();
    set(p);
    return p;
  };
  auto ocp = [](auto set) {
    ctl::OcpProblem p = rest_to_rest();
    set(p);
    return p;
  };
  // A folder where a file must go: an existing regular file blocks it.
  const std::string blocked = (std::filesystem::temp_directory_path() / "ctl_badinput_not_a_folder").string();
  return {
      // mechanics.hpp
      {"lagrangian_system_zero_dof", K::Value, {"lagrangian_system", "dof"}, [] { ctl::lagrangian_system(0, 0, spring); }},
      {"lagrangian_system_too_many_dof", K::Value, {"lagrangian_system", "dof"},
       [] { ctl::lagrangian_system(ctl::kMaxDof + 1, 0, spring); }},
      {"lagrangian_system_negative_inputs", K::Value, {"lagrangian_system", "inputs"},
       [] { ctl::lagrangian_system(1, -1, spring); }},
      {"mass_matrix_q_size", K::Dimension, {"mass_matrix", "q"},
       [] { ctl::lagrangian_system(1, 0, spring).mass_matrix(vec({1, 2}), vec({0})); }},
      {"accelerations_nan_qd", K::Value, {"accelerations", "qd"},
       [] { ctl::lagrangian_system(1, 1, spring, push).accelerations(vec({0}), vec({nan()}), vec({0})); }},
      {"accelerations_u_size", K::Dimension, {"accelerations", "u"},
       [] { ctl::lagrangian_system(1, 1, spring, push).accelerations(vec({0}), vec({0}), vec({0, 1})); }},
      {"accelerations_mass_not_positive", K::Value, {"accelerations", "positive definite"},
       [] { ctl::lagrangian_system(1, 0, negative_mass).accelerations(vec({0}), vec({0}), Eigen::VectorXd()); }},
      {"derivative_x_size", K::Dimension, {"derivative", "x"},
       [] { ctl::lagrangian_system(1, 1, spring, push).derivative(vec({0}), vec({0})); }},
      {"linearize_not_equilibrium", K::Value, {"linearize", "equilibrium"},
       [] { ctl::lagrangian_system(1, 1, spring, push).linearize(vec({1, 0}), vec({0})); }},
      {"linearize_without_inputs", K::Dimension, {"linearize", "no inputs"},
       [] { ctl::lagrangian_system(1, 0, spring).linearize(vec({0, 0}), Eigen::VectorXd()); }},
      // optimize.hpp
      {"solve_nlp_empty_x0", K::Dimension, {"solve_nlp", "x0"},
       [=] { ctl::solve_nlp(nlp([](ctl::Nlp& p) { p.x0 = Eigen::VectorXd(); })); }},
      {"solve_nlp_nan_x0", K::Value, {"solve_nlp", "x0"}, [=] { ctl::solve_nlp(nlp([](ctl::Nlp& p) { p.x0 = vec({nan()}); })); }},
      {"solve_nlp_bounds_crossed", K::Value, {"solve_nlp", "x_lower"},
       [=] {
         ctl::solve_nlp(nlp([](ctl::Nlp& p) {
           p.x_lower = vec({2});
           p.x_upper = vec({1});
         }));
       }},
      {"solve_nlp_bound_size", K::Dimension, {"solve_nlp", "x_lower"},
       [=] { ctl::solve_nlp(nlp([](ctl::Nlp& p) { p.x_lower = vec({0, 0}); })); }},
      {"solve_nlp_missing_f", K::Value, {"solve_nlp", "f"}, [=] { ctl::solve_nlp(nlp([](ctl::Nlp& p) { p.f = nullptr; })); }},
      {"solve_nlp_zero_tolerance", K::Value, {"solve_nlp", "tolerance"},
       [=] {
         ctl::NlpOptions o;
         o.tolerance = 0.0;
         ctl::solve_nlp(quadratic(), o);
       }},
      {"solve_nlp_exact_hessian_missing", K::Value, {"solve_nlp", "hess_values"},
       [=] {
         ctl::NlpOptions o;
         o.hessian = ctl::NlpHessian::exact;
         ctl::solve_nlp(nlp([](ctl::Nlp& p) { p.hess_values = nullptr; }), o);
       }},
      {"autodiff_nlp_empty_x0", K::Dimension, {"autodiff_nlp", "x0"},
       [] { ctl::autodiff_nlp([](const auto& x) { return x[0]; }, Eigen::VectorXd()); }},
      {"autodiff_nlp_bound_sizes", K::Dimension, {"autodiff_nlp", "g_lower"},
       [] {
         ctl::autodiff_nlp([](const auto& x) { return x[0]; }, [](const auto& x) { return x; }, vec({1}), vec({0, 0}),
                           vec({1}));
       }},
      // collocation.hpp
      {"solve_ocp_zero_intervals", K::Value, {"solve_ocp", "N"},
       [=] { ctl::solve_ocp(ocp([](ctl::OcpProblem& p) { p.N = 0; }), double_integrator, energy); }},
      {"solve_ocp_negative_T", K::Value, {"solve_ocp", "T"},
       [=] { ctl::solve_ocp(ocp([](ctl::OcpProblem& p) { p.T = -1; }), double_integrator, energy); }},
      {"solve_ocp_empty_x0", K::Dimension, {"solve_ocp", "x0"},
       [=] { ctl::solve_ocp(ocp([](ctl::OcpProblem& p) { p.x0 = Eigen::VectorXd(); }), double_integrator, energy); }},
      {"solve_ocp_no_inputs", K::Dimension, {"solve_ocp", "nu"},
       [=] { ctl::solve_ocp(ocp([](ctl::OcpProblem& p) { p.nu = 0; }), double_integrator, energy); }},
      {"solve_ocp_u_bounds_crossed", K::Value, {"solve_ocp", "u_lower"},
       [=] {
         ctl::solve_ocp(ocp([](ctl::OcpProblem& p) {
                          p.u_lower = vec({1});
                          p.u_upper = vec({-1});
                        }),
                        double_integrator, energy);
       }},
      {"solve_ocp_free_time_T_min_zero", K::Value, {"solve_ocp", "T_min"},
       [=] {
         ctl::solve_ocp(ocp([](ctl::OcpProblem& p) {
                          p.free_final_time = true;
                          p.T_min = 0.0;
                        }),
                        double_integrator, energy);
       }},
      {"solve_ocp_dynamics_size", K::Dimension, {"solve_ocp", "dynamics"},
       [=] {
         ctl::solve_ocp(rest_to_rest(), [](const auto& x, const auto&) { return x.head(1).eval(); }, energy);
       }},
      {"ocp_control_empty_result", K::Value, {"ocp_control", "result"}, [] { ctl::ocp_control(ctl::OcpResult(), 0.0); }},
      // figure.hpp
      {"figure_write_blocked_folder", K::Value, {"Figure::write", "ctl_badinput_not_a_folder"},
       [=] {
         std::ofstream(blocked) << "a file where the folder should be\n";
         program::Figure f;
         f.name = "fig";
         f.write(blocked);
       }},
      {"axes_add_sizes", K::Dimension, {"Axes::add", "y"},
       [] {
         program::Axes a;
         a.add("curve", vec({0, 1, 2}), vec({0, 1}));
       }},
      {"bode_figure_labels", K::Dimension, {"bode_figure", "labels"},
       [] { program::bode_figure("f", "t", {ctl::bode(ctl::tf(vec({1}), vec({1, 1})))}, {}); }},
  };
}

}  // namespace badinput
