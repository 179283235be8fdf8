#pragma once
// The AR-glasses hand model estimator, stage by stage (Real-Time Hand Model Estimation from Depth
// Images for Wearable Augmented Reality Glasses):
//   1 remove_planes        region growing on normals, OLS plane fit, removal of plane pixels
//   2 find_hand_blobs      flood fill from the bottom edge, surface-area window, contour
//   3 find_palm_center     largest inscribed circle; ray_distance_feature + BlobClassifier (SVR);
//     choose_hand          classifier, egocentric cues and the previous hand's prior; or "no hand"
//   4 find_wrist_points    contour walk from the base to a set distance from the palm
//   5 detect_fingertips    hull defects, six thresholded features, the one-finger case
//   6 FingertipTracker     occluded tips held at their last position (estimate_tracked only)
// Single-threaded, CPU only; one estimator may be used from several threads for estimate().
#include "datasets/camera.hpp"
#include "datasets/depth_image.hpp"
#include "models/fingertip/blob_classifier.hpp"
#include "models/fingertip/fingertip_settings.hpp"
#include "models/fingertip/fingertip_tracker.hpp"
#include "models/fingertip/hand_blobs.hpp"
#include "models/fingertip/hand_model.hpp"

#include <optional>

namespace hf::fingertip {

class HandModelEstimator {
 public:
  // Without a classifier every blob in the area window that passes the cues is a hand candidate
  // (confidence 1); with one, only those above the threshold; choose_hand ranks them.
  explicit HandModelEstimator(EstimatorSettings settings, std::optional<BlobClassifier> classifier = std::nullopt);

  // previous_palm_mm: the previous frame's palm centre (the prior of choose_hand), if any.
  HandModel estimate(const datasets::DepthImage& depth, const datasets::Camera& camera,
                     const std::optional<Eigen::Vector3d>& previous_palm_mm = std::nullopt) const;
  // estimate() followed by the tracker: call in frame order.
  HandModel estimate_tracked(const datasets::DepthImage& depth, const datasets::Camera& camera, FingertipTracker& tracker) const;

  // The blobs of stage 2 with their ray features (stage 3), for classifier training.
  struct BlobWithFeature {
    HandBlob blob;
    std::vector<float> feature;
    cv::Point palm_center_px;
  };
  std::vector<BlobWithFeature> blob_features(const datasets::DepthImage& depth, const datasets::Camera& camera) const;

  const EstimatorSettings& settings() const { return settings_; }
  bool has_classifier() const { return classifier_.has_value(); }

 private:
  EstimatorSettings settings_;
  std::optional<BlobClassifier> classifier_;
};

}  // namespace hf::fingertip
