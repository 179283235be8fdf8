#pragma once
// The baseline labeller the guided-optimisation paper compares with: each hand pixel takes the part
// of the bone segment nearest to its back-projected point in 3D. It ignores visibility, so where a
// finger lies in front of another the pixels near the hidden finger's bone take the hidden part.
// Also: agreement between two label images over the pixels both label with a part.
#include "datasets/camera.hpp"
#include "datasets/depth_image.hpp"
#include "datasets/frame.hpp"
#include "datasets/hand_parts.hpp"
#include "labeling/bone_segments.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace hf::labeling {

// hand_mask: 1 for pixels to label (same size as the image); other pixels become background.
datasets::PartLabelImage label_by_nearest_bone(const std::vector<BoneSegment>& segments, const datasets::DepthImage& depth,
                                     const datasets::Camera& camera, const std::vector<std::uint8_t>& hand_mask);

struct LabelAgreement {
  std::size_t compared = 0, agreed = 0;
  std::array<std::size_t, datasets::kLabelledPartCount> compared_per_part{}, agreed_per_part{};  // by the first image's part
  double fraction() const { return compared ? double(agreed) / compared : 0.0; }
  LabelAgreement& operator+=(const LabelAgreement& o);
};

// Compares `a` with `b` over the pixels where both hold a part (0..16).
LabelAgreement compare_labels(const datasets::PartLabelImage& a, const datasets::PartLabelImage& b);

}  // namespace hf::labeling
