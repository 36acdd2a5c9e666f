// Chapter 3 システムの表現 (system representation): the worked examples (3-1)-(3-27) and 演習3.
// A readable script over the ctl library: what a student would type in MATLAB, line by line.
#include <ctl/ctl.hpp>

#include "chapter_tools.hpp"

using ctl::vec;
using program::Report;
using program::Text;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

// (3-1)-(3-8): the spring-mass-damper m y'' + c y' + k y = u and its transfer function.
void spring_mass_damper(Report& r) {
  r.section("3-2", {"Transfer function of the spring-mass-damper (3-1), (3-8)", "伝達関数 (ばねダンパ系)"});
  const double m = 1.0, c = 0.5, k = 2.0;
  r.text({"m y'' + c y' + k y = u (3-1) with m = 1 kg, c = 0.5 N s/m, k = 2 N/m (values chosen here; "
          "the lecture keeps them symbolic). Laplace transform with zero initial values (3-7):",
          "m y'' + c y' + k y = u (3-1)、m = 1 kg, c = 0.5 N s/m, k = 2 N/m (講義では記号のまま)。"
          "初期値 0 でラプラス変換すると (3-7):"});
  const ctl::TransferFunction G = ctl::tf(vec({1}), vec({m, c, k}));
  r.transfer_function("eq3_8_G", "Y(s)/U(s)", G);
  r.complex_vector("eq3_8_poles", {"poles", "極"}, ctl::pole(G));
  r.conclusion({"both poles have negative real part: the free motion decays", "極の実部はともに負: 自由振動は減衰する"});
}

// (3-9)-(3-11): the feedback loop of 図 2-2.
void feedback_loop(Report& r) {
  r.section("3-3", {"Block diagram: the feedback loop (3-9)-(3-11)", "ブロック線図: フィードバック制御系"});
  const ctl::TransferFunction G = ctl::tf(vec({1}), vec({1, 1}));
  const ctl::TransferFunction H = ctl::tf(vec({2}), vec({1}));
  r.transfer_function("", "G(s)", G);
  r.transfer_function("", "H(s)", H);
  const ctl::TransferFunction T = ctl::feedback(G, H);
  r.text({"Eliminating E(s) from Y = G E (3-9) and E = R - H Y (3-10) gives Y/R = G/(1 + HG) (3-11):",
          "Y = G E (3-9), E = R - H Y (3-10) から E(s) を消去すると Y/R = G/(1 + HG) (3-11):"});
  r.transfer_function("eq3_11_T", "Y(s)/R(s)", T);
}

// (3-12)-(3-17) and 演習3-4: from c/(s² + as + b) to a state equation and back.
void tf_to_state_space(Report& r) {
  r.section("3-4", {"From a transfer function to a state equation (3-12)-(3-17)", "伝達関数から状態方程式へ"});
  const double a = 3.0, b = 2.0, c = 2.0;
  r.text({"G(s) = c/(s^2 + a s + b) (3-12) with a = 3, b = 2, c = 2. With x = (y, y')ᵀ (3-14) the lecture's "
          "realization (3-17) is:",
          "G(s) = c/(s^2 + a s + b) (3-12)、a = 3, b = 2, c = 2。x = (y, y')ᵀ (3-14) とすると状態空間表現 (3-17) は:"});
  MatrixXd A(2, 2), B(2, 1), C(1, 2);
  A << 0, 1, -b, -a;
  B << 0, c;
  C << 1, 0;
  const ctl::StateSpace lecture = ctl::ss(A, B, C, MatrixXd::Zero(1, 1));
  r.state_space("eq3_17", {"(3-17)", "(3-17)"}, lecture);
  const ctl::TransferFunction G = ctl::tf(vec({c}), vec({1, a, b}));
  const ctl::StateSpace canonical = ctl::tf2ss(G);
  r.text({"tf2ss gives the controllable canonical form (7-7): c moves from B to C, the same G(s):",
          "tf2ss は可制御正準形 (7-7) を返す (c が B から C に移るが G(s) は同じ):"});
  r.state_space("tf2ss", "tf2ss(G)", canonical);

  r.section("3-5", {"From the state equation back to G(s) = C(sI - A)⁻¹B (3-20), 演習3-4",
                    "状態方程式と伝達関数行列 (演習3-4)"});
  r.transfer_function("ex3_4_G", "C(sI - A)^-1 B", ctl::ss2tf(lecture));
  r.conclusion({"the original transfer function (3-12) is recovered", "元の伝達関数 (3-12) が得られた"});
}

// (3-21)-(3-27): a similarity transform leaves the transfer function unchanged.
void similarity(Report& r) {
  r.section("3-6", {"Similarity transform (3-26), (3-27)", "相似変換"});
  MatrixXd A(2, 2), B(2, 1), C(1, 2), T(2, 2);
  A << 0, 1, -2, -3;
  B << 0, 1;
  C << 1, 0;
  T << 1, 1, 0, 1;
  const ctl::StateSpace sys = ctl::ss(A, B, C, MatrixXd::Zero(1, 1));
  const ctl::StateSpace tilde = ctl::ss2ss(sys, T);
  r.matrix("", "T", T);
  r.state_space("eq3_26", {"x̃ = T x: (TAT⁻¹, TB, CT⁻¹)", "x̃ = T x: (TAT⁻¹, TB, CT⁻¹)"}, tilde);
  r.transfer_function("eq3_27_G_before", {"G(s) before", "変換前の G(s)"}, ctl::ss2tf(sys));
  r.transfer_function("eq3_27_G_after", {"G(s) after", "変換後の G(s)"}, ctl::ss2tf(tilde));
  r.conclusion({"(3-27): the transfer function does not depend on the choice of state",
                "(3-27): 伝達関数は状態の選び方によらない"});
}

// 演習3-2: inverse Laplace transforms by partial fractions.
void inverse_laplace(Report& r) {
  r.section({"演習3-2"}, {"Inverse Laplace transform by partial fractions (residue)", "逆ラプラス変換"});
  struct Item {
    const char* key;
    VectorXd num, den;
  };
  const double K = 2.0, Tc = 3.0, w = 2.0;
  const std::vector<Item> items{{"one_over_s", vec({1}), vec({1, 0})},
                                {"K_over_s_plus_T", vec({K}), vec({1, Tc})},
                                {"w_over_s2_plus_w2", vec({w}), vec({1, 0, w * w})},
                                {"one_over_s2_s_1", vec({1}), vec({1, 1, 1})}};
  r.text({"K = 2, T = 3, w = 2. Each F(s) = Σ rᵢ/(s - pᵢ)^k ⟷ f(t) = Σ rᵢ t^(k-1) e^(pᵢ t)/(k-1)!. "
          "(The lecture prints w/(s + w²); it means w/(s² + w²) ⟷ sin wt, see ERRATA.md.)",
          "K = 2, T = 3, w = 2。F(s) = Σ rᵢ/(s - pᵢ)^k ⟷ f(t) = Σ rᵢ t^(k-1) e^(pᵢ t)/(k-1)!。"
          "(講義の w/(s + w²) は w/(s² + w²) の誤り: ERRATA.md)"});
  const VectorXd t = vec({0.0, 0.5, 1.0, 2.0});
  std::vector<std::vector<std::string>> rows;
  for (const Item& it : items) {
    const ctl::Residue res = ctl::residue(it.num, it.den);
    const VectorXd f = ctl::impulse_from_residues(res, t);
    std::string terms;
    for (Eigen::Index i = 0; i < res.residues.size(); ++i)
      terms += (i ? ", " : "") + program::format_complex(res.residues(i), 4) + " @ " + program::format_complex(res.poles(i), 4);
    rows.push_back({"(" + program::format_polynomial(it.num) + ")/(" + program::format_polynomial(it.den) + ")", terms,
                    program::format_number(f(1), 6), program::format_number(f(3), 6)});
    r.vector(std::string("ex3_2_") + it.key, Text(""), f);
  }
  r.table({"F(s)", "residue @ pole", "f(0.5)", "f(2)"}, rows);
}

// 演習3-3: state equations of two transfer functions.
void exercise_3_3(Report& r) {
  r.section({"演習3-3"}, {"State equations of 1/(s³+s²+s+2) and (s+1)/(s²+s+1)", "状態方程式を求める"});
  const ctl::StateSpace s1 = ctl::tf2ss(ctl::tf(vec({1}), vec({1, 1, 1, 2})));
  const ctl::StateSpace s2 = ctl::tf2ss(ctl::tf(vec({1, 1}), vec({1, 1, 1})));
  r.state_space("ex3_3_1", "1) 1/(s^3 + s^2 + s + 2)", s1);
  r.state_space("ex3_3_2", "2) (s + 1)/(s^2 + s + 1)", s2);
  r.conclusion({"controllable canonical form (7-7): the last row of A holds -a0 ... -a(n-1)",
                "可制御正準形 (7-7): A の最下行が -a0 ... -a(n-1)"});
}

}  // namespace

int main(int argc, char** argv) {
  const program::ProgramInfo info{
      "ch03_system_representation",
      {"System representation: transfer functions and state equations", "システムの表現"},
      "3-1 .. 3-6, (3-1)-(3-27), 演習3-2, 3-3, 3-4",
      {{"eq3_8_G", "1/(m s^2 + c s + k), m=1, c=0.5, k=2: {num, den}"},
       {"eq3_8_poles", "its poles, [[re, im], ...]"},
       {"eq3_11_T", "G/(1+HG) for G = 1/(s+1), H = 2"},
       {"eq3_17", "the lecture's realization (3-17) of 2/(s^2+3s+2): {A, B, C, D}"},
       {"tf2ss", "controllable canonical form (7-7) of the same G"},
       {"ex3_4_G", "C(sI-A)^-1 B of (3-17)"},
       {"eq3_26", "the transformed model (TAT^-1, TB, CT^-1) for T = [1 1; 0 1]"},
       {"eq3_27_G_before, eq3_27_G_after", "G(s) before and after the transform"},
       {"ex3_2_<name>", "inverse Laplace transforms f(t) at t = 0, 0.5, 1, 2"},
       {"ex3_3_1, ex3_3_2", "state equations of 演習3-3 1) and 2)"}}};
  return program::run_program(argc, argv, info, [](Report& r) {
    r.chapter("3", {"System representation", "システムの表現"});
    spring_mass_damper(r);
    feedback_loop(r);
    tf_to_state_space(r);
    similarity(r);
    inverse_laplace(r);
    exercise_3_3(r);
  });
}
