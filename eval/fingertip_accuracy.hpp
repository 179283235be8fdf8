#pragma once
// Fingertip detection accuracy as the AR-glasses paper reports it per CVAR folder: a visible
// annotated fingertip counts as correct when a predicted fingertip lies within 15 mm of it in 3D.
// Invisible tips are neither counted nor allowed to claim a prediction.
//
// Matching is one-to-one: a prediction can make at most one tip correct.
//   kByIndex  - predicted tip k belongs to annotated tip k (regressors that output named joints).
//   kHungarian - the predictions are unordered detections; they are assigned to the visible tips by
//               the Kuhn-Munkres algorithm on cost = distance when <= radius, else a penalty larger
//               than any sum of in-radius distances. This maximises the number of correct tips
//               first and, among those assignments, minimises their total distance; greedy
//               nearest-first matching can give fewer correct tips.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace hf::eval {

inline constexpr double kFingertipRadiusMm = 15.0;

enum class FingertipMatching { kByIndex, kHungarian };

struct FingertipMatch {
  int visible = 0;
  int correct = 0;
  std::vector<int> matched_prediction;  // per annotated tip: prediction index within radius, else -1
};

// gt_tips_mm and visible have one entry per annotated tip; predicted tips with a non-finite
// coordinate are missing. With kByIndex both lists must have the same length (hf::core::Error otherwise).
FingertipMatch match_fingertips(const std::vector<Eigen::Vector3d>& gt_tips_mm, const std::vector<std::uint8_t>& visible,
                                const std::vector<Eigen::Vector3d>& predicted_tips_mm, double radius_mm,
                                FingertipMatching matching);

// The same accuracy read in the image plane: the distance between the annotated tip and the point
// where the prediction's viewing ray reaches the annotation's depth (the prediction projected onto
// the image, measured in mm at the annotated depth), so a depth error alone does not miss. Infinite
// when either point is not in front of the camera.
double image_plane_distance_mm(const Eigen::Vector3d& predicted_mm, const Eigen::Vector3d& truth_mm);
FingertipMatch match_fingertips_image_plane(const std::vector<Eigen::Vector3d>& gt_tips_mm, const std::vector<std::uint8_t>& visible,
                                            const std::vector<Eigen::Vector3d>& predicted_tips_mm, double radius_mm,
                                            FingertipMatching matching);

struct FingertipAccuracy {
  std::size_t visible_tips = 0;
  std::size_t correct_tips = 0;
  void add(const FingertipMatch& m) {
    visible_tips += static_cast<std::size_t>(m.visible);
    correct_tips += static_cast<std::size_t>(m.correct);
  }
  // Fraction of visible tips that are correct; 0 when none is visible.
  double accuracy() const { return visible_tips ? static_cast<double>(correct_tips) / visible_tips : 0.0; }
};

}  // namespace hf::eval
