#pragma once
// Stage 3b: the 48-value shape feature of a blob for false-positive rejection. Dominant direction =
// palm centre -> farthest contour point (ignoring the arm side and the frame border); rays every
// `ray_step_deg` starting at the dominant direction; for each ray the contour point whose angle
// about the palm centre is nearest the ray's (the farthest such point when several are equally
// near) gives the 3D palm-centre distance, in decimetres so that the RBF kernel sees values near 1.
#include "models/fingertip/contour_points.hpp"
#include "models/fingertip/fingertip_settings.hpp"
#include "models/fingertip/hand_blobs.hpp"
#include "models/fingertip/palm_center.hpp"

#include <vector>

namespace hf::fingertip {

// Contour index of the farthest contour point from the palm centre, not on the arm side (angle to
// the arm anchor above 90 deg) and not on the frame border; -1 when none qualifies.
int dominant_contour_point(const HandBlob& blob, const ContourPoints& contour, const PalmCircle& palm, int width_px,
                           int height_px);

std::vector<float> ray_distance_feature(const ContourPoints& contour, const PalmCircle& palm, int dominant_index,
                                        const ClassifierSettings& settings);

}  // namespace hf::fingertip
