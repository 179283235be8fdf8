#pragma once
// Stage 3d: choosing the hand among the stage-2 blobs. Egocentric AR frames show the user's hand
// entering from the bottom edge through the forearm, nearer the camera than what it holds or
// touches; the paper ranks blobs by the SVR alone. Here a blob is a candidate when
//   the classifier passes it (confidence >= threshold, when there is a classifier; a blob whose
//   palm lies within prior_gate_mm of the previous frame's needs only threshold - prior_weight),
//   its palm circle radius (stage 3a) lies in [min_palm_radius_mm, max_palm_radius_mm], and
//   the band where it meets the bottom edge or the forearm cut is forearm-wide
//   ([min_base_width_mm, max_base_width_mm]: a desk's cut or a box is wider, a stick narrower);
// and the candidates are ranked by
//   score = confidence - nearness_weight * (median depth - nearest candidate's) / 100 mm
//           + prior_weight * [palm centre within prior_gate_mm of the previous frame's]
// with ties to the larger blob. No candidate: "no hand" (-1).
#include "models/fingertip/fingertip_settings.hpp"
#include "models/fingertip/hand_blobs.hpp"
#include "models/fingertip/hand_model.hpp"

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace hf::fingertip {

double median_blob_depth_mm(const HandBlob& blob, const PixelCloud& cloud);
// Extent, along its principal axis, of the blob's base band in 3D (mm); 0 without base pixels.
double base_width_mm(const HandBlob& blob, const PixelCloud& cloud);

// Sets the gates and scores of `blobs` (confidence, depth, radius, width, palm and pixel count
// filled by the caller) and returns the chosen index, or -1 for "no hand".
int choose_hand(std::vector<BlobChoiceRecord>& blobs, const ChoiceSettings& settings, double confidence_threshold,
                bool has_classifier, const std::optional<Eigen::Vector3d>& previous_palm_mm);

}  // namespace hf::fingertip
