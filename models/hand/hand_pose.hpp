#pragma once
// The pose parameters of the hand: global translation and rotation, 20 articulation angles, a
// global scale and per-bone length scales.
//
// Articulation (20 DoF): for index, middle, ring and pinky: MCP flexion and abduction, PIP and DIP
// flexion; for the thumb: CMC flexion and abduction, MCP flexion, IP flexion.
// Angles are anatomical where the rig allows: a flexion or abduction angle is the signed angle
// between the bone and its parent bone about the joint's axis (0 = aligned). The thumb CMC has no
// parent bone to measure against; its angles are relative to the asset's bind posture.
// Positive flexion curls a digit towards the palm; positive abduction is a counter-clockwise turn
// seen from the back of the hand (about the dorsal normal).
#include "models/hand/hand_rig.hpp"

#include <Eigen/Core>
#include <array>
#include <string>
#include <string_view>

namespace hf::hand {

inline constexpr int kArticulationDofs = 20;
inline constexpr int kGlobalDofs = 6;  // translation (3) + axis-angle rotation (3)
inline constexpr int kPoseDofs = kGlobalDofs + kArticulationDofs;

enum class DofKind { kFlexion, kAbduction };

struct DofInfo {
  std::string_view name;  // e.g. "index_mcp_flex"
  int rig_joint;          // the rig joint it rotates
  DofKind kind;
};
// The 20 articulation DoFs: thumb (cmc_flex, cmc_abd, mcp_flex, ip_flex), then for index, middle,
// ring, pinky (mcp_flex, mcp_abd, pip_flex, dip_flex).
const std::array<DofInfo, kArticulationDofs>& articulation_dofs();
int articulation_dof_index(std::string_view name);  // throws hf::core::Error for unknown names

struct HandPose {
  Eigen::Vector3d wrist_position_mm = Eigen::Vector3d::Zero();    // world position of the wrist joint
  Eigen::Vector3d rotation_axis_angle = Eigen::Vector3d::Zero();  // about the wrist, radians
  std::array<double, kArticulationDofs> angles_rad{};
  double global_scale = 1.0;
  std::array<double, rig::kJointCount> bone_length_scale;  // scales the bone from parent(j) to j

  HandPose() { bone_length_scale.fill(1.0); }

  // Flat vector: translation, axis-angle, 20 angles (for solvers).
  Eigen::Matrix<double, kPoseDofs, 1> to_vector() const;
  void set_from_vector(const Eigen::Matrix<double, kPoseDofs, 1>& x);
};

}  // namespace hf::hand
