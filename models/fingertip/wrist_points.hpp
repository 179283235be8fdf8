#pragma once
// Stage 4: the two wrist points. The contour runs along the blob's base (where it meets the bottom
// edge or where the forearm was cut); from each end of that run, walk along the contour towards
// the hand until the point is within `wrist_distance_mm` of the palm centre. Without a base run
// (a blob that does not reach the base) the walk starts at the lowest contour point, both ways.
#include "models/fingertip/contour_points.hpp"
#include "models/fingertip/fingertip_settings.hpp"
#include "models/fingertip/hand_blobs.hpp"
#include "models/fingertip/palm_center.hpp"

#include <array>

namespace hf::fingertip {

struct WristPoints {
  std::array<int, 2> contour_index{-1, -1};
  bool found = false;
};

WristPoints find_wrist_points(const HandBlob& blob, const ContourPoints& contour, const PalmCircle& palm,
                              const WristSettings& settings, int height_px);

}  // namespace hf::fingertip
