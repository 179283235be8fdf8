#include "models/hso/partial_poses.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace hf::hso {

namespace {
// Articulation DoFs 4 d .. 4 d + 3 belong to digit d (hand_pose.hpp): base flexion, base abduction,
// then the two distal flexions.
int dof_joint(int dof) { return hand::articulation_dofs()[dof].rig_joint; }

std::array<PartialPoseInfo, kPartialPoseCount> make_table() {
  std::array<PartialPoseInfo, kPartialPoseCount> t;
  t[0] = {1, -1, -1, {hand::rig::kWrist}, 3};
  std::vector<int> palm;
  for (int d = 0; d < 5; ++d) palm.push_back(dof_joint(4 * d));
  t[1] = {2, -1, hand::rig::kWrist, palm, 5};
  for (int d = 0; d < 5; ++d) {
    t[2 + d] = {3, d, dof_joint(4 * d), {dof_joint(4 * d + 2)}, 2};
    t[7 + d] = {4, d, dof_joint(4 * d + 2), {dof_joint(4 * d + 3), hand::rig::tip(d)}, 2};
  }
  return t;
}
constexpr std::array<int, kPartialPoseCount> kOrder = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
}  // namespace

const std::array<PartialPoseInfo, kPartialPoseCount>& partial_poses() {
  static const auto table = make_table();
  return table;
}

std::span<const int> partial_poses_of_layer(int layer) {
  switch (layer) {
    case 1: return std::span<const int>(kOrder.data(), 1);
    case 2: return std::span<const int>(kOrder.data() + 1, 1);
    case 3: return std::span<const int>(kOrder.data() + 2, 5);
    default: return std::span<const int>(kOrder.data() + 7, 5);
  }
}

std::array<double, kMaxThetaDims> theta_of(int p, const hand::HandPose& pose, const Eigen::Vector3d& p1_mm) {
  std::array<double, kMaxThetaDims> th{};
  if (p == 0) {
    for (int a = 0; a < 3; ++a) th[a] = pose.wrist_position_mm[a] - p1_mm[a];
  } else if (p == 1) {
    const double angle = pose.rotation_axis_angle.norm();
    const Eigen::Vector3d axis = angle > 0 ? Eigen::Vector3d(pose.rotation_axis_angle / angle) : Eigen::Vector3d::UnitX();
    Eigen::Quaterniond q(Eigen::AngleAxisd(angle, axis));
    if (q.w() < 0) q.coeffs() = -q.coeffs();  // one sign per rotation for the labels
    th = {q.w(), q.x(), q.y(), q.z(), pose.global_scale};
  } else {
    const int first = partial_poses()[p].layer == 3 ? 4 * partial_poses()[p].digit : 4 * partial_poses()[p].digit + 2;
    th[0] = pose.angles_rad[first], th[1] = pose.angles_rad[first + 1];
  }
  return th;
}

void apply_theta(int p, std::span<const double> th, const Eigen::Vector3d& p1_mm, hand::HandPose& pose) {
  if (p == 0) {
    pose.wrist_position_mm = p1_mm + Eigen::Vector3d(th[0], th[1], th[2]);
  } else if (p == 1) {
    Eigen::Quaterniond q(th[0], th[1], th[2], th[3]);
    if (q.norm() < 1e-9) q = Eigen::Quaterniond::Identity();
    q.normalize();
    const Eigen::AngleAxisd aa(q);
    pose.rotation_axis_angle = aa.angle() * aa.axis();
    pose.global_scale = th[4];
  } else {
    const int first = partial_poses()[p].layer == 3 ? 4 * partial_poses()[p].digit : 4 * partial_poses()[p].digit + 2;
    pose.angles_rad[first] = th[0], pose.angles_rad[first + 1] = th[1];
  }
}

}  // namespace hf::hso
