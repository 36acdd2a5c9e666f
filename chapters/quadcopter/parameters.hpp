#pragma once
// The quadcopter of the lecture's numerical example (マルチコプタの数値例 (ノミナルモデル)): masses,
// geometry, motor (2), (3) and propeller (1) constants, and the body inertias computed from the
// geometry (慣性モーメント計算に関するメモ: plate/box 1/12 m(a² + b²), cylinder ½ m r² and
// ¼ m r² + 1/12 m L², parallel-axis theorem I = I_cg + m d²). Inputs the text omits (g, J, l, the
// part sizes and spacings) are those of the author's notebook (seeds/quadcopter_facts.md).
//
// Body axes: x forward, y right, z down; the center of gravity is the origin.
namespace quad {

// Principal moments of inertia about the part's (or the body's) own x, y, z axes [kg m²].
struct Inertia {
  double x = 0.0, y = 0.0, z = 0.0;
};

struct Geometry {
  double motor_diameter = 0.038, motor_height = 0.016;  // motor + propeller as one solid cylinder
  double frame_envelope = 0.292;                        // side of the square around the frame's X
  double frame_arm = 0.127;                             // each arm's length from its root
  double leg_diameter = 0.030, leg_height = 0.036;      // solid cylinder under each motor
  double battery_x = 0.150, battery_y = 0.050, battery_z = 0.016;
  // Vertical spacing between the parts' centers [m].
  double motor_to_leg = 0.046, frame_to_battery = 0.018, frame_to_leg = 0.028;
};

struct Parameters {
  double g = 9.80665;                                       // [m/s²]
  double motor_mass = 0.045, frame_mass = 0.190, leg_mass = 0.020, battery_mass = 0.260;  // [kg]
  double l = 0.18;        // distance between neighbouring motor centers [m]; lever arm l/2, (5)
  double J = 3.4e-6;      // rotor inertia of motor + propeller [kg m²], (3)
  double L = 3.7e-6;      // coil inductance [H], neglected in (2)
  double R = 0.12;        // coil resistance [Ω]
  double K = 3.28e-3;     // torque / back-emf constant [Nm/A], [V s/rad]
  double D = 0.0;         // viscous friction [Nm s/rad]
  double Qf = 0.0;        // friction torque [Nm]
  double CT = 8.3e-7;     // thrust coefficient [N s²/rad²], (1)
  double CQ = 3.0e-8;     // torque coefficient [Nm s²/rad²], (1)
  double battery_voltage = 11.1;  // 3-cell battery: the motor voltages lie in [0, 11.1] V
  Geometry geometry;
  Inertia inertia;        // the body's, filled by make_parameters() from the geometry

  double mass() const { return 4 * motor_mass + frame_mass + 4 * leg_mass + battery_mass; }
};

// Heights z of the parts' centers (z down) that put the center of gravity at the origin, solved
// from the stated spacings: motor above leg by motor_to_leg, leg below frame by frame_to_leg,
// battery below the frame by frame_to_battery (the notebook's layout).
struct Heights {
  double motor, frame, leg, battery;
};
Heights part_heights(const Parameters& p);

// The parts' own inertias about their centers.
struct PartInertias {
  Inertia motor, frame, leg, battery;
};

// Which formulas the part inertias use. `notebook` is the author's notebook, from which the printed
// gains Kp = 10.3, Kq = 9.11, Kr = 2.15 follow: the frame's in-plane inertias by m(a² + b²)/12 for
// the long bar (a its length, b its width) and for the two remaining arms (a their length), and the
// legs' axial and transverse moments exchanged (Ix = Iy = ½ m r²). `consistent` takes the frame as
// a thin plate (perpendicular-axis theorem Ix = Iy = Iz/2) and the legs as upright cylinders like
// the motors. The frame's inertia about z (the plate less its corners) is the same in both. The
// gains use `notebook` (the lecture's numbers); ERRATA.md gives the consistent values.
enum class InertiaModel { notebook, consistent };

PartInertias part_inertias(const Parameters& p, InertiaModel model = InertiaModel::notebook);
// Σ (I_part + m d²) over the eleven parts (parallel-axis theorem).
Inertia body_inertia(const Parameters& p, InertiaModel model = InertiaModel::notebook);

// The lecture's parameters with the body inertia computed from the geometry (InertiaModel::notebook).
Parameters make_parameters();

// The values the lecture prints (マルチコプタの慣性モーメント, プロペラとモータ, 脚, バッテリー).
struct PrintedInertias {
  Inertia body{6.10e-3, 6.53e-3, 1.16e-2};
  Inertia motor{5.02e-6, 5.02e-6, 8.12e-6};
  Inertia leg{1.14e-5, 1.14e-5, 1.67e-5};
  Inertia battery{5.97e-5, 4.93e-4, 5.24e-4};
};

}  // namespace quad
