#pragma once
// Depth statistics of a source for `hf-data info`: over every `stride`-th frame, the fraction of
// valid pixels and the minimum, maximum and mean valid depth. Frames are read in parallel.
#include "datasets/frame.hpp"

#include <cstddef>

namespace hf::datasets {

struct DepthStatistics {
  std::size_t frames_sampled = 0;
  std::size_t pixels = 0, valid_pixels = 0;
  double min_depth_mm = 0, max_depth_mm = 0, mean_depth_mm = 0;
  double valid_fraction() const { return pixels ? static_cast<double>(valid_pixels) / pixels : 0.0; }
};

DepthStatistics depth_statistics(const FrameSource& source, std::size_t stride = 1);

}  // namespace hf::datasets
