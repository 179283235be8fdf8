#pragma once
// The CDO tracker over a sequence (guided-optimisation paper §4–5): per frame, the forest-labelled
// cloud (labelled_cloud.hpp) pulls the hand's bodies, whose state carries over from the frame before,
// through one frame of simulation (projected_gauss_seidel.hpp); the bodies' joints are the pose.
//
// Initialisation and recovery: the forest's labels give the pose without any history. The mean of
// each part's points gives part centres, the forest's part-to-joint regressor turns them into
// joints (models/forest/hand_parts/part_joint_regressor.hpp), and inverse kinematics within the
// joint limits (models/hand/hand_ik.hpp, global scale fitted, bone scales not) gives a pose whose
// bodies start at rest. This happens at a sequence's first frame, after a frame without a hand, and
// when the track is lost: the mean point-to-surface distance after the frame's simulation exceeds
// lost_surface_distance_mm; the frame is then simulated again from the re-initialised pose.
// A frame with fewer than min_points labelled hand points has no hand: no joints, and the next
// frame starts afresh.
#include "models/cdo/cdo_settings.hpp"
#include "models/cdo/hand_bodies.hpp"
#include "models/cdo/projected_gauss_seidel.hpp"
#include "models/forest/hand_parts/hand_part_forest.hpp"
#include "models/hand/hand_ik.hpp"

#include <memory>
#include <optional>

namespace hf::cdo {

struct TrackedFrame {
  datasets::JointPositions joints;  // canonical 21, camera frame; all invalid when no hand
  bool hand = false;
  bool reinitialised = false;
  std::size_t hand_pixels = 0, voxels = 0, points = 0;
  double mean_surface_distance_mm = 0;
};

class CdoTracker {
 public:
  // Throws hf::core::Error for settings out of range.
  CdoTracker(std::shared_ptr<const hand::HandKinematics> kinematics, std::shared_ptr<const forest::HandPartForest> forest,
             CdoSettings settings);

  const CdoSettings& settings() const { return settings_; }
  // The next frame belongs to a new sequence: forget the state.
  void reset() { state_.reset(); }
  TrackedFrame track(const datasets::Frame& frame, std::uint64_t frame_index);
  // The simulation part of track(), on a cloud already labelled (what a bench times apart).
  TrackedFrame track_points(const std::vector<LabelledPoint>& points);
  // The pose the forest's labels alone give (the re-initialisation), and its bodies at rest.
  hand::HandPose initial_pose(const std::vector<LabelledPoint>& points) const;
  HandBodies initial_bodies(const std::vector<LabelledPoint>& points) const { return bodies_at(initial_pose(points)); }
  const hand::JointLimits& limits() const { return limits_; }
  // The tracker's current bodies (after track()); empty before a hand was seen.
  const std::optional<HandBodies>& state() const { return state_; }
  // Replaces the state (a forced failure, for recovery experiments).
  void set_state(HandBodies bodies) { state_ = std::move(bodies); }
  HandBodies bodies_at(const hand::HandPose& pose) const;

 private:
  std::shared_ptr<const hand::HandKinematics> kinematics_;
  std::shared_ptr<const forest::HandPartForest> forest_;
  CdoSettings settings_;
  hand::CapsuleHandModel capsules_;
  hand::JointLimits limits_ = hand::JointLimits::anatomical();
  hand::HandIk ik_;
  ProjectedGaussSeidel solver_;
  std::optional<HandBodies> state_;
};

}  // namespace hf::cdo
