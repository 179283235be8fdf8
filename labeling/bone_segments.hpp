#pragma once
// The posed skeleton as line segments, each tagged with the hand part whose bone it is: the digit
// segments (a rig joint to its child), the palm (wrist to each metacarpal base, and each finger's
// metacarpal), and the forearm (wrist to the far end of the generated forearm, when the rig has one).
// Used by the nearest-bone labeller and to decide which measured points lie near the hand.
#include "models/hand/hand_kinematics.hpp"

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace hf::labeling {

struct BoneSegment {
  Eigen::Vector3d a_mm, b_mm;
  std::uint8_t part = 0;
};

std::vector<BoneSegment> bone_segments(const hand::HandRig& rig, const hand::RigTransforms& world);

// Index of the segment nearest to `point_mm` and its distance (mm); {-1, inf} for no segments.
std::pair<int, double> nearest_segment(const std::vector<BoneSegment>& segments, const Eigen::Vector3d& point_mm);

}  // namespace hf::labeling
