#pragma once
// The RER's features (guided-optimisation paper §6, Eq. 7): around each estimated joint j, f depth
// differences at offsets normalised by the joint's depth,
//
//   φ_jk = clamp( I(p_j + u_k · f_px / z_j) − z_j,  −D, D )
//
// p_j the pixel joint j projects to, z_j its depth, u_k a metric offset (mm) uniform in a disc of
// radius r (radius_mm), f_px the camera's focal length, D the hand's depth range (the tracker's θ_h).
// A probe off the image or on an invalid pixel reads as background: +D. All joints' features are
// concatenated, joint-major: index j · f + k.
#include "datasets/core/random_stream.hpp"
#include "datasets/frame.hpp"
#include "datasets/joint_layout.hpp"
#include "models/rer/rer_settings.hpp"

#include <Eigen/Core>
#include <vector>

namespace hf::rer {

// The RER's two random purposes (datasets/core/random_stream.hpp's StreamPurpose values, kept here
// so that the shared header is not touched; 30 and 31 are unused there).
inline constexpr auto kOffsetsPurpose = static_cast<core::StreamPurpose>(30);
inline constexpr auto kPerturbationPurpose = static_cast<core::StreamPurpose>(31);

// The offsets u_k of every joint, metric, in the image plane: 2 × (joints · f), joint-major, drawn
// from the stream (seed, joint, kOffsetsPurpose, k), uniform in the disc.
Eigen::Matrix2Xf draw_offsets(const FeatureSettings& settings, int joints);

// The features of one frame at `joints` (canonical 21, camera frame), into `out` (size offsets.cols()).
// An invalid joint, or one at a depth ≤ 0, reads +D for all its features.
void read_features(const datasets::Frame& frame, const Eigen::Matrix3Xd& joints_mm, const Eigen::Matrix2Xf& offsets_mm,
                   double depth_range_mm, float* out);

}  // namespace hf::rer
