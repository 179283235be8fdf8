#pragma once
// Random hand poses in front of a camera, for synthetic datasets.
//
// Articulation, drawn per frame from one of three families (fractions are settings):
//   uniform  - every DoF uniform within its joint limits;
//   natural  - correlated curls: a hand-wide grip g ~ U(0, 1) and per-finger deviations that follow
//              an AR(1) chain index -> pinky (neighbouring fingers flex together), plus small per-joint
//              noise; spread shrinks as the grip closes;
//   gesture  - one of the canonical gestures (hand_gestures.hpp) with Gaussian jitter per DoF.
// Every angle is clamped into the joint limits.
// Orientation: roll (in-plane, about the optical axis; optionally in steps of 22.5 deg as in the
// guided-optimisation paper's training set), pitch and yaw, each uniform in +/- its range, applied
// to the camera-facing hand (hand_placement.hpp). Scale: a global scale and per-bone length jitter of
// the digit bones (the palm keeps its shape, so the palm centre and global scale stay identifiable).
// Position: the palm centre at a depth uniform in the camera's distance range and at an image point
// uniform in the central part of the image.
#include "datasets/camera.hpp"
#include "datasets/core/random_stream.hpp"
#include "models/hand/hand_kinematics.hpp"
#include "models/hand/joint_limits.hpp"

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hf::labeling {

struct PoseSamplerSettings {
  double uniform_fraction = 0.2;
  double natural_fraction = 0.4;
  double gesture_fraction = 0.4;  // the three are normalised by their sum
  std::vector<std::string> gestures;  // empty: all of gesture_names()
  double gesture_jitter_deg = 6.0;
  double natural_finger_sigma = 0.2;       // curl deviation of a finger from the grip
  double natural_finger_correlation = 0.7; // AR(1) coefficient between neighbouring fingers
  double natural_joint_sigma_deg = 5.0;
  double roll_range_deg = 180.0;   // in-plane rotation, +/-
  double roll_step_deg = 0.0;      // > 0: roll is a whole multiple of it (22.5 for the paper's steps)
  double pitch_range_deg = 40.0;   // about the image x axis, +/-
  double yaw_range_deg = 70.0;     // about the image y axis, +/- (180 covers both palm and back views)
  double scale_min = 0.85, scale_max = 1.15;
  double bone_scale_sigma = 0.04;  // relative length jitter of digit bones
  double distance_min_mm = 0.0, distance_max_mm = 0.0;  // 0: the camera preset's range
  double centre_fraction = 0.5;    // palm centre within this central fraction of the image width/height

  nlohmann::json to_json() const;
  // Throws hf::core::Error naming the setting when a value is out of range.
  void validate() const;
};

// Typical hand distances of each camera preset (mm): icvl 250-450, nyu 600-1000, cvar 200-450,
// dexter1 300-550, kinect2 500-900; others 300-600.
std::pair<double, double> preset_distance_range_mm(const datasets::Camera& camera);

class PoseSampler {
 public:
  PoseSampler(std::shared_ptr<const hand::HandKinematics> kinematics, hand::JointLimits limits, PoseSamplerSettings settings,
              datasets::Camera camera);
  hand::HandPose sample(core::FrameRandomStream& rng) const;
  const PoseSamplerSettings& settings() const { return settings_; }

 private:
  void sample_articulation(core::FrameRandomStream& rng, hand::HandPose& pose) const;
  std::shared_ptr<const hand::HandKinematics> kinematics_;
  hand::JointLimits limits_;
  PoseSamplerSettings settings_;
  datasets::Camera camera_;
  std::vector<std::string> gestures_;
  std::pair<double, double> distance_mm_;
};

}  // namespace hf::labeling
