// The graded tests of 演習2 (the pendulum by Newton and by Lagrange, derivatives, the partial
// derivatives of a Lagrangian): one TEST per item, named ex02.itemK_what, with its points and a
// hint for the student (GRADE). Each runs the program on the lecture's data and on seeded random
// variants (grade::check_variants: an answer typed in from the lecture fails) and compares with
// references computed here by ctl from the data it generated — never with numbers of the program
// under test, nor with numbers written into this file (the lecture's data is data).
#include <Eigen/Dense>
#include <ctl/ctl.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "exercise_inputs.hpp"
#include "grader.hpp"
#include "shared.hpp"

using Eigen::MatrixXd;
using Eigen::VectorXd;
using grade::json;

namespace {

json ex02_lecture() { return ctl_test::lecture_input("ex02"); }

json ex02_random(std::mt19937_64& g) {
  json states = json::array();
  for (int k = 0; k < 4; ++k) states.push_back(json::array({grade::uniform(g, -3.0, 3.0), grade::uniform(g, -3.0, 3.0)}));
  json times = json::array();
  for (int k = 0; k < 3; ++k) times.push_back(grade::uniform(g, 0.2, 3.0));
  auto poly = [&g] { return grade::to_json(VectorXd(grade::random_matrix(g, grade::uniform_int(g, 2, 4), 1, -2.0, 2.0).col(0))); };
  return {{"pendulum", {{"m", grade::uniform(g, 0.5, 3.0)}, {"l", grade::uniform(g, 0.3, 2.0)}, {"g", grade::uniform(g, 9.0, 10.0)}}},
          {"states", states},
          {"times", times},
          {"mass", grade::uniform(g, 0.5, 3.0)},
          {"v", poly()},
          {"x", poly()},
          {"y", poly()}};
}

// θ̈ of the pendulum (θ from the downward vertical) by ctl's Lagrange equations (2-18).
double pendulum_acceleration(double m, double l, double g, double theta, double theta_dot) {
  auto L = [m, l, g](const auto& q, const auto& qd) {
    using std::cos;
    return 0.5 * m * l * l * qd[0] * qd[0] + m * g * l * cos(q[0]);
  };
  return ctl::lagrangian_system(1, 0, L).accelerations(VectorXd::Constant(1, theta), VectorXd::Constant(1, theta_dot), VectorXd())(0);
}

void check_pendulum(const std::string& item) {
  grade::check_variants(item, ex02_lecture(), ex02_random, [](const grade::Variant& v, const json& a) {
    const json& p = v.data["pendulum"];
    const double m = grade::number(p["m"]), l = grade::number(p["l"]), g = grade::number(p["g"]);
    const json& states = v.data["states"];
    VectorXd want(static_cast<Eigen::Index>(states.size()));
    for (std::size_t k = 0; k < states.size(); ++k)
      want(static_cast<Eigen::Index>(k)) = pendulum_acceleration(m, l, g, grade::number(states[k][0]), grade::number(states[k][1]));
    const VectorXd got = grade::vector(grade::get(a, "theta_ddot"), "theta_ddot");
    if (got.size() == want.size() && (got + want).cwiseAbs().maxCoeff() <= 1e-9 * want.cwiseAbs().maxCoeff()) {
      grade::wrong(v.label + ": θ̈ has the opposite sign: θ is measured from the downward vertical (θ = 0 at rest), so "
                             "gravity pulls back: θ̈ = -(g/l) sin θ near rest");
      return false;
    }
    return grade::close(v.label + ": θ̈ at the states", got, want, 1e-9, 1e-12);
  });
}

TEST(ex02, item1_newton) {
  GRADE(2, "演習2 1 ①: the pendulum's θ̈(θ, θ̇) from Newton's law (2-1) along the circle (θ from the downward vertical). "
           "Reread 2 (2-1) and draw the forces on the mass.");
  check_pendulum("1");
}

TEST(ex02, item2_lagrange) {
  GRADE(2, "演習2 1 ②: the pendulum's θ̈(θ, θ̇) from Lagrange's equation (2-8) with L = T - U (2-11). Reread 2-2, 2-3; "
           "ctl::lagrangian_system(1, 0, L).accelerations (mechanics.hpp).");
  check_pendulum("2");
}

TEST(ex02, item3_derivatives) {
  GRADE(2, "演習2 2-1: the derivatives of t², eᵗ, log t, 1/(t + 1), sin t and ½ m v(t)² at each t. "
           "Reread 演習2 2-1; ctl::derivative (autodiff.hpp) with the functions as generic lambdas.");
  grade::check_variants("3", ex02_lecture(), ex02_random, [](const grade::Variant& v, const json& a) {
    const VectorXd t = grade::vector(v.data["times"], "times"), p = grade::vector(v.data["v"], "v");
    const double m = grade::number(v.data["mass"]);
    const Eigen::ArrayXd ta = t.array();
    VectorXd kinetic(t.size());
    for (Eigen::Index k = 0; k < t.size(); ++k) kinetic(k) = m * ctl::polyval(p, t(k)) * ctl::polyval(ctl::polyder(p), t(k));
    const std::vector<std::pair<std::string, VectorXd>> want{{"t_squared", (2.0 * ta).matrix()},
                                                             {"exp", ta.exp().matrix()},
                                                             {"log", ta.inverse().matrix()},
                                                             {"inverse", (-1.0 / ((ta + 1.0) * (ta + 1.0))).matrix()},
                                                             {"sin", ta.cos().matrix()},
                                                             {"kinetic", kinetic}};
    for (const auto& [key, ref] : want)
      if (!grade::close(v.label + ": d/dt of " + key, grade::vector(grade::get(a, key), key), ref, 1e-10, 1e-12)) return false;
    return true;
  });
}

TEST(ex02, item4_lagrangian_partials) {
  GRADE(2, "演習2 2-2: ∂L/∂ẋ and ∂L/∂ẏ of L = ½ m (ẋ + ẏ)² along x(t), y(t), and their time derivatives. "
           "Reread 演習2 2-2 and (2-8); ctl::gradient and ctl::hessian (autodiff.hpp).");
  grade::check_variants("4", ex02_lecture(), ex02_random, [](const grade::Variant& v, const json& a) {
    const VectorXd t = grade::vector(v.data["times"], "times"), x = grade::vector(v.data["x"], "x"), y = grade::vector(v.data["y"], "y");
    const double m = grade::number(v.data["mass"]);
    const VectorXd dx = ctl::polyder(x), dy = ctl::polyder(y);
    VectorXd p(t.size()), dp(t.size());
    for (Eigen::Index k = 0; k < t.size(); ++k) {
      p(k) = m * (ctl::polyval(dx, t(k)) + ctl::polyval(dy, t(k)));
      dp(k) = m * (ctl::polyval(ctl::polyder(dx), t(k)) + ctl::polyval(ctl::polyder(dy), t(k)));
    }
    for (const auto& [key, ref] : std::vector<std::pair<std::string, VectorXd>>{
             {"dL_dxdot", p}, {"dL_dydot", p}, {"ddt_dL_dxdot", dp}, {"ddt_dL_dydot", dp}})
      if (!grade::close(v.label + ": " + key, grade::vector(grade::get(a, key), key), ref, 1e-10, 1e-12)) return false;
    return true;
  });
}

}  // namespace
