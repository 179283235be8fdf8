#include "labeling/pose_sampler.hpp"

#include "datasets/core/error.hpp"
#include "labeling/hand_gestures.hpp"
#include "labeling/hand_placement.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace hf::labeling {

namespace {
constexpr double kRad = std::numbers::pi / 180.0;
}

nlohmann::json PoseSamplerSettings::to_json() const {
  return {{"uniform_fraction", uniform_fraction},
          {"natural_fraction", natural_fraction},
          {"gesture_fraction", gesture_fraction},
          {"gestures", gestures},
          {"gesture_jitter_deg", gesture_jitter_deg},
          {"natural_finger_sigma", natural_finger_sigma},
          {"natural_finger_correlation", natural_finger_correlation},
          {"natural_joint_sigma_deg", natural_joint_sigma_deg},
          {"roll_range_deg", roll_range_deg},
          {"roll_step_deg", roll_step_deg},
          {"pitch_range_deg", pitch_range_deg},
          {"yaw_range_deg", yaw_range_deg},
          {"scale_min", scale_min},
          {"scale_max", scale_max},
          {"bone_scale_sigma", bone_scale_sigma},
          {"distance_min_mm", distance_min_mm},
          {"distance_max_mm", distance_max_mm},
          {"centre_fraction", centre_fraction}};
}

void PoseSamplerSettings::validate() const {
  auto need = [](bool ok, const char* what) {
    if (!ok) throw core::Error(fmt::format("pose sampler: {}", what));
  };
  need(uniform_fraction >= 0 && natural_fraction >= 0 && gesture_fraction >= 0 &&
           uniform_fraction + natural_fraction + gesture_fraction > 0,
       "uniform_fraction, natural_fraction and gesture_fraction must be >= 0 and not all 0");
  need(scale_min > 0 && scale_max >= scale_min, "scale_min must be > 0 and <= scale_max");
  need(distance_min_mm >= 0 && (distance_max_mm == 0 || distance_max_mm >= distance_min_mm),
       "distance_min_mm must be >= 0 and <= distance_max_mm");
  need(centre_fraction >= 0 && centre_fraction <= 1, "centre_fraction must lie in [0, 1]");
  need(roll_step_deg >= 0 && roll_range_deg >= 0 && pitch_range_deg >= 0 && yaw_range_deg >= 0,
       "rotation ranges and roll_step_deg must be >= 0");
  need(natural_finger_correlation >= 0 && natural_finger_correlation < 1, "natural_finger_correlation must lie in [0, 1)");
  need(bone_scale_sigma >= 0 && bone_scale_sigma < 0.3, "bone_scale_sigma must lie in [0, 0.3)");
  for (const auto& g : gestures) gesture_shape(g);
}

std::pair<double, double> preset_distance_range_mm(const datasets::Camera& c) {
  if (c.name == "icvl") return {250, 450};
  if (c.name == "nyu") return {600, 1000};
  if (c.name == "cvar") return {200, 450};
  if (c.name == "dexter1") return {300, 550};
  if (c.name == "kinect2" || c.name == "mshd") return {500, 900};
  return {300, 600};
}

PoseSampler::PoseSampler(std::shared_ptr<const hand::HandKinematics> kinematics, hand::JointLimits limits,
                         PoseSamplerSettings settings, datasets::Camera camera)
    : kinematics_(std::move(kinematics)), limits_(limits), settings_(std::move(settings)), camera_(std::move(camera)) {
  settings_.validate();
  gestures_ = settings_.gestures.empty() ? gesture_names() : settings_.gestures;
  distance_mm_ = preset_distance_range_mm(camera_);
  if (settings_.distance_min_mm > 0) distance_mm_.first = settings_.distance_min_mm;
  if (settings_.distance_max_mm > 0) distance_mm_.second = settings_.distance_max_mm;
  if (distance_mm_.second < distance_mm_.first)
    throw core::Error(fmt::format("pose sampler: distance range {}..{} mm is empty", distance_mm_.first, distance_mm_.second));
}

void PoseSampler::sample_articulation(core::FrameRandomStream& rng, hand::HandPose& pose) const {
  const PoseSamplerSettings& s = settings_;
  const double total = s.uniform_fraction + s.natural_fraction + s.gesture_fraction;
  const double pick = rng.uniform() * total;
  if (pick < s.uniform_fraction) {
    for (int i = 0; i < hand::kArticulationDofs; ++i)
      pose.angles_rad[i] = rng.uniform(limits_.range(i).min_deg, limits_.range(i).max_deg) * kRad;
    return;
  }
  if (pick < s.uniform_fraction + s.natural_fraction) {
    HandShape shape;
    const double grip = rng.uniform();
    double e = rng.normal(0, s.natural_finger_sigma);
    shape.curl[0] = std::clamp(grip + rng.normal(0, s.natural_finger_sigma), 0.0, 1.0);
    const double rho = s.natural_finger_correlation;
    for (int f = 1; f < 5; ++f) {
      if (f > 1) e = rho * e + std::sqrt(1 - rho * rho) * rng.normal(0, s.natural_finger_sigma);
      shape.curl[f] = std::clamp(grip + e, 0.0, 1.0);
    }
    shape.thumb_opposition = rng.uniform();
    shape.spread = rng.uniform() * (1.0 - grip);
    apply_hand_shape(*kinematics_, shape, pose);
    for (double& a : pose.angles_rad) a += rng.normal(0, s.natural_joint_sigma_deg) * kRad;
    return;
  }
  const std::string& g = gestures_[static_cast<std::size_t>(rng.integer(0, static_cast<int>(gestures_.size()) - 1))];
  apply_hand_shape(*kinematics_, gesture_shape(g), pose);
  for (double& a : pose.angles_rad) a += rng.normal(0, s.gesture_jitter_deg) * kRad;
}

hand::HandPose PoseSampler::sample(core::FrameRandomStream& rng) const {
  const PoseSamplerSettings& s = settings_;
  hand::HandPose pose = kinematics_->rest_pose();
  sample_articulation(rng, pose);
  limits_.clamp(pose);

  pose.global_scale = rng.uniform(s.scale_min, s.scale_max);
  // Digit bones only (beyond the MCP / thumb CMC); each canonical bone gets one factor.
  for (int d = 0; d < 5; ++d)
    for (int l = d == 0 ? 1 : 2; l < hand::rig::level_count(d); ++l)
      pose.bone_length_scale[hand::rig::joint(d, l)] = std::max(0.5, 1.0 + rng.normal(0, s.bone_scale_sigma));

  double roll = rng.uniform(-s.roll_range_deg, s.roll_range_deg);
  if (s.roll_step_deg > 0) {
    const int steps = static_cast<int>(std::floor(s.roll_range_deg / s.roll_step_deg));
    roll = rng.integer(-steps, steps) * s.roll_step_deg;
  }
  const double pitch = rng.uniform(-s.pitch_range_deg, s.pitch_range_deg);
  const double yaw = rng.uniform(-s.yaw_range_deg, s.yaw_range_deg);
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(roll * kRad, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(pitch * kRad, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(yaw * kRad, Eigen::Vector3d::UnitY()))
                                .toRotationMatrix() *
                            facing_camera_rotation(*kinematics_, camera_);

  const double z = rng.uniform(distance_mm_.first, distance_mm_.second);
  const double half = 0.5 * s.centre_fraction;
  const double u = camera_.width_px * rng.uniform(0.5 - half, 0.5 + half);
  const double v = camera_.height_px * rng.uniform(0.5 - half, 0.5 + half);
  place_hand(*kinematics_, r, camera_.uvd_to_xyz(Eigen::Vector3d(u, v, z)), pose);
  return pose;
}

}  // namespace hf::labeling
