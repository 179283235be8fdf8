#include "models/fingertip/hand_model_estimator.hpp"

#include "datasets/core/error.hpp"
#include "models/fingertip/blob_feature.hpp"
#include "models/fingertip/contour_points.hpp"
#include "models/fingertip/fingertip_candidates.hpp"
#include "models/fingertip/hand_choice.hpp"
#include "models/fingertip/palm_center.hpp"
#include "models/fingertip/plane_removal.hpp"
#include "models/fingertip/tip_position.hpp"
#include "models/fingertip/wrist_points.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hf::fingertip {

namespace {

Keypoint keypoint_at(const Eigen::Vector3f& xyz, const cv::Point& px) {
  Keypoint k;
  k.xyz_mm = xyz.cast<double>();
  k.uv_px = {static_cast<double>(px.x), static_cast<double>(px.y)};
  k.valid = xyz.z() > 0;
  return k;
}

}  // namespace

HandModelEstimator::HandModelEstimator(EstimatorSettings settings, std::optional<BlobClassifier> classifier)
    : settings_(std::move(settings)), classifier_(std::move(classifier)) {
  if (classifier_ && (classifier_->ray_count() != settings_.classifier.ray_count ||
                      std::abs(classifier_->ray_step_deg() - settings_.classifier.ray_step_deg) > 1e-9))
    throw core::Error(fmt::format("fingertip estimator: the SVR model was trained on {} rays at {} deg, the settings ask for "
                            "{} at {} deg", classifier_->ray_count(), classifier_->ray_step_deg(),
                            settings_.classifier.ray_count, settings_.classifier.ray_step_deg));
}

std::vector<HandModelEstimator::BlobWithFeature> HandModelEstimator::blob_features(const datasets::DepthImage& depth,
                                                                                   const datasets::Camera& camera) const {
  PixelCloud cloud(depth, camera);
  remove_planes(cloud, camera, settings_.planes);
  BlobSearchResult blobs = find_hand_blobs(cloud, camera, settings_.blobs);
  std::vector<BlobWithFeature> out;
  for (HandBlob& blob : blobs.kept) {
    const ContourPoints contour(blob.contour, cloud, blob.mask, camera, settings_.fingertips.median_window_px);
    const PalmCircle palm = find_palm_center(blob, cloud, camera);
    const int dom = dominant_contour_point(blob, contour, palm, cloud.width_px, cloud.height_px);
    out.push_back({std::move(blob), ray_distance_feature(contour, palm, dom, settings_.classifier), palm.center_px});
  }
  return out;
}

HandModel HandModelEstimator::estimate(const datasets::DepthImage& depth, const datasets::Camera& camera,
                                       const std::optional<Eigen::Vector3d>& previous_palm_mm) const {
  HandModel model;
  PixelCloud cloud(depth, camera);
  // Stage 1.
  const PlaneRemovalResult planes = remove_planes(cloud, camera, settings_.planes);
  model.report.planes_removed = static_cast<int>(planes.planes.size());
  model.report.plane_pixels_removed = planes.removed_pixels;
  model.report.plane_cells_with_normal_fraction = planes.cells_with_normal_fraction;
  model.report.plane_largest_region_m2 = planes.largest_region_m2;
  // Stage 2.
  BlobSearchResult blobs = find_hand_blobs(cloud, camera, settings_.blobs);
  model.report.blobs_in_area_window = static_cast<int>(blobs.kept.size());
  model.report.blob_areas_rejected_m2 = blobs.rejected_area_m2;
  // Stage 3: palm centre, ray feature and the classifier's confidence per blob, then the choice.
  std::vector<PalmCircle> palms;
  std::vector<ContourPoints> contours;
  for (std::size_t b = 0; b < blobs.kept.size(); ++b) {
    const HandBlob& blob = blobs.kept[b];
    contours.emplace_back(blob.contour, cloud, blob.mask, camera, settings_.fingertips.median_window_px);
    palms.push_back(find_palm_center(blob, cloud, camera));
    BlobChoiceRecord r;
    if (classifier_) {
      const int dom = dominant_contour_point(blob, contours.back(), palms.back(), cloud.width_px, cloud.height_px);
      r.confidence = classifier_->confidence(ray_distance_feature(contours.back(), palms.back(), dom, settings_.classifier));
    }
    r.median_depth_mm = median_blob_depth_mm(blob, cloud);
    r.palm_radius_mm = palms.back().radius_mm;
    r.base_width_mm = base_width_mm(blob, cloud);
    r.palm_center_mm = palms.back().center_mm.cast<double>();
    r.palm_center_px = {static_cast<double>(palms.back().center_px.x), static_cast<double>(palms.back().center_px.y)};
    r.pixel_count = blob.pixel_count;
    r.contour_px.reserve(blob.contour.size());
    for (const cv::Point& p : blob.contour) r.contour_px.emplace_back(p.x, p.y);
    model.report.blob_confidences.push_back(r.confidence);
    model.report.blobs.push_back(std::move(r));
  }
  const int chosen = choose_hand(model.report.blobs, settings_.choice, settings_.classifier.confidence_threshold,
                                 classifier_.has_value(), previous_palm_mm);
  model.report.chosen_blob = chosen;
  if (chosen < 0) return model;
  const HandBlob& blob = blobs.kept[chosen];
  const ContourPoints& contour = contours[chosen];
  const PalmCircle& palm = palms[chosen];
  model.found = true;
  model.confidence = model.report.blob_confidences[chosen];
  model.palm_center = keypoint_at(palm.center_mm, palm.center_px);
  model.palm_radius_mm = palm.radius_mm;
  model.report.hand_contour_px.reserve(blob.contour.size());
  for (const cv::Point& p : blob.contour) model.report.hand_contour_px.emplace_back(p.x, p.y);
  // Stage 4.
  const WristPoints wrist = find_wrist_points(blob, contour, palm, settings_.wrist, cloud.height_px);
  if (wrist.found)
    for (int k = 0; k < 2; ++k)
      model.wrist[k] = keypoint_at(contour.xyz_mm(wrist.contour_index[k]), contour.pixel(wrist.contour_index[k]));
  // Stage 5.
  const FingertipDetection tips =
      detect_fingertips(blob, contour, palm, settings_.fingertips, cloud.width_px, cloud.height_px);
  model.report.candidates = static_cast<int>(tips.candidates.size());
  for (const auto& c : tips.candidates) {
    if (c.contour_index < 0) continue;
    if (c.accepted) ++model.report.candidates_accepted;
    const Keypoint at = locate_fingertip(c.contour_index, contour, blob, cloud, camera, settings_.fingertips);
    model.report.candidate_records.push_back({at.xyz_mm, c.accepted, c.rejected_by, c.features});
  }
  model.one_finger_case = tips.one_finger_case;
  for (int i : tips.fingertips) {
    if (model.detected_fingertips >= HandModel::kFingertips) break;
    model.fingertips[model.detected_fingertips++] =
        locate_fingertip(i, contour, blob, cloud, camera, settings_.fingertips);
  }
  return model;
}

HandModel HandModelEstimator::estimate_tracked(const datasets::DepthImage& depth, const datasets::Camera& camera,
                                               FingertipTracker& tracker) const {
  HandModel model = estimate(depth, camera, tracker.previous_palm_mm());
  tracker.update(model);
  return model;
}

}  // namespace hf::fingertip
