#pragma once
// Stage 5: fingertips from the convex hull of the contour and its convexity defects. The start and
// end points of each defect are candidates; each carries six features (finger length, defect to
// palm distance, the tip slope and the defect angle, the local and non-local curvature angles),
// each thresholded by a setting. When no candidate passes, the one-finger special case takes the
// farthest hull point and accepts it when the contour is sharp over +/-0.05 m and the finger is
// 1.5-2.1 cm wide.
#include "models/fingertip/candidate_features.hpp"
#include "models/fingertip/contour_points.hpp"
#include "models/fingertip/fingertip_settings.hpp"
#include "models/fingertip/hand_blobs.hpp"
#include "models/fingertip/palm_center.hpp"

#include <vector>

namespace hf::fingertip {

struct FingertipCandidate {
  int contour_index = -1;
  int defect_index = -1;  // contour index of the defect's deepest point; -1 for the one-finger case
  CandidateFeatures features;
  bool accepted = false;
  bool from_curvature = false;  // a k-curvature peak rather than a hull vertex
  const char* rejected_by = "";  // the first failed test, for the error analysis
};

struct FingertipDetection {
  std::vector<FingertipCandidate> candidates;  // every candidate, accepted or not
  std::vector<int> fingertips;                 // contour indices of the accepted, merged tips
  bool one_finger_case = false;
};

FingertipDetection detect_fingertips(const HandBlob& blob, const ContourPoints& contour, const PalmCircle& palm,
                                     const FingertipSettings& settings, int width_px, int height_px);

}  // namespace hf::fingertip
