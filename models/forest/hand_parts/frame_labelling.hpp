#pragma once
// Inference of the per-pixel classifier on one frame: every pixel of the segmented hand, or a
// random subset of `max_pixels` of them (the guided-optimisation paper classifies 1,000 points),
// gets the averaged tree posterior (Eq. 4) and the argmax (Eq. 5), taken when the filter is on
// over the depth-gated filter of those posteriors across the hand (posterior_filter.hpp). The
// probes are rescaled from the forest's training camera to the frame's (probe_ratios.hpp).
#include "datasets/frame.hpp"
#include "models/forest/hand_parts/hand_part_forest.hpp"
#include "models/forest/hand_parts/pixel_training_set.hpp"
#include "models/forest/hand_parts/posterior_filter.hpp"
#include "models/segmentation/hand_region.hpp"

#include <cstdint>
#include <vector>

namespace hf::forest {

struct LabellingSettings {
  segmentation::HandRegionSettings segmentation;  // models/segmentation/hand_region.hpp
  int max_pixels = 0;      // 0: every hand pixel
  std::uint64_t seed = 0;  // subset choice, per frame from (seed, frame index)
  PosteriorFilter filter;  // off by default; hf-predict takes the model's inference settings
};

struct FrameLabelling {
  int width_px = 0, class_count = 0;
  std::vector<std::uint32_t> pixel;   // y * width + x of each classified pixel
  std::vector<float> posterior;       // [pixel][class_count]: Eq. (4), never filtered (mean shift reads it)
  std::vector<std::uint8_t> label;    // argmax per classified pixel, of the filtered posterior when the filter is on
  std::vector<std::uint8_t> forest_label;  // argmax of Eq. (4) itself (= label when the filter is off)
  // Full-size label image: the argmax at classified pixels, background (17) off the hand and
  // unlabelled (255) at hand pixels left out of the subset.
  datasets::PartLabelImage image;
};

FrameLabelling label_frame(const HandPartForest& forest, const datasets::Frame& frame, const LabellingSettings& settings,
                           std::uint64_t frame_index);

}  // namespace hf::forest
