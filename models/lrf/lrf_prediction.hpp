#pragma once
// Joints of one frame from a Latent Regression Forest, Algorithm 2 of the LRF paper (Tang et al. 2014,
// §4.2), in the LTM's joint layout:
//   1. segment the hand with the model's segmentation and take its centroid ρ0 (the root's position);
//   2. per tree, from the root: at stage i, walk its split nodes with Eq. 5 features centred at the
//      current estimate of ρ_i (normalised by I(ρ0)) to a division node; its two offsets give the
//      estimates of both children, and the search recurses into both — a latent child into its stage,
//      a joint child into a leaf node, which casts one 3-D vote for the joint;
//   3. per joint, the T votes of all trees meet by Gaussian mean shift (inference.bandwidth_mm),
//      started from every vote; the joint takes the mode nearest its dependent vertex (the mean over the
//      trees of the estimate of its parent in the LTM).
// Read-only on the forest: frames may run in parallel.
#include "datasets/frame.hpp"
#include "models/lrf/lrf_forest.hpp"
#include "models/pose_regression/hand_centroid.hpp"

#include <Eigen/Core>
#include <span>

namespace hf::lrf {

struct LrfPrediction {
  datasets::JointPositions joints;  // the LTM's layout
  pose_regression::HandCentroid centroid;  // ρ0
};

LrfPrediction predict_lrf(const LrfForest& forest, const datasets::Frame& frame);

// Step 3 for one joint: the mode of `votes` (mean shift with a Gaussian kernel of `bandwidth_mm`,
// started from every vote) nearest `reference`; `votes` must not be empty.
Eigen::Vector3d mode_nearest(std::span<const Eigen::Vector3d> votes, const Eigen::Vector3d& reference, double bandwidth_mm);

}  // namespace hf::lrf
