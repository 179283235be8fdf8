#pragma once
// Per-joint Euclidean 3D error between predictions and ground truth, the quantity every ICVL/NYU
// comparison starts from (uvd -> xyz with the dataset camera, then ||pred - gt||_2 in mm).
//
// Each entry is one of: a finite error (ground truth valid, prediction present), +infinity (ground
// truth valid but the prediction is missing or NaN: a failure at every threshold, never dropped),
// or NaN (ground truth invalid: the joint is not evaluated in that frame).
#include "datasets/pose_set.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace hf::eval {

inline constexpr double kMissingPredictionError = std::numeric_limits<double>::infinity();

struct JointErrors {
  int joint_count = 0;
  std::vector<double> error_mm;  // [frame][joint]
  std::size_t frame_count() const { return joint_count ? error_mm.size() / joint_count : 0; }
  double at(std::size_t f, int j) const { return error_mm[f * joint_count + j]; }
  static bool evaluated(double e) { return !std::isnan(e); }
  static bool failed(double e) { return std::isinf(e); }
};

// Both sets must have the same frame count and joint count (throws hf::core::Error otherwise).
JointErrors joint_errors(const datasets::PoseSet& ground_truth, const datasets::PoseSet& prediction);

// Per-frame error over the joints in `joints` (indices into the error table): the mean and the
// largest joint error. NaN when the frame has no evaluated joint; +inf when any evaluated joint
// failed.
std::vector<double> frame_mean_error_mm(const JointErrors& e, const std::vector<int>& joints);
std::vector<double> frame_max_error_mm(const JointErrors& e, const std::vector<int>& joints);

}  // namespace hf::eval
