#include "models/cdo/projected_gauss_seidel.hpp"

#include "models/cdo/collision_constraints.hpp"
#include "models/cdo/joint_constraints.hpp"

#include <tuple>

namespace hf::cdo {

ProjectedGaussSeidel::ProjectedGaussSeidel(SolverSettings settings) : settings_(settings) { settings_.check("CDO solver"); }

void ProjectedGaussSeidel::project_positions(HandBodies& hand, const std::vector<std::pair<int, int>>& pairs) {
  const SolverSettings& s = settings_;
  const double h = s.step_s();
  const JointRowSettings joint_settings{h, 1.0};
  const ContactRowSettings contact_settings{h, 1.0, s.contact_slop_mm, 0.0};
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> velocity(hand.bodies.size());
  for (std::size_t i = 0; i < hand.bodies.size(); ++i) {
    RigidBody& b = hand.bodies[i];
    velocity[i] = {b.velocity_mm_per_s, b.angular_velocity_rad_per_s};
  }
  for (int it = 0; it < s.position_iterations; ++it) {
    for (RigidBody& b : hand.bodies) {
      b.update_world_inertia();
      b.velocity_mm_per_s.setZero();
      b.angular_velocity_rad_per_s.setZero();
    }
    rows_.clear();
    add_contact_rows(hand, pairs, contact_settings, rows_);
    add_joint_rows(hand, joint_settings, rows_);
    add_limit_rows(hand, joint_settings, rows_);
    for (ConstraintRow& r : rows_) r.solve(hand.bodies);
    for (RigidBody& b : hand.bodies) b.integrate(h);
  }
  for (std::size_t i = 0; i < hand.bodies.size(); ++i) {
    RigidBody& b = hand.bodies[i];
    std::tie(b.velocity_mm_per_s, b.angular_velocity_rad_per_s) = velocity[i];
    b.update_world_inertia();
  }
}

FrameSolve ProjectedGaussSeidel::solve_frame(HandBodies& hand, const std::vector<LabelledPoint>& points) {
  const SolverSettings& s = settings_;
  const double h = s.step_s();
  const PointRowSettings point_settings{h, s.point_stiffness_hz, s.point_damping_ratio, s.point_max_delta_velocity_mm_per_s,
                                       s.point_visible_surface};
  const JointRowSettings joint_settings{h, s.joint_baumgarte};
  const ContactRowSettings contact_settings{h, s.joint_baumgarte, s.contact_slop_mm, s.contact_margin_mm};
  const std::vector<std::pair<int, int>> pairs = s.collisions ? collision_pairs(hand) : std::vector<std::pair<int, int>>{};
  FrameSolve out;
  for (int step = 0; step < s.substeps_per_frame; ++step) {
    for (RigidBody& b : hand.bodies) b.update_world_inertia();
    rows_.clear();
    add_point_rows(hand, points, point_settings, rows_);
    const std::size_t first_rigid = rows_.size();
    add_contact_rows(hand, pairs, contact_settings, rows_);
    out.contact_rows_last_step = static_cast<int>(rows_.size() - first_rigid);
    add_joint_rows(hand, joint_settings, rows_);
    add_limit_rows(hand, joint_settings, rows_);
    for (int it = 0; it < s.iterations_per_substep; ++it)
      for (ConstraintRow& r : rows_) r.solve(hand.bodies);
    for (int it = 0; it < s.skeleton_iterations; ++it)
      for (std::size_t k = first_rigid; k < rows_.size(); ++k) rows_[k].solve(hand.bodies);
    out.rows_last_step = static_cast<int>(rows_.size());
    for (RigidBody& b : hand.bodies) {
      b.integrate(h);
      b.damp(h, s.linear_damping_per_s, s.angular_damping_per_s);
    }
    project_positions(hand, pairs);
  }
  out.mean_surface_distance_mm = mean_surface_distance_mm(hand, points, s.point_visible_surface);
  return out;
}

}  // namespace hf::cdo
