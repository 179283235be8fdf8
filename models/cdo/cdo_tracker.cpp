#include "models/cdo/cdo_tracker.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "models/cdo/labelled_cloud.hpp"

namespace hf::cdo {

namespace {
hand::HandIkSettings reinit_ik_settings(const TrackingSettings& t) {
  hand::HandIkSettings s;
  s.max_iterations = t.reinit_ik_iterations;
  s.fit_global_scale = true;
  s.fit_bone_scales = false;
  return s;
}
}  // namespace

CdoTracker::CdoTracker(std::shared_ptr<const hand::HandKinematics> kinematics, std::shared_ptr<const forest::HandPartForest> forest,
                       CdoSettings settings)
    : kinematics_(std::move(kinematics)),
      forest_(std::move(forest)),
      settings_((settings.check("CDO tracker"), settings)),
      capsules_(hand::build_capsule_model(*kinematics_)),
      ik_(kinematics_, limits_, reinit_ik_settings(settings_.tracking)),
      solver_(settings_.solver) {}

HandBodies CdoTracker::bodies_at(const hand::HandPose& pose) const {
  return build_hand_bodies(*kinematics_, capsules_, limits_, pose, settings_.solver.density_g_per_mm3);
}

hand::HandPose CdoTracker::initial_pose(const std::vector<LabelledPoint>& points) const {
  forest::PartCentres centres;
  std::array<int, datasets::kLabelledPartCount> count{};
  for (const LabelledPoint& p : points) {
    centres.xyz_mm.col(p.body) += p.xyz_mm;
    ++count[p.body];
  }
  for (int c = 0; c < datasets::kLabelledPartCount; ++c)
    if (count[c] > 0) centres.xyz_mm.col(c) /= count[c], centres.valid[c] = 1;
  const datasets::JointPositions joints = forest_->joints.apply(centres);
  hand::HandPose pose = kinematics_->rest_pose();
  try {
    pose = ik_.fit(joints).pose;
  } catch (const core::Error&) {
    // Fewer than three palm joints: the rest pose moved to the cloud's centre.
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const LabelledPoint& p : points) centre += p.xyz_mm;
    centre /= static_cast<double>(points.size());
    const HandBodies rest = bodies_at(pose);
    pose.wrist_position_mm += centre - rest.bodies[0].centre_mm;
  }
  return pose;
}

TrackedFrame CdoTracker::track(const datasets::Frame& frame, std::uint64_t frame_index) {
  const LabelledCloud cloud = labelled_cloud(frame, *forest_, settings_.segmentation, settings_.cloud, frame_index);
  TrackedFrame out = track_points(cloud.points);
  out.hand_pixels = cloud.hand_pixels;
  out.voxels = cloud.voxels;
  return out;
}

TrackedFrame CdoTracker::track_points(const std::vector<LabelledPoint>& points) {
  TrackedFrame out;
  out.points = points.size();
  out.joints = datasets::JointPositions(datasets::canonical::kCount);
  if (points.size() < static_cast<std::size_t>(settings_.tracking.min_points)) {
    state_.reset();
    return out;
  }
  if (!state_) {
    state_ = initial_bodies(points);
    out.reinitialised = true;
  }
  FrameSolve solve = solver_.solve_frame(*state_, points);
  if (solve.mean_surface_distance_mm > settings_.tracking.lost_surface_distance_mm && !out.reinitialised) {
    state_ = initial_bodies(points);
    out.reinitialised = true;
    solve = solver_.solve_frame(*state_, points);
  }
  out.hand = true;
  out.mean_surface_distance_mm = solve.mean_surface_distance_mm;
  out.joints = state_->canonical_joints();
  return out;
}

}  // namespace hf::cdo
