#pragma once
// The training samples of HSO's 12 forests (Tang et al. 2015, §3.2), from frames with a label pose
// in the rig's parametrisation. Per frame: the hand segmented from the depth alone (settings
// .segmentation), its centroid p_1 = CoM(Z) (models/pose_regression/hand_centroid.hpp), one probe image
// shared by every forest, and the rig's forward kinematics of the label pose. Per partial pose p and
// frame, `samples.per_image` samples: the evaluation point p_l (the centroid, or the label pose's
// joint) projected, the pixel moved uniformly by ± `jitter_px` (sample 0 unmoved; stream (seed, p,
// kPixelSampling, frame)) and back-projected at p_l's depth to p_l'; the feature centre there,
// normalised by p_l's depth (Eq. 5); ζ = children − p_l' (3 per child) and θ = the label's partial
// pose (layer 1: wrist − p_1'). Every draw depends on the seed, the partial pose and the frame only.
#include "datasets/core/progress.hpp"
#include "datasets/frame.hpp"
#include "models/forest/hand_parts/probe_image.hpp"
#include "models/hand/hand_kinematics.hpp"
#include "models/hso/hso_settings.hpp"
#include "models/hso/partial_poses.hpp"
#include "models/pose_regression/centred_depth_feature.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace hf::hso {

struct PartialPoseSamples {
  int zeta_dims = 0, theta_dims = 0;
  std::vector<std::uint32_t> first_sample;  // samples of image i: [first_sample[i], first_sample[i + 1])
  std::vector<std::uint32_t> image_of;
  std::vector<pose_regression::FeatureCentre> centre;
  std::vector<float> zeta_mm, theta;  // per sample zeta_dims and theta_dims values
  std::size_t size() const { return image_of.size(); }
};

struct HsoTrainingSet {
  datasets::Camera training_camera;
  std::vector<forest::ProbeImage> images;  // the frames kept
  std::array<PartialPoseSamples, kPartialPoseCount> partial;
  std::size_t frames_read = 0, frames_without_hand = 0, frames_without_pose = 0;
  std::uint64_t content_fingerprint = 0;  // FNV-1a of the depth and label poses read

  std::size_t memory_bytes() const;
};

// `label_poses[i]`: frame i's pose (nullopt: left out, counted). Throws hf::core::Error naming the
// source when the pose list does not fit the source or the camera is not usable.
HsoTrainingSet build_hso_training_set(const datasets::FrameSource& source, const std::vector<std::optional<hand::HandPose>>& label_poses,
                                      const hand::HandKinematics& kinematics, const HsoSettings& settings,
                                      core::Progress* progress = nullptr);

}  // namespace hf::hso
