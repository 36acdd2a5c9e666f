// The graded tests of the exercises: one TEST per item, named exNN.itemK_what, each with its
// points and a hint for the student (GRADE). Every test runs the program on the lecture's data
// and on seeded random variants (so an answer typed in from the lecture fails) and compares with
// references computed here by ctl from the data it generated — never with numbers of the
// program under test, and never with numbers written into this file (the lecture's data is data).
#include <Eigen/Dense>
#include <ctl/ctl.hpp>
#include <program/program.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "grader.hpp"

using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;
using grade::json;

namespace {

constexpr int kRandomVariants = 3;

// The lecture's data and `count` random variants (the keys `random` returns replace the lecture's).
std::vector<grade::Variant> variants(const json& lecture, const std::string& salt,
                                     const std::function<json(std::mt19937_64&)>& random) {
  std::vector<grade::Variant> out{{"the lecture's data", lecture}};
  std::mt19937_64 g = grade::rng(salt);
  for (int k = 1; k <= kRandomVariants; ++k) {
    json d = lecture;
    const json r = random(g);
    for (auto it = r.begin(); it != r.end(); ++it) d[it.key()] = it.value();
    out.push_back({"random variant " + std::to_string(k), d});
  }
  return out;
}

MatrixXd random_matrix(std::mt19937_64& g, Eigen::Index n, Eigen::Index m, double lo = -2.0, double hi = 2.0) {
  MatrixXd M(n, m);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < m; ++j) M(i, j) = std::round(grade::uniform(g, lo, hi) * 100.0) / 100.0;
  return M;
}

// A random controllable (A, b) with n states, reasonably conditioned (the answers of any correct
// method then agree to far better than the tolerances).
void random_controllable(std::mt19937_64& g, Eigen::Index n, MatrixXd& A, MatrixXd& b) {
  for (;;) {
    A = random_matrix(g, n, n);
    b = random_matrix(g, n, 1);
    if (ctl::cond(ctl::ctrb(A, b)) < 1e3 && A.cwiseAbs().maxCoeff() > 0.5) return;
  }
}

// A random 3-state system with a real pole and a lightly damped (or slightly unstable) pair.
MatrixXd random_oscillator(std::mt19937_64& g) {
  for (;;) {
    const double lambda = grade::uniform(g, -2.0, -0.2), sigma = grade::uniform(g, -0.3, 0.05), omega = grade::uniform(g, 0.5, 3.0);
    MatrixXd J = MatrixXd::Zero(3, 3);
    J(0, 0) = lambda;
    J(1, 1) = J(2, 2) = sigma;
    J(1, 2) = omega;
    J(2, 1) = -omega;
    const MatrixXd T = random_matrix(g, 3, 3, -1.0, 1.0) + 1.5 * MatrixXd::Identity(3, 3);
    if (ctl::cond(T) > 10.0) continue;
    return T * J * T.inverse();
  }
}

VectorXd x_at(const MatrixXd& A, const VectorXd& x0, double t) { return ctl::expm(A * t) * x0; }

// x(t) of x' = Ax + b·1 from 0: the upper block of e^{[A b; 0 0]t}[0; 1].
VectorXd step_state(const MatrixXd& A, const MatrixXd& b, double t) {
  const Eigen::Index n = A.rows();
  MatrixXd M = MatrixXd::Zero(n + 1, n + 1);
  M.topLeftCorner(n, n) = A;
  M.topRightCorner(n, 1) = b;
  VectorXd z = VectorXd::Zero(n + 1);
  z(n) = 1.0;
  return (ctl::expm(M * t) * z).head(n);
}

// x(t) for u = a sin(ωt) from 0: the exosystem w = (a sin ωt, a cos ωt) appended to the state.
VectorXd sine_state(const MatrixXd& A, const MatrixXd& b, double amp, double omega, double t) {
  const Eigen::Index n = A.rows();
  MatrixXd M = MatrixXd::Zero(n + 2, n + 2);
  M.topLeftCorner(n, n) = A;
  M.block(0, n, n, 1) = b;
  M(n, n + 1) = omega;
  M(n + 1, n) = -omega;
  VectorXd z = VectorXd::Zero(n + 2);
  z(n + 1) = amp;
  return (ctl::expm(M * t) * z).head(n);
}

// ---------------------------------------------------------------------------------------------
// Transfer functions compared by their values (independent of the form of the answer)
// ---------------------------------------------------------------------------------------------

using Tf = std::function<std::complex<double>(std::complex<double>)>;

// c(sI - A)⁻¹b + d at s.
std::complex<double> ss_value(const MatrixXd& A, const MatrixXd& b, const MatrixXd& c, double d, std::complex<double> s) {
  const Eigen::Index n = A.rows();
  if (n == 0) return d;
  const Eigen::MatrixXcd M = s * Eigen::MatrixXcd::Identity(n, n) - A.cast<std::complex<double>>();
  return (c.cast<std::complex<double>>() * M.partialPivLu().solve(b.cast<std::complex<double>>()))(0, 0) + d;
}

// The function num(s)/den(s) of an answer's {num, den}.
Tf tf_of(const json& tf, const std::string& what) {
  const VectorXd num = grade::vector(grade::get(tf, "num"), what + ": num"), den = grade::vector(grade::get(tf, "den"), what + ": den");
  return [num, den](std::complex<double> s) { return ctl::polyval(num, s) / ctl::polyval(den, s); };
}

// got(s) against want(s) at a few complex points away from the poles of the exercises' systems.
bool same_values(const std::string& what, const Tf& got, const Tf& want) {
  for (std::complex<double> s : {std::complex<double>(2.7, 0.9), std::complex<double>(-0.45, 2.9), std::complex<double>(0.9, 3.7),
                                 std::complex<double>(3.1, -1.7)}) {
    const std::complex<double> w = want(s), g = got(s);
    if (!(std::abs(g - w) <= 1e-7 * std::max(1.0, std::abs(w)))) {
      std::ostringstream m;
      m << what << ": the value at s = " << s << " is " << g << ", expected " << w;
      return grade::wrong(m.str());
    }
  }
  return true;
}

// The state equation {A, B, C, D} of an answer (one input, one output) against the transfer function want.
bool same_realization(const std::string& what, const json& sys, const Tf& want, Eigen::Index order) {
  const MatrixXd A = grade::matrix(grade::get(sys, "A"), what + ": A"), B = grade::matrix(grade::get(sys, "B"), what + ": B"),
                 C = grade::matrix(grade::get(sys, "C"), what + ": C"), D = grade::matrix(grade::get(sys, "D"), what + ": D");
  if (A.rows() != order || A.cols() != order || B.rows() != order || B.cols() != 1 || C.rows() != 1 || C.cols() != order ||
      D.size() != 1)
    return grade::wrong(what + ": expected A " + std::to_string(order) + " x " + std::to_string(order) + ", B " +
                        std::to_string(order) + " x 1, C 1 x " + std::to_string(order) + ", D 1 x 1 (a minimal realization)");
  return same_values(what + ": C(sI - A)^-1 B + D", [&](std::complex<double> s) { return ss_value(A, B, C, D(0, 0), s); }, want);
}

// The samples of a run in the answer, checked against states X (one row per sample time).
bool check_run(const std::string& what, const json& run, const MatrixXd& X, const MatrixXd& c, const MatrixXd* K,
               double rtol) {
  const double scale = std::max(1.0, X.cwiseAbs().maxCoeff());
  bool ok = grade::close(what + ": x at the sample times", grade::matrix(grade::get(run, "x"), "x"), X, 0.0, rtol * scale);
  const VectorXd y = X * c.transpose();
  ok = ok && grade::close(what + ": y = cx at the sample times", grade::vector(grade::get(run, "y"), "y"), y, 0.0,
                          rtol * std::max(1.0, y.cwiseAbs().maxCoeff()));
  if (K && ok) {
    const VectorXd u = -X * K->transpose();
    ok = grade::close(what + ": u = -Kx at the sample times", grade::vector(grade::get(run, "u"), "u"), u, 0.0,
                      rtol * std::max(1.0, u.cwiseAbs().maxCoeff()));
  }
  return ok;
}

// ---------------------------------------------------------------------------------------------
// 演習1
// ---------------------------------------------------------------------------------------------

json ex01_lecture() {
  return json::parse(R"({"base": 2, "exponent": 100, "digits": 2, "pi_divisor": 2, "z": [1, 1],
    "polynomials": [[1, 1, 0, 1], [1, 0, 0, 1, 0, 1]], "ode": {"a": 1, "u": 1, "x0": 0, "t_end": 5, "steps": 50}})");
}

json ex01_random(std::mt19937_64& g) {
  json polys = json::array();
  for (int k = 0; k < 2; ++k) {
    const int degree = grade::uniform_int(g, 3, 7);
    VectorXd p = random_matrix(g, degree + 1, 1, -3.0, 3.0).col(0);
    p(0) = grade::uniform_int(g, 1, 3);
    polys.push_back(grade::to_json(p));
  }
  int zr = 0, zi = 0;
  while (zr == 0 && zi == 0) zr = grade::uniform_int(g, -3, 3), zi = grade::uniform_int(g, -3, 3);
  return {{"base", grade::uniform_int(g, 2, 9)},
          {"exponent", grade::uniform_int(g, 10, 150)},
          {"digits", grade::uniform_int(g, 1, 6)},
          {"pi_divisor", grade::uniform_int(g, 1, 12)},
          {"z", json::array({zr, zi})},
          {"polynomials", polys},
          {"ode", {{"a", std::round(grade::uniform(g, 0.2, 3.0) * 10) / 10},
                   {"u", std::round(grade::uniform(g, -2.0, 2.0) * 10) / 10},
                   {"x0", std::round(grade::uniform(g, -1.0, 1.0) * 10) / 10},
                   {"t_end", grade::uniform_int(g, 2, 8)},
                   {"steps", grade::uniform_int(g, 20, 100)}}}};
}

// base^exponent in decimal, exactly (schoolbook multiplication, most significant digit first).
std::string exact_power(int base, int exponent) {
  std::vector<int> digits{1};  // least significant first
  for (int k = 0; k < exponent; ++k) {
    int carry = 0;
    for (int& d : digits) {
      const int v = d * base + carry;
      d = v % 10;
      carry = v / 10;
    }
    for (; carry; carry /= 10) digits.push_back(carry % 10);
  }
  std::string s;
  for (auto it = digits.rbegin(); it != digits.rend(); ++it) s += static_cast<char>('0' + *it);
  return s;
}

bool close_complex(const std::string& what, const json& got, std::complex<double> want, double tol) {
  const std::complex<double> z = grade::complex_number(got, what);
  MatrixXd g(1, 2), w(1, 2);
  g << z.real(), z.imag();
  w << want.real(), want.imag();
  return grade::close(what + " [re, im]", g, w, 0.0, tol);
}

TEST(ex01, item1_exact_and_approximate) {
  GRADE(2, "演習1-1: base^exponent exactly (every decimal digit, as a string), as a double, and rounded to `digits` "
           "significant digits (N[x, n]); π/divisor; I·I, I³ and z² as complex numbers. Reread 演習1 (厳密値と近似値).");
  for (const grade::Variant& v : variants(ex01_lecture(), "ex01.item1", ex01_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("1", v.data, v.label);
    if (!a) return;
    const int base = v.data["base"], exponent = v.data["exponent"], digits = v.data["digits"], divisor = v.data["pi_divisor"];
    const json& exact = grade::get(*a, "power_exact");
    const std::string want = exact_power(base, exponent);
    if (!exact.is_string() || exact.get<std::string>() != want) {
      grade::wrong(v.label + ": " + std::to_string(base) + "^" + std::to_string(exponent) + " exactly is " + want + " (" +
                   std::to_string(want.size()) + " digits), got " + exact.dump() +
                   " — a double holds only about 16 significant digits");
      return;
    }
    const double power = std::pow(static_cast<double>(base), exponent);
    if (!grade::close(v.label + ": base^exponent as a double", grade::number(grade::get(*a, "power")), power, 1e-14, 0.0)) return;
    const double unit = std::pow(10.0, std::floor(std::log10(power)) - digits + 1);
    if (!grade::close(v.label + ": base^exponent to " + std::to_string(digits) + " significant digits",
                      grade::number(grade::get(*a, "power_rounded")), std::round(power / unit) * unit, 1e-12, 0.0))
      return;
    if (!grade::close(v.label + ": π / " + std::to_string(divisor), grade::number(grade::get(*a, "pi_over")), std::acos(-1.0) / divisor,
                      1e-15, 0.0))
      return;
    const std::complex<double> I(0.0, 1.0);
    const std::complex<double> z(grade::number(v.data["z"][0]), grade::number(v.data["z"][1]));
    if (!close_complex(v.label + ": I·I", grade::get(*a, "i_squared"), I * I, 1e-15)) return;
    if (!close_complex(v.label + ": I³", grade::get(*a, "i_cubed"), I * I * I, 1e-15)) return;
    if (!close_complex(v.label + ": z²", grade::get(*a, "z_squared"), z * z, 1e-12)) return;
  }
}

TEST(ex01, item2_roots) {
  GRADE(2, "演習1-2: all roots (complex ones included) of each polynomial. Reread 演習1-2 (Solve, NSolve); ctl::roots(p).");
  for (const grade::Variant& v : variants(ex01_lecture(), "ex01.item2", ex01_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("2", v.data, v.label);
    if (!a) return;
    const json& roots = grade::get(*a, "roots");
    if (!roots.is_array() || roots.size() != v.data["polynomials"].size()) {
      grade::wrong(v.label + ": expected one list of roots per polynomial");
      return;
    }
    for (std::size_t k = 0; k < roots.size(); ++k) {
      const VectorXd p = grade::vector(v.data["polynomials"][k], "polynomial");
      if (!grade::same_roots(v.label + ": roots of polynomial " + std::to_string(k + 1), grade::complex_vector(roots[k], "roots"), p, 1e-8))
        return;
    }
  }
}

TEST(ex01, item3_ode) {
  GRADE(2, "演習1-2 (DSolve): x' + a x = u, x(0) = x0: the closed-form solution and the RK4 solution on the grid "
           "t_k = k t_end/steps, and their largest difference. Reread 演習1-2; ctl::rk4 (ode.hpp).");
  for (const grade::Variant& v : variants(ex01_lecture(), "ex01.item3", ex01_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("3", v.data, v.label);
    if (!a) return;
    const json& o = v.data["ode"];
    const double ca = grade::number(o["a"]), u = grade::number(o["u"]), x0 = grade::number(o["x0"]), t_end = grade::number(o["t_end"]);
    const int steps = o["steps"];
    const ctl::Trajectory ref = ctl::rk4([&](double, const VectorXd& x) { return VectorXd((u - ca * x.array()).matrix()); },
                                         VectorXd::Constant(1, x0), 0.0, t_end, steps);
    const VectorXd exact = (u / ca + (x0 - u / ca) * (-ca * ref.t.array()).exp()).matrix();
    if (!grade::close(v.label + ": t", grade::vector(grade::get(*a, "t"), "t"), ref.t, 1e-12, 1e-12)) return;
    if (!grade::close(v.label + ": closed form x(t)", grade::vector(grade::get(*a, "closed_form"), "closed_form"), exact, 1e-10, 1e-12))
      return;
    if (!grade::close(v.label + ": RK4 x(t)", grade::vector(grade::get(*a, "rk4"), "rk4"), VectorXd(ref.x.col(0)), 1e-10, 1e-12)) return;
    const double err = (VectorXd(ref.x.col(0)) - exact).cwiseAbs().maxCoeff();
    if (!grade::close(v.label + ": max |RK4 - closed form|", grade::number(grade::get(*a, "max_error")), err, 1e-3, 1e-14)) return;
  }
}

// ---------------------------------------------------------------------------------------------
// 演習2
// ---------------------------------------------------------------------------------------------

json ex02_lecture() {
  return json::parse(R"({"pendulum": {"m": 1, "l": 1, "g": 9.81},
    "states": [[0.1, 0], [1, 0.5], [3, -1]], "times": [0.5, 1, 2], "mass": 2,
    "v": [1, 0, 0], "x": [1, 0, 0, 0], "y": [0, 0, 1, 0]})");
}

json ex02_random(std::mt19937_64& g) {
  json states = json::array();
  for (int k = 0; k < 4; ++k) states.push_back(json::array({grade::uniform(g, -3.0, 3.0), grade::uniform(g, -3.0, 3.0)}));
  json times = json::array();
  for (int k = 0; k < 3; ++k) times.push_back(grade::uniform(g, 0.2, 3.0));
  auto poly = [&g] { return grade::to_json(VectorXd(random_matrix(g, grade::uniform_int(g, 2, 4), 1, -2.0, 2.0).col(0))); };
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
  for (const grade::Variant& v : variants(ex02_lecture(), "ex02.item" + item, ex02_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item(item, v.data, v.label);
    if (!a) return;
    const json& p = v.data["pendulum"];
    const double m = grade::number(p["m"]), l = grade::number(p["l"]), g = grade::number(p["g"]);
    const json& states = v.data["states"];
    VectorXd want(static_cast<Eigen::Index>(states.size()));
    for (std::size_t k = 0; k < states.size(); ++k)
      want(static_cast<Eigen::Index>(k)) = pendulum_acceleration(m, l, g, grade::number(states[k][0]), grade::number(states[k][1]));
    const VectorXd got = grade::vector(grade::get(*a, "theta_ddot"), "theta_ddot");
    if (got.size() == want.size() && (got + want).cwiseAbs().maxCoeff() <= 1e-9 * want.cwiseAbs().maxCoeff()) {
      grade::wrong(v.label + ": θ̈ has the opposite sign: θ is measured from the downward vertical (θ = 0 at rest), so "
                             "gravity pulls back: θ̈ = -(g/l) sin θ near rest");
      return;
    }
    if (!grade::close(v.label + ": θ̈ at the states", got, want, 1e-9, 1e-12)) return;
  }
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
  for (const grade::Variant& v : variants(ex02_lecture(), "ex02.item3", ex02_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("3", v.data, v.label);
    if (!a) return;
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
      if (!grade::close(v.label + ": d/dt of " + key, grade::vector(grade::get(*a, key), key), ref, 1e-10, 1e-12)) return;
  }
}

TEST(ex02, item4_lagrangian_partials) {
  GRADE(2, "演習2 2-2: ∂L/∂ẋ and ∂L/∂ẏ of L = ½ m (ẋ + ẏ)² along x(t), y(t), and their time derivatives. "
           "Reread 演習2 2-2 and (2-8); ctl::gradient and ctl::hessian (autodiff.hpp).");
  for (const grade::Variant& v : variants(ex02_lecture(), "ex02.item4", ex02_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("4", v.data, v.label);
    if (!a) return;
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
      if (!grade::close(v.label + ": " + key, grade::vector(grade::get(*a, key), key), ref, 1e-10, 1e-12)) return;
  }
}

// ---------------------------------------------------------------------------------------------
// 演習8
// ---------------------------------------------------------------------------------------------

json ex08_lecture() {
  return json::parse(R"({
    "A1": [[0, 1, 0], [0, 0, 1], [-9, -9, -1]], "b1": [0, 0, 1], "c1": [9, 0, 1],
    "x0s1": [[1, 0, 0], [0, 1, 0]], "sine_amplitude": 5, "sine_omega": 1, "t_end1": 20, "dt1": 0.001,
    "A": [[0, 1, 3, -1], [0, -1, -2, 2], [-1, 0, -2, -1], [-1, 0, -3, 0]], "b": [0, 0, 1, 0], "c": [1, 0, 0, 0],
    "pole_sets": [[-1, -1, -1, -1], [-3, -3, -3, -3]], "x0": [1, 0, 1, 0],
    "weights": [[1, 1], [1, 1000], [1000, 1]], "t_end": 15, "dt": 0.005, "sample_times": [1, 2, 5, 10]})");
}

struct Ex08Data {
  MatrixXd A, b, c;
  VectorXd x0, times;
};
Ex08Data ex08_data(const json& d) {
  Ex08Data p{grade::matrix(d["A"], "A"), grade::vector(d["b"], "b"), grade::vector(d["c"], "c").transpose(),
             grade::vector(d["x0"], "x0"), grade::vector(d["sample_times"], "sample_times")};
  return p;
}

// Random variants of the 4-state data: a random controllable system, pole sets (distinct real,
// a complex pair, a repeated pole), a random x0 and weights over five decades.
json ex08_random(std::mt19937_64& g) {
  MatrixXd A, b;
  random_controllable(g, 4, A, b);
  json d{{"A", grade::to_json(A)}, {"b", grade::to_json(VectorXd(b.col(0)))}, {"c", grade::to_json(VectorXd(random_matrix(g, 4, 1).col(0)))},
         {"x0", grade::to_json(VectorXd(random_matrix(g, 4, 1, -1.0, 1.0).col(0)))}};
  json sets = json::array();
  sets.push_back(json::array());
  for (int k = 0; k < 4; ++k) sets.back().push_back(-0.5 - k * grade::uniform(g, 0.5, 1.0));
  const double s = grade::uniform(g, 0.5, 2.0), w = grade::uniform(g, 0.5, 2.0);
  sets.push_back(json::array({json::array({-s, w}), json::array({-s, -w}), -grade::uniform(g, 1.0, 3.0), -grade::uniform(g, 1.0, 3.0)}));
  const double p = grade::uniform(g, 1.0, 3.0);
  sets.push_back(json::array({-p, -p, -p, -p}));
  d["pole_sets"] = sets;
  json ws = json::array();
  for (int k = 0; k < 3; ++k) ws.push_back(json::array({std::pow(10.0, grade::uniform(g, -1.0, 3.0)), std::pow(10.0, grade::uniform(g, -1.0, 3.0))}));
  d["weights"] = ws;
  return d;
}

json ex08_random_1(std::mt19937_64& g) {
  const MatrixXd A = random_oscillator(g);
  json x0s = json::array();
  for (int k = 0; k < 2; ++k) x0s.push_back(grade::to_json(VectorXd(random_matrix(g, 3, 1, -1.0, 1.0).col(0))));
  return {{"A1", grade::to_json(A)},
          {"b1", grade::to_json(VectorXd(random_matrix(g, 3, 1).col(0)))},
          {"c1", grade::to_json(VectorXd(random_matrix(g, 3, 1).col(0)))},
          {"x0s1", x0s},
          {"sine_amplitude", std::round(grade::uniform(g, 1.0, 6.0))},
          {"sine_omega", std::round(grade::uniform(g, 0.5, 3.0) * 10.0) / 10.0}};
}

TEST(ex08, item1_responses) {
  GRADE(3, "演習8-1: |sI - A| (descending coefficients), its roots, and x, y of the free responses (u = 0), the step "
           "response (u = 1) and the response to u = a sin(ωt) from x(0) = 0, sampled at sample_times. Reread 4-2 "
           "(responses) and 5-1 (poles); ctl::charpoly, ctl::pole, ctl::initial, ctl::step, ctl::lsim.");
  for (const grade::Variant& v : variants(ex08_lecture(), "ex08.item1", ex08_random_1)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("1", v.data, v.label);
    if (!a) return;
    const MatrixXd A = grade::matrix(v.data["A1"], "A1"), b = grade::vector(v.data["b1"], "b1"),
                   c = grade::vector(v.data["c1"], "c1").transpose();
    const VectorXd times = grade::vector(v.data["sample_times"], "sample_times");
    const VectorXd p = ctl::charpoly(A);
    if (!grade::same_polynomial(v.label + ": |sI - A|", grade::vector(grade::get(*a, "charpoly"), "charpoly"), p, 1e-9)) return;
    if (!grade::same_roots(v.label + ": poles", grade::complex_vector(grade::get(*a, "poles"), "poles"), p, 1e-8)) return;
    const json& initial = grade::get(*a, "initial");
    const auto x0s = v.data["x0s1"];
    if (!initial.is_array() || initial.size() != x0s.size()) {
      grade::wrong(v.label + ": expected one initial response per x0 (" + std::to_string(x0s.size()) + ")");
      return;
    }
    auto states = [&](const std::function<VectorXd(double)>& f) {
      MatrixXd X(times.size(), 3);
      for (Eigen::Index k = 0; k < times.size(); ++k) X.row(k) = f(times(k)).transpose();
      return X;
    };
    for (std::size_t k = 0; k < x0s.size(); ++k) {
      const VectorXd x0 = grade::vector(x0s[k], "x0");
      if (!check_run(v.label + ": initial response from x0 #" + std::to_string(k + 1), initial[k],
                     states([&](double t) { return x_at(A, x0, t); }), c, nullptr, 1e-8))
        return;
    }
    if (!check_run(v.label + ": step response", grade::get(*a, "step"), states([&](double t) { return step_state(A, b, t); }), c,
                   nullptr, 1e-8))
      return;
    // u = a sin ωt is smooth, not piecewise constant: a zero-order hold (lsim's default) is first
    // order in dt, a first-order hold second order; both are within this tolerance at dt = 1e-3.
    const double amp = grade::number(v.data["sine_amplitude"]), omega = grade::number(v.data["sine_omega"]);
    if (!check_run(v.label + ": response to u = " + std::to_string(amp) + " sin(" + std::to_string(omega) + " t)",
                   grade::get(*a, "sine"), states([&](double t) { return sine_state(A, b, amp, omega, t); }), c, nullptr, 5e-3))
      return;
  }
}

// K for u = -Kx: |sI - (A - bK)| must be the polynomial of the poles. The coefficients are
// compared (not eigenvalues: a repeated pole's computed eigenvalues scatter by eps^(1/4)).
bool check_placed_gain(const std::string& what, const MatrixXd& A, const MatrixXd& b, const MatrixXd& K, const VectorXcd& poles) {
  if (K.rows() != 1 || K.cols() != A.rows()) return grade::wrong(what + ": K must be 1 x " + std::to_string(A.rows()));
  const VectorXd want = ctl::poly(poles);
  const VectorXd got = ctl::charpoly(A - b * K);
  const double tol = 1e-7 * std::max(1.0, want.cwiseAbs().maxCoeff());
  if ((got - want).cwiseAbs().maxCoeff() <= tol) return true;
  if ((ctl::charpoly(A + b * K) - want).cwiseAbs().maxCoeff() <= tol)
    return grade::wrong(what + ": your K places the poles for u = +Kx (the lecture's sign); the answer is the gain for "
                               "u = -Kx, as MATLAB's acker returns it (符号に注意)");
  return grade::same_polynomial(what + ": |sI - (A - bK)| against the polynomial of the poles", got, want, 1e-7);
}

TEST(ex08, item2_pole_placement) {
  GRADE(3, "演習8-2: for each pole set, the gain K (1 x n) for u = -Kx such that A - bK has exactly those poles. "
           "Reread 8-1, (8-5) (Ackermann); ctl::acker(A, b, poles) or ctl::place.");
  for (const grade::Variant& v : variants(ex08_lecture(), "ex08.item2", ex08_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("2", v.data, v.label);
    if (!a) return;
    const Ex08Data d = ex08_data(v.data);
    const json& gains = grade::get(*a, "gains");
    if (!gains.is_array() || gains.size() != v.data["pole_sets"].size()) {
      grade::wrong(v.label + ": expected one gain per pole set");
      return;
    }
    for (std::size_t k = 0; k < gains.size(); ++k) {
      const VectorXcd poles = grade::complex_vector(v.data["pole_sets"][k], "pole_sets");
      if (!check_placed_gain(v.label + ", pole set " + std::to_string(k + 1), d.A, d.b,
                             grade::matrix(grade::get(gains[k], "K"), "K"), poles))
        return;
    }
  }
}

// The states of x' = Fx from x0 at the sample times.
MatrixXd free_states(const MatrixXd& F, const VectorXd& x0, const VectorXd& times) {
  MatrixXd X(times.size(), F.rows());
  for (Eigen::Index k = 0; k < times.size(); ++k) X.row(k) = x_at(F, x0, times(k)).transpose();
  return X;
}

// The peaks of |y| and |u| over the grid 0:dt:t_end, by ctl on the same grid.
bool check_peaks(const std::string& what, const json& run, const MatrixXd& F, const MatrixXd& b, const MatrixXd& c,
                 const MatrixXd& K, const VectorXd& x0, const json& data) {
  const double t_end = grade::number(data["t_end"]), dt = grade::number(data["dt"]);
  const VectorXd t = VectorXd::LinSpaced(static_cast<Eigen::Index>(std::round(t_end / dt)) + 1, 0.0, t_end);
  const ctl::Response r = ctl::initial(ctl::ss(F, b, c, MatrixXd::Zero(1, 1)), x0, t);
  const double peak_y = r.y.cwiseAbs().maxCoeff(), peak_u = (r.x * K.transpose()).cwiseAbs().maxCoeff();
  return grade::close(what + ": max |y| over the grid", grade::number(grade::get(run, "peak_y")), peak_y, 1e-6, 1e-9) &&
         grade::close(what + ": max |u| over the grid", grade::number(grade::get(run, "peak_u")), peak_u, 1e-6, 1e-9);
}

TEST(ex08, item3_closed_loop_responses) {
  GRADE(3, "演習8-3: for each pole set, the response of x' = (A - bK)x from x0 with the gain of item 2: x, the output "
           "y = cx and the input u = -Kx at sample_times (and their peaks). Reread 8-1 (8-3); ctl::initial on "
           "ctl::ss(A - b*K, b, c, 0), u = -x K'.");
  for (const grade::Variant& v : variants(ex08_lecture(), "ex08.item3", ex08_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("3", v.data, v.label);
    if (!a) return;
    const Ex08Data d = ex08_data(v.data);
    const json& runs = grade::get(*a, "runs");
    if (!runs.is_array() || runs.size() != v.data["pole_sets"].size()) {
      grade::wrong(v.label + ": expected one response per pole set");
      return;
    }
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const MatrixXd K = ctl::acker(d.A, d.b, grade::complex_vector(v.data["pole_sets"][k], "pole_sets"));
      const MatrixXd F = d.A - d.b * K;
      const std::string what = v.label + ", pole set " + std::to_string(k + 1);
      if (!check_run(what, runs[k], free_states(F, d.x0, d.times), d.c, &K, 1e-6)) return;
      if (!check_peaks(what, runs[k], F, d.b, d.c, K, d.x0, v.data)) return;
    }
  }
}

TEST(ex08, item4_lqr) {
  GRADE(3, "演習8-4: for each weighting Q = qI, R = r, the optimal gain K (u = -Kx) and the positive definite solution "
           "P of the Riccati equation. Reread 8-2 (8-16)-(8-18); ctl::lqr(A, b, Q, R) returns {K, S, poles}.");
  for (const grade::Variant& v : variants(ex08_lecture(), "ex08.item4", ex08_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("4", v.data, v.label);
    if (!a) return;
    const Ex08Data d = ex08_data(v.data);
    const json& designs = grade::get(*a, "designs");
    if (!designs.is_array() || designs.size() != v.data["weights"].size()) {
      grade::wrong(v.label + ": expected one design per weighting");
      return;
    }
    for (std::size_t k = 0; k < designs.size(); ++k) {
      const double q = grade::number(v.data["weights"][k][0]), r = grade::number(v.data["weights"][k][1]);
      const ctl::LqrResult ref = ctl::lqr(d.A, d.b, q * MatrixXd::Identity(4, 4), MatrixXd::Constant(1, 1, r));
      const std::string what = v.label + ", Q = " + std::to_string(q) + " I, r = " + std::to_string(r);
      if (!grade::close(what + ": K", grade::matrix(grade::get(designs[k], "K"), "K"), ref.K, 1e-6, 1e-9)) return;
      if (!grade::close(what + ": P", grade::matrix(grade::get(designs[k], "P"), "P"), ref.S, 1e-6, 1e-9)) return;
    }
  }
}

TEST(ex08, item5_lqr_poles) {
  GRADE(2, "演習8-5: for each weighting, the closed-loop poles: the eigenvalues of A - bK with the optimal K of item 4. "
           "Reread 8-2 and 5-1; (A - b*K).eigenvalues() or ctl::lqr(...).poles.");
  for (const grade::Variant& v : variants(ex08_lecture(), "ex08.item5", ex08_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("5", v.data, v.label);
    if (!a) return;
    const Ex08Data d = ex08_data(v.data);
    const json& designs = grade::get(*a, "designs");
    if (!designs.is_array() || designs.size() != v.data["weights"].size()) {
      grade::wrong(v.label + ": expected one pole list per weighting");
      return;
    }
    for (std::size_t k = 0; k < designs.size(); ++k) {
      const double q = grade::number(v.data["weights"][k][0]), r = grade::number(v.data["weights"][k][1]);
      const MatrixXd K = ctl::lqr(d.A, d.b, q * MatrixXd::Identity(4, 4), MatrixXd::Constant(1, 1, r)).K;
      const std::string what = v.label + ", Q = " + std::to_string(q) + " I, r = " + std::to_string(r);
      if (!grade::same_roots(what + ": closed-loop poles", grade::complex_vector(grade::get(designs[k], "poles"), "poles"),
                             ctl::charpoly(d.A - d.b * K), 1e-7))
        return;
    }
  }
}

TEST(ex08, item6_lqr_initial_responses) {
  GRADE(3, "演習8-6: for each weighting, the initial response of the optimal regulator from x0: x, y = cx and u = -Kx "
           "at sample_times (and their peaks). Reread 8-2; ctl::lqr, then ctl::initial on ctl::ss(A - b*K, b, c, 0).");
  for (const grade::Variant& v : variants(ex08_lecture(), "ex08.item6", ex08_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("6", v.data, v.label);
    if (!a) return;
    const Ex08Data d = ex08_data(v.data);
    const json& runs = grade::get(*a, "runs");
    if (!runs.is_array() || runs.size() != v.data["weights"].size()) {
      grade::wrong(v.label + ": expected one response per weighting");
      return;
    }
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const double q = grade::number(v.data["weights"][k][0]), r = grade::number(v.data["weights"][k][1]);
      const MatrixXd K = ctl::lqr(d.A, d.b, q * MatrixXd::Identity(4, 4), MatrixXd::Constant(1, 1, r)).K;
      const MatrixXd F = d.A - d.b * K;
      const std::string what = v.label + ", Q = " + std::to_string(q) + " I, r = " + std::to_string(r);
      if (!check_run(what, runs[k], free_states(F, d.x0, d.times), d.c, &K, 1e-6)) return;
      if (!check_peaks(what, runs[k], F, d.b, d.c, K, d.x0, v.data)) return;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// 演習9
// ---------------------------------------------------------------------------------------------

json ex09_lecture() {
  return json::parse(R"({
    "A": [[0, 1, 3, -1], [0, -1, -2, 2], [-1, 0, -2, -1], [-1, 0, -3, 0]], "b": [0, 0, 1, 0], "c": [1, 0, 0, 0],
    "observer_pole_sets": [[-1, -1, -1, -1], [-3, -3, -3, -3]], "pole_sets": [[-1, -1, -1, -1], [-3, -3, -3, -3]],
    "x0": [1, 0, 1, 0], "xhat0": [0, 0, 0, 0], "t_end": 30, "dt": 0.005, "sample_times": [1, 2, 5, 10]})");
}

struct Ex09Data {
  MatrixXd A, b, c;
  VectorXd x0, xhat0, times;
};
Ex09Data ex09_data(const json& d) {
  return {grade::matrix(d["A"], "A"), grade::vector(d["b"], "b"), grade::vector(d["c"], "c").transpose(),
          grade::vector(d["x0"], "x0"), grade::vector(d["xhat0"], "xhat0"), grade::vector(d["sample_times"], "sample_times")};
}

// Four poles: distinct real, a complex pair with two real, or one repeated pole.
json ex09_pole_set(std::mt19937_64& g, int kind) {
  if (kind == 0) {
    json s = json::array();
    for (int k = 0; k < 4; ++k) s.push_back(-0.5 - k * grade::uniform(g, 0.5, 1.0));
    return s;
  }
  if (kind == 1) {
    const double s = grade::uniform(g, 0.5, 2.0), w = grade::uniform(g, 0.5, 2.0);
    return json::array({json::array({-s, w}), json::array({-s, -w}), -grade::uniform(g, 1.0, 3.0), -grade::uniform(g, 1.0, 3.0)});
  }
  const double p = grade::uniform(g, 1.0, 4.0);
  return json::array({-p, -p, -p, -p});
}

// Random variants: a random controllable and observable 4-state system, two observer pole sets
// and two regulator pole sets of different kinds, random x0 and x̂(0).
json ex09_random_once(std::mt19937_64& g);

// Variants whose observer-based loops stay moderate (‖[x; x̂](t)‖ below 100 at the sample times for
// every pairing): a repeated pole of K and of L together on a random plant can give a transient of
// 10⁴ whose simulation, by any correct method, is only good to about 1e-4 relative.
json ex09_random(std::mt19937_64& g) {
  for (;;) {
    const json d = ex09_random_once(g);
    const MatrixXd A = grade::matrix(d["A"], "A"), b = grade::vector(d["b"], "b"), c = grade::vector(d["c"], "c").transpose();
    const Eigen::Index n = A.rows();
    VectorXd z0(2 * n);
    z0 << grade::vector(d["x0"], "x0"), grade::vector(d["xhat0"], "xhat0");
    double peak = 0.0;
    for (const json& kp : d["pole_sets"])
      for (const json& lp : d["observer_pole_sets"]) {
        const MatrixXd K = ctl::acker(A, b, grade::complex_vector(kp, "pole_sets"));
        const MatrixXd L = ctl::observer_gain(A, c, grade::complex_vector(lp, "observer_pole_sets"));
        MatrixXd M(2 * n, 2 * n);
        M << A, -b * K, L * c, A - b * K - L * c;
        for (double t : {0.5, 1.0, 2.0, 3.0, 5.0, 10.0}) peak = std::max(peak, (ctl::expm(M * t) * z0).norm());
      }
    if (peak < 100.0) return d;
  }
}

json ex09_random_once(std::mt19937_64& g) {
  MatrixXd A, b, c;
  for (;;) {
    random_controllable(g, 4, A, b);
    c = random_matrix(g, 1, 4);
    if (ctl::cond(ctl::obsv(A, c)) < 1e3) break;
  }
  const int lk = grade::uniform_int(g, 0, 2), kk = grade::uniform_int(g, 0, 2);
  return {{"A", grade::to_json(A)},
          {"b", grade::to_json(VectorXd(b.col(0)))},
          {"c", grade::to_json(VectorXd(c.row(0).transpose()))},
          {"observer_pole_sets", json::array({ex09_pole_set(g, lk), ex09_pole_set(g, (lk + 1) % 3)})},
          {"pole_sets", json::array({ex09_pole_set(g, kk), ex09_pole_set(g, (kk + 2) % 3)})},
          {"x0", grade::to_json(VectorXd(random_matrix(g, 4, 1, -1.0, 1.0).col(0)))},
          {"xhat0", grade::to_json(VectorXd(random_matrix(g, 4, 1, -1.0, 1.0).col(0)))}};
}

// L for x̂' = Ax̂ + bu + L(y - cx̂): |sI - (A - Lc)| must be the polynomial of the poles
// (coefficients, not eigenvalues: repeated poles).
bool check_observer_gain(const std::string& what, const MatrixXd& A, const MatrixXd& c, const MatrixXd& L, const VectorXcd& poles) {
  if (L.rows() != A.rows() || L.cols() != 1) return grade::wrong(what + ": L must be " + std::to_string(A.rows()) + " x 1");
  const VectorXd want = ctl::poly(poles);
  const VectorXd got = ctl::charpoly(A - L * c);
  const double tol = 1e-7 * std::max(1.0, want.cwiseAbs().maxCoeff());
  if ((got - want).cwiseAbs().maxCoeff() <= tol) return true;
  if ((ctl::charpoly(A + L * c) - want).cwiseAbs().maxCoeff() <= tol)
    return grade::wrong(what + ": your L places the poles of A + Lc (the lecture's sign, (9-4) with -L); the answer is the "
                               "gain of x̂' = Ax̂ + bu + L(y - cx̂), MATLAB's place(A', c', p)' (符号に注意)");
  return grade::same_polynomial(what + ": |sI - (A - Lc)| against the polynomial of the poles", got, want, 1e-7);
}

TEST(ex09, item1_observer_gain) {
  GRADE(3, "演習9-1: for each observer pole set, the gain L (n x 1) of x̂' = Ax̂ + bu + L(y - cx̂) such that A - Lc has "
           "exactly those poles. Reread 9-1 (9-4), (9-5) and the duality (7-21); ctl::observer_gain(A, c, poles).");
  for (const grade::Variant& v : variants(ex09_lecture(), "ex09.item1", ex09_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("1", v.data, v.label);
    if (!a) return;
    const Ex09Data d = ex09_data(v.data);
    const json& gains = grade::get(*a, "gains");
    if (!gains.is_array() || gains.size() != v.data["observer_pole_sets"].size()) {
      grade::wrong(v.label + ": expected one gain per observer pole set");
      return;
    }
    for (std::size_t k = 0; k < gains.size(); ++k) {
      const VectorXcd poles = grade::complex_vector(v.data["observer_pole_sets"][k], "observer_pole_sets");
      if (!check_observer_gain(v.label + ", observer pole set " + std::to_string(k + 1), d.A, d.c,
                               grade::matrix(grade::get(gains[k], "L"), "L"), poles))
        return;
    }
  }
}

TEST(ex09, item2_estimation_error) {
  GRADE(3, "演習9-1: for each observer pole set, the estimation error e = x - x̂ and its norm at sample_times, from x(0) = x0 "
           "and x̂(0) = xhat0: e' = (A - Lc)e. Reread 9-1 (9-5); ctl::initial on ctl::ss(A - L*c, b, c, 0) from x0 - xhat0.");
  for (const grade::Variant& v : variants(ex09_lecture(), "ex09.item2", ex09_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("2", v.data, v.label);
    if (!a) return;
    const Ex09Data d = ex09_data(v.data);
    const json& runs = grade::get(*a, "runs");
    if (!runs.is_array() || runs.size() != v.data["observer_pole_sets"].size()) {
      grade::wrong(v.label + ": expected one error run per observer pole set");
      return;
    }
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const MatrixXd L = ctl::observer_gain(d.A, d.c, grade::complex_vector(v.data["observer_pole_sets"][k], "observer_pole_sets"));
      const MatrixXd E = free_states(d.A - L * d.c, d.x0 - d.xhat0, d.times);
      const VectorXd norms = E.rowwise().norm();
      const std::string what = v.label + ", observer pole set " + std::to_string(k + 1);
      const double scale = std::max(1.0, E.cwiseAbs().maxCoeff());
      if (!grade::close(what + ": e = x - x̂ at the sample times", grade::matrix(grade::get(runs[k], "e"), "e"), E, 0.0, 1e-6 * scale))
        return;
      if (!grade::close(what + ": ‖e‖ at the sample times", grade::vector(grade::get(runs[k], "error_norm"), "error_norm"), norms,
                        0.0, 1e-6 * scale))
        return;
    }
  }
}

TEST(ex09, item3_observer_regulator) {
  GRADE(4, "演習9-2: for every pairing of a regulator pole set (K of 演習8-2, u = -Kx̂) and an observer pole set (L of item 1), "
           "the response of the loop (9-15) from x(0) = x0, x̂(0) = xhat0: [x, x̂], y = cx and u = -Kx̂ at sample_times, "
           "and the peaks of |y| and |u|. Reread 9-3 (9-14)-(9-16); ctl::observer_regulator(ctl::ss(A, b, c, 0), K, L), "
           "ctl::initial from [x0; xhat0].");
  for (const grade::Variant& v : variants(ex09_lecture(), "ex09.item3", ex09_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("3", v.data, v.label);
    if (!a) return;
    const Ex09Data d = ex09_data(v.data);
    const Eigen::Index n = d.A.rows();
    const json& runs = grade::get(*a, "runs");
    const std::size_t nk = v.data["pole_sets"].size(), nl = v.data["observer_pole_sets"].size();
    if (!runs.is_array() || runs.size() != nk * nl) {
      grade::wrong(v.label + ": expected one response per pairing (regulator set, observer set), " + std::to_string(nk * nl));
      return;
    }
    const double t_end = grade::number(v.data["t_end"]), dt = grade::number(v.data["dt"]);
    const VectorXd t = VectorXd::LinSpaced(static_cast<Eigen::Index>(std::round(t_end / dt)) + 1, 0.0, t_end);
    VectorXd z0(2 * n);
    z0 << d.x0, d.xhat0;
    for (std::size_t i = 0; i < nk; ++i)
      for (std::size_t j = 0; j < nl; ++j) {
        const MatrixXd K = ctl::acker(d.A, d.b, grade::complex_vector(v.data["pole_sets"][i], "pole_sets"));
        const MatrixXd L = ctl::observer_gain(d.A, d.c, grade::complex_vector(v.data["observer_pole_sets"][j], "observer_pole_sets"));
        // (9-15) in MATLAB's signs: [x'; x̂'] = [A, -bK; Lc, A - bK - Lc][x; x̂]
        MatrixXd M(2 * n, 2 * n);
        M << d.A, -d.b * K, L * d.c, d.A - d.b * K - L * d.c;
        const MatrixXd Z = free_states(M, z0, d.times);
        MatrixXd C2 = MatrixXd::Zero(1, 2 * n), K2 = MatrixXd::Zero(1, 2 * n);
        C2.leftCols(n) = d.c;
        K2.rightCols(n) = K;
        const std::string what = v.label + ", regulator set " + std::to_string(i + 1) + ", observer set " + std::to_string(j + 1);
        const json& run = runs[i * nl + j];
        // 1e-5 relative to the largest state: a repeated pole with a large transient amplifies the
        // rounding of a simulation over thousands of steps to about 1e-6 of the peak
        if (!check_run(what, run, Z, C2, &K2, 1e-5)) return;
        const ctl::Response r = ctl::initial(ctl::ss(M, MatrixXd::Zero(2 * n, 1), C2, MatrixXd::Zero(1, 1)), z0, t);
        const double peak_y = r.y.cwiseAbs().maxCoeff(), peak_u = (r.x * K2.transpose()).cwiseAbs().maxCoeff();
        if (!grade::close(what + ": max |y| over the grid", grade::number(grade::get(run, "peak_y")), peak_y, 1e-5, 1e-9) ||
            !grade::close(what + ": max |u| over the grid", grade::number(grade::get(run, "peak_u")), peak_u, 1e-5, 1e-9))
          return;
      }
  }
}

// ---------------------------------------------------------------------------------------------
// 演習10
// ---------------------------------------------------------------------------------------------

json ex10_lecture() {
  return json::parse(R"({
    "plants": [{"num": [2], "den": [1, 1, 1]}, {"num": [2], "den": [1, -1, 1]}],
    "references": [{"kind": "step", "amplitude": 3}, {"kind": "ramp", "amplitude": 2}, {"kind": "sine", "amplitude": 1, "omega": 1}],
    "poles": [-2, -3, -4, -5], "t_end": 20, "dt": 0.001, "t_tail": 15, "sample_times": [1, 2, 5, 10, 20]})");
}

// Random variants: a second-order plant without zeros (stable or not) and one with a stable real
// zero, the three kinds of reference with random amplitudes and frequency, five distinct poles.
json ex10_random(std::mt19937_64& g) {
  auto r2 = [&](double lo, double hi) { return std::round(grade::uniform(g, lo, hi) * 100.0) / 100.0; };
  json plants = json::array();
  plants.push_back({{"num", json::array({r2(0.5, 3.0)})}, {"den", json::array({1.0, r2(-1.5, 1.5), r2(0.3, 2.0)})}});
  const double g1 = r2(0.5, 2.0);
  plants.push_back({{"num", json::array({g1, g1 * r2(0.5, 3.0)})}, {"den", json::array({1.0, r2(-1.5, 1.5), r2(0.3, 2.0)})}});
  json refs = json::array({json{{"kind", "step"}, {"amplitude", r2(1.0, 4.0)}}, json{{"kind", "ramp"}, {"amplitude", r2(0.5, 3.0)}},
                           json{{"kind", "sine"}, {"amplitude", r2(0.5, 2.0)}, {"omega", std::round(grade::uniform(g, 0.5, 2.0) * 10.0) / 10.0}}});
  json poles = json::array();
  double p = -1.5;
  for (int k = 0; k < 5; ++k) {
    poles.push_back(p);
    p -= r2(0.5, 1.0);
  }
  return {{"plants", plants}, {"references", refs}, {"poles", poles}};
}

// The internal model of a reference of the data (10-5): s, s² or s² + ω².
VectorXd ex10_model(const json& ref) {
  const std::string kind = ref["kind"].get<std::string>();
  if (kind == "step") return (VectorXd(2) << 1, 0).finished();
  if (kind == "ramp") return (VectorXd(3) << 1, 0, 0).finished();
  const double w = grade::number(ref["omega"]);
  return (VectorXd(3) << 1, 0, w * w).finished();
}

ctl::StateSpace ex10_plant(const json& p) {
  return ctl::tf2ss(ctl::tf(grade::vector(p["num"], "num"), grade::vector(p["den"], "den")));
}

VectorXcd ex10_poles(const json& data, Eigen::Index count) {
  return grade::complex_vector(data["poles"], "poles").head(count);
}

TEST(ex10, item1_internal_model) {
  GRADE(2, "演習10: for each reference, its internal model r(s), the unstable modes of R(s): s for a step, s² for a ramp, "
           "s² + ω² for a sine (monic, descending powers). Reread 10-2 (10-5).");
  for (const grade::Variant& v : variants(ex10_lecture(), "ex10.item1", ex10_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("1", v.data, v.label);
    if (!a) return;
    const json& models = grade::get(*a, "models");
    if (!models.is_array() || models.size() != v.data["references"].size()) {
      grade::wrong(v.label + ": expected one internal model per reference");
      return;
    }
    for (std::size_t j = 0; j < models.size(); ++j) {
      const json& ref = v.data["references"][j];
      if (!grade::same_polynomial(v.label + ", reference " + ref.dump() + ": r(s)", grade::vector(grade::get(models[j], "model"), "model"),
                                  ex10_model(ref), 1e-12))
        return;
    }
  }
}

TEST(ex10, item2_servo_design) {
  GRADE(3, "演習10: for each plant and reference, the gain K (1 x (n + q)) for u = -Kz on the augmented state z = (x, ξ) of "
           "the plant realized by ctl::tf2ss with the internal model of item 1, placing the first n + q poles, and the "
           "closed-loop poles. Reread 10-2 (10-5)-(10-7); ctl::servo_place.");
  for (const grade::Variant& v : variants(ex10_lecture(), "ex10.item2", ex10_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("2", v.data, v.label);
    if (!a) return;
    const json& designs = grade::get(*a, "designs");
    const std::size_t np = v.data["plants"].size(), nr = v.data["references"].size();
    if (!designs.is_array() || designs.size() != np * nr) {
      grade::wrong(v.label + ": expected one design per plant and reference (" + std::to_string(np * nr) + ")");
      return;
    }
    for (std::size_t i = 0; i < np; ++i)
      for (std::size_t j = 0; j < nr; ++j) {
        const json& ref = v.data["references"][j];
        const json& got = designs[i * nr + j];
        const std::string what = v.label + ", plant " + std::to_string(i + 1) + ", reference " + ref.dump();
        const VectorXd model = ex10_model(ref);
        const ctl::ServoPlant sp = ctl::servo_augment(ex10_plant(v.data["plants"][i]), model);
        const Eigen::Index N = sp.A_a.rows();
        const VectorXcd poles = ex10_poles(v.data, N);
        const MatrixXd K = grade::matrix(grade::get(got, "K"), "K");
        if (K.rows() != 1 || K.cols() != N) {
          grade::wrong(what + ": K must be 1 x " + std::to_string(N));
          return;
        }
        const VectorXd want = ctl::poly(poles), cp = ctl::charpoly(sp.A_a - sp.B_a * K);
        const double tol = 1e-7 * std::max(1.0, want.cwiseAbs().maxCoeff());
        if ((cp - want).cwiseAbs().maxCoeff() > tol) {
          if ((ctl::charpoly(sp.A_a + sp.B_a * K) - want).cwiseAbs().maxCoeff() <= tol) {
            grade::wrong(what + ": your K places the poles for u = +Kz (the lecture's sign); the answer is the gain for u = -Kz (符号に注意)");
            return;
          }
          if (!grade::same_polynomial(what + ": |sI - (A_a - B_a K)| on the augmented plant of ctl::tf2ss and servo_augment "
                                             "against the polynomial of the poles",
                                      cp, want, 1e-7))
            return;
        }
        if (!grade::same_roots(what + ": closed-loop poles", grade::complex_vector(grade::get(got, "poles"), "poles"), want, 1e-7))
          return;
      }
  }
}

// The closed loop of the servo (placed by ctl) driven by its reference, exactly: the reference is
// the output of an exosystem w' = Sw (a step: S = 0; a ramp: the double integrator; a sine: the
// oscillator), appended to the closed loop z' = Fz + B_r r. Returns y and e = r - y at the times.
struct Ex10Ref {
  MatrixXd M, C;  // state (z, w); rows of C: y, r
  VectorXd s0;
};
Ex10Ref ex10_exact(const ctl::ServoDesign& d, const json& ref) {
  const std::string kind = ref["kind"].get<std::string>();
  const double a = grade::number(ref["amplitude"]);
  const Eigen::Index N = d.closed_loop.states();
  const Eigen::Index q = kind == "step" ? 1 : 2;
  MatrixXd S = MatrixXd::Zero(q, q);
  VectorXd w0(q);
  if (kind == "step") {
    w0 << a;
  } else if (kind == "ramp") {
    S(0, 1) = 1.0;  // (r, r')
    w0 << 0.0, a;
  } else {
    const double w = grade::number(ref["omega"]);
    S(0, 1) = w;  // (a sin wt, a cos wt)
    S(1, 0) = -w;
    w0 << 0.0, a;
  }
  Ex10Ref e;
  e.M = MatrixXd::Zero(N + q, N + q);
  e.M.topLeftCorner(N, N) = d.closed_loop.A;
  e.M.block(0, N, N, 1) = d.closed_loop.B.col(0);
  e.M.bottomRightCorner(q, q) = S;
  e.C = MatrixXd::Zero(2, N + q);
  e.C.block(0, 0, 1, N) = d.closed_loop.C.row(0);
  e.C(0, N) = d.closed_loop.D(0, 0);
  e.C(1, N) = 1.0;
  e.s0 = VectorXd::Zero(N + q);
  e.s0.tail(q) = w0;
  return e;
}

TEST(ex10, item3_tracking) {
  GRADE(4, "演習10: for each plant and reference, the servo of item 2 driven by y_d from rest: y and e = y_d - y at "
           "sample_times, the final error e(t_end) and the largest |e| for t >= t_tail (the error must vanish: the "
           "internal model). Reread 10-2 (10-7); ctl::lsim on the design's closed_loop (outputs y, e), first-order hold.");
  for (const grade::Variant& v : variants(ex10_lecture(), "ex10.item3", ex10_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("3", v.data, v.label);
    if (!a) return;
    const json& runs = grade::get(*a, "runs");
    const std::size_t np = v.data["plants"].size(), nr = v.data["references"].size();
    if (!runs.is_array() || runs.size() != np * nr) {
      grade::wrong(v.label + ": expected one run per plant and reference (" + std::to_string(np * nr) + ")");
      return;
    }
    const double t_end = grade::number(v.data["t_end"]), dt = grade::number(v.data["dt"]), t_tail = grade::number(v.data["t_tail"]);
    const VectorXd times = grade::vector(v.data["sample_times"], "sample_times");
    const auto steps = static_cast<Eigen::Index>(std::round(t_end / dt)), tail = static_cast<Eigen::Index>(std::round(t_tail / dt));
    for (std::size_t i = 0; i < np; ++i)
      for (std::size_t j = 0; j < nr; ++j) {
        const json& ref = v.data["references"][j];
        const std::string what = v.label + ", plant " + std::to_string(i + 1) + ", reference " + ref.dump();
        const VectorXd model = ex10_model(ref);
        const ctl::StateSpace P = ex10_plant(v.data["plants"][i]);
        const ctl::ServoDesign d = ctl::servo_place(P, model, ex10_poles(v.data, P.states() + model.size() - 1));
        const Ex10Ref e = ex10_exact(d, ref);
        VectorXd y(times.size()), err(times.size());
        for (Eigen::Index k = 0; k < times.size(); ++k) {
          const VectorXd o = e.C * ctl::expm(e.M * times(k)) * e.s0;
          y(k) = o(0);
          err(k) = o(1) - o(0);
        }
        // the tail on the grid: from t_tail, one step of e^{M dt} at a time
        const MatrixXd Phi = ctl::expm(e.M * dt);
        VectorXd s = ctl::expm(e.M * (tail * dt)) * e.s0;
        double tail_error = 0.0, final_error = 0.0;
        for (Eigen::Index k = tail; k <= steps; ++k) {
          const VectorXd o = e.C * s;
          final_error = o(1) - o(0);
          tail_error = std::max(tail_error, std::abs(final_error));
          s = Phi * s;
        }
        const json& run = runs[i * nr + j];
        // a zero-order hold (lsim's default) lags the ramp and the sine by about dt/2: allowed
        const double scale = std::max(1.0, y.cwiseAbs().maxCoeff());
        if (!grade::close(what + ": y at the sample times", grade::vector(grade::get(run, "y"), "y"), y, 0.0, 5e-3 * scale) ||
            !grade::close(what + ": e = y_d - y at the sample times", grade::vector(grade::get(run, "e"), "e"), err, 0.0, 5e-3 * scale) ||
            !grade::close(what + ": e(t_end)", grade::number(grade::get(run, "final_error")), final_error, 1e-3, 5e-3) ||
            !grade::close(what + ": max |e| for t >= t_tail", grade::number(grade::get(run, "tail_error")), tail_error, 1e-3, 5e-3))
          return;
      }
  }
}

// ---------------------------------------------------------------------------------------------
// 演習7
// ---------------------------------------------------------------------------------------------

json ex07_lecture() {
  return json::parse(R"({
    "A": [[0, 1, 3, -1], [0, -1, -2, 2], [-1, 0, -2, -1], [-1, 0, -3, 0]],
    "bs": [[1, 0, 0, 0], [0, 0, 1, 0]], "cs": [[0, 1, 0, 0], [1, 0, 0, 0]]})");
}

// Random variants: A = T J T⁻¹ with modes λ₁, λ₂ (real) and σ ± jω; b₁ reaches every mode, b₂
// misses one (a real mode or the pair), c₁ sees every mode, c₂ misses another one — so the
// answers are a mix of full and deficient ranks and of cancelled and kept modes.
json ex07_random(std::mt19937_64& g) {
  for (;;) {
    const double l1 = grade::uniform(g, -3.0, -0.3), l2 = grade::uniform(g, 0.2, 1.5), s = grade::uniform(g, -1.0, 0.5),
                 w = grade::uniform(g, 0.8, 2.0);
    MatrixXd J = MatrixXd::Zero(4, 4);
    J(0, 0) = l1;
    J(1, 1) = l2;
    J(2, 2) = J(3, 3) = s;
    J(2, 3) = w;
    J(3, 2) = -w;
    const MatrixXd T = random_matrix(g, 4, 4, -1.0, 1.0) + 1.5 * MatrixXd::Identity(4, 4);
    if (ctl::cond(T) > 10.0) continue;
    const MatrixXd Ti = T.inverse();
    VectorXd b1 = random_matrix(g, 4, 1, 0.5, 1.5).col(0), b2 = random_matrix(g, 4, 1, 0.5, 1.5).col(0);
    VectorXd c1 = random_matrix(g, 4, 1, 0.5, 1.5).col(0), c2 = random_matrix(g, 4, 1, 0.5, 1.5).col(0);
    const int hide_b = grade::uniform_int(g, 0, 2), hide_c = grade::uniform_int(g, 0, 2);
    // 0: λ₁, 1: λ₂, 2: the pair
    auto hide = [](VectorXd& v, int which) {
      if (which == 2) v(2) = v(3) = 0.0;
      else v(which) = 0.0;
    };
    hide(b2, hide_b);
    hide(c2, (hide_b + 1 + hide_c % 2) % 3);  // another mode than b₂'s
    const MatrixXd A = T * J * Ti;
    return {{"A", grade::to_json(A)},
            {"bs", json::array({grade::to_json(VectorXd(T * b1)), grade::to_json(VectorXd(T * b2))})},
            {"cs", json::array({grade::to_json(VectorXd(Ti.transpose() * c1)), grade::to_json(VectorXd(Ti.transpose() * c2))})}};
  }
}

struct Ex07Data {
  MatrixXd A;
  std::vector<MatrixXd> bs, cs;
};
Ex07Data ex07_data(const json& d) {
  Ex07Data p{grade::matrix(d["A"], "A"), {}, {}};
  for (const json& b : d["bs"]) p.bs.push_back(grade::vector(b, "b"));
  for (const json& c : d["cs"]) p.cs.push_back(grade::vector(c, "c").transpose());
  return p;
}

// An orthonormal basis of the range of M: its left singular vectors for the singular values
// above 1e-10·scale (scale: the size of the unreduced matrix M comes from, so that rounding left
// in a reduced block is not mistaken for a direction).
MatrixXd ex07_range(const MatrixXd& M, double scale) {
  return ctl::orth(M, 1e-10 * std::max(scale, 1e-300));
}

// The A of the controllable and observable part of (A, b, c) (Kalman decomposition by the SVD:
// the controllable subspace range ctrb, then the part of it seen from c); 0 x 0 when G = 0.
MatrixXd ex07_minimal_A(const MatrixXd& A, const MatrixXd& b, const MatrixXd& c) {
  const MatrixXd C = ctl::ctrb(A, b), Vc = ex07_range(C, C.norm());
  if (Vc.cols() == 0) return MatrixXd(0, 0);
  const MatrixXd Ac = Vc.transpose() * A * Vc, cc = c * Vc;
  const MatrixXd Vo = ex07_range(ctl::obsv(Ac, cc).transpose(), ctl::obsv(A, c).norm());
  return Vo.transpose() * Ac * Vo;
}

// The dimension of the controllable and observable part: the rank of the Hankel matrix obsv·ctrb,
// with a threshold relative to ‖obsv‖·‖ctrb‖ (the rounding of the product is of that size, far
// above eps·σ₁ of the product when obsv or ctrb is ill-conditioned).
int ex07_order(const MatrixXd& A, const MatrixXd& b, const MatrixXd& c) {
  const MatrixXd O = ctl::obsv(A, c), C = ctl::ctrb(A, b);
  return ctl::rank(O * C, 1e-10 * O.norm() * C.norm());
}

// A transfer function {num, den} of the answer against c(sI - A)⁻¹b.
bool same_tf_values(const std::string& what, const json& tf, const MatrixXd& A, const MatrixXd& b, const MatrixXd& c) {
  return same_values(what, tf_of(tf, what), [&](std::complex<double> s) { return ss_value(A, b, c, 0.0, s); });
}

// The degree of a polynomial once leading coefficients at rounding level (|p_k| <= 1e-9·max|p|) are dropped.
Eigen::Index effective_degree(const VectorXd& p) {
  const double big = p.cwiseAbs().maxCoeff();
  Eigen::Index k = 0;
  while (k < p.size() - 1 && std::abs(p(k)) <= 1e-9 * big) ++k;
  return p.size() - 1 - k;
}

// The ranks accepted for a controllability/observability matrix M of the random variants, whose
// modes are exactly hidden or well visible: the rank at 1e-10·‖M‖, or more when the extra singular
// values are at rounding level (below 1e-12·σ₁: rank() with an eps-sized default tolerance, as
// MATLAB's rank, may count those).
bool ex07_rank_ok(const std::string& what, const json& got, const MatrixXd& M) {
  const VectorXd sv = ctl::singular_values(M);
  const int want = ctl::rank(M, 1e-10 * M.norm());
  const double r = grade::number(got);
  for (int k = want; k <= static_cast<int>(sv.size()); ++k) {
    if (k > want && !(sv(k - 1) <= 1e-12 * sv(0))) break;
    if (r == k) return true;
  }
  return grade::close(what, r, want, 0.0, 0.0);
}

// 演習7-1, 7-2: one answer {rank, <verdict>} per pair, checked against the rank of its matrix
// (controllability or observability); the verdict must be true exactly when the rank is n. False
// (after grade::wrong) at the first wrong answer.
bool ex07_check_ranks(const json& answer, const std::vector<MatrixXd>& matrices, const std::vector<std::string>& pair_names,
                      const std::string& matrix_name, const std::string& verdict_key, Eigen::Index n, const std::string& label) {
  const json& pairs = grade::get(answer, "pairs");
  if (!pairs.is_array() || pairs.size() != matrices.size()) {
    grade::wrong(label + ": expected one answer per " + (verdict_key == "controllable" ? "b" : "c"));
    return false;
  }
  for (std::size_t k = 0; k < matrices.size(); ++k) {
    const std::string what = label + ", " + pair_names[k];
    if (!ex07_rank_ok(what + ": rank of the " + matrix_name, grade::get(pairs[k], "rank"), matrices[k])) return false;
    const int rank = static_cast<int>(grade::number(grade::get(pairs[k], "rank")));
    const json& verdict = grade::get(pairs[k], verdict_key);
    if (!verdict.is_boolean() || verdict.get<bool>() != (rank == n)) {
      grade::wrong(what + ": " + verdict_key + " must be " + std::string(rank == n ? "true" : "false"));
      return false;
    }
  }
  return true;
}

TEST(ex07, item1_controllability) {
  GRADE(2, "演習7-1: for each b of bs, the rank of the controllability matrix [b, Ab, ..., A^(n-1)b] and whether (A, b) "
           "is controllable (rank n). Reread 7-1 (7-5); ctl::ctrb and ctl::rank, or ctl::controllable_rank.");
  for (const grade::Variant& v : variants(ex07_lecture(), "ex07.item1", ex07_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("1", v.data, v.label);
    if (!a) return;
    const Ex07Data d = ex07_data(v.data);
    std::vector<MatrixXd> matrices;
    std::vector<std::string> names;
    for (std::size_t j = 0; j < d.bs.size(); ++j) {
      matrices.push_back(ctl::ctrb(d.A, d.bs[j]));
      names.push_back("(A, b" + std::to_string(j + 1) + ")");
    }
    if (!ex07_check_ranks(*a, matrices, names, "controllability matrix", "controllable", d.A.rows(), v.label)) return;
  }
}

TEST(ex07, item2_observability) {
  GRADE(2, "演習7-2: for each c of cs, the rank of the observability matrix [c; cA; ...; cA^(n-1)] and whether (c, A) "
           "is observable (rank n). Reread 7-2 (7-12); ctl::obsv and ctl::rank, or ctl::observable_rank.");
  for (const grade::Variant& v : variants(ex07_lecture(), "ex07.item2", ex07_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("2", v.data, v.label);
    if (!a) return;
    const Ex07Data d = ex07_data(v.data);
    std::vector<MatrixXd> matrices;
    std::vector<std::string> names;
    for (std::size_t i = 0; i < d.cs.size(); ++i) {
      matrices.push_back(ctl::obsv(d.A, d.cs[i]));
      names.push_back("(c" + std::to_string(i + 1) + ", A)");
    }
    if (!ex07_check_ranks(*a, matrices, names, "observability matrix", "observable", d.A.rows(), v.label)) return;
  }
}

TEST(ex07, item3_transfer_functions) {
  GRADE(4, "演習7-3: for every c of cs and b of bs, c(sI - A)^-1 b with the denominator |sI - A| (raw), and the same "
           "function with the uncontrollable and unobservable modes cancelled (minimal: the denominator has the degree "
           "of the controllable and observable part). Reread 3-3 (3-20) and 7-1, 7-2; ctl::ss2tf, ctl::minreal or "
           "ctl::controllability_staircase.");
  for (const grade::Variant& v : variants(ex07_lecture(), "ex07.item3", ex07_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("3", v.data, v.label);
    if (!a) return;
    const Ex07Data d = ex07_data(v.data);
    const json& pairs = grade::get(*a, "pairs");
    if (!pairs.is_array() || pairs.size() != d.bs.size() * d.cs.size()) {
      grade::wrong(v.label + ": expected one answer per pair (c, b)");
      return;
    }
    for (std::size_t i = 0; i < d.cs.size(); ++i)
      for (std::size_t j = 0; j < d.bs.size(); ++j) {
        const json& p = pairs[i * d.bs.size() + j];
        const std::string what = v.label + ", (c" + std::to_string(i + 1) + ", A, b" + std::to_string(j + 1) + ")";
        const json& raw = grade::get(p, "raw");
        if (!same_tf_values(what + ", raw", raw, d.A, d.bs[j], d.cs[i])) return;
        if (!grade::same_polynomial(what + ", raw: the denominator |sI - A|", grade::vector(grade::get(raw, "den"), "den"),
                                    ctl::charpoly(d.A), 1e-8))
          return;
        const json& minimal = grade::get(p, "minimal");
        if (!same_tf_values(what + ", minimal", minimal, d.A, d.bs[j], d.cs[i])) return;
        const int order = ex07_order(d.A, d.bs[j], d.cs[i]);
        const Eigen::Index deg = effective_degree(grade::vector(grade::get(minimal, "den"), "den"));
        if (deg != order) {
          grade::wrong(what + ", minimal: the denominator has degree " + std::to_string(deg) + ", expected " +
                       std::to_string(order) + " (the dimension of the controllable and observable part)");
          return;
        }
      }
  }
}

TEST(ex07, item4_poles) {
  GRADE(2, "演習7-4: i) the n roots of |sI - A| = 0; ii) for every pair (c, b) the roots of the denominator of its minimal "
           "transfer function (item 3). Reread 5-1 and 7-1, 7-2; ctl::roots(ctl::charpoly(A)), ctl::roots(G.den).");
  for (const grade::Variant& v : variants(ex07_lecture(), "ex07.item4", ex07_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("4", v.data, v.label);
    if (!a) return;
    const Ex07Data d = ex07_data(v.data);
    const json& pairs = grade::get(*a, "pairs");
    if (!pairs.is_array() || pairs.size() != d.bs.size() * d.cs.size()) {
      grade::wrong(v.label + ": expected one answer per pair (c, b)");
      return;
    }
    for (std::size_t i = 0; i < d.cs.size(); ++i)
      for (std::size_t j = 0; j < d.bs.size(); ++j) {
        const json& p = pairs[i * d.bs.size() + j];
        const std::string what = v.label + ", (c" + std::to_string(i + 1) + ", A, b" + std::to_string(j + 1) + ")";
        if (!grade::same_roots(what + ": i) roots of |sI - A|", grade::complex_vector(grade::get(p, "from_A"), "from_A"),
                               ctl::charpoly(d.A), 1e-7))
          return;
        const MatrixXd Am = ex07_minimal_A(d.A, d.bs[j], d.cs[i]);
        const VectorXcd got = grade::complex_vector(grade::get(p, "from_tf"), "from_tf");
        if (got.size() != Am.rows()) {
          grade::wrong(what + ": ii) " + std::to_string(got.size()) + " poles of the minimal transfer function, expected " +
                       std::to_string(Am.rows()));
          return;
        }
        if (Am.rows() > 0 && !grade::same_roots(what + ": ii) poles of the minimal transfer function", got, ctl::charpoly(Am), 1e-6))
          return;
      }
  }
}

// ---------------------------------------------------------------------------------------------
// 演習5
// ---------------------------------------------------------------------------------------------

json ex05_lecture() {
  return json::parse(R"({
    "denominators": [[1, 2], [1, 0, 2], [1, 1, 2], [1, 1, 1, 2], [1, 1, 1, 1, 2], [1, 1, 1, 1, 1, 2],
                     [1, 2], [1, 0], [1, -2], [1, 3, 2], [1, 2, 1], [1, 1, 1], [1, 0, 1], [1, -1, 1], [1, 1, -2]],
    "characteristic": [[1, 1, 1, -1], [1, 1, 1, 1, 1, 1]],
    "A": [[0, 1, 3, -1], [0, -1, -2, 2], [-1, 0, -2, -1], [-1, 0, -3, 0]]})");
}

// A polynomial from factors: (s + a) with a random sign, (s² + 2ζω s + ω²) stable or not, and, when
// `axis`, possibly s or s² + w² (simple roots on the imaginary axis).
struct Ex05Poly {
  VectorXd p;
  std::string verdict;
};
Ex05Poly ex05_polynomial(std::mt19937_64& g, bool axis) {
  auto r1 = [&](double lo, double hi) { return std::round(grade::uniform(g, lo, hi) * 10.0) / 10.0; };
  VectorXd p = VectorXd::Ones(1);
  bool right = false, on_axis = false;
  const int factors = grade::uniform_int(g, 1, 3);
  for (int k = 0; k < factors; ++k) {
    VectorXd f;
    const int kind = grade::uniform_int(g, 0, axis ? 3 : 1);
    if (kind == 0) {
      const double a = r1(0.5, 3.0) * (grade::uniform(g, 0.0, 1.0) < 0.3 ? -1.0 : 1.0);
      right = right || a < 0;
      f = (VectorXd(2) << 1, a).finished();
    } else if (kind == 1) {
      const double b = r1(-2.0, 2.0), c = r1(0.5, 4.0);
      if (b == 0.0) continue;
      right = right || b < 0;
      f = (VectorXd(3) << 1, b, c).finished();
    } else if (!on_axis) {
      on_axis = true;  // one factor on the axis at most: no repeated imaginary root
      f = kind == 2 ? (VectorXd(2) << 1, 0).finished() : (VectorXd(3) << 1, 0, r1(0.5, 4.0)).finished();
    } else {
      continue;
    }
    p = ctl::conv(p, f);
  }
  if (p.size() < 2) p = (VectorXd(2) << 1, 1).finished();
  return {p, right ? "unstable" : on_axis ? "marginal" : "stable"};
}

json ex05_random(std::mt19937_64& g) {
  json dens = json::array(), chars = json::array();
  for (int k = 0; k < 6; ++k) dens.push_back(grade::to_json(ex05_polynomial(g, true).p));
  for (int k = 0; k < 3; ++k) chars.push_back(grade::to_json(ex05_polynomial(g, false).p));
  return {{"denominators", dens}, {"characteristic", chars}, {"A", grade::to_json(random_matrix(g, 4, 4))}};
}

// The verdict of 1/p from its roots: the same rule as the lecture's 5-1, decided here.
std::string ex05_verdict(const VectorXd& p) {
  const VectorXcd z = ctl::roots(p);
  auto on_axis = [](std::complex<double> s) { return std::abs(s.real()) <= 1e-7 * std::max(1.0, std::abs(s)); };
  bool right = false, axis = false, repeated = false;
  for (Eigen::Index i = 0; i < z.size(); ++i) {
    if (on_axis(z(i))) {
      axis = true;
      for (Eigen::Index j = 0; j < i; ++j)
        if (on_axis(z(j)) && std::abs(z(i) - z(j)) <= 1e-5 * std::max(1.0, std::abs(z(i)))) repeated = true;
    } else if (z(i).real() > 0) {
      right = true;
    }
  }
  return right || repeated ? "unstable" : axis ? "marginal" : "stable";
}

TEST(ex05, item1_poles) {
  GRADE(3, "演習5-1: for each denominator, the poles of 1/den(s) and the verdict: stable (all Re < 0), marginal (simple "
           "poles on the imaginary axis, none with Re > 0) or unstable. Reread 5-1; ctl::roots(den) or ctl::pole.");
  for (const grade::Variant& v : variants(ex05_lecture(), "ex05.item1", ex05_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("1", v.data, v.label);
    if (!a) return;
    const json& systems = grade::get(*a, "systems");
    if (!systems.is_array() || systems.size() != v.data["denominators"].size()) {
      grade::wrong(v.label + ": expected one answer per denominator");
      return;
    }
    for (std::size_t k = 0; k < systems.size(); ++k) {
      const VectorXd den = grade::vector(v.data["denominators"][k], "den");
      const std::string what = v.label + ", 1/(" + program::format_polynomial(den) + ")";
      if (!grade::same_roots(what + ": poles", grade::complex_vector(grade::get(systems[k], "poles"), "poles"), den, 1e-8)) return;
      const json& verdict = grade::get(systems[k], "verdict");
      const std::string want = ex05_verdict(den);
      if (!verdict.is_string() || verdict.get<std::string>() != want) {
        grade::wrong(what + ": the verdict is '" + want + "', your answer " + verdict.dump());
        return;
      }
    }
  }
}

TEST(ex05, item2_stability) {
  GRADE(2, "演習5-2: for each characteristic equation, the number of roots with Re > 0 and whether the system is stable. "
           "Reread 5-2, 5-3 (the Routh criterion); ctl::routh(p).sign_changes, or the real parts of ctl::roots(p).");
  for (const grade::Variant& v : variants(ex05_lecture(), "ex05.item2", ex05_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("2", v.data, v.label);
    if (!a) return;
    const json& eqs = grade::get(*a, "equations");
    if (!eqs.is_array() || eqs.size() != v.data["characteristic"].size()) {
      grade::wrong(v.label + ": expected one answer per characteristic equation");
      return;
    }
    for (std::size_t k = 0; k < eqs.size(); ++k) {
      const VectorXd p = grade::vector(v.data["characteristic"][k], "p");
      const VectorXcd z = ctl::roots(p);
      int rhp = 0;
      for (Eigen::Index i = 0; i < z.size(); ++i) rhp += z(i).real() > 0 ? 1 : 0;
      const std::string what = v.label + ", " + program::format_polynomial(p) + " = 0";
      if (!grade::close(what + ": roots with Re > 0", grade::number(grade::get(eqs[k], "right_half_plane")), rhp, 0.0, 0.0)) return;
      const json& stable = grade::get(eqs[k], "stable");
      if (!stable.is_boolean() || stable.get<bool>() != (rhp == 0)) {
        grade::wrong(what + ": stable must be " + std::string(rhp == 0 ? "true" : "false"));
        return;
      }
    }
  }
}

TEST(ex05, item3_matrix_poles) {
  GRADE(2, "演習5-3: |sI - A| (descending coefficients) and its roots, the poles of x' = Ax. Reread 5-1; ctl::charpoly(A), "
           "ctl::roots or A.eigenvalues().");
  for (const grade::Variant& v : variants(ex05_lecture(), "ex05.item3", ex05_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("3", v.data, v.label);
    if (!a) return;
    const VectorXd p = ctl::charpoly(grade::matrix(v.data["A"], "A"));
    if (!grade::same_polynomial(v.label + ": |sI - A|", grade::vector(grade::get(*a, "charpoly"), "charpoly"), p, 1e-9)) return;
    if (!grade::same_roots(v.label + ": poles", grade::complex_vector(grade::get(*a, "poles"), "poles"), p, 1e-7)) return;
  }
}

// ---------------------------------------------------------------------------------------------
// 演習4
// ---------------------------------------------------------------------------------------------

json ex04_lecture() {
  return json::parse(R"({
    "A": [[0, 1], [-1, -1]], "times": [0, 0.5, 1, 2],
    "taylor_t": 0.1, "taylor_tolerance": 0.05, "taylor_max_order": 6,
    "ode": [1, 1, 1], "u": 1, "t_end": 15, "dt": 0.01, "sample_times": [1, 2, 5, 10],
    "cases": [[4, 1], [2, 1], [1, 1]]})");
}

double round_to(double x, double step) { return std::round(x / step) * step; }

// Random variants: a 2 x 2 or 3 x 3 A with well separated eigenvalues, other times, series time and
// tolerance; a stable a2 y'' + a1 y' + a0 y = u; the three kinds of 1/(s² + as + b) in a random
// order (the double pole with a = 2k, b = k², k a multiple of 1/2, so that a² = 4b exactly).
json ex04_random(std::mt19937_64& g) {
  const Eigen::Index n = grade::uniform_int(g, 2, 3);
  MatrixXd A;
  for (;;) {
    A = random_matrix(g, n, n);
    const VectorXcd e = ctl::roots(ctl::charpoly(A));
    double gap = INFINITY;
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < i; ++j) gap = std::min(gap, std::abs(e(i) - e(j)));
    if (gap > 0.2 && e.real().maxCoeff() < 1.0) break;
  }
  auto r = [&](double lo, double hi, double step) { return round_to(grade::uniform(g, lo, hi), step); };
  const double b_real = r(0.3, 2.0, 0.1), b_complex = r(0.5, 3.0, 0.1), k = 0.5 * grade::uniform_int(g, 1, 5);
  json cases = json::array({json::array({round_to(2.0 * std::sqrt(b_real) * grade::uniform(g, 1.3, 2.0), 0.1), b_real}),
                            json::array({2.0 * k, k * k}),
                            json::array({round_to(2.0 * std::sqrt(b_complex) * grade::uniform(g, 0.1, 0.7), 0.1), b_complex})});
  std::shuffle(cases.begin(), cases.end(), g);
  const double tolerances[] = {0.05, 0.01, 1e-3, 1e-4};
  return {{"A", grade::to_json(A)},
          {"times", {0.0, r(0.1, 0.9, 0.01), r(1.0, 2.0, 0.01), r(2.0, 3.0, 0.01)}},
          {"taylor_t", r(0.05, 0.5, 0.01)},
          {"taylor_tolerance", tolerances[grade::uniform_int(g, 0, 3)]},
          {"taylor_max_order", 8},
          {"ode", {r(0.5, 2.0, 0.1), r(0.3, 3.0, 0.1), r(0.3, 3.0, 0.1)}},
          {"u", r(0.5, 3.0, 0.1)},
          {"sample_times", {r(0.3, 2.0, 0.01), r(2.0, 4.0, 0.01), r(4.0, 8.0, 0.01), r(8.0, 14.0, 0.01)}},
          {"cases", cases}};
}

// The step response y(t) = u·c x(t) of a2 y'' + a1 y' + a0 y = u at the times, by the exact exponential of the
// companion form (x = (y, ẏ)).
VectorXd ex04_step(const VectorXd& ode, double u, const VectorXd& times) {
  MatrixXd A(2, 2), b(2, 1);
  A << 0, 1, -ode(2) / ode(0), -ode(1) / ode(0);
  b << 0, u / ode(0);
  VectorXd y(times.size());
  for (Eigen::Index k = 0; k < times.size(); ++k) y(k) = step_state(A, b, times(k))(0);
  return y;
}

TEST(ex04, item1_exponential) {
  GRADE(1, "演習4-1 1): e^{At} at each of the times (the identity at t = 0, (4-4)). Reread 4-1 (4-3); ctl::expm(A * t).");
  for (const grade::Variant& v : variants(ex04_lecture(), "ex04.item1", ex04_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("1", v.data, v.label);
    if (!a) return;
    const MatrixXd A = grade::matrix(v.data["A"], "A");
    const json& list = grade::get(*a, "exponentials");
    if (!list.is_array() || list.size() != v.data["times"].size()) {
      grade::wrong(v.label + ": expected one e^{At} per time");
      return;
    }
    for (std::size_t k = 0; k < list.size(); ++k) {
      const double t = v.data["times"][k].get<double>();
      if (!grade::close(v.label + ": e^{At} at t = " + std::to_string(t), grade::matrix(grade::get(list[k], "expm"), "expm"),
                        ctl::expm(A * t), 1e-9, 1e-12))
        return;
    }
  }
}

TEST(ex04, item2_taylor_series) {
  GRADE(2, "演習4-1 2): the relative error ‖T_n - e^{At}‖_F/‖e^{At}‖_F (Frobenius norm) of the series (4-3) cut after "
           "(At)^n/n!, for n = 0 .. taylor_max_order, and the smallest n with error <= taylor_tolerance. Reread 4-1 (4-3); "
           "ctl::expm_taylor(A * t, n) and ctl::expm.");
  for (const grade::Variant& v : variants(ex04_lecture(), "ex04.item2", ex04_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("2", v.data, v.label);
    if (!a) return;
    const MatrixXd At = grade::matrix(v.data["A"], "A") * v.data["taylor_t"].get<double>();
    const int max_order = v.data["taylor_max_order"].get<int>();
    const double tol = v.data["taylor_tolerance"].get<double>();
    const MatrixXd E = ctl::expm(At);
    // the partial sums, term by term
    MatrixXd term = MatrixXd::Identity(At.rows(), At.cols()), sum = term;
    VectorXd errors(max_order + 1);
    int order = -1;
    for (int n = 0; n <= max_order; ++n) {
      if (n > 0) {
        term = term * At / n;
        sum += term;
      }
      errors(n) = (sum - E).norm() / E.norm();
      if (order < 0 && errors(n) <= tol) order = n;
    }
    if (!grade::close(v.label + ": the relative errors for n = 0 .. " + std::to_string(max_order),
                      grade::vector(grade::get(*a, "errors"), "errors"), errors, 1e-6, 1e-13))
      return;
    if (!grade::close(v.label + ": the smallest n with error <= " + std::to_string(tol), grade::number(grade::get(*a, "order")), order,
                      0.0, 0.0))
      return;
  }
}

TEST(ex04, item3_identities) {
  GRADE(3, "演習4-1 3)-5): at each time (e^{At})^-1 and e^{-At} (4-5), d/dt e^{At} (a difference quotient) and Ae^{At} "
           "(4-7), and the inverse Laplace transform of (sI - A)^-1 entry by entry (4-6). Reread 4-1; ctl::expm, "
           "ctl::ss2tf, ctl::residue, ctl::impulse_from_residues.");
  for (const grade::Variant& v : variants(ex04_lecture(), "ex04.item3", ex04_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("3", v.data, v.label);
    if (!a) return;
    const MatrixXd A = grade::matrix(v.data["A"], "A");
    const json& list = grade::get(*a, "identities");
    if (!list.is_array() || list.size() != v.data["times"].size()) {
      grade::wrong(v.label + ": expected one answer per time");
      return;
    }
    for (std::size_t k = 0; k < list.size(); ++k) {
      const double t = v.data["times"][k].get<double>();
      const std::string at = v.label + ", t = " + std::to_string(t);
      const MatrixXd E = ctl::expm(A * t), Einv = ctl::expm(-A * t);
      auto m = [&](const char* key) { return grade::matrix(grade::get(list[k], key), key); };
      if (!grade::close(at + ": 3) (e^{At})^-1", m("inverse"), Einv, 1e-8, 1e-12)) return;
      if (!grade::close(at + ": 3) e^{-At}", m("exp_minus"), Einv, 1e-9, 1e-12)) return;
      if (!grade::close(at + ": 4) d/dt e^{At}", m("derivative"), A * E, 1e-5, 1e-8)) return;
      if (!grade::close(at + ": 4) A e^{At}", m("A_exp"), A * E, 1e-9, 1e-12)) return;
      if (!grade::close(at + ": 5) the inverse Laplace transform of (sI - A)^-1", m("inverse_laplace"), E, 1e-7, 1e-10)) return;
    }
  }
}

TEST(ex04, item4_three_ways) {
  GRADE(3, "演習4-2: the step response of a2 y'' + a1 y' + a0 y = u from rest three ways: i) the ODE's solution, ii) G(s) "
           "and the inverse Laplace transform of G(s)u/s, iii) a state equation (any realization of G) and its solution. "
           "Reread 3-2, 4-1, 4-2; ctl::roots, ctl::tf, ctl::residue, ctl::impulse_from_residues, ctl::tf2ss, ctl::lsim.");
  for (const grade::Variant& v : variants(ex04_lecture(), "ex04.item4", ex04_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("4", v.data, v.label);
    if (!a) return;
    const VectorXd ode = grade::vector(v.data["ode"], "ode"), times = grade::vector(v.data["sample_times"], "sample_times");
    const Tf G = [&](std::complex<double> s) { return 1.0 / ctl::polyval(ode, s); };
    if (!same_values(v.label + ": ii) G(s)", tf_of(grade::get(*a, "G"), "G"), G)) return;
    if (!same_realization(v.label + ": iii) the state equation", grade::get(*a, "state_space"), G, 2)) return;
    const VectorXd y = ex04_step(ode, v.data["u"].get<double>(), times);
    for (const char* key : {"y_ode", "y_laplace", "y_state"})
      if (!grade::close(v.label + ": " + key + " at the sample times", grade::vector(grade::get(*a, key), key), y, 1e-6, 1e-9)) return;
  }
}

TEST(ex04, item5_second_order) {
  GRADE(2, "演習4-3, 4-4: for each [a, b], the poles of 1/(s^2 + as + b), their kind (real: a^2 > 4b, double: a^2 = 4b, "
           "complex: a^2 < 4b) and the unit-step response at the sample times. Reread 4-3; ctl::roots, ctl::step.");
  for (const grade::Variant& v : variants(ex04_lecture(), "ex04.item5", ex04_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("5", v.data, v.label);
    if (!a) return;
    const json& cases = grade::get(*a, "cases");
    if (!cases.is_array() || cases.size() != v.data["cases"].size()) {
      grade::wrong(v.label + ": expected one answer per case");
      return;
    }
    const VectorXd times = grade::vector(v.data["sample_times"], "sample_times");
    for (std::size_t k = 0; k < cases.size(); ++k) {
      const double ca = v.data["cases"][k][0].get<double>(), cb = v.data["cases"][k][1].get<double>();
      const VectorXd den = (VectorXd(3) << 1, ca, cb).finished();
      const std::string what = v.label + ", 1/(" + program::format_polynomial(den) + ")";
      if (!grade::same_roots(what + ": poles", grade::complex_vector(grade::get(cases[k], "poles"), "poles"), den, 1e-8)) return;
      const double disc = ca * ca - 4.0 * cb;
      const std::string kind = disc == 0.0 ? "double" : disc > 0.0 ? "real" : "complex";
      const json& got = grade::get(cases[k], "kind");
      if (!got.is_string() || got.get<std::string>() != kind) {
        grade::wrong(what + ": the kind is '" + kind + "' (a^2 - 4b = " + std::to_string(disc) + "), your answer " + got.dump());
        return;
      }
      if (!grade::close(what + ": y at the sample times", grade::vector(grade::get(cases[k], "y"), "y"), ex04_step(den, 1.0, times),
                        1e-6, 1e-9))
        return;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// 演習6
// ---------------------------------------------------------------------------------------------

json ex06_lecture() {
  return json::parse(R"({
    "plant": {"num": [1], "den": [1, -0.5]}, "gains": [0.25, 1, 1.5, 2, 3, 10],
    "t_end": 10, "dt": 0.01, "sample_times": [0.5, 1, 2, 5, 10],
    "inner_gain": 1.5, "pid_sets": [[1, 0, 0], [4, 0, 0], [0, 1, 0], [0, 0, 1], [2, 1, 0], [2, 1, 0.5], [10, 10, 0]],
    "pid": [1, 1, 1], "settling_time": 1,
    "bode": [{"num": [1], "den": [1, 0]}, {"num": [1, 0], "den": [1]}, {"num": [1], "den": [1, 1]}, {"num": [1, 1], "den": [1]},
             {"num": [1], "den": [1, 1, 1]}, {"num": [1, 1], "den": [1, 1, 1]}, {"num": [1], "den": [1, 1, 1, 2]}],
    "frequencies": [0.1, 1, 10]})");
}

// Random variants: G = g/(s - p) with the inner loop stable (K_inner > p); gains K on both sides of
// p (no pole within 0.2 of the axis); PID sets with some gains 0; Bode data of random first, second
// and third order loops (some unstable, some with zeros) and an improper one.
json ex06_random(std::mt19937_64& g) {
  auto r = [&](double lo, double hi) { return round_to(grade::uniform(g, lo, hi), 0.05); };
  const double p = r(-1.0, 1.0), gain = r(0.5, 2.0), inner = round_to(p / gain + grade::uniform(g, 0.5, 2.5) / gain, 0.05);
  json gains = json::array();
  while (gains.size() < 5) {
    const double K = r(-0.5, 4.0);
    if (std::abs(gain * K - p) > 0.2) gains.push_back(K);
  }
  json sets = json::array();
  for (int k = 0; k < 5; ++k) {
    const int pattern = grade::uniform_int(g, 1, 7);  // bits: which of K_P, K_I, K_D are nonzero
    sets.push_back({pattern & 1 ? r(0.5, 10.0) : 0.0, pattern & 2 ? r(0.5, 10.0) : 0.0, pattern & 4 ? r(0.1, 2.0) : 0.0});
  }
  auto poly = [&](int degree) {
    json c = json::array({1.0});
    for (int k = 0; k < degree; ++k) c.push_back(r(-1.0, 3.0));
    return c;
  };
  json bode = json::array({json{{"num", {r(0.5, 3.0)}}, {"den", poly(1)}}, json{{"num", {r(0.5, 3.0), r(0.2, 2.0)}}, {"den", poly(2)}},
                           json{{"num", {r(1.0, 5.0)}}, {"den", poly(3)}}, json{{"num", {r(2.0, 8.0)}}, {"den", {1.0, r(0.5, 2.0), r(0.5, 2.0), 0.0}}},
                           json{{"num", {1.0, r(0.2, 2.0)}}, {"den", {r(0.5, 2.0)}}}});
  return {{"plant", {{"num", {gain}}, {"den", {1.0, -p}}}},
          {"gains", gains},
          {"sample_times", {r(0.1, 1.0), r(1.0, 3.0), r(3.0, 6.0), r(6.0, 10.0)}},
          {"inner_gain", inner},
          {"pid_sets", sets},
          {"pid", {r(0.5, 5.0), r(0.5, 5.0), r(0.1, 2.0)}},
          {"settling_time", r(0.3, 3.0)},
          {"bode", bode},
          {"frequencies", {r(0.05, 0.5), r(0.5, 2.0), r(2.0, 20.0)}}};
}

// The closed loop T = CP/(1 + CP) of 図 6-2 (P = G/(1 + K_inner G), C = K_P + K_I/s + K_D s) as
// polynomials, without the factor s in C when K_I = 0 (so no cancelled pole at 0).
struct Ex06Tf {
  VectorXd num, den;
};
Ex06Tf ex06_pid_loop(const VectorXd& nG, const VectorXd& dG, double inner, const VectorXd& k) {
  const VectorXd nP = nG, dP = ctl::polyadd(dG, inner * nG);
  const VectorXd nC = ctl::trim_leading_zeros(k(1) != 0.0 ? (VectorXd(3) << k(2), k(0), k(1)).finished() : (VectorXd(2) << k(2), k(0)).finished());
  const VectorXd dC = k(1) != 0.0 ? (VectorXd(2) << 1, 0).finished() : VectorXd::Ones(1);
  const VectorXd num = ctl::conv(nC, nP);
  return {num, ctl::trim_leading_zeros(ctl::polyadd(ctl::conv(dC, dP), num))};
}

// A loop of items 1 and 2 against T = num/den: the transfer function by its values, the poles, the
// verdict, y and e at the sample times (exact exponential of a realization) and the steady-state error.
bool ex06_check_loop(const std::string& what, const json& got, const Ex06Tf& T, const VectorXd& times) {
  if (!same_values(what + ": T(s)", tf_of(grade::get(got, "T"), what + ": T"),
                   [&](std::complex<double> s) { return ctl::polyval(T.num, s) / ctl::polyval(T.den, s); }))
    return false;
  const ctl::TransferFunction Tm = ctl::minreal(ctl::tf(T.num, T.den));
  if (!grade::same_roots(what + ": the poles", grade::complex_vector(grade::get(got, "poles"), "poles"), Tm.den, 1e-8)) return false;
  const VectorXcd z = ctl::roots(Tm.den);
  const bool stable = z.real().maxCoeff() < 0.0;
  const json& verdict = grade::get(got, "stable");
  if (!verdict.is_boolean() || verdict.get<bool>() != stable)
    return grade::wrong(what + ": stable must be " + std::string(stable ? "true" : "false"));
  const ctl::StateSpace sys = ctl::tf2ss(Tm);
  VectorXd y(times.size());
  for (Eigen::Index k = 0; k < times.size(); ++k) y(k) = (sys.C * step_state(sys.A, sys.B, times(k)))(0) + sys.D(0, 0);
  const double scale = std::max(1.0, y.cwiseAbs().maxCoeff());
  if (!grade::close(what + ": y at the sample times", grade::vector(grade::get(got, "y"), "y"), y, 0.0, 1e-6 * scale)) return false;
  if (!grade::close(what + ": e = r - y at the sample times", grade::vector(grade::get(got, "e"), "e"), VectorXd::Ones(y.size()) - y,
                    0.0, 1e-6 * scale))
    return false;
  const double e = grade::number(grade::get(got, "steady_state_error"));
  if (!stable) {
    if (std::isfinite(e)) return grade::wrong(what + ": the loop is unstable, there is no steady-state error (expected NaN)");
    return true;
  }
  return grade::close(what + ": the steady-state error 1 - T(0)", e, 1.0 - Tm.num(Tm.num.size() - 1) / Tm.den(Tm.den.size() - 1), 0.0,
                      1e-9);
}

TEST(ex06, item1_static_feedback) {
  GRADE(2, "演習6-1: for each K, the loop of u = r - Ky around G: T = G/(1 + KG), its poles and stability, y and e = 1 - y "
           "of the unit step at the sample times, the steady-state error (NaN when unstable). Reread 6-1, 6-2 (6-3), "
           "(6-4); ctl::feedback, ctl::pole, ctl::step, ctl::dcgain.");
  for (const grade::Variant& v : variants(ex06_lecture(), "ex06.item1", ex06_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("1", v.data, v.label);
    if (!a) return;
    const json& loops = grade::get(*a, "loops");
    if (!loops.is_array() || loops.size() != v.data["gains"].size()) {
      grade::wrong(v.label + ": expected one loop per K");
      return;
    }
    const VectorXd nG = grade::vector(v.data["plant"]["num"], "num"), dG = grade::vector(v.data["plant"]["den"], "den");
    for (std::size_t k = 0; k < loops.size(); ++k) {
      const double K = v.data["gains"][k].get<double>();
      if (!ex06_check_loop(v.label + ", K = " + std::to_string(K), loops[k], {nG, ctl::polyadd(dG, K * nG)},
                           grade::vector(v.data["sample_times"], "sample_times")))
        return;
    }
  }
}

TEST(ex06, item2_pid_variations) {
  GRADE(3, "演習6-2: for each (K_P, K_I, K_D), the loop of 図 6-2 (plant G/(1 + K G), C = K_P + K_I/s + K_D s): T, its poles "
           "(no cancelled pairs), stability, y and e at the sample times, the steady-state error (6-8)-(6-10). Reread 6-3; "
           "ctl::feedback, ctl::series, ctl::minreal, ctl::step, ctl::dcgain.");
  for (const grade::Variant& v : variants(ex06_lecture(), "ex06.item2", ex06_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("2", v.data, v.label);
    if (!a) return;
    const json& loops = grade::get(*a, "loops");
    if (!loops.is_array() || loops.size() != v.data["pid_sets"].size()) {
      grade::wrong(v.label + ": expected one loop per gain set");
      return;
    }
    const VectorXd nG = grade::vector(v.data["plant"]["num"], "num"), dG = grade::vector(v.data["plant"]["den"], "den");
    for (std::size_t k = 0; k < loops.size(); ++k) {
      const VectorXd gains = grade::vector(v.data["pid_sets"][k], "gains");
      if (!ex06_check_loop(v.label + ", (K_P, K_I, K_D) = " + v.data["pid_sets"][k].dump(), loops[k],
                           ex06_pid_loop(nG, dG, v.data["inner_gain"].get<double>(), gains),
                           grade::vector(v.data["sample_times"], "sample_times")))
        return;
    }
  }
}

TEST(ex06, item3_pid_design) {
  GRADE(3, "演習6-3: Y(s)/R(s) of 図 6-2 with C = K_P + K_I/s + K_D s for the gains `pid`; then gains of your choice with "
           "zero steady-state error, a stable loop and a 2 % settling time <= settling_time, and that loop's poles. Reread "
           "6-3 (6-5)-(6-9); ctl::feedback, ctl::series, ctl::stepinfo, ctl::pole.");
  for (const grade::Variant& v : variants(ex06_lecture(), "ex06.item3", ex06_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("3", v.data, v.label);
    if (!a) return;
    const VectorXd nG = grade::vector(v.data["plant"]["num"], "num"), dG = grade::vector(v.data["plant"]["den"], "den");
    const double inner = v.data["inner_gain"].get<double>();
    const Ex06Tf T = ex06_pid_loop(nG, dG, inner, grade::vector(v.data["pid"], "pid"));
    if (!same_values(v.label + ": Y(s)/R(s)", tf_of(grade::get(*a, "T"), "T"),
                     [&](std::complex<double> s) { return ctl::polyval(T.num, s) / ctl::polyval(T.den, s); }))
      return;
    const json& tuned = grade::get(*a, "tuned");
    const VectorXd k = grade::vector(grade::get(tuned, "gains"), "gains");
    if (k.size() != 3 || !k.allFinite()) {
      grade::wrong(v.label + ": the tuned gains must be three numbers (K_P, K_I, K_D)");
      return;
    }
    const Ex06Tf Tt = ex06_pid_loop(nG, dG, inner, k);
    const ctl::TransferFunction Tm = ctl::minreal(ctl::tf(Tt.num, Tt.den));
    const std::string what = v.label + ", the tuned gains " + grade::to_json(k).dump();
    if (!grade::same_roots(what + ": the poles of the loop", grade::complex_vector(grade::get(tuned, "poles"), "poles"), Tm.den, 1e-7))
      return;
    if (!(ctl::roots(Tm.den).real().maxCoeff() < 0.0)) {
      grade::wrong(what + ": the loop is unstable");
      return;
    }
    if (!Tm.is_proper()) {
      grade::wrong(what + ": the loop is improper (1 + K_D·b = 0 for the plant b/(s + a)): no step response");
      return;
    }
    if (!grade::close(what + ": the steady-state error 1 - T(0)", 1.0 - ctl::dcgain(Tm), 0.0, 0.0, 1e-9)) return;
    const double ts = ctl::stepinfo(Tm).settling_time, target = v.data["settling_time"].get<double>();
    if (!(ts <= target)) {
      grade::wrong(what + ": the 2 % settling time is " + std::to_string(ts) + " s, more than " + std::to_string(target) + " s");
      return;
    }
  }
}

// Two margins agree: both infinite (no crossover), both NaN (no crossover frequency) or close.
bool ex06_same_margin(const std::string& what, const json& got, double want, double rtol) {
  const double x = grade::number(got);
  if (std::isinf(want)) return std::isinf(x) && x > 0 ? true : grade::wrong(what + ": expected Inf (no crossover), got " + got.dump());
  if (std::isnan(want)) return std::isnan(x) ? true : grade::wrong(what + ": expected NaN (no crossover), got " + got.dump());
  return grade::close(what, x, want, rtol, 1e-9);
}

TEST(ex06, item4_bode) {
  GRADE(3, "演習6-4: for each L, 20 log10|L(jω)| [dB] and the phase of L(jω) [deg] (any branch) at the frequencies, whether "
           "L is proper, and for proper L the gain margin (absolute and dB), the phase margin and the crossover frequencies "
           "as MATLAB's margin reports them. Reread 6-4, 6-5; ctl::bode, ctl::margin.");
  for (const grade::Variant& v : variants(ex06_lecture(), "ex06.item4", ex06_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("4", v.data, v.label);
    if (!a) return;
    const json& systems = grade::get(*a, "systems");
    if (!systems.is_array() || systems.size() != v.data["bode"].size()) {
      grade::wrong(v.label + ": expected one answer per transfer function");
      return;
    }
    const VectorXd w = grade::vector(v.data["frequencies"], "frequencies");
    for (std::size_t i = 0; i < systems.size(); ++i) {
      const VectorXd num = grade::vector(v.data["bode"][i]["num"], "num"), den = grade::vector(v.data["bode"][i]["den"], "den");
      const std::string what = v.label + ", L = (" + program::format_polynomial(num) + ")/(" + program::format_polynomial(den) + ")";
      VectorXd mag(w.size()), phase_err(w.size());
      const VectorXd phase = grade::vector(grade::get(systems[i], "phase_deg"), "phase_deg");
      if (phase.size() != w.size()) {
        grade::wrong(what + ": expected one phase per frequency");
        return;
      }
      for (Eigen::Index k = 0; k < w.size(); ++k) {
        const std::complex<double> L = ctl::polyval(num, {0.0, w(k)}) / ctl::polyval(den, {0.0, w(k)});
        mag(k) = 20.0 * std::log10(std::abs(L));
        const double d = phase(k) - std::arg(L) * 180.0 / M_PI;
        phase_err(k) = d - 360.0 * std::round(d / 360.0);  // the same angle on any branch
      }
      if (!grade::close(what + ": gain [dB]", grade::vector(grade::get(systems[i], "mag_db"), "mag_db"), mag, 0.0, 1e-8)) return;
      if (!grade::close(what + ": phase [deg] (modulo 360)", phase_err, VectorXd::Zero(w.size()), 0.0, 1e-7)) return;
      const bool proper = num.size() <= den.size();
      const json& got_proper = grade::get(systems[i], "proper");
      if (!got_proper.is_boolean() || got_proper.get<bool>() != proper) {
        grade::wrong(what + ": proper must be " + std::string(proper ? "true" : "false"));
        return;
      }
      if (!proper) continue;
      const ctl::Margins m = ctl::margin(ctl::tf(num, den));
      const json& got = grade::get(systems[i], "margins");
      if (!ex06_same_margin(what + ": gain margin", grade::get(got, "gm"), m.gm, 1e-6) ||
          !ex06_same_margin(what + ": gain margin [dB]", grade::get(got, "gm_db"), m.gm_db(), 1e-6) ||
          !ex06_same_margin(what + ": phase margin [deg]", grade::get(got, "pm"), m.pm, 1e-6) ||
          !ex06_same_margin(what + ": phase crossover frequency", grade::get(got, "wcg"), m.wcg, 1e-6) ||
          !ex06_same_margin(what + ": gain crossover frequency", grade::get(got, "wcp"), m.wcp, 1e-6))
        return;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// 演習3
// ---------------------------------------------------------------------------------------------

json ex03_lecture() {
  return json::parse(R"({
    "functions": [{"kind": "step", "k": 3}, {"kind": "step", "k": 2}, {"kind": "ramp", "k": 1}, {"kind": "ramp", "k": 3},
                  {"kind": "sin", "w": 2}, {"kind": "cos", "w": 3}, {"kind": "exp", "a": -1}, {"kind": "exp", "a": 2},
                  {"kind": "t_exp", "a": 2}, {"kind": "exp_sin", "a": 2, "w": 2}],
    "s_points": [2, 3, 5],
    "transforms": [{"num": [1], "den": [1]}, {"num": [1], "den": [1, 0]}, {"num": [2], "den": [1, 3]},
                   {"num": [2], "den": [1, 0, 4]}, {"num": [1], "den": [1, 1, 1]}],
    "times": [0, 0.5, 1, 2],
    "systems": [{"num": [1], "den": [1, 1, 1, 2]}, {"num": [1, 1], "den": [1, 1, 1]}],
    "a": 3, "b": 2, "c": 2})");
}

// Random variants: the same kinds with other constants (a of either sign), real s above every growth
// rate; random proper F(s) of degree 1 to 3 (one biproper, one with a double pole); random G(s) of
// orders 2 and 3 (one biproper); other a, b, c.
json ex03_random(std::mt19937_64& g) {
  auto r = [&](double lo, double hi) { return round_to(grade::uniform(g, lo, hi), 0.1); };
  const double a1 = r(-1.5, 3.0), a2 = r(0.5, 3.0), a3 = r(-1.0, 2.0);
  json functions = json::array({json{{"kind", "step"}, {"k", r(-3.0, 5.0)}}, json{{"kind", "ramp"}, {"k", r(0.5, 4.0)}},
                                json{{"kind", "sin"}, {"w", r(0.5, 4.0)}}, json{{"kind", "cos"}, {"w", r(0.5, 4.0)}},
                                json{{"kind", "exp"}, {"a", a1}}, json{{"kind", "t_exp"}, {"a", a2}},
                                json{{"kind", "exp_sin"}, {"a", a3}, {"w", r(0.5, 3.0)}}});
  const double growth = std::max({0.0, -a1, -a2, -a3});
  json s = json::array();
  for (int k = 0; k < 3; ++k) s.push_back(round_to(growth + 0.5 + 1.5 * k + grade::uniform(g, 0.0, 1.0), 0.1));
  auto poly = [&](int degree) {
    json c = json::array({1.0});
    for (int k = 0; k < degree; ++k) c.push_back(r(0.2, 3.0));
    return c;
  };
  const double p = r(0.3, 2.0);
  json transforms = json::array({json{{"num", {r(0.5, 3.0)}}, {"den", poly(1)}}, json{{"num", {r(0.5, 3.0), r(-1.0, 1.0)}}, {"den", poly(2)}},
                                 json{{"num", {r(0.5, 2.0), r(0.5, 2.0), r(0.5, 2.0)}}, {"den", poly(2)}},
                                 json{{"num", {r(0.5, 3.0)}}, {"den", {1.0, 2.0 * p, p * p, 0.0}}},
                                 json{{"num", {r(0.5, 3.0), r(0.5, 3.0)}}, {"den", poly(3)}}});
  json systems = json::array({json{{"num", {r(0.5, 3.0)}}, {"den", poly(3)}}, json{{"num", {r(0.5, 3.0), r(0.5, 3.0)}}, {"den", poly(2)}},
                              json{{"num", {r(0.5, 2.0), r(0.5, 2.0), r(0.5, 2.0)}}, {"den", poly(2)}}});
  return {{"functions", functions},
          {"s_points", s},
          {"transforms", transforms},
          {"times", {0.0, r(0.1, 1.0), r(1.0, 2.0), r(2.0, 4.0)}},
          {"systems", systems},
          {"a", r(0.2, 4.0)},
          {"b", r(0.2, 4.0)},
          {"c", r(0.5, 3.0)}};
}

// F(s) of the table of 3-1 for a function of the list.
std::complex<double> ex03_table(const json& f, std::complex<double> s) {
  const std::string kind = f["kind"].get<std::string>();
  auto c = [&](const char* key) { return f[key].get<double>(); };
  if (kind == "step") return c("k") / s;
  if (kind == "ramp") return c("k") / (s * s);
  if (kind == "sin") return c("w") / (s * s + c("w") * c("w"));
  if (kind == "cos") return s / (s * s + c("w") * c("w"));
  if (kind == "exp") return 1.0 / (s + c("a"));
  if (kind == "t_exp") return 1.0 / ((s + c("a")) * (s + c("a")));
  return c("w") / ((s + c("a")) * (s + c("a")) + c("w") * c("w"));  // exp_sin
}

TEST(ex03, item1_laplace) {
  GRADE(3, "演習3-1: for each function of the list, its Laplace transform F(s) from the table (as num/den) and the "
           "integral of f(t)e^{-st} over t >= 0 computed numerically at each s of s_points (it must agree with F(s)). "
           "Reread 3-1 (3-5) and the table of transform pairs; ctl::tf, std::exp.");
  for (const grade::Variant& v : variants(ex03_lecture(), "ex03.item1", ex03_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("1", v.data, v.label);
    if (!a) return;
    const json& list = grade::get(*a, "functions");
    if (!list.is_array() || list.size() != v.data["functions"].size()) {
      grade::wrong(v.label + ": expected one answer per function");
      return;
    }
    const VectorXd s = grade::vector(v.data["s_points"], "s_points");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const json& f = v.data["functions"][i];
      const std::string what = v.label + ", f = " + f.dump();
      if (!same_values(what + ": F(s)", tf_of(grade::get(list[i], "F"), "F"), [&](std::complex<double> z) { return ex03_table(f, z); }))
        return;
      VectorXd want(s.size());
      for (Eigen::Index k = 0; k < s.size(); ++k) want(k) = ex03_table(f, s(k)).real();
      if (!grade::close(what + ": the numerical integrals at s_points", grade::vector(grade::get(list[i], "numerical"), "numerical"), want,
                        1e-6, 1e-9))
        return;
    }
  }
}

TEST(ex03, item2_inverse_laplace) {
  GRADE(3, "演習3-2: for each F(s), its partial fractions (residues, poles, powers and the direct term: F = Σ r/(s - p)^k + "
           "direct) and f(t) at the times (the impulse of the direct term left out). Reread 3-2; ctl::residue, "
           "ctl::impulse_from_residues.");
  for (const grade::Variant& v : variants(ex03_lecture(), "ex03.item2", ex03_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("2", v.data, v.label);
    if (!a) return;
    const json& list = grade::get(*a, "transforms");
    if (!list.is_array() || list.size() != v.data["transforms"].size()) {
      grade::wrong(v.label + ": expected one answer per F(s)");
      return;
    }
    const VectorXd times = grade::vector(v.data["times"], "times");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const VectorXd num = grade::vector(v.data["transforms"][i]["num"], "num"), den = grade::vector(v.data["transforms"][i]["den"], "den");
      const std::string what = v.label + ", F = (" + program::format_polynomial(num) + ")/(" + program::format_polynomial(den) + ")";
      const VectorXcd res = grade::complex_vector(grade::get(list[i], "residues"), "residues"),
                      poles = grade::complex_vector(grade::get(list[i], "poles"), "poles");
      const VectorXd powers = grade::vector(grade::get(list[i], "powers"), "powers"), direct = grade::vector(grade::get(list[i], "direct"), "direct");
      if (res.size() != poles.size() || powers.size() != poles.size()) {
        grade::wrong(what + ": residues, poles and powers must have the same length");
        return;
      }
      const Tf sum = [&](std::complex<double> s) {
        std::complex<double> y = direct.size() ? ctl::polyval(direct, s) : 0.0;
        for (Eigen::Index k = 0; k < res.size(); ++k) y += res(k) / std::pow(s - poles(k), powers(k));
        return y;
      };
      if (!same_values(what + ": Σ r/(s - p)^k + direct", sum, [&](std::complex<double> s) { return ctl::polyval(num, s) / ctl::polyval(den, s); }))
        return;
      // f(t) = c e^{At} b of a realization of the strictly proper part
      const ctl::StateSpace sys = ctl::tf2ss(ctl::tf(num, den));
      VectorXd f(times.size());
      for (Eigen::Index k = 0; k < times.size(); ++k)
        f(k) = sys.A.rows() ? (sys.C * ctl::expm(sys.A * times(k)) * sys.B)(0, 0) : 0.0;
      if (!grade::close(what + ": f(t) at the times", grade::vector(grade::get(list[i], "f"), "f"), f, 1e-7, 1e-9)) return;
    }
  }
}

TEST(ex03, item3_state_equations) {
  GRADE(2, "演習3-3: for each G(s), a state equation (A, B, C, D) with deg den states whose transfer function C(sI - A)^-1 B "
           "+ D is G (any realization). Reread 3-3 (3-14)-(3-17); ctl::tf2ss.");
  for (const grade::Variant& v : variants(ex03_lecture(), "ex03.item3", ex03_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("3", v.data, v.label);
    if (!a) return;
    const json& list = grade::get(*a, "systems");
    if (!list.is_array() || list.size() != v.data["systems"].size()) {
      grade::wrong(v.label + ": expected one state equation per G(s)");
      return;
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      const VectorXd num = grade::vector(v.data["systems"][i]["num"], "num"), den = grade::vector(v.data["systems"][i]["den"], "den");
      const std::string what = v.label + ", G = (" + program::format_polynomial(num) + ")/(" + program::format_polynomial(den) + ")";
      if (!same_realization(what, list[i], [&](std::complex<double> s) { return ctl::polyval(num, s) / ctl::polyval(den, s); },
                            den.size() - 1))
        return;
    }
  }
}

TEST(ex03, item4_back_to_transfer_function) {
  GRADE(2, "演習3-4: the state equation (3-17) of c/(s^2 + as + b): A = [0 1; -b -a], B = (0, c)^T, C = (1 0), and "
           "G(s) = C(sI - A)^-1 B computed from it, which must be (3-12). Reread 3-3 (3-12)-(3-20); ctl::ss, ctl::ss2tf.");
  for (const grade::Variant& v : variants(ex03_lecture(), "ex03.item4", ex03_random)) {
    SCOPED_TRACE("the --input data of " + v.label + ": " + v.data.dump());
    const auto a = grade::run_item("4", v.data, v.label);
    if (!a) return;
    const double ca = v.data["a"].get<double>(), cb = v.data["b"].get<double>(), cc = v.data["c"].get<double>();
    MatrixXd A(2, 2), B(2, 1), C(1, 2);
    A << 0, 1, -cb, -ca;
    B << 0, cc;
    C << 1, 0;
    const json& sys = grade::get(*a, "state_space");
    if (!grade::close(v.label + ": A of (3-17)", grade::matrix(grade::get(sys, "A"), "A"), A, 0.0, 1e-12) ||
        !grade::close(v.label + ": B of (3-17)", grade::matrix(grade::get(sys, "B"), "B"), B, 0.0, 1e-12) ||
        !grade::close(v.label + ": C of (3-17)", grade::matrix(grade::get(sys, "C"), "C"), C, 0.0, 1e-12))
      return;
    const VectorXd den = (VectorXd(3) << 1, ca, cb).finished();
    if (!same_values(v.label + ": C(sI - A)^-1 B", tf_of(grade::get(*a, "G"), "G"),
                     [&](std::complex<double> s) { return cc / ctl::polyval(den, s); }))
      return;
    if (!grade::same_polynomial(v.label + ": the denominator s^2 + as + b of (3-12)", grade::vector(grade::get(grade::get(*a, "G"), "den"), "den"),
                                den, 1e-10))
      return;
  }
}

}  // namespace
