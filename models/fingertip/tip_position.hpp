#pragma once
// The 3D keypoint of a detected fingertip. A CVAR tip annotation (joint.txt u, v, z with the CVAR
// camera) is a point on the finger's axis near its end, not the surface pixel where the silhouette
// ends, so the keypoint is modelled as that surface point moved
//   - `tip_inset_mm` along the finger's image axis towards the palm (the axis runs from the tip to
//     the midpoint of the contour points +/-local_curvature_mm either side; mm converted to pixels at
//     the rim depth), and
//   - `finger_radius_mm` along the viewing ray, from the visible skin to the axis.
// The surface depth at the inset pixel is median_surface_depth_mm over the blob pixels within
// `tip_depth_disc_px`, so that a single rim or hole pixel cannot drag it. Both defaults are the
// medians measured on P1/P3 by `hf-eval tip-stats` (annotated pixel to the finger's end
// 12.8 mm, p25-p75 8.5-17.0; annotated z minus the surface depth 4.2 mm, p25-p75 -2.6-11.3).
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
                          const datasets::Camera& camera, const FingertipSettings& settings);

}  // namespace hf::fingertip
