#pragma once
// The frames the Latent Regression Forest learns from (LRF paper §4.2): per frame the hand segmented
// without ground truth (settings.segmentation), its centroid ρ0 (models/pose_regression/hand_centroid.hpp),
// the probe image of the segmented pixels with the frame's probe ratios against the training camera,
// the joints in the latent tree model's joint layout, and the frame's training subset S_d of
// Algorithm 1, drawn uniformly from the stream (seed, 0, kLrfSubset, frame). Frames without a segmented
// hand or with an invalid joint are left out and counted. Every draw depends on the seed and the frame
// only, so the set is the same on any thread count.
#include "datasets/core/progress.hpp"
#include "datasets/frame.hpp"
#include "models/forest/hand_parts/probe_image.hpp"
#include "models/lrf/lrf_settings.hpp"

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace hf::lrf {

struct LrfFrame {
  forest::ProbeImage image;
  datasets::Camera camera;        // the frame's own (its projection of the vertex positions)
  forest::ProbeRatios ratios;     // its probe ratios against the training camera
  Eigen::Vector3d rho0_mm{0, 0, 0};  // ρ0, camera frame
  Eigen::Matrix3Xd joints_mm;     // 3 x J, the LTM's joint layout
  int subset = 0;                 // d of S_d
};

struct LrfTrainingSet {
  datasets::Camera training_camera;
  std::string joint_layout;
  int joint_count = 0;
  int subsets = 0;  // D
  std::vector<LrfFrame> frames;
  std::size_t frames_read = 0, frames_without_hand = 0, frames_with_invalid_joints = 0;
  std::uint64_t content_fingerprint = 0;  // FNV-1a of the depth and joints read, for provenance
  std::size_t memory_bytes() const;
};

// `joint_layout` is the LTM's (the source's is mapped into it through the canonical skeleton when they
// differ); `subsets` is D (>= 2). Throws hf::core::Error naming the source for a source without joints
// or a layout that cannot be mapped.
LrfTrainingSet build_lrf_training_set(const datasets::FrameSource& source, const LrfSettings& settings,
                                      const std::string& joint_layout, int subsets, core::Progress* progress = nullptr);

}  // namespace hf::lrf
