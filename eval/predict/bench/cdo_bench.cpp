#include "eval/predict/bench/cdo_bench.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/bench_clock.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/provenance.hpp"
#include "datasets/hand_parts.hpp"
#include "datasets/pack_list.hpp"
#include "models/cdo/cdo_tracker.hpp"
#include "models/cdo/cdo_tracker_file.hpp"
#include "models/cdo/labelled_cloud.hpp"
#include "models/forest/hand_parts/frame_labelling.hpp"
#include "models/forest/hand_parts/hand_part_forest_file.hpp"
#include "models/forest/hand_parts/part_mean_shift.hpp"
#include "labeling/pose_params.hpp"

#include <array>
#include <cstdlib>
#include <ctime>
#include <fmt/format.h>

namespace hf::predict {

namespace {
using core::bench::thread_cpu_seconds;
using core::bench::load_average_1min;


// Sum of joint errors over the joints valid in both, and their count.
struct ErrorSum {
  double sum_mm = 0;
  std::size_t joints = 0;
  std::vector<double> joint_sum_mm = std::vector<double>(datasets::canonical::kCount, 0.0);
  std::vector<std::size_t> joint_count = std::vector<std::size_t>(datasets::canonical::kCount, 0);
  void add(const datasets::JointPositions& predicted, const datasets::JointPositions& truth) {
    for (int j = 0; j < truth.size(); ++j)
      if (truth.valid[j] && predicted.valid[j]) {
        const double e = (predicted.xyz_mm.col(j) - truth.xyz_mm.col(j)).norm();
        sum_mm += e, ++joints, joint_sum_mm[j] += e, ++joint_count[j];
      }
  }
  double mean() const { return joints ? sum_mm / static_cast<double>(joints) : 0.0; }
  nlohmann::json per_joint() const {
    nlohmann::json j;
    for (int k = 0; k < datasets::canonical::kCount; ++k)
      j[datasets::canonical_layout().joint_name(k)] = joint_count[k] ? joint_sum_mm[k] / static_cast<double>(joint_count[k]) : 0.0;
    return j;
  }
};

}  // namespace

nlohmann::json run_cdo_bench_report(const std::filesystem::path& tracker_model, const std::vector<std::filesystem::path>& packs,
                                    std::size_t max_frames, bool independent_frames, bool pack_labels,
                                    bool true_pose_check) {
  const cdo::CdoTrackerModel model = cdo::load_cdo_tracker(tracker_model);
  auto forest = std::make_shared<const forest::HandPartForest>(forest::load_hand_part_forest(model.forest_model));
  auto kinematics = std::make_shared<const hand::HandKinematics>(std::make_shared<const hand::HandRig>(hand::load_default_hand_rig()));
  cdo::CdoTracker tracker(kinematics, forest, model.settings);
  const cdo::CdoSettings& s = tracker.settings();
  forest::LabellingSettings peer;
  peer.segmentation = s.segmentation;
  peer.max_pixels = s.cloud.max_points;
  peer.seed = s.cloud.seed;
  const forest::MeanShiftSettings mean_shift;

  const datasets::PackList data(packs);
  const std::size_t frames = std::min(max_frames, data.size());
  if (frames == 0) throw core::Error("bench-cdo: no frames");
  if (true_pose_check && (data.packs().size() != 1 || data.packs().front()->pose(0).empty()))
    throw core::Error("bench-cdo: --true-pose-check needs one pack with true poses (/pose)");
  cdo::CdoTracker from_truth(kinematics, forest, model.settings);  // the true-pose check's own tracker
  ErrorSum model_error, drift_error;
  std::array<double, cdo::kBodyCount> depth_sum_mm{};
  std::array<std::size_t, cdo::kBodyCount> depth_count{};
  const double load_start = load_average_1min();
  // Stage seconds: segmentation, voxel filter, forest, solver; then the peer.
  std::array<double, 4> stage{};
  double peer_seconds = 0;
  ErrorSum cdo_error, peer_error, peer_error_same, init_error;
  std::size_t no_hand = 0, reinitialised = 0, points = 0;
  std::string sequence;
  for (std::size_t i = 0; i < frames; ++i) {
    const datasets::Frame f = data.load(i);
    const datasets::JointPositions truth = datasets::canonical_joints(f);
    if (independent_frames || i == 0 || f.sequence != sequence) tracker.reset(), sequence = f.sequence;
    double t = thread_cpu_seconds();
    const std::vector<std::uint8_t> mask = segmentation::hand_region(f, s.segmentation);
    double now = thread_cpu_seconds();
    stage[0] += now - t, t = now;
    const std::vector<cdo::CloudPoint> voxels = cdo::voxel_downsample(cdo::back_project(f, mask), f, mask, s.cloud, i);
    now = thread_cpu_seconds();
    stage[1] += now - t, t = now;
    std::vector<cdo::LabelledPoint> labelled;
    if (!pack_labels) {
      labelled = cdo::label_points(voxels, *forest, f, mask);
    } else {
      if (!f.parts) throw core::Error(fmt::format("bench-cdo: frame {} has no part labels", f.id));
      for (const cdo::CloudPoint& p : voxels)
        if (f.parts->labels[p.pixel] < datasets::kHandPartCount) labelled.push_back({p.xyz_mm.cast<double>(), f.parts->labels[p.pixel]});
    }
    now = thread_cpu_seconds();
    stage[2] += now - t, t = now;
    const cdo::TrackedFrame tracked = tracker.track_points(labelled);
    now = thread_cpu_seconds();
    stage[3] += now - t, t = now;
    const forest::FrameLabelling l = forest::label_frame(*forest, f, peer, i);
    const datasets::JointPositions peer_joints = forest->joints.apply(forest::part_modes(l, f, mean_shift));
    peer_seconds += thread_cpu_seconds() - t;
    // Untimed diagnostic: the re-initialisation alone (forest labels, part-to-joint regressor, IK) on
    // the frames where CDO found a hand, the pose the simulation must improve on.
    if (tracked.hand) init_error.add(tracker.initial_bodies(labelled).canonical_joints(), truth);
    if (true_pose_check && f.parts) {
      const cdo::HandBodies at_truth = from_truth.bodies_at(labeling::pose_from_params(data.packs().front()->pose(i)));
      model_error.add(at_truth.canonical_joints(), truth);
      std::vector<cdo::LabelledPoint> truly;
      for (const cdo::CloudPoint& p : voxels)
        if (f.parts->labels[p.pixel] < datasets::kHandPartCount) truly.push_back({p.xyz_mm.cast<double>(), f.parts->labels[p.pixel]});
      for (const cdo::LabelledPoint& p : truly) {
        const Eigen::Vector3d surface = cdo::closest_visible_surface_point(at_truth.shapes[p.body], at_truth.bodies[p.body], p.xyz_mm);
        depth_sum_mm[p.body] += (p.xyz_mm - surface).dot(p.xyz_mm.normalized());
        ++depth_count[p.body];
      }
      if (truly.size() >= static_cast<std::size_t>(s.tracking.min_points)) {
        from_truth.set_state(at_truth);
        drift_error.add(from_truth.track_points(truly).joints, truth);
      }
    }

    no_hand += !tracked.hand;
    reinitialised += tracked.reinitialised;
    points += tracked.points;
    cdo_error.add(tracked.joints, truth);
    peer_error.add(peer_joints, truth);
    if (tracked.hand) peer_error_same.add(peer_joints, truth);
  }
  const double cdo_seconds = stage[0] + stage[1] + stage[2] + stage[3];
  const char* names[4] = {"segmentation", "voxel_filter", "forest", "solver"};
  nlohmann::json r;
  r["tracker_model"] = tracker_model.string();
  r["forest_model"] = model.forest_model.string();
  r["data"] = data.identity();
  r["frames"] = frames;
  r["independent_frames"] = independent_frames;
  r["pack_labels"] = pack_labels;
  r["settings"] = s.to_json();
  for (int k = 0; k < 4; ++k) r["cdo_stage_ms_per_frame"][names[k]] = 1000 * stage[k] / frames;
  r["cdo_frames_per_cpu_second"] = cdo_seconds > 0 ? frames / cdo_seconds : 0;
  r["mean_shift_frames_per_cpu_second"] = peer_seconds > 0 ? frames / peer_seconds : 0;
  r["cdo_speed_over_mean_shift"] = cdo_seconds > 0 ? peer_seconds / cdo_seconds : 0;
  r["cdo_mean_error_mm"] = cdo_error.mean();
  r["mean_shift_mean_error_mm"] = peer_error.mean();
  r["cdo_scored_joints"] = cdo_error.joints;
  r["mean_shift_scored_joints"] = peer_error.joints;
  r["mean_shift_mean_error_on_cdo_frames_mm"] = peer_error_same.mean();
  r["initialisation_mean_error_on_cdo_frames_mm"] = init_error.mean();
  r["cdo_mean_error_per_joint_mm"] = cdo_error.per_joint();
  r["initialisation_mean_error_per_joint_on_cdo_frames_mm"] = init_error.per_joint();
  r["mean_shift_mean_error_per_joint_on_cdo_frames_mm"] = peer_error_same.per_joint();
  r["cdo_no_hand_frames"] = no_hand;
  r["cdo_reinitialised_frames"] = reinitialised;
  r["cdo_mean_points"] = static_cast<double>(points) / frames;
  if (true_pose_check) {
    r["true_pose_model_joint_error_mm"] = model_error.mean();
    r["true_pose_model_joint_error_per_joint_mm"] = model_error.per_joint();
    r["true_pose_one_frame_simulated_error_mm"] = drift_error.mean();
    r["true_pose_one_frame_simulated_error_per_joint_mm"] = drift_error.per_joint();
    for (int b = 0; b < cdo::kBodyCount; ++b)
      r["true_pose_mean_depth_behind_surface_mm"][std::string(datasets::part_name(static_cast<std::uint8_t>(b)))] = depth_count[b] ? depth_sum_mm[b] / depth_count[b] : 0.0;
  }
  r["load_average_1min_at_start"] = load_start;
  r["load_average_1min_at_end"] = load_average_1min();
  r["paper_frames_per_second"] = 40;
  r["provenance"] = core::Provenance{"hf-predict bench-cdo", core::tool_version(), core::git_revision(), s.cloud.seed, r["settings"]}.to_json();

  fmt::print("CDO tracker vs the forest's mean-shift joints, {} frames, single thread (CPU time)\n", frames);
  for (int k = 0; k < 4; ++k) fmt::print("  {:<14} {:8.3f} ms/frame\n", names[k], 1000 * stage[k] / frames);
  fmt::print("  {:<14} {:8.3f} ms/frame  {:8.1f} fps (paper: 40 fps)\n", "CDO total", 1000 * cdo_seconds / frames,
             r["cdo_frames_per_cpu_second"].get<double>());
  fmt::print("  {:<14} {:8.3f} ms/frame  {:8.1f} fps\n", "mean shift", 1000 * peer_seconds / frames,
             r["mean_shift_frames_per_cpu_second"].get<double>());
  fmt::print("  CDO speed / mean-shift speed: {:.2f}\n", r["cdo_speed_over_mean_shift"].get<double>());
  fmt::print("  mean joint error: CDO {:.2f} mm ({} joints), mean shift {:.2f} mm ({} joints)\n", cdo_error.mean(), cdo_error.joints,
             peer_error.mean(), peer_error.joints);
  fmt::print("  on the frames where CDO found a hand: mean shift {:.2f} mm, CDO's initialisation alone {:.2f} mm\n",
             peer_error_same.mean(), init_error.mean());
  if (pack_labels) fmt::print("  (CDO fitted to the pack's own part labels, not the forest's)\n");
  fmt::print("  CDO: {} frame(s) without a hand, {} re-initialisation(s), {:.0f} points per frame\n", no_hand, reinitialised,
             r["cdo_mean_points"].get<double>());
  if (true_pose_check) {
    fmt::print("  true pose: the bodies' joints {:.2f} mm from the ground truth; one frame simulated from it: {:.2f} mm\n",
               model_error.mean(), drift_error.mean());
    fmt::print("  true pose, mean depth of the points behind each body's camera-facing surface (mm):\n   ");
    for (int b = 0; b < cdo::kBodyCount; ++b)
      fmt::print(" {}={:.1f}", datasets::part_name(static_cast<std::uint8_t>(b)), depth_count[b] ? depth_sum_mm[b] / depth_count[b] : 0.0);
    fmt::print("\n");
  }
  fmt::print("  load average (1 min): {:.2f} at the start, {:.2f} at the end\n", load_start, r["load_average_1min_at_end"].get<double>());
  return r;
}

}  // namespace hf::predict
