#pragma once
// The estimator's output: the paper's 8-keypoint hand model (five fingertips, the palm centre, two
// wrist points) in 3D with a confidence, and what each stage saw (for the error analysis).
#include "models/fingertip/candidate_features.hpp"

#include <Eigen/Core>
#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hf::fingertip {

struct Keypoint {
  Eigen::Vector3d xyz_mm = Eigen::Vector3d::Zero();
  Eigen::Vector2d uv_px = Eigen::Vector2d::Zero();
  bool valid = false;
  bool held = false;  // not seen in this frame: the last known position of an occluded fingertip
};

struct CandidateRecord {
  Eigen::Vector3d xyz_mm = Eigen::Vector3d::Zero();  // at the contour, before the inset
  bool accepted = false;
  std::string rejected_by;  // the first failed test when not accepted
  CandidateFeatures features;
};

// One stage-2 blob as stage 3 saw it: the classifier's confidence, the egocentric cues and the
// choice (hand_choice.hpp).
struct BlobChoiceRecord {
  double confidence = 1;          // classifier output (1 without a classifier)
  double median_depth_mm = 0;     // of the blob's pixels
  double palm_radius_mm = 0;      // the metric inscribed circle of stage 3a
  double base_width_mm = 0;       // extent of the band where the blob meets the bottom edge or the cut
  Eigen::Vector3d palm_center_mm = Eigen::Vector3d::Zero();
  Eigen::Vector2d palm_center_px = Eigen::Vector2d::Zero();
  int pixel_count = 0;
  bool classifier_passes = true, palm_in_range = true, base_forearm_wide = true, near_previous_hand = false;
  double score = 0;               // the choice's score (meaningful for candidates)
  bool candidate() const { return classifier_passes && palm_in_range && base_forearm_wide; }
  std::vector<Eigen::Vector2i> contour_px;  // outer contour (for the evaluation's labels); not in to_json()
  nlohmann::json to_json() const;
};

struct StageReport {
  int planes_removed = 0;
  std::size_t plane_pixels_removed = 0;
  double plane_cells_with_normal_fraction = 0;  // stage 1's diagnostics (PlaneRemovalResult)
  double plane_largest_region_m2 = 0;
  int blobs_in_area_window = 0;
  std::vector<double> blob_areas_rejected_m2;
  std::vector<double> blob_confidences;  // per blob in the area window
  std::vector<BlobChoiceRecord> blobs;   // per blob in the area window: cues and choice
  int chosen_blob = -1;                  // index into blobs, -1: no hand
  int candidates = 0;
  int candidates_accepted = 0;
  std::vector<CandidateRecord> candidate_records;
  // The chosen blob's outer contour in the image (u, v), for the error analysis; not in to_json().
  std::vector<Eigen::Vector2i> hand_contour_px;
  nlohmann::json to_json() const;
};

struct HandModel {
  static constexpr int kFingertips = 5;
  bool found = false;       // a blob passed the area window, the classifier and the cues ("no hand" otherwise)
  double confidence = 0;    // the SVR output for the chosen blob (1 without a classifier)
  // Fingertips carry no finger identity: the detected ones first, then held ones.
  std::array<Keypoint, kFingertips> fingertips{};
  int detected_fingertips = 0;
  bool one_finger_case = false;
  Keypoint palm_center;
  double palm_radius_mm = 0;
  std::array<Keypoint, 2> wrist{};
  StageReport report;

  std::vector<Eigen::Vector3d> detected_fingertips_mm() const;
  nlohmann::json to_json() const;
  // The eight keypoints in the paper's order: tips 0-4, palm centre, wrist 0, wrist 1.
  static const std::array<const char*, 8>& keypoint_names();
};

}  // namespace hf::fingertip
