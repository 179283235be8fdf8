#pragma once
// The RER's FeatureReader over training frames (cascade.hpp): sample i's features (Eq. 7,
// depth_features.hpp) read on its frame at its current state. The samples asked for are grouped
// by frame, each frame loaded once, OpenMP over frames; every sample's row is its own, so the
// result does not depend on the thread count.
#include "datasets/frame.hpp"

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace hf::rer {

class FrameFeatureReader {
 public:
  FrameFeatureReader(const datasets::FrameSource& data, const std::vector<std::size_t>& sample_frame, const Eigen::Matrix2Xf& offsets_mm,
                     double depth_range_mm)
      : data_(data), sample_frame_(sample_frame), offsets_mm_(offsets_mm), depth_range_mm_(depth_range_mm) {}

  // Rows: the features of states.col(samples[r]) on frame sample_frame[samples[r]].
  Eigen::MatrixXf operator()(const Eigen::MatrixXd& states, const std::vector<std::size_t>& samples) const;

 private:
  const datasets::FrameSource& data_;
  const std::vector<std::size_t>& sample_frame_;
  const Eigen::Matrix2Xf& offsets_mm_;
  double depth_range_mm_;
};

}  // namespace hf::rer
