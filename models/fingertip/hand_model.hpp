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

struct StageReport {
  int planes_removed = 0;
  std::size_t plane_pixels_removed = 0;
  int blobs_in_area_window = 0;
  std::vector<double> blob_areas_rejected_m2;
  std::vector<double> blob_confidences;  // per blob in the area window
  int candidates = 0;
  int candidates_accepted = 0;
  std::vector<CandidateRecord> candidate_records;
  // The chosen blob's outer contour in the image (u, v), for the error analysis; not in to_json().
  std::vector<Eigen::Vector2i> hand_contour_px;
  nlohmann::json to_json() const;
};

struct HandModel {
  static constexpr int kFingertips = 5;
  bool found = false;       // a blob passed the area window and the classifier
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
