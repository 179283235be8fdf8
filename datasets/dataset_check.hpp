#pragma once
// `hf-data check`: every frame of a source decodes, its labels are in range, and the counts agree.
// Per sequence it counts frames, decode failures, valid / invalid joints, joints whose depth is not
// positive or not finite (a failure), joints projecting outside the image (reported: real labels do
// leave the frame), and the median gap between the depth image and the label depth at the valid
// joints (the sanity check that labels and images belong together). Frames are checked in parallel.
#include "datasets/core/progress.hpp"
#include "datasets/frame.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace hf::datasets {

struct SequenceCheck {
  std::string sequence;
  std::size_t frames = 0, decode_failures = 0;
  std::size_t joints_valid = 0, joints_invalid = 0, joints_bad_depth = 0, joints_outside_image = 0;
  std::size_t depth_samples = 0;      // valid joints with a valid depth pixel under them
  double median_depth_gap_mm = 0;     // |depth image - label depth| at those joints
};

struct DatasetCheckReport {
  std::string dataset;
  std::size_t frames = 0, frames_with_depth = 0;
  std::vector<SequenceCheck> sequences;  // in order of first appearance
  std::vector<std::string> failures;     // the first messages (at most 20), one line each
  std::size_t failure_count = 0;
  bool ok() const { return failure_count == 0; }
};

DatasetCheckReport check_dataset(const FrameSource& source, core::Progress* progress = nullptr);

}  // namespace hf::datasets
