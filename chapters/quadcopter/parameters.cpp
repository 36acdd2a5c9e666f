#include "parameters.hpp"

#include <cmath>
#include <initializer_list>

namespace quad {

Heights part_heights(const Parameters& p) {
  const Geometry& G = p.geometry;
  // With the frame at z_f: motor z_f - (motor_to_leg - frame_to_leg), leg z_f + frame_to_leg,
  // battery z_f + frame_to_battery; Σ m z = 0 fixes z_f.
  const double motor_above_frame = G.motor_to_leg - G.frame_to_leg;
  const double moment = 4 * p.motor_mass * (-motor_above_frame) + 4 * p.leg_mass * G.frame_to_leg +
                        p.battery_mass * G.frame_to_battery;
  const double zf = -moment / p.mass();
  return {zf - motor_above_frame, zf, zf + G.frame_to_leg, zf + G.frame_to_battery};
}

namespace {

// Solid cylinder with its axis along z (メモ: ½ m r² about the axis, ¼ m r² + 1/12 m L² across).
Inertia upright_cylinder(double m, double diameter, double height) {
  const double r = diameter / 2;
  const double across = m * r * r / 4 + m * height * height / 12;
  return {across, across, m * r * r / 2};
}

// Uniform box a (x) × b (y) × c (z) (メモ: 1/12 m(a² + b²)).
Inertia box(double m, double a, double b, double c) {
  return {m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12};
}

// The frame: the square of side e less four corner squares of side a (arms of width w = e - 2a).
Inertia frame_plate(double m, double e, double a, InertiaModel model) {
  const double w = e - 2 * a;
  const double area = 4 * a * w + w * w;
  const double m_full = m * e * e / area;   // the square if the corners were filled
  const double m_corner = m * a * a / area; // one corner square
  const double d = (e - a) / std::sqrt(2.0);  // center of the frame to a corner square's center
  const double iz = m_full * e * e / 6 - 4 * (m_corner * a * a / 6 + m_corner * d * d);
  if (model == InertiaModel::consistent) return {iz / 2, iz / 2, iz};
  const double m_bar = m * e * w / area, m_arm = m * a * w / area;
  const double in_plane = m_bar * (e * e + w * w) / 12 + 2 * m_arm * (a * a + w * w) / 12;
  return {in_plane, in_plane, iz};
}

}  // namespace

PartInertias part_inertias(const Parameters& p, InertiaModel model) {
  const Geometry& G = p.geometry;
  Inertia leg = upright_cylinder(p.leg_mass, G.leg_diameter, G.leg_height);
  if (model == InertiaModel::notebook) leg = {leg.z, leg.z, leg.x};
  return {upright_cylinder(p.motor_mass, G.motor_diameter, G.motor_height),
          frame_plate(p.frame_mass, G.frame_envelope, G.frame_arm, model), leg,
          box(p.battery_mass, G.battery_x, G.battery_y, G.battery_z)};
}

Inertia body_inertia(const Parameters& p, InertiaModel model) {
  const PartInertias I = part_inertias(p, model);
  const Heights h = part_heights(p);
  const double a = p.l / 2;  // motors and legs at x, y = ±l/2
  auto add = [](Inertia& sum, const Inertia& own, double m, double x, double y, double z) {
    sum.x += own.x + m * (y * y + z * z);
    sum.y += own.y + m * (x * x + z * z);
    sum.z += own.z + m * (x * x + y * y);
  };
  Inertia body;
  for (double sx : {1.0, -1.0})
    for (double sy : {1.0, -1.0}) {
      add(body, I.motor, p.motor_mass, sx * a, sy * a, h.motor);
      add(body, I.leg, p.leg_mass, sx * a, sy * a, h.leg);
    }
  add(body, I.frame, p.frame_mass, 0, 0, h.frame);
  add(body, I.battery, p.battery_mass, 0, 0, h.battery);
  return body;
}

Parameters make_parameters() {
  Parameters p;
  p.inertia = body_inertia(p);
  return p;
}

}  // namespace quad
