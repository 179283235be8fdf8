#pragma once
// The 16-body model of the guided-optimisation tracker: 15 tapered capsules (three per digit) and
// a palm box, sized from the rig's bones and skin. Kept separate from the mesh: the tracker fits
// these bodies, the labeller renders the mesh.
#include "models/hand/hand_kinematics.hpp"

#include <Eigen/Core>
#include <array>
#include <vector>

namespace hf::hand {

struct Capsule {
  int rig_joint = -1;            // frame it is attached to (the segment's proximal joint)
  datasets::HandPart part = datasets::HandPart::kPalm;
  Eigen::Vector3d a_local_mm, b_local_mm;  // axis end points in the joint's bind-local frame
  double radius_a_mm = 0, radius_b_mm = 0; // proximal and distal radii
};

struct PalmBox {
  int rig_joint = rig::kWrist;
  Eigen::Isometry3d box_local = Eigen::Isometry3d::Identity();  // box frame in the wrist frame
  Eigen::Vector3d half_extent_mm = Eigen::Vector3d::Zero();
};

struct CapsuleHandModel {
  std::array<Capsule, 15> capsules;  // digit-major: thumb 1-3, index 1-3, ..., pinky 1-3
  PalmBox palm;

  // World-space end points and radii under the given joint transforms.
  struct PosedCapsule {
    datasets::HandPart part;
    Eigen::Vector3d a_mm, b_mm;
    double radius_a_mm, radius_b_mm;
  };
  std::array<PosedCapsule, 15> posed(const RigTransforms& world) const;
};

// Radii are the medians of the distances of each segment's skin vertices (those whose dominant
// weight is the segment's joint) to the segment axis, over its proximal and distal halves. The palm
// box bounds the 2nd-98th percentile of the palm vertices in the wrist frame.
CapsuleHandModel build_capsule_model(const HandKinematics& kinematics);

}  // namespace hf::hand
