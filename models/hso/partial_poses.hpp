#pragma once
// The 12 partial poses of HSO (Tang et al. ICCV 2015, §3), four layers along the kinematic tree, in
// the rig's 26-DoF parametrisation (models/hand/hand_pose.hpp):
//   layer 1  P0      wrist translation: θ = wrist − p_1, p_1 the hand's centroid CoM(Z); child: the wrist
//   layer 2  P1      global rotation as a unit quaternion (w, x, y, z), plus the global scale as a 5th
//                    component (the synthetic hands vary in size); p_2 the wrist; children: the five
//                    palm joints (thumb CMC, index..pinky MCP), which no articulation angle moves
//   layer 3  P2..P6  per digit its base joint's flexion and abduction (thumb CMC, finger MCP);
//                    p_3 that joint; child: the next joint (thumb MCP, finger PIP)
//   layer 4  P7..P11 per digit the two distal flexions (thumb MCP and IP, finger PIP and DIP);
//                    p_4 the layer-3 child; children: the next joint and the tip
// ζ, the regression target of a partial pose's forest (Eq. 6), is the 3-D offsets from p_l to its
// children, 3 per child; θ the partial pose itself.
#include "models/hand/hand_kinematics.hpp"

#include <Eigen/Core>
#include <array>
#include <span>
#include <vector>

namespace hf::hso {

inline constexpr int kPartialPoseCount = 12;
inline constexpr int kLayerCount = 4;
inline constexpr int kMaxChildren = 5;
inline constexpr int kMaxThetaDims = 5;

struct PartialPoseInfo {
  int layer = 1;             // 1..4
  int digit = -1;            // layers 3 and 4: 0 thumb .. 4 pinky
  int evaluation_joint = -1; // rig joint at p_l (layer 1: -1, the centroid)
  std::vector<int> children; // rig joints whose offsets from p_l are ζ
  int theta_dims = 0;
  int zeta_dims() const { return 3 * static_cast<int>(children.size()); }
};

// The table above, index = partial pose.
const std::array<PartialPoseInfo, kPartialPoseCount>& partial_poses();
// The partial poses of layer 1..4, in the order the search visits them.
std::span<const int> partial_poses_of_layer(int layer);

// θ of partial pose p in `pose` (layer 1 needs the evaluation point p_1, the centroid).
std::array<double, kMaxThetaDims> theta_of(int p, const hand::HandPose& pose, const Eigen::Vector3d& p1_mm);
// Writes θ of partial pose p into `pose` (the quaternion is normalised first).
void apply_theta(int p, std::span<const double> theta, const Eigen::Vector3d& p1_mm, hand::HandPose& pose);

}  // namespace hf::hso
