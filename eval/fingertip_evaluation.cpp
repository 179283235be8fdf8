#include "eval/fingertip_evaluation.hpp"

#include "datasets/core/error.hpp"
#include "eval/fingertip_accuracy.hpp"
#include "models/fingertip/tip_surface_depth.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace hf::eval {

std::optional<double> paper_fingertip_accuracy(const std::string& folder) {
  // Table 1 of the AR-glasses paper (P2 is not in the public release).
  static const std::map<std::string, double> table{{"P1", 0.987}, {"P2", 0.957}, {"P3", 0.941}, {"P4", 0.938},
                                                   {"P5", 0.942}, {"P6", 0.862}, {"P7", 0.841}};
  const auto it = table.find(folder);
  if (it == table.end()) return std::nullopt;
  return it->second;
}

nlohmann::json FolderFingertipAccuracy::to_json() const {
  nlohmann::json j{{"folder", folder},
                   {"frames", frames},
                   {"frames_with_hand_found", frames_with_hand},
                   {"visible_fingertips", visible_tips},
                   {"visible_fingertips_where_image_depth_agrees_with_annotation", visible_tips_depth_agrees},
                   {"accuracy_ceiling_reading_depth_from_image", depth_agreement()},
                   {"visible_fingertips_where_bare_surface_depth_agrees", visible_tips_surface_agrees},
                   {"accuracy_ceiling_bare_surface_depth_no_finger_radius", surface_agreement()},
                   {"correct_fingertips", correct_tips},
                   {"accuracy_within_15mm", accuracy()},
                   {"correct_fingertips_image_plane", correct_tips_image_plane},
                   {"accuracy_within_15mm_image_plane", image_plane_accuracy()},
                   {"visible_per_finger_thumb_first", visible_per_finger},
                   {"correct_per_finger_thumb_first", correct_per_finger},
                   {"frames_no_hand", frames_no_hand},
                   {"frames_with_a_plane_removed", frames_with_plane},
                   {"plane_grid_cells_with_a_normal_fraction", Distribution::of(plane_cells_with_normal_fraction).to_json()},
                   {"plane_largest_grown_region_m2", Distribution::of(plane_largest_region_m2).to_json()},
                   {"frames_no_hand_with_visible_tips", frames_no_hand_with_visible_tips},
                   {"classifier", {{"hand_blobs", hand_blobs},
                                   {"hand_blobs_passed", hand_blobs_passed},
                                   {"non_hand_blobs", non_hand_blobs},
                                   {"non_hand_blobs_passed", non_hand_blobs_passed},
                                   {"precision", classifier_precision()},
                                   {"recall", classifier_recall()}}},
                   {"choice", {{"frames_with_hand_blob", frames_with_hand_blob},
                               {"frames_hand_blob_chosen", frames_hand_blob_chosen}}},
                   {"hand_blob_palm_radius_mm", Distribution::of(hand_blob_palm_radius_mm).to_json()},
                   {"hand_blob_base_width_mm", Distribution::of(hand_blob_base_width_mm).to_json()},
                   {"non_hand_blob_palm_radius_mm", Distribution::of(non_hand_blob_palm_radius_mm).to_json()},
                   {"non_hand_blob_base_width_mm", Distribution::of(non_hand_blob_base_width_mm).to_json()},
                   {"detected_fingertips", detected_tips},
                   {"detected_fingertips_matched", detected_tips_matched},
                   {"precision_of_detections", precision()},
                   {"mean_error_of_correct_tips_mm", correct_tips ? tip_error_sum_mm / correct_tips : 0.0},
                   {"missed_fingertips_by_stage", missed_by_stage},
                   {"missed_fingertips_rejected_by_test", rejected_by_test},
                   {"depth_error_of_detections_on_the_tips_viewing_ray_mm", Distribution::of(on_ray_depth_error_mm).to_json()}};
  if (auto p = paper_fingertip_accuracy(folder)) j["paper_table1_accuracy"] = *p;
  return j;
}

namespace {

// Whether the depth image itself agrees with the annotated tip under the estimator's keypoint model
// (tip_position.hpp): the annotated (u, v), back-projected with the surface depth read there as the
// estimator reads it (median_surface_depth_mm over tip_depth_disc_px) and moved `radius_mm` along
// the viewing ray, lands within 15 mm of the annotated 3D tip. A detector that reads the tip's depth
// from the image with this model cannot do better than this, wherever it puts the tip in the image
// on the right ray. radius_mm = 0 gives the bare surface ceiling of earlier versions.
bool depth_agrees_with_annotation(const datasets::Frame& frame, const Eigen::Vector3d& tip_mm, int disc_px, double radius_mm) {
  const Eigen::Vector3d uvd = frame.camera.xyz_to_uvd(tip_mm);
  const int u = static_cast<int>(std::lround(uvd.x())), v = static_cast<int>(std::lround(uvd.y()));
  const double depth = fingertip::median_surface_depth_mm(u, v, disc_px, [&](int x, int y) {
    return x >= 0 && y >= 0 && x < frame.depth.width() && y < frame.depth.height() && frame.depth.valid(x, y)
               ? frame.depth.depth_mm(x, y)
               : 0.0f;
  });
  if (depth <= 0) return false;
  Eigen::Vector3d seen = frame.camera.uvd_to_xyz(Eigen::Vector3d(uvd.x(), uvd.y(), depth));
  seen += seen.normalized() * radius_mm;
  return (seen - tip_mm).norm() <= eval::kFingertipRadiusMm;
}

// Distance in pixels from `p` to the blob outlined by `contour`: 0 inside, else to the outline.
double image_distance_to_outline_px(const std::vector<Eigen::Vector2i>& contour, const Eigen::Vector2d& p) {
  if (contour.size() < 3) return std::numeric_limits<double>::infinity();
  std::vector<cv::Point> pts;
  pts.reserve(contour.size());
  for (const auto& c : contour) pts.emplace_back(c.x(), c.y());
  const double signed_px = cv::pointPolygonTest(pts, cv::Point2f(static_cast<float>(p.x()), static_cast<float>(p.y())), true);
  return signed_px >= 0 ? 0.0 : -signed_px;
}

// The blobs of stage 2 against the annotation: hand when the mean of the annotated joints (its
// projection) lies inside the blob's outline, as in train/blob_training_set.
void add_blob_labels(FolderFingertipAccuracy& a, const datasets::Frame& frame, const fingertip::HandModel& model) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int n = 0;
  for (int j = 0; j < frame.joints.size(); ++j)
    if (frame.joints.valid[j]) {
      mean += frame.joints.xyz_mm.col(j);
      ++n;
    }
  if (n == 0) return;
  const Eigen::Vector2d at = frame.camera.xyz_to_uvd(Eigen::Vector3d(mean / n)).head<2>();
  bool any_hand = false;
  for (std::size_t b = 0; b < model.report.blobs.size(); ++b) {
    const auto& r = model.report.blobs[b];
    const bool hand = image_distance_to_outline_px(r.contour_px, at) == 0.0;
    any_hand |= hand;
    if (hand) {
      ++a.hand_blobs;
      a.hand_blobs_passed += r.classifier_passes;
      a.hand_blob_palm_radius_mm.push_back(r.palm_radius_mm);
      a.hand_blob_base_width_mm.push_back(r.base_width_mm);
      if (static_cast<int>(b) == model.report.chosen_blob) ++a.frames_hand_blob_chosen;
    } else {
      ++a.non_hand_blobs;
      a.non_hand_blobs_passed += r.classifier_passes;
      a.non_hand_blob_palm_radius_mm.push_back(r.palm_radius_mm);
      a.non_hand_blob_base_width_mm.push_back(r.base_width_mm);
    }
  }
  a.frames_with_hand_blob += any_hand;
}

void add_frame(FolderFingertipAccuracy& a, const datasets::Frame& frame, const fingertip::HandModel& model,
               const std::vector<Eigen::Vector3d>& gt, const eval::FingertipFlags& visible_flags,
               const eval::FingertipMatch& match, const eval::FingertipMatch& match_image_plane,
               const std::vector<Eigen::Vector3d>& predicted, const fingertip::FingertipSettings& settings) {
  ++a.frames;
  a.frames_with_plane += model.report.planes_removed > 0;
  a.plane_cells_with_normal_fraction.push_back(model.report.plane_cells_with_normal_fraction);
  a.plane_largest_region_m2.push_back(model.report.plane_largest_region_m2);
  if (model.found) ++a.frames_with_hand;
  else {
    ++a.frames_no_hand;
    a.frames_no_hand_with_visible_tips += match.visible > 0;
  }
  add_blob_labels(a, frame, model);
  a.visible_tips += match.visible;
  a.correct_tips += match.correct;
  a.correct_tips_image_plane += match_image_plane.correct;
  for (std::size_t t = 0; t < gt.size() && t < 5; ++t)
    if (visible_flags[t]) {
      ++a.visible_per_finger[t];
      a.correct_per_finger[t] += match.matched_prediction[t] >= 0;
    }
  a.detected_tips += predicted.size();
  for (std::size_t t = 0; t < gt.size(); ++t) {
    if (!visible_flags[t]) continue;
    const bool image_agrees =
        depth_agrees_with_annotation(frame, gt[t], settings.tip_depth_disc_px, settings.finger_radius_mm);
    if (image_agrees) ++a.visible_tips_depth_agrees;
    if (depth_agrees_with_annotation(frame, gt[t], settings.tip_depth_disc_px, 0.0)) ++a.visible_tips_surface_agrees;
    // The detection nearest the tip's viewing ray, scaled to the tip's depth.
    double best_lateral_mm = eval::kFingertipRadiusMm;
    const Eigen::Vector3d* on_ray = nullptr;
    for (const auto& q : predicted)
      if (q.z() > 0) {
        const double lateral_mm = (q * (gt[t].z() / q.z()) - gt[t]).norm();
        if (lateral_mm <= best_lateral_mm) {
          best_lateral_mm = lateral_mm;
          on_ray = &q;
        }
      }
    if (on_ray) a.on_ray_depth_error_mm.push_back(on_ray->z() - gt[t].z());
    const int p = match.matched_prediction[t];
    if (p >= 0) {
      ++a.detected_tips_matched;
      a.tip_error_sum_mm += (predicted[p] - gt[t]).norm();
      continue;
    }
    // Which stage lost this tip.
    std::string stage;
    if (model.report.blobs_in_area_window == 0) stage = "no_hand_blob";
    else if (!model.found) stage = "rejected_blob";
    else {
      const fingertip::CandidateRecord* near_accepted = nullptr;
      const fingertip::CandidateRecord* near_rejected = nullptr;
      for (const auto& c : model.report.candidate_records) {
        if ((c.xyz_mm - gt[t]).norm() > eval::kFingertipRadiusMm) continue;
        if (c.accepted) near_accepted = &c;
        else if (!near_rejected) near_rejected = &c;
      }
      if (near_accepted) {
        // Accepted near the truth: either its inset 3D tip is off, or it was merged away or capped.
        bool kept = false;
        for (const auto& q : predicted)
          if ((q - near_accepted->xyz_mm).norm() < 25.0) kept = true;
        stage = kept ? "localisation" : "merged_or_capped";
      } else if (near_rejected) {
        stage = "candidate_rejected";
        ++a.rejected_by_test[near_rejected->rejected_by];
      } else {
        // No candidate within 15 mm in 3D: is one there in the image (its viewing ray passes within
        // 15 mm of the truth, measured at the truth's depth) so that only its depth is off?
        bool on_ray = false;
        for (const auto& c : model.report.candidate_records)
          if (c.xyz_mm.z() > 0 && (c.xyz_mm * (gt[t].z() / c.xyz_mm.z()) - gt[t]).norm() <= eval::kFingertipRadiusMm)
            on_ray = true;
        if (on_ray) stage = image_agrees ? "candidate_depth_off" : "candidate_depth_off_beyond_ceiling";
        else if (image_distance_to_outline_px(model.report.hand_contour_px, frame.camera.xyz_to_uvd(gt[t]).head<2>()) >
                 eval::kFingertipRadiusMm * frame.camera.fx_px / gt[t].z())
          stage = "tip_off_the_chosen_blob";
        else stage = "no_candidate";
      }
    }
    ++a.missed_by_stage[stage];
  }
}

}  // namespace

FingertipEvaluation evaluate_fingertips(const datasets::FrameSource& source, const std::vector<int>& tip_joints,
                                       const VisibilityLookup& visibility, const fingertip::HandModelEstimator& estimator,
                                       bool keep_frames, const std::function<void()>& on_frame) {
  if (tip_joints.size() != 5) throw core::Error(fmt::format("fingertip evaluation: {} tip joints given, 5 needed", tip_joints.size()));
  FingertipEvaluation out;
  out.total.folder = "all";
  std::map<std::string, std::size_t> folder_index;
  std::optional<Eigen::Vector3d> previous_palm_mm;
  std::string previous_folder;
  for (std::size_t i = 0; i < source.size(); ++i) {
    const datasets::Frame frame = source.load(i);
    const eval::FingertipFlags* flags = visibility(i, frame);
    if (flags) {
      std::vector<Eigen::Vector3d> gt;
      std::vector<std::uint8_t> visible(flags->begin(), flags->end());
      for (int t = 0; t < 5; ++t) {
        const int j = tip_joints[t];
        if (j < 0 || j >= frame.joints.size())
          throw core::Error(fmt::format("{}: frame {} has no joint {} (fingertip {})", source.name(), frame.id, j, t));
        gt.push_back(frame.joints.xyz_mm.col(j));
        if (!frame.joints.valid[j]) visible[t] = 0;
      }
      eval::FingertipFlags vis_flags{};
      for (int t = 0; t < 5; ++t) vis_flags[t] = visible[t];
      const std::string folder = frame.sequence.empty() ? source.name() : frame.sequence;
      // The previous evaluated frame's hand of the same folder is the choice's prior (frames in order).
      if (folder != previous_folder) previous_palm_mm.reset();
      const fingertip::HandModel model = estimator.estimate(frame.depth, frame.camera, previous_palm_mm);
      previous_folder = folder;
      previous_palm_mm.reset();
      if (model.found && model.palm_center.valid) previous_palm_mm = model.palm_center.xyz_mm;
      const std::vector<Eigen::Vector3d> predicted = model.detected_fingertips_mm();
      const eval::FingertipMatch match = eval::match_fingertips(gt, visible, predicted, eval::kFingertipRadiusMm,
                                                                eval::FingertipMatching::kHungarian);
      const eval::FingertipMatch match_image_plane = eval::match_fingertips_image_plane(
          gt, visible, predicted, eval::kFingertipRadiusMm, eval::FingertipMatching::kHungarian);
      auto [it, fresh] = folder_index.emplace(folder, out.folders.size());
      if (fresh) {
        out.folders.emplace_back();
        out.folders.back().folder = folder;
      }
      add_frame(out.folders[it->second], frame, model, gt, vis_flags, match, match_image_plane, predicted,
                estimator.settings().fingertips);
      add_frame(out.total, frame, model, gt, vis_flags, match, match_image_plane, predicted, estimator.settings().fingertips);
      if (keep_frames) out.frames.push_back({frame.id, folder, model, match.visible, match.correct});
    }
    if (on_frame) on_frame();
  }
  return out;
}

}  // namespace hf::eval
