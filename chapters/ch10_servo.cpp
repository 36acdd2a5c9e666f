// Chapter 10 サーボ系 (servo systems): the type of the loop and the steady-state error (10-1)-(10-4)
// with table 10-1 reproduced numerically, the internal model principle (10-5)-(10-7) as a servo
// design on the plant augmented by the reference model (both on the plant 1/(s + 1) of 例 6-3),
// and 10-3: the computed-torque method (10-8)-(10-12) on a two-link arm whose equations of motion
// come from its Lagrangian (chapters/two_link_arm.hpp). 演習10 is walked through at the end, with
// the reference solution when solutions/ is built (chapter_exercise.hpp).
// A readable script over the ctl library: what a student would type in MATLAB, line by line.
#include <ctl/ctl.hpp>
#include <ctl/servo.hpp>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "chapter_exercise.hpp"
#include "chapter_tools.hpp"
#include "two_link_arm.hpp"

using chapter::chop;
using chapter::sig;
using ctl::vec;
using program::Report;
using program::Text;
using ctl::TransferFunction;
using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;

namespace {

std::string fmt(double x, int digits = 6) {
  if (std::isinf(x)) return x > 0 ? "∞" : "-∞";
  if (std::isnan(x)) return "—";
  return program::format_number(sig(x, digits), digits);
}

// The plant of 例 6-3, P(s) = 1/(s + 1), the example of this chapter.
TransferFunction plant_6_3() { return ctl::tf(vec({1}), vec({1, 1})); }

// s^k as a polynomial (the denominators of the step, ramp and parabola references).
VectorXd s_power(int k) {
  VectorXd p = VectorXd::Zero(k + 1);
  p(0) = 1.0;
  return p;
}

// --- 10-1 ---------------------------------------------------------------------------------------

// (10-1)-(10-4) on the plant of 例 6-3: P control leaves r_d/(1 + K), an integrator removes it.
void steady_state_error_section(Report& r) {
  r.section("10-1", {"System type and steady-state error (10-1)-(10-4)", "システムの形と定常偏差"});
  r.text({"A servo system makes y follow the reference r. For a constant r_d (10-2), R(s) = r_d/s, and the final value "
          "theorem gives the steady-state error of the feedback loop of 図 10-1 (10-1), (10-3):\n"
          "  e_ss = lim_{s→0} s·1/(1 + P(s)C_b(s))·r_d/s = r_d/(1 + P(0)C_b(0)),\n"
          "which is 0 when P or C_b contains an integrator, C_b = C_b'/s (10-4).",
          "サーボ系は出力 y を目標値 r に追従させる。一定の目標値 r_d では R(s) = r_d/s (10-2) であり、最終値の定理より"
          "図 10-1 のフィードバック制御系の定常偏差は (10-1), (10-3)\n"
          "  e_ss = lim_{s→0} s·1/(1 + P(s)C_b(s))·r_d/s = r_d/(1 + P(0)C_b(0))\n"
          "となる。P か C_b が積分器を含めば (C_b = C_b'/s) 0 になる (10-4)。"});
  const TransferFunction P = plant_6_3();
  const double rd = 1.0;
  r.transfer_function("", {"P(s) (例 6-3)", "P(s) (例 6-3)"}, P);
  struct Item {
    Text name;
    TransferFunction C;
    std::string formula;
    double value;  // the closed form of (10-3), (10-4)
  };
  // P control with K = 1, and PI control C_b = (Kp s + Ki)/s with Kp = 3, Ki = 4, which makes the
  // closed loop (s + 2)² (the integrator removes the error, the P part speeds up the transient).
  const double K = 1.0;
  const std::vector<Item> items{
      {{"P: C_b = 1", "比例: C_b = 1"}, ctl::tf(vec({K}), vec({1})), "r_d/(1 + K) (10-3)", rd / (1.0 + K)},
      {{"PI: C_b = (3s + 4)/s", "PI: C_b = (3s + 4)/s"}, ctl::tf(vec({3, 4}), vec({1, 0})), "0 (10-4)", 0.0}};
  const VectorXd t = ctl::time_grid(60.0, 0.01);
  std::vector<std::vector<std::string>> rows;
  VectorXd formula(2), library(2), simulated(2);
  for (std::size_t k = 0; k < items.size(); ++k) {
    const auto kk = static_cast<Eigen::Index>(k);
    const TransferFunction L = ctl::series(items[k].C, P);
    const TransferFunction T = ctl::feedback(L, ctl::tf(vec({1}), vec({1})));
    formula(kk) = items[k].value;
    library(kk) = ctl::steady_state_error(L, vec({rd}), vec({1, 0}));
    simulated(kk) = rd - ctl::lsim(T, VectorXd::Constant(t.size(), rd), t).y(t.size() - 1, 0);
    rows.push_back({r.tr(items[k].name), std::to_string(ctl::system_type(L)), chapter::ratio(T.num, T.den),
                    items[k].formula + " = " + fmt(formula(kk)), fmt(library(kk)), fmt(simulated(kk))});
  }
  r.text({"r_d = 1:", "r_d = 1:"});
  r.table({"C_b(s)", r.tr({"type", "形"}), "Y/R", r.tr({"e_ss (lecture)", "e_ss (講義)"}), "steady_state_error",
           r.tr({"simulated e(60)", "シミュレーション e(60)"})},
          rows);
  r.json("eq10_3_rd", rd);
  r.json("eq10_3_K", K);
  r.json("eq10_3_error_formula", formula);
  r.json("eq10_3_error", library);
  r.json("eq10_3_error_simulated", simulated);
  r.conclusion({"the integrator makes the steady-state error 0 for any gains that keep the loop stable; the P term "
                "only shapes the transient (here the closed loop (s + 2)²)",
                "積分器を含めると、閉ループが安定である限りゲインによらず定常偏差は 0。比例要素は過渡応答を"
                "速くする (ここでは閉ループ (s + 2)²)"});
}

struct TypeExample {
  int type;
  TransferFunction L;
};

// Loops of type 0..3: 4/(s + 1) (closed loop s + 5), and for N = 1..3 loops whose closed loops are
// d_L + n_L = (s + 1)^(N+1).
std::vector<TypeExample> type_examples() {
  return {{0, ctl::tf(vec({4}), vec({1, 1}))},
          {1, ctl::tf(vec({1}), vec({1, 2, 0}))},
          {2, ctl::tf(vec({3, 1}), vec({1, 3, 0, 0}))},
          {3, ctl::tf(vec({6, 4, 1}), vec({1, 4, 0, 0, 0}))}};
}

// Table 10-1: the type N of L = P C_b and the steady-state errors for R = 1/s, 1/s², 1/s³.
void table_10_1(Report& r) {
  r.text({"Table 10-1 reproduced: the errors for a unit step (R = 1/s), ramp (R = 1/s², r = t) and parabola "
          "(R = 1/s³, r = t²/2), computed exactly from the polynomials by steady_state_error. The loops of type 1-3 "
          "are chosen so that the closed loop is (s + 1)^(N+1); the type-0 loop 4/(s + 1) closes to s + 5. K_N = lim s^N L(s) is the error constant of the diagonal "
          "(K_p, K_v, K_a): e = 1/(1 + K_p), 1/K_v, 1/K_a.",
          "表 10-1 の数値による再現: 単位ステップ (R = 1/s)、ランプ (R = 1/s², r = t)、二次関数 (R = 1/s³, r = t²/2) "
          "に対する定常偏差を steady_state_error で多項式から厳密に計算する。形 1-3 のループは閉ループが (s + 1)^(N+1) となるように"
          "選んだ。形 0 のループ 4/(s + 1) の閉ループは s + 5。K_N = lim s^N L(s) は対角成分の偏差定数 (K_p, K_v, K_a): e = 1/(1 + K_p), 1/K_v, 1/K_a。"});
  std::vector<std::vector<std::string>> rows;
  const std::vector<TypeExample> ex = type_examples();
  VectorXd types(4), step(4), ramp(4), parabola(4), constants(4);
  bool agrees = true;
  for (std::size_t k = 0; k < ex.size(); ++k) {
    const auto kk = static_cast<Eigen::Index>(k);
    const TransferFunction& L = ex[k].L;
    const int N = ctl::system_type(L);
    types(kk) = N;
    step(kk) = ctl::steady_state_error(L, vec({1}), s_power(1));
    ramp(kk) = ctl::steady_state_error(L, vec({1}), s_power(2));
    parabola(kk) = ctl::steady_state_error(L, vec({1}), s_power(3));
    constants(kk) = ctl::dcgain(ctl::series(ctl::tf(s_power(N), vec({1})), L));  // lim s^N L
    // Table 10-1: 0 above the diagonal (k < N + 1), a nonzero constant on it, ∞ below.
    const VectorXd e = (VectorXd(3) << step(kk), ramp(kk), parabola(kk)).finished();
    for (int j = 0; j < 3; ++j) {
      const int reference_order = j + 1;  // s^j in R·s: step 1, ramp 2, parabola 3
      const bool ok = reference_order <= N       ? e(j) == 0.0
                      : reference_order == N + 1 ? std::isfinite(e(j)) && e(j) != 0.0
                                                 : std::isinf(e(j));
      agrees = agrees && ok;
    }
    r.json("table10_1_type" + std::to_string(N) + "_num", L.num);
    r.json("table10_1_type" + std::to_string(N) + "_den", L.den);
    rows.push_back({std::to_string(N), chapter::ratio(L.num, L.den), fmt(constants(kk)), fmt(step(kk)), fmt(ramp(kk)),
                    fmt(parabola(kk))});
  }
  r.table({r.tr({"type N", "システムの形"}), "L(s) = P(s)C_b(s)", "K_N", r.tr({"step (position)", "定常位置偏差"}),
           r.tr({"ramp (velocity)", "定常速度偏差"}), r.tr({"parabola (acceleration)", "定常加速度偏差"})},
          rows);
  r.json("table10_1_types", types);
  r.json("table10_1_constants", constants);
  r.json("table10_1_step", step);
  r.json("table10_1_ramp", ramp);
  r.json("table10_1_parabola", parabola);
  r.flag("table10_1_agrees", {"pattern of table 10-1 (0 / constant ≠ 0 / ∞)", "表 10-1 のパターン (0 / 0 以外の定数 / ∞)"}, agrees,
         {"reproduced", "再現された"}, {"NOT reproduced", "再現されない"});
  r.conclusion({"each integrator in P C_b removes the error of one more polynomial order of the reference: type N follows "
                "t^(N-1) exactly, t^N with the constant error 1/K_N, and t^(N+1) not at all",
                "P C_b の積分器が一つ増えるごとに、一次高い多項式の目標値まで定常偏差が 0 になる: 形 N のシステムは "
                "t^(N-1) に偏差なく、t^N に一定偏差 1/K_N で追従し、t^(N+1) には追従できない"});
}

// --- 10-2 ---------------------------------------------------------------------------------------

// The servo design of this program: the internal model r(s) and placed closed-loop poles.
VectorXcd chosen_poles(Eigen::Index N) {
  VectorXcd p(N);
  for (Eigen::Index k = 0; k < N; ++k) p(k) = -2.0 - static_cast<double>(k);
  return p;
}

// E(s)/R(s): the transfer function from r to the second output e of the servo's closed loop.
TransferFunction error_tf(const ctl::ServoDesign& d) {
  const TransferFunction E = ctl::ss2tf(d.closed_loop, 0, 1);
  return ctl::tf(chapter::tidy(chop(E.num, 1e-10), 1e-9), chapter::tidy(E.den, 1e-9));
}

void internal_model_section(Report& r) {
  r.section("10-2", {"The internal model principle (10-5)-(10-7)", "内部モデル原理 (internal model principle)"});
  r.text({"For a reference R(s) = p(s)/r(s) (10-5) and P = b/a, C_b = d/c (10-6), all coprime, the error is (10-7)\n"
          "  e(s) = a(s)c(s)/(a(s)c(s) + b(s)d(s)) · p(s)/r(s).\n"
          "It tends to 0 when ① a c + b d is a stable polynomial and ② a(s)c(s) contains the unstable modes r(s) of the "
          "reference (the internal model), which is impossible when b(s) shares a root with r(s).",
          "目標値 R(s) = p(s)/r(s) (10-5)、P = b/a, C_b = d/c (10-6) (それぞれ互いに素) に対し偏差は (10-7)\n"
          "  e(s) = a(s)c(s)/(a(s)c(s) + b(s)d(s)) · p(s)/r(s)\n"
          "となる。① a c + b d を安定多項式にし、② a(s)c(s) が目標値の不安定モード r(s) を含めば (内部モデル原理)、"
          "偏差は 0 に収束する。b(s) が r(s) と共通の根を持つときは不可能。"},
         true);
  r.text({"State-space form used here (MATLAB signs, u = -Kz): every output gets the companion realization of 1/r(s), "
          "driven by the error, ξ' = A_r ξ + b_r (r - y); the augmented plant z = (x, ξ) is\n"
          "  z' = [A 0; -b_r C A_r] z + [B; -b_r D] u + [0; b_r] r,\n"
          "and u = -K_x x - K_ξ ξ places the poles of A_a - B_a K (condition ①) while the controller contains r(s) "
          "(condition ②). The lecture's gain (u = Kx, 8-2) is -K.",
          "ここでの状態空間表現 (MATLAB の符号 u = -Kz): 各出力に 1/r(s) の可制御正準形を置き、偏差で駆動する: "
          "ξ' = A_r ξ + b_r (r - y)。拡大系 z = (x, ξ) は\n"
          "  z' = [A 0; -b_r C A_r] z + [B; -b_r D] u + [0; b_r] r\n"
          "となり、u = -K_x x - K_ξ ξ で A_a - B_a K の極を配置する (条件 ①)。コントローラは r(s) を含む (条件 ②)。"
          "講義の符号 (u = Kx, 8-2) ではゲインは -K。"});
  const TransferFunction G = plant_6_3();
  const ctl::StateSpace P = ctl::tf2ss(G);
  const VectorXd model = vec({1, 0, 1});
  r.text({"Example: the plant 1/(s + 1) of 例 6-3 (b(s) = 1, a(s) = s + 1) and the reference y_d = sin t, "
          "R(s) = 1/(s² + 1), r(s) = s² + 1:",
          "例: 例 6-3 の制御対象 1/(s + 1) (b(s) = 1, a(s) = s + 1) と目標値 y_d = sin t、R(s) = 1/(s² + 1)、r(s) = s² + 1:"});
  r.transfer_function("eq10_6_plant", {"(10-6) P(s) = b(s)/a(s)", "(10-6) P(s) = b(s)/a(s)"}, G);
  r.polynomial("eq10_5_model", {"(10-5) r(s), the internal model", "(10-5) r(s) (内部モデル)"}, model);
  const ctl::ServoPlant sp = ctl::servo_augment(P, model);
  if (!r.options().brief) {
    r.matrix("eq10_7_Aa", "A_a", chop(sp.A_a));
    r.matrix("eq10_7_Ba", "B_a", chop(sp.B_a));
    r.matrix("eq10_7_Br", "B_r", chop(sp.B_r));
  }
  const ctl::ServoDesign d = ctl::servo_place(P, model, chosen_poles(3));
  const TransferFunction E = error_tf(d);
  r.transfer_function("eq10_7_E", {"E(s)/R(s) of the servo (poles -2, -3, -4)", "サーボ系の E(s)/R(s) (極 -2, -3, -4)"}, E);
  const ctl::PolyDivision qr = ctl::deconv(E.num, model);
  r.polynomial("eq10_7_quotient", {"numerator / r(s): quotient", "分子 / r(s) の商"}, qr.quotient);
  r.value("eq10_7_remainder", {"remainder (max |coefficient|)", "余り (係数の最大絶対値)"}, qr.remainder.cwiseAbs().maxCoeff());
  r.conclusion({"the numerator a(s)c(s) of E/R contains r(s) = s² + 1: it cancels the reference's poles ±j and e → 0 (10-7)",
                "E/R の分子 a(s)c(s) は r(s) = s² + 1 を含み、目標値の極 ±j を打ち消すので e → 0 (10-7)"});

  r.text({"A plant whose numerator shares a root with r(s), here s/(s + 1) with r(s) = s (a step), is refused:",
          "制御対象の分子が r(s) と共通の根を持つ場合 (ここでは s/(s + 1) と r(s) = s) は構成できない:"});
  bool refused = false;
  std::string message;
  try {
    ctl::servo_augment(ctl::tf2ss(ctl::tf(vec({1, 0}), vec({1, 1}))), vec({1, 0}));
  } catch (const ctl::StructureError& e) {
    refused = true;
    message = e.what();
  }
  r.string("", {"refused", "拒否"}, refused ? message : r.tr({"(accepted)", "(受理された)"}));
  r.json("eq10_7_shared_root_refused", refused);
  r.conclusion({"b(s) = s cancels the integrator of the controller: a c + b d then has the factor s and the error cannot vanish",
                "b(s) = s がコントローラの積分器と約分され、a c + b d が因子 s を持つので偏差は 0 にならない"});
}

// --- 10-3 computed torque (10-8)-(10-12) on the two-link arm --------------------------------------

// The reference motion q_d(t) of both joints and its first two derivatives.
struct Reference {
  Eigen::Vector2d q, qd, qdd;
};
Reference reference(double t) {
  Reference r;
  r.q << 0.5 + 0.5 * std::sin(t), 0.8 * std::sin(1.5 * t);
  r.qd << 0.5 * std::cos(t), 1.2 * std::cos(1.5 * t);
  r.qdd << -0.5 * std::sin(t), -1.8 * std::sin(1.5 * t);
  return r;
}

constexpr double kArmOmega = 10.0;  // K_p = ω² I, K_v = 2ω I: the error dynamics (10-12) have a double pole at -ω

struct ArmRun {
  std::string key;
  Text law, model, start;
  bool feedback;      // (10-11) with PD feedback, or the feedforward of q̈_d alone
  bool payload;       // the plant carries a payload the controller does not know
  bool offset;        // x(0) = x_d(0) + (0.1, -0.1, 0, 0), or x(0) = x_d(0)
};

void computed_torque_section(Report& r) {
  r.section("10-3", {"Other methods: computed torque for a robot arm (10-8)-(10-12)", "その他 (計算トルク法)"});
  r.text({"A two-link arm in the vertical plane (chapters/two_link_arm.hpp), its equations of motion (10-8) "
          "M(q)q̈ + h(q, q̇) + Vq̇ + g(q) = τ derived from its Lagrangian by automatic differentiation (mechanics.hpp). "
          "The law (10-9) needs the measured q̈; with q̈ replaced by the reference q̈_d it is the pure cancellation "
          "(inverse-dynamics feedforward) τ = M q̈_d + h + Vq̇ + g, which gives q̈ = q̈_d and so q = q_d (10-10) only when "
          "the model is exact and the arm starts on the reference. The law (10-11) adds PD feedback.",
          "鉛直面内で動く 2 リンクアーム (chapters/two_link_arm.hpp) の運動方程式 (10-8) M(q)q̈ + h(q, q̇) + Vq̇ + g(q) = τ を、"
          "ラグランジアンから自動微分で求める (mechanics.hpp)。(10-9) は q̈ の測定を必要とする。q̈ を目標値の q̈_d に置き換えると、"
          "純粋な打ち消し (逆動力学のフィードフォワード) τ = M q̈_d + h + Vq̇ + g となり、q̈ = q̈_d、すなわち q = q_d (10-10) が"
          "成り立つのはモデルが正確で、アームが目標軌道上から動き始める場合だけである。(10-11) は PD フィードバックを加える。"});
  r.text({"Sign: with u = q̈_d + K_v(q̇ - q̇_d) + K_p(q - q_d) as printed in (10-11), M q̈ = M u gives "
          "ë - K_v ė - K_p e = 0 for e = q_d - q, unstable for positive definite K_v, K_p. The error equation (10-12) "
          "needs u = q̈_d + K_v(q̇_d - q̇) + K_p(q_d - q), which is simulated here (ERRATA.md).",
          "符号: (10-11) のとおり u = q̈_d + K_v(q̇ - q̇_d) + K_p(q - q_d) とすると、e = q_d - q に対して "
          "ë - K_v ė - K_p e = 0 となり、正定な K_v, K_p では不安定である。誤差方程式 (10-12) を得るには "
          "u = q̈_d + K_v(q̇_d - q̇) + K_p(q_d - q) とする必要があり、ここではこれを用いる (ERRATA.md)。"},
         true);
  const double Kp = kArmOmega * kArmOmega, Kv = 2 * kArmOmega;
  r.value("eq10_11_omega",
          {"gains K_p = ω² I, K_v = 2ω I (double pole at -ω) with ω", "ゲイン K_p = ω² I、K_v = 2ω I (-ω に重根) の ω"},
          kArmOmega, "rad/s");
  r.value("eq10_11_Kp", {"K_p (each joint)", "K_p (各関節)"}, Kp, "1/s²");
  r.value("eq10_11_Kv", {"K_v (each joint)", "K_v (各関節)"}, Kv, "1/s");
  r.complex_vector("eq10_12_poles", {"poles of (10-12), s² + K_v s + K_p", "(10-12) の極 s² + K_v s + K_p"},
                   chop(ctl::roots(vec({1, Kv, Kp}))));
  r.complex_vector("eq10_11_printed_sign_poles",
                   {"poles with the sign printed in (10-11), s² - K_v s - K_p", "(10-11) の印刷どおりの符号での極 s² - K_v s - K_p"},
                   chop(ctl::roots(vec({1, -Kv, -Kp}))));

  two_link_arm::Parameters nominal_p, loaded_p;
  loaded_p.payload = 0.1 * (nominal_p.m1 + nominal_p.m2);  // 10 % of the arm's mass, at the tip
  const auto nominal = two_link_arm::model(nominal_p);
  const auto loaded = two_link_arm::model(loaded_p);
  r.value("eq10_11_payload",
          {"payload unknown to the controller (10 % of the arm's mass)", "制御器が知らない先端の負荷 (アーム質量の 10 %)"},
          loaded_p.payload, "kg");

  const std::vector<ArmRun> runs{
      {"ff_exact", {"cancellation (10-9) with q̈_d", "打ち消し (10-9)、q̈_d を使用"}, {"exact", "正確"}, {"on q_d", "q_d 上"}, false, false, false},
      {"ff_offset", {"cancellation (10-9) with q̈_d", "打ち消し (10-9)、q̈_d を使用"}, {"exact", "正確"}, {"offset", "ずれあり"}, false, false, true},
      {"ff_payload", {"cancellation (10-9) with q̈_d", "打ち消し (10-9)、q̈_d を使用"}, {"+ payload", "負荷あり"}, {"on q_d", "q_d 上"}, false, true, false},
      {"pd_offset", {"computed torque (10-11)", "計算トルク法 (10-11)"}, {"exact", "正確"}, {"offset", "ずれあり"}, true, false, true},
      {"pd_payload", {"computed torque (10-11)", "計算トルク法 (10-11)"}, {"+ payload", "負荷あり"}, {"on q_d", "q_d 上"}, true, true, false}};
  const double T = 10.0;
  ctl::OdeOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  opt.t_out = ctl::time_grid(T, 0.01);
  std::vector<std::vector<std::string>> rows;
  std::map<std::string, double> max_error;
  program::Axes ax = program::time_axes(r.tr({"tracking error ‖q_d - q‖", "追従誤差 ‖q_d - q‖"}), "‖e‖ [rad]");
  ax.ylog = true;
  for (const ArmRun& run : runs) {
    const auto& plant = run.payload ? loaded : nominal;
    // τ = M(q) u + h + Vq̇ + g from the controller's (nominal) model; bias() is h + Vq̇ + g.
    const ctl::OdeRhs f = [&](double t, const VectorXd& x) {
      const Reference ref = reference(t);
      const VectorXd q = x.head(2), qd = x.tail(2);
      VectorXd u = ref.qdd;
      if (run.feedback) u += Kv * (ref.qd - qd) + Kp * (ref.q - q);
      const VectorXd tau = nominal.mass_matrix(q, qd) * u + nominal.bias(q, qd);
      return plant.derivative(x, tau);
    };
    const Reference r0 = reference(0.0);
    VectorXd x0(4);
    x0 << r0.q, r0.qd;
    if (run.offset) x0.head(2) += vec({0.1, -0.1});
    const ctl::Trajectory traj = ctl::dopri45(f, x0, 0.0, T, opt);
    VectorXd e(traj.t.size());
    double closed_form_gap = 0.0;
    for (Eigen::Index k = 0; k < traj.t.size(); ++k) {
      const Reference ref = reference(traj.t[k]);
      const Eigen::Vector2d ek = ref.q - traj.x.row(k).head(2).transpose();
      e[k] = ek.norm();
      // (10-12) with a double pole at -ω, e(0) = e0, ė(0) = 0: e(t) = (1 + ωt) e^{-ωt} e0.
      const double w = kArmOmega, t = traj.t[k];
      closed_form_gap = std::max(closed_form_gap, (ek - (1 + w * t) * std::exp(-w * t) * Eigen::Vector2d(-0.1, 0.1)).norm());
    }
    const Eigen::Index half = e.size() / 2;
    const double max_e = e.maxCoeff(), tail_e = e.tail(e.size() - half).maxCoeff(), final_e = e[e.size() - 1];
    max_error[run.key] = max_e;
    rows.push_back({r.tr(run.law), r.tr(run.model), r.tr(run.start), fmt(max_e, 3), fmt(tail_e, 3), fmt(final_e, 3)});
    r.json("eq10_11_" + run.key + "_max_error", max_e);
    r.json("eq10_11_" + run.key + "_tail_error", tail_e);
    if (run.key == "pd_offset") r.json("eq10_12_closed_form_gap", closed_form_gap);
    VectorXd shown = e.cwiseMax(1e-12);  // log axis
    ax.plot(run.key, traj.t, shown);
  }
  r.table({r.tr({"law", "制御則"}), r.tr({"model", "モデル"}), "x(0)", "max ‖e‖", "max ‖e‖ (5-10 s)", "‖e(10)‖"}, rows);
  r.figure(program::Figure{"fig10-3_computed_torque",
                       r.tr({"10-3 computed torque on a two-link arm: tracking error", "10-3 2 リンクアームの計算トルク法: 追従誤差"}), {ax}});
  const double ff_payload = max_error["ff_payload"], pd_payload = max_error["pd_payload"];
  r.conclusion({"cancellation alone tracks only with a perfect model and start; with PD feedback (10-11) the error obeys "
                "(10-12), (1 + ωt)e^{-ωt} from an offset, and the unknown payload leaves an error of " + fmt(pd_payload, 2) +
                    " rad instead of " + fmt(ff_payload, 2) + " rad (larger gains or integral action shrink it further)",
                "打ち消しだけではモデルと初期値が正確な場合しか追従しない。PD フィードバック (10-11) を加えると誤差は (10-12) に従い"
                "初期のずれからは (1 + ωt)e^{-ωt} で減衰する。未知の負荷による誤差は " + fmt(ff_payload, 2) + " rad から " +
                    fmt(pd_payload, 2) + " rad に減る (ゲインを上げるか積分動作を加えるとさらに小さくなる)"});
}

}  // namespace

int main(int argc, char** argv) {
  const program::ProgramInfo info{
      "ch10_servo",
      {"Servo systems", "サーボ系"},
      "10-1 .. 10-3, (10-1)-(10-12), table 10-1, 演習10 (with solutions/)",
      {{"eq10_3_rd, eq10_3_K", "(10-3) example: r_d and the P gain for 1/(s + 1) of 例 6-3"},
       {"eq10_3_error_formula, eq10_3_error, eq10_3_error_simulated",
        "steady-state errors [P, PI (3s + 4)/s]: closed form, steady_state_error, simulation"},
       {"table10_1_type<N>_num, table10_1_type<N>_den", "the example loop of type N = 0..3"},
       {"table10_1_types, table10_1_constants", "their types and K_N = lim s^N L(s)"},
       {"table10_1_step, table10_1_ramp, table10_1_parabola", "errors for R = 1/s, 1/s^2, 1/s^3 (\"inf\": diverges)"},
       {"table10_1_agrees", "the 0 / constant / inf pattern of table 10-1 is reproduced"},
       {"eq10_6_plant, eq10_5_model", "the plant 1/(s + 1) and the internal model r(s) = s^2 + 1 of y_d = sin t"},
       {"eq10_7_Aa, eq10_7_Ba, eq10_7_Br", "the augmented plant"},
       {"eq10_7_E, eq10_7_quotient, eq10_7_remainder", "E(s)/R(s) of its servo (poles -2, -3, -4); numerator / r(s)"},
       {"eq10_7_shared_root_refused", "s/(s + 1) with r(s) = s is refused"},
       {"eq10_11_omega, eq10_11_Kp, eq10_11_Kv", "computed torque (10-11): K_p = omega^2, K_v = 2 omega per joint"},
       {"eq10_12_poles, eq10_11_printed_sign_poles", "error-equation poles with the corrected and the printed sign"},
       {"eq10_11_payload", "tip payload [kg] unknown to the controller"},
       {"eq10_11_<run>_max_error, eq10_11_<run>_tail_error",
        "max ||q_d - q|| over 0-10 s and 5-10 s; run = ff_exact, ff_offset, ff_payload, pd_offset, pd_payload"},
       {"eq10_12_closed_form_gap", "pd_offset: max ||e(t) - (1 + omega t)e^{-omega t} e0||"},
       {"exercise", "演習10 walked through: {program, items {K: the items of ex10_solution}} with solutions/, "
                    "otherwise {program: ex10, reference: absent}"}}};
  return program::run_program(argc, argv, info, [](Report& r) {
    r.chapter("10", {"Servo systems", "サーボ系"});
    r.text({"Of the structures of 図 10-1 (feedforward, feedback, two degrees of freedom) this chapter uses feedback: "
            "the inverse system 1/P(s) of feedforward control is improper and unstable for unstable zeros, and "
            "feedback corrects for disturbances.",
            "図 10-1 の構成 (フィードフォワード、フィードバック、2 自由度) のうち本章ではフィードバック制御系を扱う: "
            "フィードフォワードの逆システム 1/P(s) は非プロパーで、不安定零点があれば不安定になり、"
            "フィードバックは外乱を補正できる。"});
    steady_state_error_section(r);
    table_10_1(r);
    internal_model_section(r);
    computed_torque_section(r);
    chapter::exercise_items(r, {"1", "2", "3", "4"});
  });
}
