// Chapter 3 システムの表現 (system representation): the worked examples (3-1)-(3-27), the
// spring-mass-damper of 3-2 carried through 3-4 and 3-5; 演習3 (ex03) where the chapter reaches it
// (chapter_exercise.hpp).
// A readable script over the ctl library: what a student would type in MATLAB, line by line.
#include <ctl/ctl.hpp>

#include "chapter_exercise.hpp"
#include "chapter_tools.hpp"

using ctl::vec;
using program::Report;
using Eigen::MatrixXd;

namespace {

// The spring-mass-damper m y'' + c y' + k y = u (3-1) of 3-2 (values chosen here; the lecture keeps
// them symbolic).
constexpr double kMass = 1.0, kDamping = 0.5, kSpring = 2.0;

// (3-1)-(3-8): the spring-mass-damper m y'' + c y' + k y = u and its transfer function.
void spring_mass_damper(Report& r) {
  r.section("3-2", {"Transfer function of the spring-mass-damper (3-1), (3-8)", "伝達関数 (ばねダンパ系)"});
  const double m = kMass, c = kDamping, k = kSpring;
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

// (3-12)-(3-17): from c/(s² + as + b) to a state equation, and (3-20) back.
void tf_to_state_space(Report& r) {
  r.section("3-4", {"From a transfer function to a state equation (3-12)-(3-17)", "伝達関数から状態方程式へ"});
  const double a = kDamping / kMass, b = kSpring / kMass, c = 1.0 / kMass;
  r.text({"(3-1) of 3-2 divided by m is G(s) = c/(s^2 + a s + b) (3-12) with a = c/m = 0.5, b = k/m = 2, c = 1/m = 1. "
          "With x = (y, y')ᵀ (3-14) the lecture's realization (3-17) is:",
          "3-2 の (3-1) を m で割ると G(s) = c/(s^2 + a s + b) (3-12)、a = c/m = 0.5, b = k/m = 2, c = 1/m = 1。"
          "x = (y, y')ᵀ (3-14) とすると状態空間表現 (3-17) は:"});
  const ctl::TransferFunction G = ctl::tf(vec({c}), vec({1, a, b}));
  r.transfer_function("eq3_12_G", "G(s) (3-12)", G);
  MatrixXd A(2, 2), B(2, 1), C(1, 2);
  A << 0, 1, -b, -a;
  B << 0, c;
  C << 1, 0;
  const ctl::StateSpace lecture = ctl::ss(A, B, C, MatrixXd::Zero(1, 1));
  r.state_space("eq3_17", {"(3-17)", "(3-17)"}, lecture);
  r.text({"tf2ss gives the controllable canonical form (7-7), which puts c into C instead of B (the same matrices here, "
          "c = 1):",
          "tf2ss は可制御正準形 (7-7) を返す。c は B ではなく C に入る (ここでは c = 1 なので同じ行列):"});
  r.state_space("tf2ss", "tf2ss(G)", ctl::tf2ss(G));

  r.section("3-5", {"From the state equation back to G(s) = C(sI - A)⁻¹B (3-20)", "状態方程式と伝達関数行列"});
  r.transfer_function("eq3_20_G", "C(sI - A)^-1 B", ctl::ss2tf(lecture));
  r.conclusion({"the transfer function (3-12) is recovered", "元の伝達関数 (3-12) が得られた"});
  chapter::exercise_items(r, {"4"});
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

}  // namespace

int main(int argc, char** argv) {
  const program::ProgramInfo info{
      "ch03_system_representation",
      {"System representation: transfer functions and state equations", "システムの表現"},
      "3-1 .. 3-6, (3-1)-(3-27), 演習3 (ex03)",
      {{"eq3_8_G", "1/(m s^2 + c s + k), m=1, c=0.5, k=2: {num, den}"},
       {"eq3_8_poles", "its poles, [[re, im], ...]"},
       {"eq3_11_T", "G/(1+HG) for G = 1/(s+1), H = 2"},
       {"eq3_12_G", "(3-12) of the same system: c/(s^2+as+b) with a = 0.5, b = 2, c = 1"},
       {"eq3_17", "the lecture's realization (3-17) of it: {A, B, C, D}"},
       {"tf2ss", "controllable canonical form (7-7) of the same G"},
       {"eq3_20_G", "C(sI-A)^-1 B of (3-17)"},
       {"eq3_26", "the transformed model (TAT^-1, TB, CT^-1) for T = [1 1; 0 1]"},
       {"eq3_27_G_before, eq3_27_G_after", "G(s) before and after the transform"},
       {"exercise", "演習3 with solutions/ built: program (ex03_solution) and items {2, 3, 4} as ex03_solution --json "
                    "writes them; otherwise program (ex03) and reference: absent"}}};
  return program::run_program(argc, argv, info, [](Report& r) {
    r.chapter("3", {"System representation", "システムの表現"});
    spring_mass_damper(r);
    feedback_loop(r);
    tf_to_state_space(r);
    similarity(r);
    chapter::exercise_items(r, {"2", "3"});
  });
}
