#include "models/rer/state_perturbation.hpp"

#include "models/rer/depth_features.hpp"

#include <Eigen/Geometry>
#include <numbers>

namespace hf::rer {

hand::HandPose perturb_pose(const hand::HandPose& pose, const PerturbationSettings& s, const hand::JointLimits& limits,
                            std::uint64_t frame_index, int perturbation) {
  if (perturbation == 0) return pose;
  core::RandomStream r = core::RandomStream::derive(s.seed, frame_index, kPerturbationPurpose, static_cast<std::uint64_t>(perturbation));
  constexpr double kRad = std::numbers::pi / 180;
  hand::HandPose out = pose;
  for (int a = 0; a < 3; ++a) out.wrist_position_mm(a) += r.normal(0, s.translation_sd_mm);
  Eigen::Vector3d delta;
  for (int a = 0; a < 3; ++a) delta(a) = r.normal(0, s.rotation_sd_deg * kRad);
  const double old_angle = pose.rotation_axis_angle.norm(), delta_angle = delta.norm();
  const Eigen::AngleAxisd old_rotation(old_angle, old_angle > 0 ? Eigen::Vector3d(pose.rotation_axis_angle / old_angle) : Eigen::Vector3d::UnitX());
  const Eigen::AngleAxisd delta_rotation(delta_angle, delta_angle > 0 ? Eigen::Vector3d(delta / delta_angle) : Eigen::Vector3d::UnitX());
  const Eigen::AngleAxisd rotated(Eigen::Matrix3d(delta_rotation.toRotationMatrix() * old_rotation.toRotationMatrix()));
  out.rotation_axis_angle = rotated.angle() * rotated.axis();
  for (double& angle : out.angles_rad) angle += r.normal(0, s.articulation_sd_deg * kRad);
  limits.clamp(out);
  return out;
}

}  // namespace hf::rer
