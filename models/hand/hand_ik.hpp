#pragma once
// Fits the rig to annotated joints: inverse kinematics over the pose parameters within joint limits.
//
// 1. Global transform: the palm joints (wrist, thumb CMC, four finger MCPs) do not move with the
//    articulation, so a similarity (Umeyama 1991, with or without scale) between the rest pose's palm
//    joints and the annotated ones gives the rotation, the wrist position and the global scale.
// 2. Bone scales (optional): each digit bone's length scale is the annotated bone length over the
//    rig's, divided by the global scale (the palm keeps its shape).
// 3. Levenberg-Marquardt (Marquardt 1963, with diagonal scaling) over the 26 pose parameters:
//    wrist translation, a rotation increment about the wrist, and the 20 articulation angles, each
//    step projected into the joint limits. Residuals are model minus annotated joint positions of the
//    valid canonical joints; the Jacobian is by forward differences.
#include "datasets/joint_layout.hpp"
#include "models/hand/hand_kinematics.hpp"
#include "models/hand/joint_limits.hpp"

#include <array>
#include <memory>
#include <vector>

namespace hf::hand {

struct HandIkSettings {
  int max_iterations = 100;
  double initial_damping = 1e-3;
  double step_tolerance = 1e-8;   // stop when the largest parameter change (mm or rad) is below it
  bool fit_global_scale = true;
  bool fit_bone_scales = true;
  double scale_min = 0.6, scale_max = 1.6;  // bounds of the global and per-bone scales
  // Weight of each canonical joint's residual. Datasets whose wrist annotation sits elsewhere than the
  // rig's wrist joint (CVAR's lies nearer the forearm) fit better with a low wrist weight; a joint of
  // weight below 0.5 is also left out of the palm alignment when three other palm joints remain.
  std::array<double, 21> joint_weight = make_unit_weights();
  static constexpr std::array<double, 21> make_unit_weights() {
    std::array<double, 21> w{};
    for (double& x : w) x = 1.0;
    return w;
  }
};

struct HandIkResult {
  HandPose pose;
  std::vector<double> residual_mm;  // per canonical joint; -1 where the annotation is invalid
  double mean_residual_mm = 0, max_residual_mm = 0;
  int valid_joints = 0;
  int iterations = 0;
};

class HandIk {
 public:
  HandIk(std::shared_ptr<const HandKinematics> kinematics, JointLimits limits, HandIkSettings settings = {});
  // `targets` in the canonical layout (21 joints). Throws hf::core::Error when fewer than three palm joints
  // are valid (the global transform is then undetermined).
  HandIkResult fit(const datasets::JointPositions& targets) const;
  // The residuals of a given pose against `targets` (what fit() reports for its own pose; 0 iterations).
  HandIkResult evaluate(const HandPose& pose, const datasets::JointPositions& targets) const;
  const HandIkSettings& settings() const { return settings_; }

 private:
  std::shared_ptr<const HandKinematics> kinematics_;
  JointLimits limits_;
  HandIkSettings settings_;
};

}  // namespace hf::hand
