#pragma once
// The 3D position of a detected fingertip. The contour pixel lies on the finger's rim, where the
// sensor mixes finger and background depths, while CVAR's annotated tips (joint.txt u, v, z with
// the CVAR camera) sit a few pixels inside the silhouette, on the finger. So the tip pixel is pulled
// `tip_inset_mm` (converted to pixels at the contour depth) into the finger along its axis (towards
// the midpoint of the contour points +/-local_curvature_mm either side), and its depth is the median
// of the valid blob pixels within `tip_depth_disc_px` of that point, a depth that a single rim or
// hole pixel cannot drag; it is then pushed `tip_depth_offset_mm` along the viewing ray (towards
// the phalanx centre) and back-projected with the camera.
#include "datasets/camera.hpp"
#include "models/fingertip/contour_points.hpp"
#include "models/fingertip/fingertip_settings.hpp"
#include "models/fingertip/hand_blobs.hpp"
#include "models/fingertip/hand_model.hpp"
#include "models/fingertip/pixel_cloud.hpp"

namespace hf::fingertip {

// The keypoint of the fingertip at contour index `index`; falls back to the contour point's own
// 3D position when the pulled point leaves the blob or no pixel near it has a depth.
Keypoint locate_fingertip(int index, const ContourPoints& contour, const HandBlob& blob, const PixelCloud& cloud,
                          const Camera& camera, const FingertipSettings& settings);

}  // namespace hf::fingertip
