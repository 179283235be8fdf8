#include "models/cdo/point_constraints.hpp"

#include <array>

namespace hf::cdo {

void add_point_rows(const HandBodies& hand, const std::vector<LabelledPoint>& points, const PointRowSettings& s,
                    std::vector<ConstraintRow>& rows) {
  std::array<int, kBodyCount> per_body{};
  for (const LabelledPoint& p : points) ++per_body[p.body];
  for (const LabelledPoint& p : points) {
    const RigidBody& body = hand.bodies[p.body];
    const Eigen::Vector3d surface = surface_target(hand.shapes[p.body], body, p.xyz_mm, s.visible_surface);
    const Eigen::Vector3d d = p.xyz_mm - surface;
    const double distance = d.norm();
    if (distance < 1e-9) continue;
    const Eigen::Vector3d n = d / distance;
    ConstraintRow r;
    r.body_a = p.body;
    r.j_lin_a = n;
    r.j_ang_a = (surface - body.centre_mm).cross(n);
    r.prepare(hand.bodies);
    if (!(r.inverse_rigid_mass > 0)) continue;
    r.set_soft(s.step_s, s.stiffness_hz, s.damping_ratio, -distance);
    const double cap = s.max_delta_velocity_mm_per_s / (r.inverse_rigid_mass * per_body[p.body]);
    r.lo = -cap;
    r.hi = cap;
    rows.push_back(r);
  }
}

double mean_surface_distance_mm(const HandBodies& hand, const std::vector<LabelledPoint>& points, bool visible_surface) {
  if (points.empty()) return 0;
  double sum = 0;
  for (const LabelledPoint& p : points)
    sum += (p.xyz_mm - surface_target(hand.shapes[p.body], hand.bodies[p.body], p.xyz_mm, visible_surface)).norm();
  return sum / static_cast<double>(points.size());
}

}  // namespace hf::cdo
