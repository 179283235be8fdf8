#pragma once
// Forward kinematics and linear blend skinning of a HandRig under a HandPose.
//
// Joint frames (Eq. 1):  G_j = G_parent(j) * T(k_j t_j) * R_j^bind * R_j(theta),
//   t_j, R_j^bind: j's bind transform relative to its parent; k_j: its bone-length scale;
//   R_j(theta) = Rot(n_j, theta_abd - theta_abd^bind) * Rot(f_j, theta_flex - theta_flex^bind)
//   with f_j the flexion axis and n_j the dorsal (abduction) axis in j's frame.
// The root:  G_wrist = T(p) * R_global * s * T(-w_bind) * G_wrist^bind.
// Skinning (Eq. 2):  v' = sum_j w_j M_j v,  M_j = G_j * S_j * (G_j^bind)^-1, where S_j stretches
//   along the bone j -> child by the child's length scale, so the mesh follows scaled bones.
// At the rest pose (HandKinematics::rest_pose) every G_j equals its bind transform.
#include "datasets/joint_layout.hpp"
#include "models/hand/hand_pose.hpp"
#include "models/hand/hand_rig.hpp"

#include <Eigen/Geometry>
#include <array>
#include <memory>

namespace hf::hand {

using RigTransforms = std::array<Eigen::Affine3d, rig::kJointCount>;

// Rig joint that each canonical joint (datasets/benchmark_layouts.hpp) sits on.
int rig_joint_of_canonical(int canonical_joint);

class HandKinematics {
 public:
  explicit HandKinematics(std::shared_ptr<const HandRig> rig);

  const HandRig& rig() const { return *rig_; }
  std::shared_ptr<const HandRig> rig_ptr() const { return rig_; }
  // Wrist at its bind position, no rotation, every angle at its bind value, unit scales.
  HandPose rest_pose() const;
  double bind_angle_rad(int dof) const { return bind_angle_[dof]; }
  // Flexion or abduction axis of a DoF in world coordinates at bind.
  Eigen::Vector3d bind_axis_world(int dof) const;

  void forward(const HandPose& pose, RigTransforms& world) const;
  RigTransforms forward(const HandPose& pose) const {
    RigTransforms w;
    forward(pose, w);
    return w;
  }
  // Positions of the 21 canonical joints (all valid).
  datasets::JointPositions canonical_joints(const HandPose& pose) const;
  static datasets::JointPositions canonical_joints(const RigTransforms& world);

  // M_j of Eq. 2 for every rig joint.
  void skin_matrices(const HandPose& pose, const RigTransforms& world, RigTransforms& skin) const;
  // Posed vertices (3 x n, mm) and unit normals; normals may be null.
  void skin(const HandPose& pose, Eigen::Matrix3Xd& vertices_mm, Eigen::Matrix3Xd* normals) const;
  // Posed vertices into a float buffer with `stride` floats per vertex (x, y, z first), the layout
  // a ray-tracing vertex buffer wants.
  void skin_into(const RigTransforms& skin, float* xyz, int stride) const;

 private:
  std::shared_ptr<const HandRig> rig_;
  std::array<Eigen::Isometry3d, rig::kJointCount> bind_local_;  // relative to parent
  std::array<Eigen::Isometry3d, rig::kJointCount> bind_world_inverse_;
  std::array<Eigen::Vector3d, rig::kJointCount> bone_dir_local_;  // unit, towards the child (zero for the wrist)
  std::array<int, rig::kJointCount> child_;                       // the next joint along the digit, -1 at tips/wrist
  std::array<Eigen::Vector3d, kArticulationDofs> axis_local_;
  std::array<double, kArticulationDofs> bind_angle_{};
  std::array<int, rig::kJointCount> flex_dof_, abd_dof_;
};

}  // namespace hf::hand
